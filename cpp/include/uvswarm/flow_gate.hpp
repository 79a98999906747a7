#pragma once
/// @file flow_gate.hpp
/// @brief The roundabout gate of the flow rule (docs/algorithm.md §5.23, issue 9 sixth pass):
/// the §5.20 rotation is only wanted where many crossing conflicts share one centre (a circle
/// swap: every goal line passes through the same point), not where conflicts are spread along
/// the goal line (random fields, lanes crossing at several points), where a right rotation per
/// conflict sends a drone into the next one.
///
/// Input: the conflicts of one decision, each with its conflict point at distance L_j [m] along
/// the own goal line and its fade w_j in [0, 1] (flow_rule.hpp). The densest window is the
/// interval [L_a, L_a + W] (a a conflict) maximising S = Σ_{L_a ≤ L_j ≤ L_a + W} w_j (ties: the
/// nearest L_a). The gate's factor is g = clamp(S − (n_min − 1), 0, 1): 0 with fewer than
/// n_min − 1 full conflicts at one centre, 1 from n_min, linear between, so the rotation grows
/// continuously as conflicts gather.
#include <cmath>
#include <cstddef>
#include <vector>

#include "uvswarm/types.hpp"

namespace uvswarm {

/// One straight-line conflict on the own goal line.
struct FlowConflict {
  double L_m = 0.0;   ///< conflict point's distance along the goal line [m]
  double fade = 0.0;  ///< w_j in [0, 1]
};

/// The densest window of a set of conflicts.
struct FlowWindow {
  double L_lo_m = 0.0;   ///< start of the window [m] (L_a)
  double L_hi_m = 0.0;   ///< end of the window [m] (L_a + W)
  double S = 0.0;        ///< summed fades in the window
  int n = 0;             ///< conflicts in the window
};

/// Densest window of length window_m (> 0) over conflicts (any order; sorted in place).
/// Empty input: S = 0, n = 0.
FlowWindow densest_window(std::vector<FlowConflict>& conflicts, double window_m);

/// Gate factor clamp(S − (n_min − 1), 0, 1) for n_min >= 1.
double flow_gate_factor(double S, double n_min);

/// The roundabout a drone joined (PlannerMemory::roundabout): its centre C and radius rho,
/// kept from the detection (the gate open) until the drone has gone round it (its straight
/// line to the goal clears the disc, or C is behind) or hold_max_s has passed.
struct RoundaboutMemory {
  bool valid = false;
  Vec2 centre_m{0.0, 0.0};
  double rho_m = 0.0;
  double t_join_s = 0.0;
  double t_left_s = -HUGE_VAL;  ///< when the last roundabout was left [s]
};

/// Right rotation [rad] of the goal bearing that passes the disc (C, rho) with C on the left
/// (a counter-clockwise roundabout): the goal line from p (bearing beta_g to the goal at
/// d_goal) passes within rho of C ahead of p -> beta = bearing(C) − asin(rho/|C − p|)
/// (outside the disc; inside: bearing(C) − π/2, the tangent), rotation = wrap(beta_g − beta)
/// clipped to [0, max_rad]; the line clear of the disc or C not ahead: −1 (leave it).
double roundabout_rotation(const Vec2& p_m, const Vec2& goal_m, const Vec2& centre_m,
                           double rho_m, double max_rad);

}  // namespace uvswarm
