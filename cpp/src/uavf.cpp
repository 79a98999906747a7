/// @file uavf.cpp
/// @brief UAVF: predicted-position histogram, (v, omega) candidates scored by the seed's B(c),
/// first collision-free candidate by space-time sweeps (docs/algorithm.md section 5).
#include "uvswarm/uavf.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "clearance_cost.hpp"
#include "noncoop_escape.hpp"
#include "uavf_commit.hpp"
#include "uavf_depth.hpp"
#include "uavf_pass.hpp"
#include "uavf_scene.hpp"
#include "uvswarm/check.hpp"
#include "uvswarm/obstacle_reach.hpp"
#include "uvswarm/sweep.hpp"

namespace uvswarm {
namespace {

using namespace uavf_detail;

struct Scored {
  Candidate c;
  CostTerms terms;
  double cost = 0.0;
  bool pruned = false;
  bool prune_waivable = false;  ///< §5.21: a speed plan pays w_prune only when it conflicts
};

/// Goal bearing (rotated by goal_rot_rad: the liveness detour) and preferred speed of a decision.
struct GoalRef {
  double beta_t = 0.0;
  double v_pref = 0.0;
  SmoothRef smooth;  ///< previous command, for the smoothness cost (§5.10)
};

/// Preferred speed of a decision (§5.4 with §5.17): the braking-limited approach speed, and at
/// most arrival_omega_radps · r near the goal, r = d / (2 sin min(|e|, π/2)) the radius of the
/// arc from the current pose through the goal (e: heading error to the goal).
double decision_speed(const UavfParams& P, const PlanInput& in, double v_cruise_mps) {
  const Vec2 to_goal = in.goal_m - in.self.p_m;
  const double d_goal = to_goal.norm();
  const double v = preferred_speed(d_goal, v_cruise_mps, P.goal_tolerance_m, in.limits);
  if (!(P.arrival_omega_radps > 0.0) || d_goal <= P.goal_tolerance_m) return v;
  const double e = std::abs(
      wrap_angle(std::atan2(to_goal.y(), to_goal.x()) - in.self.heading_rad));
  const double s = std::sin(std::min(e, 0.5 * kPi));
  if (!(s > 0.0)) return v;
  const double v_turn = P.arrival_omega_radps * d_goal / (2.0 * s);
  return std::clamp(std::min(v, v_turn), in.limits.v_min_mps, in.limits.v_max_mps);
}

GoalRef goal_ref(const UavfParams& P, const PlanInput& in, double goal_rot_rad,
                 double v_cruise_mps) {
  return {std::atan2(in.goal_m.y() - in.self.p_m.y(), in.goal_m.x() - in.self.p_m.x()) +
              goal_rot_rad,
          decision_speed(P, in, v_cruise_mps),
          SmoothRef{}};  // smooth: set by plan() from the planner memory
}

/// B(c) of one candidate over its turn-rate profile (§5.4, §5.7) and whether its direction is
/// blocked in the masked histogram.
void score_one(const UavfParams& P, const PlanInput& in, const Scene& sc, double prev_dir,
               const GoalRef& g, const Candidate& c, std::vector<double>& w, Scored& s) {
  const int K = P.cand.n_steps();
  s.c = c;
  candidate_profile(c, P.cand, w);
  s.terms.sigma_t = sigma_goal_profile(in.self.heading_rad, w.data(), P.cand.rollout_dt_s, K, g.beta_t);
  // §5.13: a smooth candidate's speed is measured from v_pref via its tracking level v_r,
  // |v - v_r| + |v_r - v_pref| (the seed's |v - v_pref| unless it overshoots the approach)
  double v_eval = std::isnan(c.v_ref_mps) ? c.v_mps
                  : g.v_pref - std::abs(c.v_mps - c.v_ref_mps) -
                        std::abs(c.v_ref_mps - g.v_pref);
  if (!std::isnan(c.v_plan_mps))  // §5.21: a speed plan's speed term over the horizon
    v_eval = g.v_pref - speed_plan_mean_deviation(c, g.v_pref, P.cand.rollout_dt_s, K);
  s.terms.sigma_v = sigma_speed_profile(v_eval, w.data(), K, c.omega0_radps,
                                        P.cand.d_omega_step(), g.v_pref, in.limits);
  s.terms.sigma_h = sigma_heading(c.direction_rad, in.self.heading_rad);
  s.terms.sigma_d = sigma_direction(c.direction_rad, prev_dir);
  s.cost = s.terms.total(P.mu) + c.penalty +
           smoothness_cost(P.smooth, in.limits, g.smooth, c.v_mps, c.omega_cmd_radps);
  if (!std::isnan(c.v_ref_mps))  // §5.16: a smooth candidate's squared turn rate
    s.cost += turn2_cost(P.profile, w.data(), K, in.limits.omega_max_radps);
  s.pruned = sc.masked[std::size_t(sector_of(c.direction_rad, P.hist.n_sectors))] != 0;
  s.prune_waivable = s.pruned && speed_plan_prune_waivable(P.speed_plan, P.profile, in, c);
}

/// B(c) of every candidate (analytic: no roll-out needed), pruned by the masked histogram.
void score(const UavfParams& P, const PlanInput& in, const Scene& sc, double prev_dir,
           const GoalRef& g, const std::vector<Candidate>& cands, std::vector<Scored>& out) {
  out.resize(cands.size());
  std::vector<double> w;
  for (std::size_t i = 0; i < cands.size(); ++i) score_one(P, in, sc, prev_dir, g, cands[i], w, out[i]);
}

/// Safety checks and selection score of one candidate (§5.7, §5.8): braking-safe, its horizon
/// roll-out's first contacts (all partners / non-cooperative ones) and J = B + w_prune·[pruned]
/// + w_ttc·(1 - min(t_all, T)/T) + w_side·[wrong side] (J only when safe).
struct Evaluation {
  bool braking_safe = false;
  double t_all = HUGE_VAL, t_nc = HUGE_VAL;
  double t_hard = HUGE_VAL;  ///< t_nc; t_all without the braking check (every contact hard)
  double J = HUGE_VAL;
  bool safe() const { return braking_safe && std::isinf(t_hard); }
};

/// §5.13: a smooth candidate is also checked against the static obstacles on its roll-out at
/// max(v, v_pref), continued straight to kObstacleLookahead_s, the contact time scaled into
/// the horizon (soft, into t_all): slowing down never removes an obstacle ahead, it only
/// moves it past the horizon (the jerk-limited speed window made drones crawl to a stop in
/// front of obstacles on their goal line), and a ramped turn needs to start earlier.
constexpr double kObstacleLookahead_s = 5.0;

double obstacle_contact_ahead(const UavfParams& P, const PlanInput& in, const Scene& sc,
                              const Candidate& c) {
  if (!in.obstacles || in.obstacles->empty() || std::isnan(c.v_ref_mps)) return HUGE_VAL;
  const double v_pref = preferred_speed((in.goal_m - in.self.p_m).norm(), P.v_cruise_mps,
                                        P.goal_tolerance_m, in.limits);
  const int K = P.cand.n_steps();
  const double dtr = P.cand.rollout_dt_s, T = P.cand.horizon_s;
  const int K_obs = std::max(K, int(std::lround(kObstacleLookahead_s / dtr)));
  SampledPath ghost{0.0, dtr, std::vector<Vec2>(std::size_t(K_obs + 1))};
  Candidate cg = c;
  cg.v_mps = std::max(c.v_mps, v_pref);
  cg.v_plan_mps = std::numeric_limits<double>::quiet_NaN();  // the ghost holds its speed
  rollout_candidate(in.self, cg, P.cand, ghost.p_m.data());
  const Vec2 step = ghost.p_m[std::size_t(K)] - ghost.p_m[std::size_t(K - 1)];
  for (int k = K + 1; k <= K_obs; ++k) ghost.p_m[std::size_t(k)] = ghost.p_m[std::size_t(k - 1)] + step;
  const auto t = first_obstacle_contact_time(
      ghost, obstacle_contact_radius(sc, in.radius_m + P.hist.safety_margin_m), *in.obstacles,
      P.sweep_backend == 1 ? SweepBackend::FCL : SweepBackend::Analytic);
  return t ? *t * T / (double(K_obs) * dtr) : HUGE_VAL;
}

Evaluation evaluate(const UavfParams& P, const PlanInput& in, const Scene& sc, const Scored& s,
                    double lb, SampledPath& path, std::vector<Vec2>& own) {
  Evaluation e;
  const Candidate& c = s.c;
  if (closes_measured_distance(sc.close, in, c.v_mps, c.omega_cmd_radps)) return e;  // §5.26
  if (P.brake.enabled) {
    own_braking_path(in.self, c.v_mps, c.omega_cmd_radps, 0.0, in.dt_s, in.limits, sc.n_brake,
                     own.data());
    if (!std::isinf(braking_contact(P, in, sc, own))) return e;
  }
  e.braking_safe = true;
  rollout_candidate(in.self, c, P.cand, path.p_m.data());
  horizon_contact(P, in, sc, path, e.t_all, e.t_nc);
  e.t_hard = P.brake.enabled ? e.t_nc : e.t_all;
  if (!std::isinf(e.t_hard)) {  // §5.22: a late conflict with an open escape stays soft
    if (!noncoop_deferrable(P, in, sc, c, e.t_nc)) return e;
    e.t_hard = HUGE_VAL;  // t_nc is in t_all: the time-to-contact term sees it
  }
  e.t_all = std::min(e.t_all, obstacle_contact_ahead(P, in, sc, c));
  if (!std::isnan(c.v_plan_mps)) e.t_all = speed_plan_contact(P, in, sc, path, e.t_all);  // §5.21
  if (s.prune_waivable && !std::isinf(e.t_all)) lb += P.live.w_prune;  // not free: it pays
  // goal-aware look-ahead (liveness.hpp rule 4): nothing after the arrival counts as soft
  const int K = P.cand.n_steps();
  const int k_arr = arrival_sample(path.p_m.data(), K + 1, in.goal_m, P.goal_tolerance_m);
  if (k_arr <= K && e.t_all >= double(k_arr) * P.cand.rollout_dt_s) e.t_all = HUGE_VAL;
  if (P.obstacle_reach && in.obstacles && !in.obstacles->empty()) {
    // static obstacles: the look-ahead is a distance (v_pref·T), not a time (§5.14)
    const double v_ref = preferred_speed((in.goal_m - in.self.p_m).norm(), P.v_cruise_mps,
                                         P.goal_tolerance_m, in.limits);
    e.t_all = std::min(e.t_all, reach_obstacle_contact(
        path.p_m.data(), K + 1, c.direction_rad, c.v_mps, v_ref, P.cand.rollout_dt_s,
        obstacle_contact_radius(sc, in.radius_m + P.hist.safety_margin_m), *in.obstacles,
        in.goal_m, P.goal_tolerance_m));
  }
  const double T = P.cand.horizon_s;
  e.J = lb + P.live.w_ttc * (1.0 - std::min(e.t_all, T) / T) +
        P.live.w_side * wrong_side(P, in, sc, path, k_arr + 1);
  if (P.w_clearance > 0.0)  // §5.22: no grazing of the contact radius
    e.J += P.w_clearance * clearance_shortfall(P, in, sc, path, k_arr + 1, P.clearance_m);
  if (P.pass.w_pass > 0.0)  // §5.25: the held pass side and clearance (soft only)
    e.J += P.pass.w_pass * held_pass_shortfall(P, in, sc, path, k_arr + 1);
  return e;
}

/// The committed primitive's continuation (§5.9) at each speed level of the candidate set (the
/// turn is committed, the speed is chosen afresh): the one with the lowest J among the safe
/// ones into best / best_e (best_e.safe() false when none is safe).
void best_continuation(const UavfParams& P, const PlanInput& in, const Scene& sc,
                       double prev_dir, const GoalRef& g, const CommittedPrimitive& cm,
                       const std::vector<Candidate>& cands, SampledPath& path,
                       std::vector<Vec2>& own, PlanDiagnostics& diag, Scored& best,
                       Evaluation& best_e) {
  std::vector<double> w;
  Scored s;
  for (std::size_t i = 0; i < cands.size(); ++i) {
    if (i > 0 && cands[i].v_mps == cands[i - 1].v_mps) continue;  // speed-major: one per level
    Candidate c = continuation_candidate(cm, in, P.cand);
    c.v_mps = cands[i].v_mps;
    c.v_ref_mps = cands[i].v_ref_mps;  // a smooth-set speed level stays one (§5.13)
    copy_speed_plan(cands[i], c);      // and a speed plan keeps its profile (§5.21)
    // the seed's set pays w_rough; a smooth level's continuation pays no w_sharp (§5.16)
    c.penalty = std::isnan(cands[i].v_ref_mps) ? cands[i].penalty : 0.0;
    score_one(P, in, sc, prev_dir, g, c, w, s);
    const double lb = s.cost + (s.pruned ? P.live.w_prune : 0.0);
    if (lb >= best_e.J) continue;
    ++diag.candidates_evaluated;
    const Evaluation e = evaluate(P, in, sc, s, lb, path, own);
    if (e.safe() && e.J < best_e.J) {
      best = s;
      best_e = e;
    }
  }
}

/// Ascending lower bound B(c) + w_prune·[pruned] of the selection score J; stable so ties keep
/// the generation order (omega ascending: the right turn first).
std::vector<std::size_t> evaluation_order(const UavfParams& P, const std::vector<Scored>& sc_c,
                                          std::vector<double>& lb) {
  lb.resize(sc_c.size());
  for (std::size_t i = 0; i < sc_c.size(); ++i)
    lb[i] = sc_c[i].cost + (sc_c[i].pruned && !sc_c[i].prune_waivable ? P.live.w_prune : 0.0);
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
  FallbackKey best_key;
  const Vec2 escape = at_rest ? escape_direction(sc, in.self.p_m, in.radius_m + P.hist.safety_margin_m)
                              : Vec2(0.0, 0.0);
  for (std::size_t i = 0; i < cands.size() && (at_rest || cands[i].v_mps == v_lo); ++i) {
    const double w = cands[i].omega_cmd_radps;  // the first period's turn rate
    const double v = cands[i].v_mps;
    if (closes_measured_distance(sc.close, in, v, w)) continue;  // §5.26 (v = 0 never does)
    own_braking_path(in.self, v, w, w, in.dt_s, in.limits, sc.n_brake, own.data());
    double t = braking_contact(P, in, sc, own);
    own_braking_path(in.self, v, w, w, dtr, in.limits, K + 1, hp.p_m.data());
    double t_all = HUGE_VAL, t_nc = HUGE_VAL;
    horizon_contact(P, in, sc, hp, t_all, t_nc);
    t = std::min(t, t_nc);
    // already in contact: the least deep option moves out (§5.15)
    FallbackKey key{t, 0.0, 0.0, v, std::abs(w)};
    if (std::isfinite(t)) {
      key.depth_m = std::max(braking_depth(sc, own), noncoop_depth(P, in, sc, hp));
      const double h = in.self.heading_rad + w * in.dt_s;
      key.escape = escape.dot(Vec2(std::cos(h), std::sin(h)));
    }
    if (best_key.t_s < 0.0 || fallback_better(key, best_key, kTtcTie_s)) {
      best = i;
      best_key = key;
    }
  }
  return best;
}

/// Right of way (liveness.hpp rule 5, §5.19): in recovery, cooperative partners of larger id
/// leave the soft terms (time to contact, passing side) and, with right_of_way = 2, the
/// histogram stops pruning; the braking tubes and the hard checks stay as they are.
void apply_right_of_way(const LivenessParams& L, bool recovering, int self_id, Scene& sc) {
  if (!recovering || L.right_of_way == 0) return;
  for (std::size_t j = 0; j < sc.nb_id.size(); ++j)
    if (sc.nb_coop[j] && has_right_of_way(L, recovering, self_id, sc.nb_id[j])) sc.nb_soft[j] = 0;
  if (L.right_of_way == 2) std::fill(sc.masked.begin(), sc.masked.end(), std::uint8_t(0));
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
  add_hold_candidates(P.smooth, in.self, in.limits, P.cand, cands);
  to_heading_law(P.smooth, in.self, in.limits, P.cand,
                 {std::atan2(in.goal_m.y() - in.self.p_m.y(), in.goal_m.x() - in.self.p_m.x()),
                  mem.prev_direction_rad},
                 cands);
  const double v_hi = cands.back().v_mps;
  Scene sc;
  build_scene(P, in, v_hi, mem, sc);
  sc.close = close_range_set(P.close, in);  // §5.26: the measured close neighbours at rest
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
    mem.commit.valid = false;
    return out;
  }
  const bool recovering = update_liveness(P.live, in.t_s, d_goal, mem.live);
  apply_right_of_way(P.live, recovering, in.self_id, sc);
  mark_held_passes(P, in, recovering, mem.pass, sc);  // §5.25
  // §5.20: the roundabout offset of sigma_t's reference bearing and the free-flow cruise speed
  // (soft: only the ranking of braking-safe candidates); a recovery overrides both
  const FlowDecision flow = recovering ? FlowDecision{} : flow_decision(
      P.flow, in, std::max(1.0, decision_speed(P, in, P.v_cruise_mps)), P.brake.coop_msg_age_s);
  const double v_cruise = flow_cruise_speed(P.flow, flow, P.v_cruise_mps, recovering);
  // §5.13: the smooth set (jerk-limited speeds, ramped turns) after the seed's, which pays
  // w_rough — not while stuck (recovery: the seed's set alone); n_seed = the seed's candidates
  // (the braking fallback uses only those)
  const std::size_t n_seed =
      recovering ? cands.size()
                 : add_smooth_set(decision_profile(P.profile, in), in.self, in.limits, in.dt_s, P.cand,
                                  smooth_ref(mem.smooth, in.self, in.t_s, in.dt_s).a_prev_mps2,
                                  decision_speed(P, in, v_cruise), cands);
  if (!recovering && P.profile.enabled() && speed_plan_wanted(P.speed_plan, in))  // §5.21
    add_speed_plans(P.speed_plan, in.self, in.limits, in.dt_s, P.cand,
                    smooth_ref(mem.smooth, in.self, in.t_s, in.dt_s).a_prev_mps2,
                    P.profile.jerk_max_mps3, P.profile.turn_accel_max_radps2,
                    P.profile.lateral_jerk_max_mps3, decision_speed(P, in, v_cruise),
                    speed_plan_may_slow(in), cands);
  // Emergency: replan from scratch (no smoothness towards the previous direction).
  const double prev_dir = sc.emergency ? in.self.heading_rad : mem.prev_direction_rad;
  GoalRef g =
      goal_ref(P, in,
               recovering ? -P.live.recovery_turn_rad
                          : -flow_rotation(P.flow, in, flow, mem.roundabout),  // §5.20, §5.23
               v_cruise);
  g.smooth = smooth_ref(mem.smooth, in.self, in.t_s, in.dt_s);
  g.smooth.off = sc.emergency;
  std::vector<Scored> sc_c;
  score(P, in, sc, prev_dir, g, cands, sc_c);
  std::vector<double> lb;
  const std::vector<std::size_t> order = evaluation_order(P, sc_c, lb);
  const int K = P.cand.n_steps();
  SampledPath path{0.0, P.cand.rollout_dt_s, std::vector<Vec2>(std::size_t(K + 1))};
  std::vector<Vec2> own(std::size_t(sc.n_brake));
  // Plan commitment (§5.9): the continuation of the committed primitive, checked exactly like
  // every candidate, is kept unless a fresh one is better by more than the margin.
  Scored cont;
  Evaluation cont_e;
  if (commitment_holds(P.commit, P.cand, in, mem, recovering))
    best_continuation(P, in, sc, prev_dir, g, mem.commit, cands, path, own, out.diag, cont,
                      cont_e);
  long chosen = -1;  // index into cands; -2 = the continuation
  bool braking = false;  // the braking fallback was chosen
  double best_J = HUGE_VAL, t_evade = -1.0;
  bool chosen_free = false;
  if (cont_e.safe()) {  // the margin protects a clear plan only: none when it conflicts or its
                        // direction is blocked (a plan the scene rejects is not prolonged)
    chosen = -2;
    chosen_free = std::isinf(cont_e.t_all);
    best_J = cont_e.J - (chosen_free && !cont.pruned ? P.commit.margin : 0.0);
  }
  std::vector<double> evade_t(cands.size(), -1.0);  // braking-safe, t_nc finite
  const double sector_w = 2.0 * kPi / double(P.hist.n_sectors);
  for (std::size_t idx : order) {  // J >= lb: stop once no candidate can beat the best
    // a refinement of the continuation (same direction within one sector: the same plan,
    // re-timed) competes without the margin
    const bool refine = chosen == -2 && std::abs(wrap_angle(sc_c[idx].c.direction_rad -
                                                            cont.c.direction_rad)) <= sector_w;
    const double bar = refine ? std::max(best_J, cont_e.J) : best_J;
    if (lb[idx] >= std::max(bar, chosen == -2 ? cont_e.J : best_J)) break;
    if (lb[idx] >= bar) continue;
    ++out.diag.candidates_evaluated;
    const Evaluation e = evaluate(P, in, sc, sc_c[idx], lb[idx], path, own);
    if (!e.braking_safe) continue;
    if (!e.safe()) {  // hard: non-cooperative ones
      evade_t[idx] = e.t_nc;  // candidate evasion of a non-cooperative track (may speed up)
      t_evade = std::max(t_evade, e.t_nc);
      continue;
    }
    if (e.J < bar) {
      best_J = e.J;
      chosen = long(idx);
      chosen_free = std::isinf(e.t_all);
    }
  }
  if (chosen != -1) {
    out.diag.candidates_feasible = 1;
    out.status = chosen_free ? PlanStatus::Ok : PlanStatus::NoFeasibleCandidate;
  } else if (t_evade > kTtcTie_s) {  // braking-safe, but a close non-cooperative track
    // conflicts: the latest contact, among those within kTtcTie_s of it the cheapest (order).
    // When every evasion is in contact at once (a close start before the link is up, §5.19)
    // the cheapest is no evasion — it may close in: the braking fallback's depth order decides.
    for (std::size_t idx : order)
      if (chosen < 0 && evade_t[idx] >= 0.0 && evade_t[idx] >= t_evade - kTtcTie_s)
        chosen = long(idx);
    out.status = PlanStatus::EmergencyStop;
  } else {
    chosen = long(braking_fallback(
        P, in, sc, std::vector<Candidate>(cands.begin(), cands.begin() + long(n_seed))));
    out.status = PlanStatus::EmergencyStop;
    braking = true;
  }
  const Scored& c = chosen == -2 ? cont : sc_c[std::size_t(chosen)];
  double v = c.c.v_mps, w = c.c.omega_cmd_radps;  // the profile's first step
  saturate_command(in.limits, in.self.v_mps, in.dt_s, v, w);
  close_range_turn(sc.close, in, g.beta_t, v, w);  // §5.26: at rest, turn to where it may move
  out.v_cmd_mps = v;
  out.omega_cmd_radps = w;
  update_smooth_memory(mem.smooth, in.t_s, in.self.v_mps, v, in.dt_s);
  announce_speed_plan(in.limits, g.v_pref, v, braking, out.diag);
  if (!braking) announce_plan_profile(c.c, out.diag);  // §5.21: a speed plan's own target
  out.diag.chosen_direction_rad = c.c.direction_rad;
  out.diag.cost = c.cost;
  out.diag.cost_terms = {c.terms.sigma_t, c.terms.sigma_v, c.terms.sigma_h, c.terms.sigma_d};
  out.diag.continued = chosen == -2;
  if (chosen == -2) {
    ++mem.commit.kept;
    mem.commit.v_mps = c.c.v_mps;  // the speed is chosen afresh every decision
  } else if (out.status != PlanStatus::EmergencyStop && !(P.smooth.heading_gain_ps > 0.0)) {
    commit_fresh(c.c, P.cand, in, recovering, mem.commit);
  } else {
    mem.commit.valid = false;  // a fallback is not a plan to announce
  }
  mem.prev_direction_rad = c.c.direction_rad;
  mem.prev_heading_rad = in.self.heading_rad;
  return out;
}

}  // namespace uvswarm
