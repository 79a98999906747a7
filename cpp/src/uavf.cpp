/// @file uavf.cpp
/// @brief UAVF: predicted-position histogram, (v, omega) candidates scored by the seed's B(c),
/// first collision-free candidate by space-time sweeps (docs/algorithm.md section 5).
#include "uvswarm/uavf.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "uavf_scene.hpp"
#include "uvswarm/check.hpp"
#include "uvswarm/sweep.hpp"

namespace uvswarm {
namespace {

using namespace uavf_detail;

struct Scored {
  Candidate c;
  CostTerms terms;
  double cost = 0.0;
  bool pruned = false;
};

/// B(c) of every candidate (analytic: no roll-out needed), pruned by the masked histogram; the
/// goal bearing is rotated by goal_rot_rad (liveness recovery: a detour).
void score(const UavfParams& P, const PlanInput& in, const Scene& sc, double prev_dir,
           double goal_rot_rad, const std::vector<Candidate>& cands, std::vector<Scored>& out) {
  const double d_goal = (in.goal_m - in.self.p_m).norm();
  const double v_pref = preferred_speed(d_goal, P.v_cruise_mps, P.goal_tolerance_m, in.limits);
  const double beta_t =
      std::atan2(in.goal_m.y() - in.self.p_m.y(), in.goal_m.x() - in.self.p_m.x()) + goal_rot_rad;
  out.resize(cands.size());
  const int K = P.cand.n_steps();
  std::vector<double> w;
  for (std::size_t i = 0; i < cands.size(); ++i) {
    const Candidate& c = cands[i];
    Scored& s = out[i];
    s.c = c;
    candidate_profile(c, P.cand, w);  // costs over the horizon of the turn-rate profile (§5.4)
    s.terms.sigma_t = sigma_goal_profile(in.self.heading_rad, w.data(), P.cand.rollout_dt_s, K, beta_t);
    s.terms.sigma_v = sigma_speed_profile(c.v_mps, w.data(), K, c.omega0_radps,
                                          P.cand.d_omega_step(), v_pref, in.limits);
    s.terms.sigma_h = sigma_heading(c.direction_rad, in.self.heading_rad);
    s.terms.sigma_d = sigma_direction(c.direction_rad, prev_dir);
    s.cost = s.terms.total(P.mu);
    s.pruned = sc.masked[std::size_t(sector_of(c.direction_rad, P.hist.n_sectors))] != 0;
  }
}

/// Ascending lower bound B(c) + w_prune·[pruned] of the selection score J; stable so ties keep
/// the generation order (omega ascending: the right turn first).
std::vector<std::size_t> evaluation_order(const UavfParams& P, const std::vector<Scored>& sc_c,
                                          std::vector<double>& lb) {
  lb.resize(sc_c.size());
  for (std::size_t i = 0; i < sc_c.size(); ++i)
    lb[i] = sc_c[i].cost + (sc_c[i].pruned ? P.live.w_prune : 0.0);
  std::vector<std::size_t> order(sc_c.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return lb[a] < lb[b]; });
  return order;
}

/// Fallback when no candidate is braking-safe: the braking manoeuvre (maximum deceleration from
/// the first period on, turning at one of the candidate turn rates) whose first contact — with
/// the braking tubes, the obstacles and the non-cooperative partners' predicted paths — is the
/// latest; among those within kTtcTie_s of it the smallest |omega|. Never a faster one.
constexpr double kTtcTie_s = 0.1;

std::size_t braking_fallback(const UavfParams& P, const PlanInput& in, const Scene& sc,
                             const std::vector<Candidate>& cands) {
  const int K = P.cand.n_steps();
  const double dtr = P.cand.rollout_dt_s;
  std::vector<Vec2> own(std::size_t(sc.n_brake));
  SampledPath hp{0.0, dtr, std::vector<Vec2>(std::size_t(K + 1))};
  const double v_lo = cands.front().v_mps;  // speed-major, ascending: the slowest level
  // At rest there is nothing to brake: every speed level may move away (a later contact by
  // more than kTtcTie_s; §5.10 — two drones at rest inside each other's tubes froze).
  const double v_rest = in.limits.v_min_mps + 1e-9;
  const bool at_rest = v_lo <= v_rest && in.self.v_mps <= v_rest;
  std::size_t best = 0;
  double best_t = -1.0;
  for (std::size_t i = 0; i < cands.size() && (at_rest || cands[i].v_mps == v_lo); ++i) {
    const double w = cands[i].omega_cmd_radps;  // the first period's turn rate
    const double v = cands[i].v_mps;
    own_braking_path(in.self, v, w, w, in.dt_s, in.limits, sc.n_brake, own.data());
    double t = braking_contact(P, in, sc, own);
    own_braking_path(in.self, v, w, w, dtr, in.limits, K + 1, hp.p_m.data());
    double t_all = HUGE_VAL, t_nc = HUGE_VAL;
    horizon_contact(P, in, sc, hp, t_all, t_nc);
    t = std::min(t, t_nc);
    const bool better = t > best_t + kTtcTie_s ||
                        (t >= best_t - kTtcTie_s && cands[i].v_mps == cands[best].v_mps &&
                         std::abs(w) < std::abs(cands[best].omega_cmd_radps));
    if (best_t < 0.0 || better) {
      best = i;
      best_t = std::max(best_t, t);
    }
  }
  return best;
}

}  // namespace

