#pragma once
/// @file smoothing.hpp
/// @brief UAVF smoothness between decisions (issue 13, docs/algorithm.md §5.10): a quadratic
/// cost on the change of the commanded turn rate and of the commanded acceleration from one
/// decision to the next, and a "hold the current turn rate" candidate per speed level so that a
/// turn can be continued at any rate, not only at the n_turn_rates levels. Only the ranking of
/// candidates changes: every executed command is still a candidate that passed the braking and
/// horizon checks of §5.7/§5.8.
#include <vector>

#include "uvswarm/candidates.hpp"
#include "uvswarm/kinematics.hpp"

namespace uvswarm {

struct SmoothParams {
  /// Weight of ((omega_cmd - omega_0) / (2·omega_max))², omega_0 the current turn rate, [0, 1e3].
  double w_domega = 0.0;
  /// Weight of ((a_cmd - a_prev) / (a_max - a_min))², a_cmd = (v_cmd - v)/dt and a_prev the
  /// acceleration commanded at the previous decision, [0, 1e3].
  double w_daccel = 0.0;
  /// Jerk allowance of the acceleration term [m/s³], [0, 1e4]: only the part of
  /// |a_cmd - a_prev| above jerk_free·dt is penalised (a ramp of one speed level per period
  /// stays free, so the drone still leaves rest although the seed's speed term is weak).
  double jerk_free_mps3 = 0.0;
  /// 1: add a candidate holding the current turn rate to every speed level, [0, 1].
  int hold_turn_rate = 0;
  /// k_h of the heading-law candidates [1/s], [0, 100]; 0 = the seed's turn-then-straight
  /// primitives. > 0: every candidate turns by the proportional law w = k_h·(theta_c - theta)
  /// towards its direction theta_c (heading_law_profile).
  double heading_gain_ps = 0.0;
  /// With heading_gain_ps > 0: 1 keeps the turn-then-straight primitives beside the heading-law
  /// ones (the cost chooses), 0 replaces them, [0, 1].
  int keep_step_primitives = 0;
  /// Throws std::invalid_argument naming the field and its range.
  void validate() const;
};

/// What the smoothness cost needs from the previous decision (in PlannerMemory).
struct SmoothMemory {
  bool valid = false;
  double t_s = 0.0;      ///< time of the previous decision [s]
  double a_mps2 = 0.0;   ///< acceleration commanded then, (v_cmd - v)/dt [m/s²]
};

/// Reference of one decision: the current turn rate and the previous commanded acceleration
/// (0 when the previous decision is not the last period's, e.g. the first one).
struct SmoothRef {
  double omega0_radps = 0.0;
  double a_prev_mps2 = 0.0;
  double v0_mps = 0.0;
  double dt_s = 0.1;
  bool off = false;  ///< no smoothness cost (an Emergency neighbour: replan at once, §5.2)
};

SmoothRef smooth_ref(const SmoothMemory& m, const DroneState& self, double t_s, double dt_s);

/// w_domega·((omega_cmd - omega_0)/(2 omega_max))² + w_daccel·((max(0, |a_cmd - a_prev| -
/// jerk_free·dt))/(a_max - a_min))², each square in [0, 1] (clamped): the change of the lateral (v·omega) and of the
/// longitudinal acceleration between decisions, i.e. the jerk of the command.
double smoothness_cost(const SmoothParams& p, const KinematicLimits& lim, const SmoothRef& r,
                       double v_cmd_mps, double omega_cmd_radps);

/// Records the command of this decision for the next one.
void update_smooth_memory(SmoothMemory& m, double t_s, double v0_mps, double v_cmd_mps,
                          double dt_s);

/// With p.hold_turn_rate: inserts into every speed block of cands (speed-major, as
/// generate_candidates makes them) a candidate whose target turn rate is the current one
/// (clamped to omega_max), unless a level already equals it within 1e-9 rad/s. Its profile,
/// command and direction are computed like every candidate's (turn_rate_profile).
void add_hold_candidates(const SmoothParams& p, const DroneState& s, const KinematicLimits& lim,
                         const CandidateParams& cp, std::vector<Candidate>& cands);

/// With p.heading_gain_ps > 0: turns every candidate of cands (speed-major) into a heading-law
/// candidate towards the direction its turn-then-straight primitive reaches (heading +
/// omega·tau), with turn-rate limit omega_max, and adds per speed level the heading law towards
/// each of extra_dirs_rad (absolute directions: the goal bearing and the previous choice, so that
/// re-deciding can keep the same target: the law is time-consistent). direction_rad = the
/// target direction; omega_cmd = the profile's first step.
void to_heading_law(const SmoothParams& p, const DroneState& s, const KinematicLimits& lim,
                    const CandidateParams& cp, const std::vector<double>& extra_dirs_rad,
                    std::vector<Candidate>& cands);

}  // namespace uvswarm
