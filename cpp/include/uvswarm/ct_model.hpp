#pragma once
/// @file ct_model.hpp
/// @brief Coordinated-turn motion models in polar form on the UKF template (ukf.hpp):
/// CTRV x = [px, py, v, theta, omega] and CTRA x = [px, py, v, theta, omega, a], with exact
/// arc integration (safe as omega -> 0), process noise on the turn rate and the longitudinal
/// acceleration / jerk, and wrapped heading residuals with a circular heading mean.
///
/// Kinematics (unicycle, the drones' own model): p' = v e(theta), v' = a, theta' = omega,
/// e(theta) = (cos theta, sin theta). With omega and a constant over T the exact solution is
///   p(T) = p0 + v0 S1(omega, T) e0 + a S2(omega, T) e0,
///   S1 = int_0^T R(omega s) ds,  S2 = int_0^T s R(omega s) ds  (R = 2D rotation),
/// both of the form [[c, -s], [s, c]] with closed forms below and Taylor series for
/// |omega T| < 1e-3 (truncation error < 1e-18 relative), so omega = 0 is plain
/// straight-line (CV / CA) motion with no division by zero. docs/algorithm.md section 4.4.
#include <Eigen/Core>
#include <cmath>

#include "uvswarm/check.hpp"
#include "uvswarm/measurement_models.hpp"
#include "uvswarm/types.hpp"
#include "uvswarm/ukf.hpp"

namespace uvswarm {

/// Coefficients of S1 = [[c1, -s1], [s1, c1]] and S2 = [[c2, -s2], [s2, c2]] for a turn at
/// omega [rad/s] over T [s] (see the file comment).
struct TurnIntegrals {
  double c1 = 0.0, s1 = 0.0, c2 = 0.0, s2 = 0.0;
  /// S1 * u
  Vec2 S1(const Vec2& u) const { return Vec2(c1 * u.x() - s1 * u.y(), s1 * u.x() + c1 * u.y()); }
  /// S2 * u
  Vec2 S2(const Vec2& u) const { return Vec2(c2 * u.x() - s2 * u.y(), s2 * u.x() + c2 * u.y()); }
};

/// turn_integrals with sin(omega T) and cos(omega T) supplied by a caller that needs them too
/// (the IMM's CT flow rotates by the same angle: one evaluation instead of two, issue 10).
inline TurnIntegrals turn_integrals(double omega_radps, double T_s, double sin_th, double cos_th) {
  const double th = omega_radps * T_s, T = T_s, T2 = T * T;
  TurnIntegrals r;
  if (std::abs(th) < 1e-3) {
    const double t2 = th * th, t4 = t2 * t2;
    r.c1 = T * (1.0 - t2 / 6.0 + t4 / 120.0);
    r.s1 = T * th * (0.5 - t2 / 24.0 + t4 / 720.0);
    r.c2 = T2 * (0.5 - t2 / 8.0 + t4 / 144.0);
    r.s2 = T2 * th * (1.0 / 3.0 - t2 / 30.0 + t4 / 840.0);
  } else {
    const double w = omega_radps, s = sin_th, c = cos_th;
    r.c1 = s / w;
    r.s1 = (1.0 - c) / w;
    r.c2 = T * s / w + (c - 1.0) / (w * w);
    r.s2 = -T * c / w + s / (w * w);
  }
  return r;
}

inline TurnIntegrals turn_integrals(double omega_radps, double T_s) {
  const double th = omega_radps * T_s;
  if (std::abs(th) < 1e-3) return turn_integrals(omega_radps, T_s, 0.0, 1.0);  // series branch
  return turn_integrals(omega_radps, T_s, std::sin(th), std::cos(th));
}

/// UKF hooks for a state whose component H is an angle: wrapped residual, circular mean.
template <int H>
struct AngleHooks {
  template <class V>
  static V residual(const V& a, const V& b) {
    V r = a - b;
    r(H) = wrap_angle(r(H));
    return r;
  }
  template <class Sig, class W>
  static auto mean(const Sig& X, const W& wm) -> Eigen::Matrix<double, Sig::RowsAtCompileTime, 1> {
    Eigen::Matrix<double, Sig::RowsAtCompileTime, 1> m = X * wm;
    double s = 0.0, c = 0.0;
    for (int i = 0; i < X.cols(); ++i) {
      s += wm(i) * std::sin(X(H, i));
      c += wm(i) * std::cos(X(H, i));
    }
    m(H) = std::atan2(s, c);
    return m;
  }
};

/// Continuous white-noise blocks along one axis: white acceleration (order 2) and white jerk
/// (order 3), q = spectral density.
inline Eigen::Matrix2d white_accel_block(double T, double q) {
  Eigen::Matrix2d m;
  m << T * T * T / 3.0, T * T / 2.0, T * T / 2.0, T;
  return q * m;
}

/// CTRV: x = [px, py, v, theta, omega]; noise: white longitudinal acceleration q_acc
/// [m^2/s^3] on (along-track position, v) and white turn acceleration q_yaw [rad^2/s^3] on
/// (theta, omega). Q is evaluated at the prior mean's heading (state dependent, PSD, rank 4).
struct CtrvModel {
  static constexpr int kN = 5;
  static constexpr int kHeading = 3;
  using VecN = Eigen::Matrix<double, kN, 1>;
  using MatN = Eigen::Matrix<double, kN, kN>;
  static VecN fx(const VecN& x, double T) {
    const TurnIntegrals ti = turn_integrals(x(4), T);
    const Vec2 e0(std::cos(x(3)), std::sin(x(3)));
    VecN y = x;
    y.head<2>() += x(2) * ti.S1(e0);
    y(3) = wrap_angle(x(3) + x(4) * T);
    return y;
  }
  static MatN Q(const VecN& x, double T, double q_acc, double q_yaw) {
    const Vec2 e(std::cos(x(3)), std::sin(x(3)));
    const Eigen::Matrix2d A = white_accel_block(T, q_acc), W = white_accel_block(T, q_yaw);
    MatN Qm = MatN::Zero();
    Qm.topLeftCorner<2, 2>() = A(0, 0) * e * e.transpose();
    Qm.block<2, 1>(0, 2) = A(0, 1) * e;
    Qm.block<1, 2>(2, 0) = A(1, 0) * e.transpose();
    Qm(2, 2) = A(1, 1);
    Qm.block<2, 2>(3, 3) = W;
    return Qm;
  }
};

/// CTRA: x = [px, py, v, theta, omega, a]; noise: white longitudinal jerk q_acc [m^2/s^5] on
/// (along-track position, v, a) and white turn acceleration q_yaw [rad^2/s^3] on (theta, omega).
struct CtraModel {
  static constexpr int kN = 6;
  static constexpr int kHeading = 3;
  using VecN = Eigen::Matrix<double, kN, 1>;
  using MatN = Eigen::Matrix<double, kN, kN>;
  static VecN fx(const VecN& x, double T) {
    const TurnIntegrals ti = turn_integrals(x(4), T);
    const Vec2 e0(std::cos(x(3)), std::sin(x(3)));
    VecN y = x;
    y.head<2>() += x(2) * ti.S1(e0) + x(5) * ti.S2(e0);
    y(2) = x(2) + x(5) * T;
    y(3) = wrap_angle(x(3) + x(4) * T);
    return y;
  }
  static MatN Q(const VecN& x, double T, double q_jerk, double q_yaw) {
    const Vec2 e(std::cos(x(3)), std::sin(x(3)));
    const double T2 = T * T, T3 = T2 * T, T4 = T3 * T, T5 = T4 * T;
    const double J[3][3] = {{T5 / 20.0, T4 / 8.0, T3 / 6.0},
                            {T4 / 8.0, T3 / 3.0, T2 / 2.0},
                            {T3 / 6.0, T2 / 2.0, T}};
    // along-track generalised coordinates (s, v, a) -> state rows (px,py), 2, 5
    Eigen::Matrix<double, kN, 3> G = Eigen::Matrix<double, kN, 3>::Zero();
    G.block<2, 1>(0, 0) = e;
    G(2, 1) = 1.0;
    G(5, 2) = 1.0;
    Eigen::Matrix3d Jm;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) Jm(i, j) = q_jerk * J[i][j];
    MatN Qm = G * Jm * G.transpose();
    Qm.block<2, 2>(3, 3) += white_accel_block(T, q_yaw);
    return Qm;
  }
};