PlanOutput UavfPlanner::plan(const PlanInput& in, PlannerMemory& mem) const {
  validate_plan_input(in);
  const UavfParams& P = p_;
  PlanOutput out;
  if (!mem.initialised) {
    mem.initialised = true;
    mem.prev_direction_rad = in.self.heading_rad;
    mem.prev_heading_rad = in.self.heading_rad;
  }
  std::vector<Candidate> cands;
  generate_candidates(in.self, in.limits, in.dt_s, P.cand, cands);
  const double v_hi = cands.back().v_mps;
  Scene sc;
  build_scene(P, in, v_hi, mem, sc);
  out.diag.histogram = sc.H;
  out.diag.blocked = sc.masked;
  out.diag.replanned = sc.emergency;
  mem.prev_binary = sc.binary;
  const double d_goal = (in.goal_m - in.self.p_m).norm();
  if (d_goal <= P.goal_tolerance_m) {
    double v = 0.0, w = 0.0;
    saturate_command(in.limits, in.self.v_mps, in.dt_s, v, w);
    out.v_cmd_mps = v;
    out.omega_cmd_radps = w;
    out.status = PlanStatus::GoalReached;
    return out;
  }
  const bool recovering = update_liveness(P.live, in.t_s, d_goal, mem.live);
  // Emergency: replan from scratch (no smoothness towards the previous direction).
  const double prev_dir = sc.emergency ? in.self.heading_rad : mem.prev_direction_rad;
  std::vector<Scored> sc_c;
  score(P, in, sc, prev_dir, recovering ? -P.live.recovery_turn_rad : 0.0, cands, sc_c);
  std::vector<double> lb;
  const std::vector<std::size_t> order = evaluation_order(P, sc_c, lb);
  const int K = P.cand.n_steps();
  const double T = P.cand.horizon_s;
  SampledPath path{0.0, P.cand.rollout_dt_s, std::vector<Vec2>(std::size_t(K + 1))};
  std::vector<Vec2> own(std::size_t(sc.n_brake));
  long chosen = -1;
  double best_J = HUGE_VAL, t_evade = -1.0;
  std::vector<double> evade_t(cands.size(), -1.0);  // braking-safe, t_nc finite
  bool chosen_free = false;
  for (std::size_t idx : order) {  // J >= lb: stop once no candidate can beat the best
    if (lb[idx] >= best_J) break;
    const Candidate& c = cands[idx];
    ++out.diag.candidates_evaluated;
    if (P.brake.enabled) {
      own_braking_path(in.self, c.v_mps, c.omega_cmd_radps, 0.0, in.dt_s, in.limits, sc.n_brake,
                       own.data());
      if (!std::isinf(braking_contact(P, in, sc, own))) continue;
    }
    rollout_candidate(in.self, c, P.cand, path.p_m.data());
    double t_all = HUGE_VAL, t_nc = HUGE_VAL;
    horizon_contact(P, in, sc, path, t_all, t_nc);
    if (!std::isinf(P.brake.enabled ? t_nc : t_all)) {  // hard: non-cooperative ones
      evade_t[idx] = t_nc;  // candidate evasion of a non-cooperative track (may speed up)
      t_evade = std::max(t_evade, evade_t[idx]);
      continue;
    }
    // goal-aware look-ahead (liveness.hpp rule 4): nothing after the arrival counts as soft
    const int k_arr = arrival_sample(path.p_m.data(), K + 1, in.goal_m, P.goal_tolerance_m);
    if (k_arr <= K && t_all >= double(k_arr) * P.cand.rollout_dt_s) t_all = HUGE_VAL;
    const double J = lb[idx] + P.live.w_ttc * (1.0 - std::min(t_all, T) / T) +
                     P.live.w_side * wrong_side(P, in, sc, path, k_arr + 1);
    if (J < best_J) {
      best_J = J;
      chosen = long(idx);
      chosen_free = std::isinf(t_all);
    }
  }
  if (chosen >= 0) {
    out.diag.candidates_feasible = 1;
    out.status = chosen_free ? PlanStatus::Ok : PlanStatus::NoFeasibleCandidate;
  } else if (t_evade >= 0.0) {  // braking-safe, but a close non-cooperative track conflicts:
    // the latest contact, among those within kTtcTie_s of it the cheapest (order)
    for (std::size_t idx : order)
      if (chosen < 0 && evade_t[idx] >= 0.0 && evade_t[idx] >= t_evade - kTtcTie_s)
        chosen = long(idx);
    out.status = PlanStatus::EmergencyStop;
  } else {
    chosen = long(braking_fallback(P, in, sc, cands));
    out.status = PlanStatus::EmergencyStop;
  }
  const Scored& c = sc_c[std::size_t(chosen)];
  double v = c.c.v_mps, w = c.c.omega_cmd_radps;  // the profile's first step
  saturate_command(in.limits, in.self.v_mps, in.dt_s, v, w);
  out.v_cmd_mps = v;
  out.omega_cmd_radps = w;
  out.diag.chosen_direction_rad = c.c.direction_rad;
  out.diag.cost = c.cost;
  out.diag.cost_terms = {c.terms.sigma_t, c.terms.sigma_v, c.terms.sigma_h, c.terms.sigma_d};
  mem.prev_direction_rad = c.c.direction_rad;
  mem.prev_heading_rad = in.self.heading_rad;
  return out;
}

}  // namespace uvswarm
