/// @file flow_gate.cpp
/// @brief Roundabout gate of the flow rule (flow_gate.hpp, docs/algorithm.md §5.23).
#include "uvswarm/flow_gate.hpp"

#include <algorithm>
#include <cmath>

namespace uvswarm {

FlowWindow densest_window(std::vector<FlowConflict>& conflicts, double window_m) {
  FlowWindow best;
  std::sort(conflicts.begin(), conflicts.end(),
            [](const FlowConflict& a, const FlowConflict& b) { return a.L_m < b.L_m; });
  // two pointers: window [L_a, L_a + W] for every conflict a, in ascending L_a (strict '>'
  // keeps the nearest window on ties)
  double S = 0.0;
  std::size_t hi = 0;
  for (std::size_t a = 0; a < conflicts.size(); ++a) {
    if (a > 0) S -= conflicts[a - 1].fade;
    if (hi < a) hi = a;
    while (hi < conflicts.size() && conflicts[hi].L_m <= conflicts[a].L_m + window_m)
      S += conflicts[hi++].fade;
    if (S > best.S || best.n == 0) {
      best.S = S;
      best.n = int(hi - a);
      best.L_lo_m = conflicts[a].L_m;
      best.L_hi_m = conflicts[a].L_m + window_m;
    }
  }
  return best;
}

double flow_gate_factor(double S, double n_min) {
  return std::clamp(S - (n_min - 1.0), 0.0, 1.0);
}

double roundabout_rotation(const Vec2& p_m, const Vec2& goal_m, const Vec2& centre_m,
                           double rho_m, double max_rad) {
  const Vec2 to_goal = goal_m - p_m, q = centre_m - p_m;
  const double d_goal = to_goal.norm(), D = q.norm();
  if (!(d_goal > 0.0)) return -1.0;
  const Vec2 g_hat = to_goal / d_goal;
  const double along = q.dot(g_hat);  // C's projection on the goal line
  const double lateral = std::abs(g_hat.x() * q.y() - g_hat.y() * q.x());
  // the segment p -> goal passes within rho of C only if C's foot lies on it (or the goal
  // itself is inside the disc, where the drone must go anyway: leave)
  if (!(along > 0.0 && along < d_goal && lateral < rho_m)) return -1.0;
  if ((goal_m - centre_m).norm() <= rho_m) return -1.0;
  const double beta_c = std::atan2(q.y(), q.x());
  const double beta = D > rho_m ? beta_c - std::asin(rho_m / D) : beta_c - 0.5 * kPi;
  const double rot = wrap_angle(std::atan2(g_hat.y(), g_hat.x()) - beta);
  return std::clamp(rot, 0.0, max_rad);
}

}  // namespace uvswarm
