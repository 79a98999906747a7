#pragma once
/// @file uavf_commit.hpp
/// @brief Internal to the UAVF planner: plan commitment (commitment.hpp, docs/algorithm.md
/// §5.9) — when the remembered primitive may be continued, its continuation as a candidate,
/// and recording a new choice. Not installed.
#include "uvswarm/candidates.hpp"
#include "uvswarm/commitment.hpp"
#include "uvswarm/planner.hpp"

namespace uvswarm::uavf_detail {

/// True when mem.commit may be continued at in.t_s: commitment on (mode 2, or mode 1 and some
/// neighbour threatening), a valid primitive, the same goal and liveness-recovery state as at
/// its decision, no threatening neighbour that was not threatening then or is now at a higher
/// threat level, time not run backwards, and the drone flew the primitive's turn rate in the
/// last period (within 1e-6). Otherwise the caller decides afresh.
bool commitment_holds(const CommitParams& cp, const CandidateParams& cand, const PlanInput& in,
                      const PlannerMemory& mem, bool recovering);

/// The continuation of c = mem.commit at in.t_s as a candidate: speed c.v, the turn rate
/// profile from the current turn rate towards c.omega for what is left of the turn
/// (round((t_s + turn_s - now) / rollout_dt) steps, >= 0), then back to straight; direction =
/// heading at the end of the roll-out, command = the profile's first step.
Candidate continuation_candidate(const CommittedPrimitive& c, const PlanInput& in,
                                 const CandidateParams& cand);

/// A primitive from the current state: speed v, turn rate profile towards omega for
/// n_turn_steps roll-out steps, then straight (direction and first command filled in);
/// d_omega_step < 0: the planner's turn-acceleration step (Candidate::d_omega_step).
Candidate primitive_candidate(double v_mps, double omega_radps, int n_turn_steps,
                              const PlanInput& in, const CandidateParams& cand,
                              double d_omega_step = -1.0);

/// Turn rate the primitive prescribes for the roll-out step that contains time t_s (the
/// profile of turn_rate_profile from c.omega0 over c.turn_s, then straight).
double committed_omega_at(const CommittedPrimitive& c, const CandidateParams& cand, double t_s);

/// Records the freshly chosen candidate `chosen` (started now) as the committed primitive, with
/// the goal, the recovery state and the threatening neighbours of this decision.
void commit_fresh(const Candidate& chosen, const CandidateParams& cand, const PlanInput& in,
                  bool recovering, CommittedPrimitive& out);

/// The speed plan announced with the decision (docs §4.7) into d.plan_v_target_mps /
/// d.plan_accel_mps2: the braking fallback brakes at |a_min| to v_min; any other decision moves
/// towards the preferred speed v_pref at the acceleration limit (a_max up, |a_min| down) — the
/// speed UAVF's σ_v steers to in the following periods while nothing else forces a change.
void announce_speed_plan(const KinematicLimits& lim, double v_pref_mps, double v_cmd_mps,
                         bool braking, PlanDiagnostics& d);

}  // namespace uvswarm::uavf_detail
