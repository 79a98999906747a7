#pragma once
/// @file jerk_profile.hpp
/// @brief UAVF's smooth candidate set (issue 13, docs/algorithm.md §5.13): commands reachable
/// *smoothly* from the previous one — the commanded acceleration changes by at most
/// j_max·dt per period (a jerk limit on the speed) and the turn rate ramps from the current one
/// by at most alpha_s·dt per roll-out step (a turn-acceleration limit) — tried before the
/// seed's full candidate set, which stays as the fallback with a selection penalty. Safety is
/// untouched: every candidate, smooth or not, passes the same braking-safe check (§5.7) on the
/// command it would fly, and the braking fallback stays the hard brake.
///
/// Functions are pure and thread-safe.
#include <vector>

#include "uvswarm/candidates.hpp"
#include "uvswarm/kinematics.hpp"
#include "uvswarm/planner.hpp"

namespace uvswarm {

struct JerkProfileParams {
  /// Jerk limit of the smooth set's speed profile |a_i - a_{i-1}|/dt [m/s³], [0, 1e4];
  /// 0 = no smooth set (the seed's candidates only, bit-identical to before §5.13).
  double jerk_max_mps3 = 10.0;
  /// Turn-acceleration limit of the smooth set's turn-rate profiles [rad/s²], [0.1, 1e4].
  double turn_accel_max_radps2 = 4.0;
  /// Lateral jerk limit v·|dω/dt| of the smooth set [m/s³], [0, 1e4]; 0 = jerk_max_mps3.
  /// At speed v the turn acceleration is min(turn_accel_max, lateral_jerk_max / v).
  double lateral_jerk_max_mps3 = 30.0;
  /// Largest |turn rate| of the smooth set [rad/s], [0, 100]; 0 = omega_max. A heading change
  /// spread over a longer, gentler turn (the turn-rate RMS is quadratic in omega).
  double omega_max_radps = 0.0;
  /// Selection penalty of a smooth candidate whose target |turn rate| exceeds omega_max_radps
  /// [-], [0, 1e3] (it stays available where a sharper turn pays, e.g. at an obstacle).
  double w_sharp = 1.0;
  /// Speed levels of the smooth set over its acceleration window (plus the tracking level),
  /// [1, 51].
  int n_speeds = 3;
  /// Selection penalty of the seed's (non-smooth) candidates, in units of B(c), [0, 1e3]:
  /// one of them is flown only when it beats every smooth one by more than this (e.g. when no
  /// smooth candidate is braking-safe).
  double w_rough = 1.5;
  /// Turn-rate cap of the smooth set while the drone is *calm* [rad/s], [0, 100]; 0 = none
  /// (§5.16): no neighbour above Safe or within calm_range_m, and no static obstacle within
  /// calm_obstacle_range_m.
  /// Applied like omega_max_radps (targets beyond it pay w_sharp), the tighter of the two.
  double calm_omega_max_radps = 0.3;
  /// In calm, the cap is at least |heading error to the goal| / calm_turn_time_s [s], [0.1, 1e3]:
  /// a large alignment turn is spread over this time instead of being flown at the cap
  /// (or won by a sharp seed turn).
  double calm_turn_time_s = 3.0;
  /// A static obstacle nearer than this [m], [0, 1e4], ends the calm.
  double calm_obstacle_range_m = 30.0;
  /// A tracked neighbour nearer than this [m], [0, 1e4], ends the calm (default R3: any
  /// neighbour the fence reports; a dense swarm is never calm).
  double calm_range_m = 60.0;
  /// Weight of the quadratic turn rate over the horizon of a smooth candidate [-], [0, 1e3]
  /// (§5.16): + w_turn2·mean_k (w_k / omega_max)², a heading change spread over a gentler,
  /// longer turn costs less (the turn-rate RMS is quadratic in omega; sigma_v's mean |w_k|
  /// is not: it is the same for any turn of the same angle).
  double w_turn2 = 0.0;
  /// Throws std::invalid_argument naming the field and its allowed range.
  void validate() const;
  bool enabled() const { return jerk_max_mps3 > 0.0; }
};

/// Acceleration window of one period under the jerk limit: [a_prev - j·dt, a_prev + j·dt]
/// intersected with [a_min, a_max] and with the accelerations that keep the speed within
/// [v_min, v_max] after the period; when the intersection is empty, the admissible
/// acceleration nearest to the jerk window (the jerk limit yields to the kinematic limits).
void jerk_accel_window(const KinematicLimits& lim, double v_mps, double a_prev_mps2,
                       double jerk_max_mps3, double dt_s, double& a_lo_mps2, double& a_hi_mps2);

/// Jerk-limited tracking step towards the speed v_target: the largest acceleration magnitude
/// a (towards the target) from which ramping a down to 0 by j·dt per period still ends at
/// or before v_target: a²/(2j) + |a|·dt/2 + j·dt²/8 <= |e|, e = v_target - v (the discrete
/// ramp-down gains at most the left side), i.e. |a| = j·(-dt/2 + sqrt(dt²/4 + 2(|e| -
/// j·dt²/8)/j)); at least min(|e|/dt, j·dt) (the last steps land on the target), at most
/// |e|/dt (no overshoot in the period); clamped into jerk_accel_window. Returns it [m/s²].
double jerk_tracking_accel(const KinematicLimits& lim, double v_mps, double a_prev_mps2,
                           double v_target_mps, double jerk_max_mps3, double dt_s);

/// With p.enabled(): gives every candidate already in cands (the seed's set) the selection
/// penalty p.w_rough, then appends the smooth set — speed levels n_speeds evenly over the jerk
/// window plus the tracking level towards v_pref_mps, ascending; per level the n_turn_rates
/// target turn rates of generate_candidates and the current turn rate, each reached from the
/// current turn rate at p.turn_accel_max_radps2 (Candidate::d_omega_step) — with v_ref_mps =
/// the tracking level's speed (the speed term of sigma_v measures the distance from the
/// jerk-limited approach of v_pref, not from v_pref itself, which an acceleration-limited
/// command cannot reach without overshoot). Returns the number of seed candidates (the smooth
/// ones follow them).
/// §5.16: w_turn2·mean_k (w_k/omega_max)² over the K steps of a smooth candidate's turn-rate
/// profile w (0 when w_turn2 = 0).
double turn2_cost(const JerkProfileParams& p, const double* w_radps, int K,
                  double omega_max_radps);

/// The smooth-set parameters of one decision (§5.16): p with omega_max_radps tightened to
/// max(calm_omega_max_radps, |wrap(goal bearing - heading)| / calm_turn_time_s) when every neighbour is Safe and farther than calm_range_m and no
/// obstacle is within calm_obstacle_range_m of the own position.
JerkProfileParams decision_profile(const JerkProfileParams& p, const PlanInput& in);

std::size_t add_smooth_set(const JerkProfileParams& p, const DroneState& s,
                           const KinematicLimits& lim, double dt_s, const CandidateParams& cp,
                           double a_prev_mps2, double v_pref_mps, std::vector<Candidate>& cands);

}  // namespace uvswarm
