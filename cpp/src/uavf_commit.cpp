/// @file uavf_commit.cpp
/// @brief UAVF plan commitment: continuation of the remembered primitive (uavf_commit.hpp,
/// docs/algorithm.md §5.9).
#include "uavf_commit.hpp"

#include <algorithm>
#include <cmath>

#include "uvswarm/check.hpp"

namespace uvswarm {

void CommitParams::validate() const {
  UVSWARM_CHECK(mode >= 0 && mode <= 2, "commit = " << mode << " (allowed: 0 off, 1 while threatened, 2 always)");
  check_range("commit_margin", margin, 0.0, 100.0);
}

namespace uavf_detail {
namespace {

/// Roll-out steps of [t_s, t) (rounded to the grid of rollout_dt).
long steps_since(const CommittedPrimitive& c, const CandidateParams& cand, double t_s) {
  return std::lround((t_s - c.t_s) / cand.rollout_dt_s);
}

int turn_steps(const CommittedPrimitive& c, const CandidateParams& cand) {
  return int(std::lround(c.turn_s / cand.rollout_dt_s));
}

/// True when every threatening neighbour now was threatening at the decision, at least as
/// high (threats sorted by id).
bool same_fence_situation(const PlanInput& in, const CommittedPrimitive& c) {
  if (!in.neighbours) return true;
  for (const NeighbourTrack& nb : *in.neighbours) {
    if (nb.threat == ThreatState::Safe) continue;
    const auto it = std::lower_bound(c.threats.begin(), c.threats.end(),
                                     std::make_pair(nb.id, -1));
    if (it == c.threats.end() || it->first != nb.id || int(nb.threat) > it->second) return false;
  }
  return true;
}

}  // namespace

double committed_omega_at(const CommittedPrimitive& c, const CandidateParams& cand, double t_s) {
  const long k = steps_since(c, cand, t_s);
  if (k < 0) return c.omega0_radps;
  const int nt = turn_steps(c, cand);
  // the profile reaches 0 at most ceil(2·omega_max / d_omega) steps after the turn
  const long n = std::min<long>(k + 1, long(nt) + 4L * long(cand.n_steps()) + 2L);
  std::vector<double> w(static_cast<std::size_t>(n));
  const double d_omega = c.d_omega_step >= 0.0 ? c.d_omega_step : cand.d_omega_step();
  turn_rate_profile(c.omega0_radps, c.omega_radps, d_omega, int(n), nt, w.data());
  return k < n ? w[std::size_t(k)] : 0.0;
}

bool commitment_holds(const CommitParams& cp, const CandidateParams& cand, const PlanInput& in,
                      const PlannerMemory& mem, bool recovering) {
  const CommittedPrimitive& c = mem.commit;
  if (cp.mode == 0 || !c.valid) return false;
  if (in.t_s < c.t_s - 1e-9 || c.recovering != recovering) return false;
  if ((in.goal_m - c.goal_m).norm() > 1e-9) return false;
  // the turn rate flown in the last period is the primitive's (decided one period ago)
  const double w_prev = committed_omega_at(c, cand, in.t_s - in.dt_s);
  if (in.t_s - in.dt_s >= c.t_s - 1e-9 && std::abs(in.self.omega_radps - w_prev) > 1e-6)
    return false;
  if (cp.mode == 1) {  // only while a neighbour is threatening (fence state above Safe)
    bool any = false;
    if (in.neighbours)
      for (const NeighbourTrack& nb : *in.neighbours) any = any || nb.threat != ThreatState::Safe;
    if (!any) return false;
  }
  return same_fence_situation(in, c);
}

Candidate primitive_candidate(double v_mps, double omega_radps, int n_turn_steps,
                              const PlanInput& in, const CandidateParams& cand,
                              double d_omega_step) {
  Candidate out;
  out.d_omega_step = d_omega_step;
  out.v_mps = v_mps;
  out.omega_radps = omega_radps;
  out.omega0_radps = std::clamp(in.self.omega_radps, -in.limits.omega_max_radps,
                                in.limits.omega_max_radps);
  out.n_turn_steps = n_turn_steps;
  std::vector<double> w;
  candidate_profile(out, cand, w);
  set_profile_command(out, w, in.self.heading_rad, cand.rollout_dt_s);
  return out;
}

Candidate continuation_candidate(const CommittedPrimitive& c, const PlanInput& in,
                                 const CandidateParams& cand) {
  const long done = std::max(0L, steps_since(c, cand, in.t_s));
  return primitive_candidate(c.v_mps, c.omega_radps,
                             int(std::max(0L, long(turn_steps(c, cand)) - done)), in, cand,
                             c.d_omega_step);
}

void commit_fresh(const Candidate& chosen, const CandidateParams& cand, const PlanInput& in,
                  bool recovering, CommittedPrimitive& out) {
  out.valid = true;
  out.t_s = in.t_s;
  out.v_mps = chosen.v_mps;
  out.omega0_radps = chosen.omega0_radps;
  out.omega_radps = chosen.omega_radps;
  // resolved (the planner's step when the candidate has none): announced as the ramp (§4.8)
  out.d_omega_step = chosen.d_omega_step >= 0.0 ? chosen.d_omega_step : cand.d_omega_step();
  const int nt = chosen.n_turn_steps < 0 ? cand.n_turn_steps() : chosen.n_turn_steps;
  out.turn_s = double(nt) * cand.rollout_dt_s;
  out.direction_rad = chosen.direction_rad;
  out.goal_m = in.goal_m;
  out.recovering = recovering;
  out.kept = 0;
  out.threats.clear();
  if (in.neighbours)
    for (const NeighbourTrack& nb : *in.neighbours)
      if (nb.threat != ThreatState::Safe) out.threats.emplace_back(nb.id, int(nb.threat));
  std::sort(out.threats.begin(), out.threats.end());
}

void announce_speed_plan(const KinematicLimits& lim, double v_pref_mps, double v_cmd_mps,
                         bool braking, PlanDiagnostics& d) {
  if (braking) {
    d.plan_v_target_mps = lim.v_min_mps;
    d.plan_accel_mps2 = std::abs(lim.a_min_mps2);
    return;
  }
  d.plan_v_target_mps = std::clamp(v_pref_mps, lim.v_min_mps, lim.v_max_mps);
  d.plan_accel_mps2 = d.plan_v_target_mps >= v_cmd_mps ? std::max(0.0, lim.a_max_mps2)
                                                      : std::abs(lim.a_min_mps2);
}

}  // namespace uavf_detail
}  // namespace uvswarm
