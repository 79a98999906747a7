#pragma once
/// @file liveness.hpp
/// @brief UAVF liveness (docs/algorithm.md §5.8): decentralised rules that keep dense swarms
/// flowing instead of freezing. Each drone decides from what it senses and receives; there is no
/// coordinator and no negotiation.
///  1. Time-to-contact-aware selection: among braking-safe candidates, J(c) = B(c) +
///     w_ttc·(1 − min(t_c, T)/T) + w_side·[wrong side] + w_prune·[pruned], t_c the first contact
///     of the candidate's horizon roll-out with any predicted neighbour (margin included), T the
///     horizon. A conflict-free candidate is preferred by its B(c) alone (the seed's rule).
///  2. Consistent passing side ("keep right"): a candidate whose roll-out passes a conflicting
///     neighbour (closest approach within side_conflict_m of contact) with that neighbour on
///     its right pays w_side; every drone applies the same rule, so in a head-on both veer right
///     and a circle swap turns into a counter-clockwise roundabout.
///  3. Stuck detection and recovery: no progress towards the goal (best distance improved by
///     less than stuck_progress_m) for stuck_time_s starts a recovery of recovery_time_s in which
///     the goal bearing used by sigma_t is rotated by −recovery_turn_rad (a detour to the right,
///     the same side for everyone).
///  4. Goal-aware look-ahead (§5.11): a roll-out ends where it first passes within the goal
///     tolerance (the drone arrives and leaves the airspace there), so a conflict predicted
///     after that moment enters neither the time-to-contact term nor the side rule. Without it
///     a drone approaching its goal sees its straight roll-out overshoot into the neighbours
///     that arrive next to it and orbits the goal for seconds. The hard checks (braking tubes,
///     non-cooperative tracks) still use the whole path.
///  5. Right of way (§5.19): while a drone is in recovery (rule 3), the soft terms (time to
///     contact, passing side; with right_of_way = 2 also the histogram pruning) leave out every
///     cooperative neighbour whose broadcast id is larger than its own. The ids form a strict
///     total order every drone evaluates identically, so in any set of drones that wait for
///     each other the one with the smallest id sees none of the others in its soft terms and
///     moves on the hard checks alone; the others keep yielding to it. A frozen ring (every
///     drone at rest because every moving candidate conflicts with neighbours that rest too)
///     cannot persist. The hard checks (braking tubes, close UV-only tracks) are unchanged, so
///     the safety argument of §5.7 is untouched.
#include "uvswarm/types.hpp"

namespace uvswarm {

struct LivenessParams {
  double w_ttc = 6.0;               ///< weight of the time-to-contact term, [0, 1e3]
  double w_side = 2.0;              ///< weight of passing a conflict on the wrong side, [0, 1e3]
  double side_conflict_m = 3.0;     ///< a neighbour whose closest approach is within this of
                                    ///< contact is a conflict for the side rule [m], [0, 100]
  double side_cos_max = 1.0;        ///< the side rule applies to a conflict only when the
                                    ///< cosine between the two mean directions is at most this
                                    ///< (1: every conflict; 0: only opposing ones), [-1, 1]
  double w_prune = 1.0;             ///< weight of a direction blocked in the masked histogram,
                                    ///< [0, 1e3]
  double stuck_time_s = 6.0;        ///< no progress for this long = stuck [s], (0, 1e4]
  double stuck_progress_m = 1.0;    ///< progress that resets the stuck timer [m], (0, 1e3]
  double recovery_time_s = 3.0;     ///< length of a recovery [s], [0, 1e3]
  double recovery_turn_rad = 1.0;   ///< goal bearing rotated right by this in recovery, [0, pi]
  int right_of_way = 2;             ///< rule 5 (§5.19): 0 off; 1 in recovery the soft terms
                                    ///< skip cooperative neighbours of larger id; 2 also the
                                    ///< histogram pruning, {0, 1, 2}
  void validate() const;
};

/// Per-drone progress memory (in PlannerMemory).
struct LivenessMemory {
  double best_goal_dist_m = HUGE_VAL;  ///< smallest distance to the goal so far [m]
  double best_t_s = 0.0;               ///< when it last improved by stuck_progress_m [s]
  double recovery_until_s = -HUGE_VAL; ///< recovering while t < this [s]
  int recoveries = 0;                  ///< recoveries started (diagnostics)
};

/// Updates the progress memory at time t with the current distance to the goal; returns true
/// while the drone is in recovery (a recovery starts when no progress was made for
/// stuck_time_s, and the timer restarts when it ends).
bool update_liveness(const LivenessParams& p, double t_s, double d_goal_m, LivenessMemory& m);

/// Right of way (rule 5, §5.19): true when the own drone, in recovery, leaves a cooperative
/// neighbour out of its soft terms — the neighbour's broadcast id is larger than the own one
/// (a strict total order every drone evaluates the same way from the ids it receives). Both
/// ids must be known (>= 0); the hard checks are never affected.
bool has_right_of_way(const LivenessParams& p, bool recovering, int self_id, int other_id);

/// Index of the first roll-out sample from which the path has passed within tol_m of the goal:
/// the smallest k >= 1 whose segment (k-1, k) comes within tol_m of goal (n_samples when never;
/// 0 when p[0] already is within tol_m).
int arrival_sample(const Vec2* p, int n_samples, const Vec2& goal_m, double tol_m);

/// Closest approach of two paths sampled at the same times (piecewise linear): returns the
/// minimum distance and writes the side of b seen from a at that moment along a's direction of
/// motion u_a (+1: b on a's left, −1: on its right, 0: undefined).
double closest_approach_side(const Vec2* a, const Vec2* b, int n_samples, int& side);

}  // namespace uvswarm
