#pragma once
/// @file imm.hpp
/// @brief Modes on the common Cartesian state [p, v, a, omega] (imm_state.hpp) and the
/// interacting-multiple-model (IMM) filter over one unscented filter per mode.
///
/// Modes:
///  - CA: constant acceleration in the world frame (ca_model.hpp on the first six entries),
///    omega carried unchanged (a random walk of density q_omega).
///  - CT: Cartesian coordinated turn with body-fixed acceleration: v' = omega J v + a,
///    a' = omega J a, omega' = 0 (J = 90 deg rotation). Exact solution over T:
///    v(T) = R(omega T)(v0 + T a0), a(T) = R(omega T) a0, p(T) = p0 + S1 v0 + S2 a0
///    (ct_model.hpp turn_integrals, safe at omega -> 0 where it is CA). With a0 along v0 this
///    is exactly CTRA (constant turn rate and longitudinal acceleration); a normal component
///    of a0 is an extra, rotating lateral acceleration.
///  Both: white jerk q_jerk [m^2/s^5] on (p, v, a) per axis (Bar-Shalom 6.2.3) and white
///  turn acceleration q_omega [rad^2/s^3] on omega (variance q_omega T per step).
///
/// IMM cycle (Blom & Bar-Shalom 1988; identical sequence to filterpy.kalman.IMMEstimator so
/// that it is an exact oracle): predict(Pi): cbar_j = sum_i Pi_ij mu_i,
/// w_ij = Pi_ij mu_i / cbar_j, x0_j = sum_i w_ij x_i, P0_j = sum_i w_ij (P_i + d d^T),
/// each mode's UKF predicts from (x0_j, P0_j), mu <- cbar. update(z): each mode's UKF updates,
/// L_j = N(nu_j; 0, S_j), mu_j <- mu_j L_j / sum (in log space: no underflow).
#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "uvswarm/check.hpp"
#include "uvswarm/ct_model.hpp"
#include "uvswarm/imm_state.hpp"
#include "uvswarm/measurement_models.hpp"
#include "uvswarm/ukf.hpp"

namespace uvswarm {

enum class ModeKind { CA = 0, CT = 1 };

/// One mode of the common state: its kinematics and process noise.
struct ModeModel {
  ModeKind kind = ModeKind::CA;
  double q_jerk = 1.0;   ///< white jerk density [m^2/s^5], > 0
  double q_omega = 0.1;  ///< white turn-acceleration density [rad^2/s^3], > 0
  void validate() const {
    check_positive("q_jerk", q_jerk);
    check_positive("q_omega", q_omega);
  }
  /// Noise-free transition over T >= 0.
  Vec7 fx(const Vec7& x, double T) const {
    Vec7 y = x;
    const Vec2 v0 = x.segment<2>(2), a0 = x.segment<2>(4);
    if (kind == ModeKind::CA) {
      y.head<2>() += T * v0 + (0.5 * T * T) * a0;
      y.segment<2>(2) += T * a0;
      return y;
    }
    const double th = x(6) * T, c = std::cos(th), s = std::sin(th);
    const TurnIntegrals ti = turn_integrals(x(6), T, s, c);
    const auto rot = [c, s](const Vec2& u) { return Vec2(c * u.x() - s * u.y(), s * u.x() + c * u.y()); };
    y.head<2>() += ti.S1(v0) + ti.S2(a0);
    y.segment<2>(2) = rot(v0 + T * a0);
    y.segment<2>(4) = rot(a0);
    return y;
  }
  /// Closed-form process noise over T (PSD by construction).
  Mat7 Q(double T) const {
    const double T2 = T * T, T3 = T2 * T, T4 = T3 * T, T5 = T4 * T;
    const double J[3][3] = {{T5 / 20.0, T4 / 8.0, T3 / 6.0},
                            {T4 / 8.0, T3 / 3.0, T2 / 2.0},
                            {T3 / 6.0, T2 / 2.0, T}};
    Mat7 Qm = Mat7::Zero();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int a = 0; a < 2; ++a) Qm(2 * i + a, 2 * j + a) = q_jerk * J[i][j];
    Qm(6, 6) = q_omega * T;
    return Qm;
  }
};

/// Mode transition matrix over dt from mean sojourn times tau_j [s]: Pi_jj = exp(-dt/tau_j),
/// the rest spread evenly over the other modes (rows sum to 1; dt = 0 gives the identity, so
/// several measurements at one time stamp do not mix repeatedly).
inline Eigen::MatrixXd mode_transition(const std::vector<double>& sojourn_s, double dt_s) {
  const int M = int(sojourn_s.size());
  check_nonnegative("dt_s", dt_s);
  Eigen::MatrixXd Pi = Eigen::MatrixXd::Identity(M, M);
  if (M < 2) return Pi;
  for (int j = 0; j < M; ++j) {
    check_positive("sojourn_s", sojourn_s[std::size_t(j)]);
    const double stay = std::exp(-dt_s / sojourn_s[std::size_t(j)]);
    for (int i = 0; i < M; ++i) Pi(j, i) = (i == j) ? stay : (1.0 - stay) / double(M - 1);
  }
  return Pi;
}

/// IMM time update by dt with transition matrix Pi (M x M, rows sum to 1). Transactional.
/// (Defined in imm.cpp, like the updates below: the unscented transform of the 7-state mode
/// filters is compiled once for the library.)
void imm_predict(ImmState& s, const std::vector<ModeModel>& modes, const Eigen::MatrixXd& Pi,
                 double dt_s, const SigmaPointParams& sp = {});

/// IMM measurement update with a measurement model of measurement_models.hpp reading the first
/// entries of the common state. Returns the log-likelihood log sum_j mu_j L_j. Transactional.
double imm_update(ImmState& s, const Vec2& z, const Mat2& R, const PositionModel<2>& model,
                  const SigmaPointParams& sp = {});
double imm_update(ImmState& s, const Eigen::Vector4d& z, const Eigen::Matrix4d& R,
                  const StateModel<2>& model, const SigmaPointParams& sp = {});
double imm_update(ImmState& s, const Vec2& z, const Mat2& R, const RangeBearingModel<2>& model,
                  const SigmaPointParams& sp = {});
double imm_update(ImmState& s, const Eigen::Matrix<double, 1, 1>& z,
                  const Eigen::Matrix<double, 1, 1>& R, const RangeModel<2>& model,
                  const SigmaPointParams& sp = {});

/// Initial IMM state: every mode starts at (x0, P0) with probabilities mu0.
inline ImmState make_imm_state(const Vec7& x0, const Mat7& P0, const std::vector<double>& mu0) {
  check_all_finite("x0", x0);
  check_spd("P0", P0);
  UVSWARM_CHECK(!mu0.empty() && mu0.size() <= kMaxImmModes,
                "mu0 has " << mu0.size() << " modes (allowed: 1 to " << kMaxImmModes << ")");
  double sum = 0.0;
  for (double m : mu0) {
    UVSWARM_CHECK(std::isfinite(m) && m >= 0.0, "mu0 entries must be >= 0, got " << m);
    sum += m;
  }
  UVSWARM_CHECK(std::abs(sum - 1.0) < 1e-9, "mu0 must sum to 1, got " << sum);
  ImmState s;
  s.x.assign(mu0.size(), x0);
  s.P.assign(mu0.size(), symmetrised(P0));
  s.mu = mu0;
  return s;
}

}  // namespace uvswarm
