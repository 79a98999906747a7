#pragma once
/// @file ca_model.hpp
/// @brief Constant-acceleration (CA) motion model in D = 2 or 3 dimensions, with the
/// continuous white-jerk process noise, and the CA unscented filter built on ukf.hpp.
///
/// State layout (block by derivative): x = [p (D), v (D), a (D)], so 2D is
/// [px, py, vx, vy, ax, ay] (the TrackManager layout) and 3D is [px, py, pz, vx, vy, vz, ax, ay, az].
///
/// Seed: S(k) = Phi S(k-1) + W(k), rho(k) = rho(k-1) + T V + 1/2 T^2 a, V(k) = V(k-1) + T a.
/// Per axis Phi = [[1, T, T^2/2], [0, 1, T], [0, 0, 1]] and, for white jerk of spectral density
/// q [m^2/s^5], Q = q [[T^5/20, T^4/8, T^3/6], [T^4/8, T^3/3, T^2/2], [T^3/6, T^2/2, T]]
/// (Bar-Shalom, Li & Kirubarajan 2001, Sec. 6.2.3: the discretised continuous Wiener-process
/// acceleration model). Both are exact for any T, so a long gap is one prediction step.
#include <Eigen/Core>

#include "uvswarm/check.hpp"
#include "uvswarm/measurement_models.hpp"
#include "uvswarm/ukf.hpp"

namespace uvswarm {

template <int D>
struct ConstantAccelerationModel {
  static_assert(D == 2 || D == 3, "constant-acceleration model is 2D or 3D");
  static constexpr int kN = 3 * D;
  using VecN = Eigen::Matrix<double, kN, 1>;
  using MatN = Eigen::Matrix<double, kN, kN>;

  /// Transition matrix Phi(T) (seed's Phi), T = dt_s >= 0.
  static MatN Phi(double dt_s) {
    MatN F = MatN::Identity();
    for (int a = 0; a < D; ++a) {
      F(a, D + a) = dt_s;
      F(a, 2 * D + a) = 0.5 * dt_s * dt_s;
      F(D + a, 2 * D + a) = dt_s;
    }
    return F;
  }

  /// Closed-form white-jerk process noise Q(T) for spectral density q_jerk [m^2/s^5].
  static MatN Q(double dt_s, double q_jerk) {
    const double T = dt_s, T2 = T * T, T3 = T2 * T, T4 = T3 * T, T5 = T4 * T;
    const double axis[3][3] = {{T5 / 20.0, T4 / 8.0, T3 / 6.0},
                               {T4 / 8.0, T3 / 3.0, T2 / 2.0},
                               {T3 / 6.0, T2 / 2.0, T}};
    MatN Qm = MatN::Zero();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int a = 0; a < D; ++a) Qm(i * D + a, j * D + a) = q_jerk * axis[i][j];
    return Qm;
  }

  /// fx: the seed's rho(k) = rho + T V + T^2 a / 2, V(k) = V + T a, a(k) = a.
  static VecN fx(const VecN& x, double dt_s) {
    VecN y = x;
    y.template segment<D>(0) += dt_s * x.template segment<D>(D) +
                                (0.5 * dt_s * dt_s) * x.template segment<D>(2 * D);
    y.template segment<D>(D) += dt_s * x.template segment<D>(2 * D);
    return y;
  }
};

/// The CA unscented filter: a UnscentedKalmanFilter<3D> plus the CA process model and the
/// measurement models of measurement_models.hpp. Value type (copyable, no pointers).
///
/// Build cost: the member functions are defined in ca_ukf_impl.hpp and instantiated once, in
/// cpp/src/ca_ukf2.cpp and ca_ukf3.cpp (`extern template` below), so a unit that uses CaUkf
/// does not instantiate the unscented transform again (the most expensive code to compile).
template <int D>
class CaUkf {
 public:
  using Model = ConstantAccelerationModel<D>;
  static constexpr int kN = Model::kN;
  using VecN = typename Model::VecN;
  using MatN = typename Model::MatN;
  using VecD = Eigen::Matrix<double, D, 1>;
  using MatD = Eigen::Matrix<double, D, D>;
  using Vec2D = Eigen::Matrix<double, 2 * D, 1>;
  using Mat2D = Eigen::Matrix<double, 2 * D, 2 * D>;

  /// @param q_jerk white-jerk spectral density [m^2/s^5], > 0
  /// @param dt_s default prediction step [s], > 0
  CaUkf(const VecN& x0, const MatN& P0, double q_jerk, double dt_s,
        const SigmaPointParams& sp = {});

  const VecN& x() const { return ukf_.x(); }
  const MatN& P() const { return ukf_.P(); }
  double q_jerk() const { return q_jerk_; }
  double dt_s() const { return dt_s_; }
  const UnscentedKalmanFilter<kN>& ukf() const { return ukf_; }
  void set_state(const VecN& x, const MatN& P);

  /// Predict by dt_s >= 0 (0 is a no-op). Negative dt throws std::invalid_argument:
  /// the filter never runs backwards (see TrackManager for out-of-sequence data).
  void predict(double dt_s);
  void predict() { predict(dt_s_); }

  /// Position measurement z = p + noise.
  double update_position(const VecD& z_m, const MatD& R);
  /// Position + velocity (a broadcast state message).
  double update_state(const Vec2D& z, const Mat2D& R);
  /// Range + bearing (2D) or range + azimuth + elevation (3D) from `observer_m`.
  double update_range_bearing(const VecD& z, const MatD& R, const VecD& observer_m);
  /// Range only from `observer_m`.
  double update_range(double range_m, double range_var_m2, const VecD& observer_m);

 private:
  UnscentedKalmanFilter<kN> ukf_;
  double q_jerk_;
  double dt_s_;
};

extern template class CaUkf<2>;
extern template class CaUkf<3>;

using CaUkf2 = CaUkf<2>;
using CaUkf3 = CaUkf<3>;

}  // namespace uvswarm
