#pragma once
/// @file candidates.hpp
/// @brief UAVF motion primitives (v, omega): the seed's feasible set v in [v_min, v_max],
/// dv/dt in [a_min, a_max], |omega| <= omega_max, each rolled out over the horizon with the
/// seed's arc motion G_B.
#include <limits>
#include <vector>

#include "uvswarm/kinematics.hpp"
#include "uvswarm/types.hpp"

namespace uvswarm {

struct CandidateParams {
  int n_speeds = 5;               ///< speed levels in the reachable window, [1, 51]
  int n_turn_rates = 11;          ///< turn-rate levels in [-omega_max, omega_max] (odd, so 0 is
                                  ///< one of them), [1, 101]
  double horizon_s = 3.0;         ///< roll-out horizon [s], (0, 30]
  double rollout_dt_s = 0.1;      ///< roll-out sample spacing [s], [0.01, 1]
  double direction_time_s = 0.5;  ///< tau: a primitive turns at omega for tau, then flies
                                  ///< straight; its direction is alpha + omega·tau [s], [0, 10]
  /// Turn-acceleration limit |d omega/dt| of the primitives' turn-rate profiles [rad/s²],
  /// [0.1, 1e4]: the turn rate moves from the current omega towards the candidate's at most
  /// this fast, holds it for tau, and returns to 0 as fast (1e4: the step profile of the seed's
  /// constant-omega primitives). docs/algorithm.md §5.3.
  double omega_accel_max_radps2 = 1e4;
  void validate() const;
  /// Largest turn-rate change per roll-out step, omega_accel_max·rollout_dt [rad/s].
  double d_omega_step() const { return omega_accel_max_radps2 * rollout_dt_s; }
  /// Roll-out steps K = round(horizon / rollout_dt) (>= 1).
  int n_steps() const;
  /// Turning steps round(tau / rollout_dt), at most K.
  int n_turn_steps() const;
};

/// One candidate motion primitive: speed v over the horizon, turn rate omega for the first
/// tau seconds, then straight (a turn-then-straight primitive, as VFH*'s projections; the
/// plant flies (v, omega) for one period and the planner decides again).
struct Candidate {
  double v_mps = 0.0;         ///< speed held over the horizon [m/s]
  double omega_radps = 0.0;   ///< target turn rate for the first tau seconds [rad/s]
  double direction_rad = 0.0; ///< heading at the end of the roll-out, wrapped (-pi, pi]
  double omega0_radps = 0.0;  ///< turn rate the profile starts from (the drone's current one)
  double omega_cmd_radps = 0.0;  ///< the profile's first step: the command for this period
  /// Turning steps of the profile; -1 = CandidateParams::n_turn_steps() (a fresh primitive).
  /// A committed primitive's continuation (commitment.hpp) turns for what is left of its turn.
  int n_turn_steps = -1;
  /// Heading-law candidate (smoothing.hpp, §5.10) when finite: the target direction's offset
  /// from the current heading [rad]; the profile is then heading_law_profile and omega_radps
  /// is the largest |turn rate| it may use. NaN: the turn-then-straight profile above.
  double heading_offset_rad = std::numeric_limits<double>::quiet_NaN();
  double heading_gain_ps = 0.0;  ///< k_h of a heading-law candidate [1/s]
  /// Turn-rate change per roll-out step of this candidate's profile [rad/s]; < 0 =
  /// CandidateParams::d_omega_step() (the smooth set of jerk_profile.hpp sets its own, §5.13).
  double d_omega_step = -1.0;
  /// Reference speed of sigma_v's speed term [m/s]; NaN = v_pref (the smooth set: the
  /// jerk-limited tracking level, §5.13).
  double v_ref_mps = std::numeric_limits<double>::quiet_NaN();
  double penalty = 0.0;  ///< selection penalty added to B(c) (§5.13: the non-smooth set)
  // --- speed plan (speed_plan.hpp, §5.21): the speed changes over the horizon ---
  /// Target speed of the candidate's jerk-limited speed profile [m/s]; NaN = v_mps held.
  double v_plan_mps = std::numeric_limits<double>::quiet_NaN();
  double plan_a0_mps2 = 0.0;     ///< acceleration of the first step (v_mps = v + a0·dt) [m/s²]
  double plan_jerk_mps3 = 0.0;   ///< jerk limit of the profile [m/s³]
  double plan_a_lo_mps2 = 0.0;   ///< acceleration bounds of the profile [m/s²]
  double plan_a_hi_mps2 = 0.0;
  double plan_v_lo_mps = 0.0;    ///< speed band of the profile (the plant's [v_min, v_max])
  double plan_v_hi_mps = 0.0;
};

/// Turn-rate profile of the proportional heading law towards a direction e_0 = offset away:
/// w_k = clamp(k_h·e_k, w_{k-1} ± d_omega, ±omega_lim), e_{k+1} = e_k - w_k·dt, w_{-1} = omega0
/// (exponential convergence of the heading, as ORCA's steering; within the turn-rate and
/// turn-acceleration limits). Writes n_steps values to w_out.
void heading_law_profile(double omega0_radps, double offset_rad, double gain_ps,
                         double omega_lim_radps, double d_omega_radps, double dt_s, int n_steps,
                         double* w_out);

/// Turn-rate profile of a primitive over n_steps roll-out steps (held constant within each):
/// from omega0 towards omega_target by at most d_omega per step while k < n_turn_steps, then
/// towards 0 by at most d_omega per step. Writes n_steps values to w_out.
void turn_rate_profile(double omega0_radps, double omega_target_radps, double d_omega_radps,
                       int n_steps, int n_turn_steps, double* w_out);

/// A candidate's first-step command and direction from its turn-rate profile w (one value per
/// roll-out step of dt_s): omega_cmd = w[0], direction = wrap(heading + sum_k w_k·dt_s), the
/// heading at the end of the roll-out (the arc kinematics of §1).
void set_profile_command(Candidate& c, const std::vector<double>& w, double heading_rad,
                         double dt_s);

/// The profile of candidate c (omega0 = c.omega0_radps, d_omega = p.d_omega_step(), turning
/// steps c.n_turn_steps or p.n_turn_steps() when -1), into w_out (resized to p.n_steps()).
void candidate_profile(const Candidate& c, const CandidateParams& p, std::vector<double>& w_out);

/// Rolls a turn-rate profile out with the seed's G_B step by step: p_{k+1} = p_k + v·dt·u_k,
/// u_k = (cos, sin)(theta_k + w_k·dt/2), theta_{k+1} = theta_k + w_k·dt (equals iterated
/// arc_step). Writes n_steps+1 positions and n_steps chord directions (either may be null).
void rollout_profile(const DroneState& s, double v_mps, const double* w, double dt_s, int n_steps,
                     Vec2* p_out, Vec2* u_out);

/// Reachable speed window in one control period: [max(v_min, v0 + a_min·dt),
/// min(v_max, v0 + a_max·dt)]; when v0 lies outside [v_min, v_max] the window is clamped to
/// the nearest limit.
void reachable_speeds(const KinematicLimits& lim, double v0_mps, double dt_s, double& v_lo_mps,
                      double& v_hi_mps);

/// The candidate set: n_speeds levels spread evenly over the reachable window (one level when
/// the window is a point) times n_turn_rates target levels over [-omega_max, omega_max]
/// (omega = 0, straight flight, included for odd counts), each reached from the current turn
/// rate s.omega_radps by its turn_rate_profile. Ordered speed-major, omega ascending.
void generate_candidates(const DroneState& s, const KinematicLimits& lim, double dt_s,
                         const CandidateParams& p, std::vector<Candidate>& out);

/// Rolls candidate c out over the horizon: candidate_profile + rollout_profile at p.rollout_dt_s
/// (p.n_steps() + 1 positions into p_out).
void rollout_candidate(const DroneState& s, const Candidate& c, const CandidateParams& p,
                       Vec2* p_out);

/// Rolls a primitive out with the seed's G_B over n_steps periods of dt (the plant applies
/// commands with arc_step): p_{k+1} = p_k + v·dt·u_k with chord direction
/// u_k = (cos, sin)(alpha + omega·dt·(k + 1/2)) for k < n_turn_steps, and the heading reached
/// after the turn for the straight rest. One sin/cos per candidate (rotation recurrence);
/// equals iterated arc_step up to rounding (tested). Writes n_steps+1 positions to p_out and
/// n_steps unit chord directions to u_out (either may be null).
void rollout_arc(const DroneState& s, double v_mps, double omega_radps, double dt_s, int n_steps,
                 int n_turn_steps, Vec2* p_out, Vec2* u_out);

}  // namespace uvswarm