/// A broadcast state message z = [px, py, vx, vy] seen by a polar state: h = [p, v e(theta)].
struct PolarStateModel : LinearHooks {
  static constexpr int kM = 4;
  template <class VecN>
  Eigen::Matrix<double, 4, 1> h(const VecN& x) const {
    Eigen::Matrix<double, 4, 1> z;
    z << x(0), x(1), x(2) * std::cos(x(3)), x(2) * std::sin(x(3));
    return z;
  }
};

/// A polar coordinated-turn UKF (Model = CtrvModel or CtraModel): predict with the exact arc,
/// update with position, state message or range + bearing; the heading is kept in (-pi, pi].
/// The members are defined in ct_ukf_impl.hpp and instantiated once for CTRV and CTRA in
/// cpp/src/ct_ukf.cpp (`extern template` below; README "Install time").
template <class Model>
class PolarTurnUkf {
 public:
  static constexpr int kN = Model::kN;
  using VecN = typename Model::VecN;
  using MatN = typename Model::MatN;
  using Hooks = AngleHooks<Model::kHeading>;

  /// @param q_acc longitudinal noise density (CTRV: acceleration [m^2/s^3], CTRA: jerk
  ///   [m^2/s^5]), > 0; @param q_yaw turn-acceleration density [rad^2/s^3], > 0
  PolarTurnUkf(const VecN& x0, const MatN& P0, double q_acc, double q_yaw,
               const SigmaPointParams& sp = {});
  const VecN& x() const { return ukf_.x(); }
  const MatN& P() const { return ukf_.P(); }
  const UnscentedKalmanFilter<kN>& ukf() const { return ukf_; }
  void set_state(const VecN& x, const MatN& P);
  /// Process noise used by predict(dt): Q at the current mean's heading.
  MatN Q(double dt_s) const;
  /// Predict by dt_s >= 0 (0 is a no-op).
  void predict(double dt_s);
  double update_position(const Vec2& z, const Mat2& R);
  double update_state(const Eigen::Vector4d& z, const Eigen::Matrix4d& R);
  double update_range_bearing(const Vec2& z, const Mat2& R, const Vec2& observer_m);

 private:
  double after(double nis) {
    wrap_heading();
    return nis;
  }
  void wrap_heading();
  UnscentedKalmanFilter<kN> ukf_;
  double q_acc_, q_yaw_;
};

extern template class PolarTurnUkf<CtrvModel>;
extern template class PolarTurnUkf<CtraModel>;

using CtrvUkf = PolarTurnUkf<CtrvModel>;
using CtraUkf = PolarTurnUkf<CtraModel>;

}  // namespace uvswarm
