/// @file liveness.cpp
/// @brief UAVF liveness rules: progress memory and passing side (liveness.hpp).
#include "uvswarm/liveness.hpp"

#include <algorithm>
#include <cmath>

#include "uvswarm/check.hpp"

namespace uvswarm {

void LivenessParams::validate() const {
  check_range("w_ttc", w_ttc, 0.0, 1e3);
  check_range("w_side", w_side, 0.0, 1e3);
  check_range("side_conflict_m", side_conflict_m, 0.0, 100.0);
  check_range("side_cos_max", side_cos_max, -1.0, 1.0);
  check_range("w_prune", w_prune, 0.0, 1e3);
  check_range("stuck_time_s", stuck_time_s, 0.0, 1e4, true, false);
  check_range("stuck_progress_m", stuck_progress_m, 0.0, 1e3, true, false);
  check_range("recovery_time_s", recovery_time_s, 0.0, 1e3);
  check_range("recovery_turn_rad", recovery_turn_rad, 0.0, kPi);
  UVSWARM_CHECK(right_of_way >= 0 && right_of_way <= 2,
                "right_of_way = " << right_of_way << " (allowed: 0, 1 or 2)");
}

bool has_right_of_way(const LivenessParams& p, bool recovering, int self_id, int other_id) {
  return p.right_of_way > 0 && recovering && self_id >= 0 && other_id > self_id;
}

bool update_liveness(const LivenessParams& p, double t_s, double d_goal_m, LivenessMemory& m) {
  if (!std::isfinite(m.best_goal_dist_m)) {
    m.best_goal_dist_m = d_goal_m;
    m.best_t_s = t_s;
  }
  if (d_goal_m < m.best_goal_dist_m - p.stuck_progress_m) {
    m.best_goal_dist_m = d_goal_m;
    m.best_t_s = t_s;
  }
  if (t_s < m.recovery_until_s) return true;
  if (t_s - m.best_t_s >= p.stuck_time_s && p.recovery_time_s > 0.0) {
    m.recovery_until_s = t_s + p.recovery_time_s;
    // The timer restarts at the end of the recovery; progress made meanwhile counts from here.
    m.best_t_s = m.recovery_until_s;
    m.best_goal_dist_m = d_goal_m;
    ++m.recoveries;
    return true;
  }
  return false;
}

int arrival_sample(const Vec2* p, int n_samples, const Vec2& goal_m, double tol_m) {
  if (n_samples <= 0) return 0;
  const double tol2 = tol_m * tol_m;
  if ((p[0] - goal_m).squaredNorm() <= tol2) return 0;
  for (int k = 1; k < n_samples; ++k) {
    const Vec2 e = p[k] - p[k - 1];
    const double q = e.squaredNorm();
    const double tau = q > 0.0 ? std::clamp((goal_m - p[k - 1]).dot(e) / q, 0.0, 1.0) : 0.0;
    if ((p[k - 1] + tau * e - goal_m).squaredNorm() <= tol2) return k;
  }
  return n_samples;
}

double closest_approach_side(const Vec2* a, const Vec2* b, int n_samples, int& side) {
  side = 0;
  if (n_samples <= 0) return HUGE_VAL;
  double best = (a[0] - b[0]).squaredNorm();
  int k_best = 0;
  double tau_best = 0.0;
  for (int k = 0; k + 1 < n_samples; ++k) {
    const Vec2 d = b[k] - a[k];
    const Vec2 dd = (b[k + 1] - b[k]) - (a[k + 1] - a[k]);
    const double q = dd.squaredNorm();
    const double tau = q > 0.0 ? std::clamp(-d.dot(dd) / q, 0.0, 1.0) : 0.0;
    const double m = (d + tau * dd).squaredNorm();
    if (m < best) {
      best = m;
      k_best = k;
      tau_best = tau;
    }
  }
  const int k1 = std::min(k_best + 1, n_samples - 1);
  const Vec2 u = a[k1] - a[k_best];
  const Vec2 rel = (b[k_best] + tau_best * (b[k1] - b[k_best])) -
                   (a[k_best] + tau_best * (a[k1] - a[k_best]));
  const double cr = u.x() * rel.y() - u.y() * rel.x();
  if (u.squaredNorm() > 1e-12 && std::abs(cr) > 1e-12) side = cr > 0.0 ? 1 : -1;
  return std::sqrt(best);
}

}  // namespace uvswarm
