#pragma once
/// @file speed_plan.hpp
/// @brief UAVF's speed-plan candidates (issue 13, fifth pass, docs/algorithm.md §5.21): keep the
/// heading and change the speed over *seconds*, jerk-limited, so that a conflict can be resolved
/// by crossing behind (or ahead of) a neighbour instead of swerving. A speed-plan candidate
/// flies the speed profile v_k of a jerk-limited approach to a target speed v_s (the
/// acceleration moves by at most j·dt per step and stays within ±a_plan) with the turn-rate
/// profile of a straight primitive (ramped from the current turn rate to 0, or held), and is
/// rolled out with that profile over the horizon — the seed's primitives hold one speed over
/// the horizon, so slowing down could only be expressed as v + a·dt for 3 s.
///
/// Safety is untouched: the command of the period is the profile's first step, inside the
/// reachable window, and it passes the same braking-safe check (§5.7) as every candidate.
///
/// Functions are pure and thread-safe.
#include <vector>

#include "uvswarm/candidates.hpp"
#include "uvswarm/jerk_profile.hpp"
#include "uvswarm/kinematics.hpp"
#include "uvswarm/planner.hpp"

namespace uvswarm {

struct SpeedPlanParams {
  /// 1: speed-plan candidates while some neighbour is above Safe; 0: none (bit-identical to
  /// §5.19's planner), [0, 1].
  int enabled = 1;
  /// Largest |acceleration| of a speed plan [m/s²], [0.1, 100] (within the plant's limits).
  double accel_mps2 = 3.0;
  /// Target speeds evenly over [v_min, v_max], [2, 51]; plus v_pref and the current speed.
  int n_levels = 5;
  /// Look-ahead of a speed plan's conflict check [s], [0, 60]: past the horizon the roll-out
  /// and the cooperative partners are continued straight to this time, and its contact times
  /// are scaled into the horizon (a plan that only delays a conflict past T is not free).
  double lookahead_s = 6.0;
  /// 1: a speed plan free of conflict on the look-ahead pays no w_prune (§5.21), [0, 1].
  int waive_prune = 1;
  /// Speed plans only while every threatening neighbour's last state message is at most this
  /// old [s], [0, 10]: yielding relies on the others' announced plans (lossy, late links:
  /// the seed's candidates and the smooth set only).
  double max_msg_age_s = 0.5;
  /// Throws std::invalid_argument naming the field and its allowed range.
  void validate() const;
};

/// Speed profile of a speed-plan candidate c (finite c.v_plan_mps) over n_steps roll-out steps
/// of dt_s: v_0 = c.v_mps (the command of the period, acceleration c.plan_a0_mps2), then
/// a_k = jerk-limited tracking of c.v_plan_mps from (v_{k-1}, a_{k-1}) with jerk
/// c.plan_jerk_mps3 within [c.plan_a_lo, c.plan_a_hi] and the speed band [c.plan_v_lo,
/// c.plan_v_hi] (jerk_tracking_accel), v_k = v_{k-1} + a_k·dt. For a constant-speed candidate
/// (NaN v_plan) every v_k = c.v_mps. Writes n_steps values.
void speed_plan_profile(const Candidate& c, double dt_s, int n_steps, double* v_out);

/// Rolls out a candidate with per-step speeds (G_B step by step as rollout_profile):
/// p_{k+1} = p_k + v_k·dt·(cos, sin)(theta_k + w_k·dt/2). Writes n_steps + 1 positions.
void rollout_speeds(const DroneState& s, const double* v_mps, const double* w_radps, double dt_s,
                    int n_steps, Vec2* p_out);

/// Mean over the horizon of |v_k - v_pref| of candidate c's speed profile [m/s] (the speed term
/// of sigma_v "evaluated over the horizon" for a speed plan).
double speed_plan_mean_deviation(const Candidate& c, double v_pref_mps, double dt_s, int n_steps);

/// True when p.enabled and some neighbour of in is above Safe, every such neighbour has sent
/// a state message at most p.max_msg_age_s ago (none is a UV-only track: an intruder is
/// overtaken, not followed) — the speed plans are generated only then.
bool speed_plan_wanted(const SpeedPlanParams& p, const PlanInput& in);

/// Appends the speed-plan candidates: per target speed (n_levels evenly over [v_min, v_max],
/// only those >= v unless may_slow; v_pref and the current speed v) the jerk-limited approach from (v, a_prev) with jerk j and
/// |a| <= min(accel_mps2, a_max, |a_min|), at the turn targets {0, omega0} ramped by
/// d_omega_step (the smooth set's step at that speed). v_ref_mps = v_pref (a smooth candidate:
/// the obstacle look-ahead of §5.13 applies). Returns the number of candidates appended.
std::size_t add_speed_plans(const SpeedPlanParams& p, const DroneState& s,
                            const KinematicLimits& lim, double dt_s, const CandidateParams& cp,
                            double a_prev_mps2, double jerk_mps3, double turn_accel_radps2,
                            double lateral_jerk_mps3, double v_pref_mps, bool may_slow,
                            std::vector<Candidate>& cands);

/// Whether this drone may slow down to let its threatening neighbours pass (§5.21): every
/// neighbour above Safe is moving (> 0.3 m/s) on a heading line that crosses the own one at
/// more than 15°, and for every one whose crossing point lies ahead of both, the own drone
/// reaches it later (at the current speeds) — the one ahead goes on, the one behind yields;
/// at least one such crossing. Head-on and overtaking encounters: false.
bool speed_plan_may_slow(const PlanInput& in);

/// True when the speed plan c may skip the masked-histogram penalty w_prune while its
/// roll-out is conflict-free on the look-ahead (§5.21): c is a speed plan, waive_prune is on,
/// and no static obstacle is within prof.calm_obstacle_range_m of the own position (the
/// histogram is not time-aware: a neighbour's predicted path that crosses the own heading
/// blocks it even when the space-time check shows the drone passes behind or ahead).
bool speed_plan_prune_waivable(const SpeedPlanParams& p, const JerkProfileParams& prof,
                               const PlanInput& in, const Candidate& c);

/// Copies the speed-plan fields (v_plan_mps, plan_*) of from into to.
void copy_speed_plan(const Candidate& from, Candidate& to);

/// For a speed plan c: the announced speed plan (docs §4.7) is its own target c.v_plan_mps at
/// its acceleration bound (|plan_a_lo| down, plan_a_hi up) instead of v_pref; no change for
/// other candidates.
void announce_plan_profile(const Candidate& c, PlanDiagnostics& d);

}  // namespace uvswarm
