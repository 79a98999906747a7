/// @file message_gate.cpp
/// @brief Chi-square gates of state messages (message_gate.hpp, docs/threat-model.md).
#include "uvswarm/message_gate.hpp"

#include <Eigen/Cholesky>
#include <boost/math/distributions/chi_squared.hpp>
#include <cmath>
#include <limits>

#include "uvswarm/check.hpp"

namespace uvswarm {

int SenderIntegrity::record(bool passed, int flag_after_failures, int unflag_after_passes) {
  if (passed) {
    consecutive_failures = 0;
    ++consecutive_passes;
    if (flagged && consecutive_passes >= unflag_after_passes) {
      flagged = false;
      return -1;
    }
    return 0;
  }
  consecutive_passes = 0;
  ++consecutive_failures;
  if (!flagged && consecutive_failures >= flag_after_failures) {
    flagged = true;
    return +1;
  }
  return 0;
}

double chi2_gate(int dof, double prob) {
  UVSWARM_CHECK(dof >= 1, "dof = " << dof << " (allowed: >= 1)");
  check_range("gate_prob", prob, 0.0, 1.0, true, false);
  if (prob >= 1.0) return std::numeric_limits<double>::infinity();
  // The quantile is an iterative inverse (a few µs) and every state message asks for the same
  // one or two: a per-thread memo of the last few (dof, prob) pairs returns the same double.
  struct Memo {
    int dof = 0;
    double prob = -1.0, gate = 0.0;
  };
  constexpr int kMemo = 4;
  thread_local Memo memo[kMemo];
  thread_local int next = 0;
  for (const Memo& m : memo)
    if (m.dof == dof && m.prob == prob) return m.gate;
  const double gate = boost::math::quantile(boost::math::chi_squared(double(dof)), prob);
  memo[next] = Memo{dof, prob, gate};
  next = (next + 1) % kMemo;
  return gate;
}

double state_message_nis(const Eigen::Matrix<double, 6, 1>& x, const Eigen::Matrix<double, 6, 6>& P,
                         const Eigen::Vector4d& z, const Eigen::Vector4d& sigma) {
  const Eigen::Vector2d nu = z.head<2>() - x.head<2>();
  Eigen::Matrix2d S = P.topLeftCorner<2, 2>();
  S.diagonal() += sigma.head<2>().cwiseProduct(sigma.head<2>());
  const Eigen::Matrix2d Ss = 0.5 * (S + S.transpose());
  Eigen::LLT<Eigen::Matrix2d> llt(Ss);
  if (llt.info() != Eigen::Success || !nu.allFinite()) {
    return std::numeric_limits<double>::infinity();
  }
  return nu.dot(llt.solve(nu));
}

double range_bearing_nis(const Vec2& p_m, const Eigen::Matrix2d& P_pos_m2, double range_m,
                         double range_sigma_m, double bearing_rad, double bearing_sigma_rad,
                         const Vec2& observer_p_m) {
  const Vec2 d = p_m - observer_p_m;
  const double r = d.norm();
  if (!(r > 1e-9) || !std::isfinite(r)) return std::numeric_limits<double>::infinity();
  const Vec2 u = d / r, n(-u.y(), u.x());
  Eigen::Matrix2d J;
  J.row(0) = u.transpose();
  J.row(1) = n.transpose() / r;
  Eigen::Matrix2d S = J * P_pos_m2 * J.transpose();
  S(0, 0) += range_sigma_m * range_sigma_m;
  S(1, 1) += bearing_sigma_rad * bearing_sigma_rad;
  S = (0.5 * (S + S.transpose())).eval();
  const Vec2 nu(range_m - r, wrap_angle(bearing_rad - std::atan2(d.y(), d.x())));
  Eigen::LLT<Eigen::Matrix2d> llt(S);
  if (llt.info() != Eigen::Success || !nu.allFinite()) {
    return std::numeric_limits<double>::infinity();
  }
  return nu.dot(llt.solve(nu));
}

double uv_crosscheck_nis(const ClaimedState& c, double t_uv_s, double range_m,
                         double range_sigma_m, double bearing_rad, double bearing_sigma_rad,
                         const Vec2& observer_p_m) {
  const double dt = t_uv_s - c.t_s;
  const Vec2 p = c.p_m + dt * c.v_mps + 0.5 * dt * dt * c.a_mps2;
  const double h = 0.5 * dt * dt;
  const double var = c.p_sigma_m * c.p_sigma_m + dt * dt * c.v_sigma_mps * c.v_sigma_mps +
                     h * h * c.a_sigma_mps2 * c.a_sigma_mps2;
  return range_bearing_nis(p, var * Eigen::Matrix2d::Identity(), range_m, range_sigma_m,
                           bearing_rad, bearing_sigma_rad, observer_p_m);
}

}  // namespace uvswarm
