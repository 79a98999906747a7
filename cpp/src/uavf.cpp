/// @file uavf.cpp
/// @brief UAVF: predicted-position histogram, (v, omega) candidates scored by the seed's B(c),
/// first collision-free candidate by space-time sweeps (docs/algorithm.md section 5).
#include "uvswarm/uavf.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "uvswarm/check.hpp"
#include "uvswarm/sweep.hpp"

namespace uvswarm {
namespace {

using Spec = ParamSpec<UavfParams>;

#define UAVF_PARAM(NAME, FIELD, LO, HI, INT, DOC)                                   \
  Spec {                                                                            \
    NAME, LO, HI, INT, DOC, [](const UavfParams& p) { return double(p.FIELD); },    \
        [](UavfParams& p, double v) { p.FIELD = decltype(p.FIELD)(v); }             \
  }

const std::vector<Spec>& specs() {
  static const std::vector<Spec> s = {
      UAVF_PARAM("n_sectors", hist.n_sectors, 8, 720, true, "polar histogram sectors n"),
      UAVF_PARAM("C", hist.C, 1e-9, 1e6, false, "certainty constant C in m = C·zeta²"),
      UAVF_PARAM("a_influence", hist.a_influence, 1, 100, false, "seed's influence constant a"),
      UAVF_PARAM("rho_n_m", hist.rho_n_m, 1e-3, 1e4, false, "influence threshold rho_n [m]"),
      UAVF_PARAM("safety_margin_m", hist.safety_margin_m, 0, 100, false, "s in r_{r+s} [m]"),
      UAVF_PARAM("tau_low", hist.tau_low, 0, 1e6, false, "binary histogram low threshold"),
      UAVF_PARAM("tau_high", hist.tau_high, 0, 1e6, false, "binary histogram high threshold"),
      UAVF_PARAM("s_max", hist.s_max, 1, 720, true, "wide-valley width [sectors]"),
      UAVF_PARAM("n_speeds", cand.n_speeds, 1, 51, true, "speed levels per decision"),
      UAVF_PARAM("n_turn_rates", cand.n_turn_rates, 1, 101, true, "turn-rate levels"),
      UAVF_PARAM("horizon_s", cand.horizon_s, 0.01, 30, false, "roll-out horizon [s]"),
      UAVF_PARAM("rollout_dt_s", cand.rollout_dt_s, 0.01, 1, false, "roll-out spacing [s]"),
      UAVF_PARAM("direction_time_s", cand.direction_time_s, 0, 10, false,
                 "tau of a candidate's direction alpha + omega·tau/2 [s]"),
      UAVF_PARAM("omega_accel_max_radps2", cand.omega_accel_max_radps2, 0.1, 1e4, false,
                 "turn-acceleration limit of the primitives' turn-rate profiles [rad/s²]"),
      UAVF_PARAM("mu1", mu.mu1, 0, 1e3, false, "weight of sigma_t (goal), > mu2+mu3+mu4"),
      UAVF_PARAM("mu2", mu.mu2, 0, 1e3, false, "weight of sigma_v (speed, turn rate)"),
      UAVF_PARAM("mu3", mu.mu3, 0, 1e3, false, "weight of sigma_h (heading change)"),
      UAVF_PARAM("mu4", mu.mu4, 0, 1e3, false, "weight of sigma_d (direction change)"),
      UAVF_PARAM("v_cruise_mps", v_cruise_mps, 0, 100, false, "preferred speed [m/s]"),
      UAVF_PARAM("goal_tolerance_m", goal_tolerance_m, 1e-3, 100, false, "goal radius [m]"),
      UAVF_PARAM("sigma_scale", sigma_scale, 0, 10, false, "k in k-sigma inflation"),
      UAVF_PARAM("emergency_ttc_s", emergency_ttc_s, 0, 30, false,
                 "EmergencyStop below this time to contact [s]"),
      UAVF_PARAM("deviation_growth_mps", deviation_growth_mps, 0, 10, false,
                 "neighbours inflated by this x look-ahead time (prediction error) [m/s]"),
      UAVF_PARAM("hist_stride", hist_stride, 1, 1000, true, "prediction samples stride"),
      UAVF_PARAM("sweep_all_neighbours", sweep_all_neighbours, 0, 1, true,
                 "1: sweep-check reachable Safe neighbours too"),
      UAVF_PARAM("sweep_backend", sweep_backend, 0, 1, true, "0 analytic, 1 FCL"),
      UAVF_PARAM("obstacle_sample_m", obstacle_sample_m, 0.05, 100, false,
                 "polygon boundary sampling [m]"),
  };
  return s;
}
#undef UAVF_PARAM

double max_sigma_radius(const Mat2& c) {
  const double tr2 = 0.5 * (c(0, 0) + c(1, 1));
  const double det = c(0, 0) * c(1, 1) - c(0, 1) * c(1, 0);
  const double lam = tr2 + std::sqrt(std::max(0.0, tr2 * tr2 - det));
  return std::sqrt(std::max(0.0, lam));
}

/// Everything one decision needs that does not depend on the candidate.
struct Scene {
  std::vector<double> H;
  std::vector<std::uint8_t> binary, masked;
  std::vector<PolarDisc> mask_discs;
  // sweep partners, resampled at the roll-out times (relative clock: t0 = 0); the one that
  // blocked the last candidate is checked first (candidates in cost order are similar)
  std::vector<SampledPath> nb_paths;
  std::vector<double> nb_radius;
  std::vector<std::vector<double>> nb_extra;
  std::vector<BoundingCircle> nb_bound;  ///< partner path + radius + max extra
  bool emergency = false;
  mutable std::size_t hint = 0;
};

}  // namespace

void UavfParams::validate() const {
  hist.validate();
  cand.validate();
  mu.validate();
  check_range("v_cruise_mps", v_cruise_mps, 0.0, 100.0);
  check_range("goal_tolerance_m", goal_tolerance_m, 0.0, 100.0, true, false);
  check_range("sigma_scale", sigma_scale, 0.0, 10.0);
  check_range("emergency_ttc_s", emergency_ttc_s, 0.0, 30.0);
  check_range("deviation_growth_mps", deviation_growth_mps, 0.0, 10.0);
  UVSWARM_CHECK(hist_stride >= 1 && hist_stride <= 1000,
                "hist_stride = " << hist_stride << " (allowed: [1, 1000])");
  UVSWARM_CHECK(sweep_all_neighbours == 0 || sweep_all_neighbours == 1,
                "sweep_all_neighbours = " << sweep_all_neighbours << " (allowed: 0 or 1)");
  UVSWARM_CHECK(sweep_backend == 0 || sweep_backend == 1,
                "sweep_backend = " << sweep_backend << " (allowed: 0 analytic, 1 FCL)");
  check_range("obstacle_sample_m", obstacle_sample_m, 0.05, 100.0);
}

UavfPlanner::UavfPlanner(const UavfParams& p) : p_(p) { p_.validate(); }

std::vector<ParamInfo> UavfPlanner::params() const { return describe_params(p_, specs()); }

void UavfPlanner::set_param(const std::string& name, double value) {
  assign_param(p_, specs(), this->name(), name, value);
}

void resample_neighbour(const NeighbourTrack& nb, double t_now_s, double dt_s, int K,
                        double sigma_scale, std::vector<Vec2>& p_out,
                        std::vector<double>& extra_out) {
  p_out.resize(std::size_t(K + 1));
  extra_out.resize(std::size_t(K + 1));
  const PredictedTrajectory& tr = nb.prediction;
  const double sigma0 = max_sigma_radius(nb.pos_cov_m2);
  // Fast path: the prediction is sampled at the roll-out times (same dt, t0 on the grid).
  long off = -1;
  if (!tr.mean_m.empty() && std::abs(tr.dt_s - dt_s) < 1e-12) {
    const double f = (t_now_s - tr.t0_s) / dt_s;
    const long r = std::lround(f);
    if (r >= 0 && std::abs(f - double(r)) < 1e-9) off = r;
  }
  for (int k = 0; k <= K; ++k) {
    const double t = t_now_s + dt_s * double(k);
    if (tr.mean_m.empty()) {
      const double tau = t - t_now_s;
      p_out[std::size_t(k)] = nb.p_m + tau * nb.v_mps + 0.5 * tau * tau * nb.a_mps2;
      extra_out[std::size_t(k)] = sigma_scale * sigma0;
      continue;
    }
    std::size_t idx;
    const std::size_t n = tr.size();
    if (off >= 0 && std::size_t(off + k) < n) {
      idx = std::size_t(off + k);
      p_out[std::size_t(k)] = tr.mean_m[idx];
    } else {
      const double t_end = tr.t0_s + tr.horizon_s();
      if (t > t_end && n >= 2) {  // linear extrapolation past the prediction's end
        const Vec2 v_end = (tr.mean_m[n - 1] - tr.mean_m[n - 2]) / tr.dt_s;
        p_out[std::size_t(k)] = tr.mean_m[n - 1] + (t - t_end) * v_end;
      } else {
        p_out[std::size_t(k)] = tr.position_at(t);
      }
      idx = std::size_t(std::clamp<long>(std::lround((t - tr.t0_s) / tr.dt_s), 0, long(n) - 1));
    }
    extra_out[std::size_t(k)] = sigma_scale * (tr.cov_m2.empty() ? sigma0 : tr.sigma_radius_m(idx));
  }
}

namespace {

/// Adds one threatening neighbour's predicted samples to the histogram (max over its samples
/// per sector, summed over neighbours).
void add_neighbour(const UavfParams& P, const PlanInput& in, const NeighbourTrack& nb,
                   const std::vector<Vec2>& pts, std::vector<double>& one, Scene& sc) {
  const HistogramParams& hp = P.hist;
  const double r_rs = in.radius_m + nb.radius_m + hp.safety_margin_m;
  bool any = false;
  for (std::size_t k = 0; k < pts.size(); k += std::size_t(P.hist_stride)) {
    const Vec2 rel = pts[k] - in.self.p_m;
    const double z = influence_zeta(rel.norm(), r_rs, hp.rho_n_m, hp.a_influence);
    if (z <= 0.0) continue;
    if (!any) std::fill(one.begin(), one.end(), 0.0);
    add_disc(one, rel, r_rs, certainty(z, hp.C), true);
    any = true;
  }
  if (any)
    for (std::size_t s = 0; s < one.size(); ++s) sc.H[s] += one[s];
  sc.mask_discs.push_back({nb.p_m - in.self.p_m, r_rs});
}

/// One pass over the neighbours: resample each once, feed the histogram (threatening ones,
/// fence) and the sweep partners (those that can reach us within the horizon).
void build_scene(const UavfParams& P, const PlanInput& in, double v_hi, PlannerMemory& mem,
                 Scene& sc) {
  const HistogramParams& hp = P.hist;
  sc.H.assign(std::size_t(hp.n_sectors), 0.0);
  std::vector<double> one(std::size_t(hp.n_sectors), 0.0);
  std::vector<Vec2> pts;
  std::vector<double> extra;
  const int K = P.cand.n_steps();
  const double dt = P.cand.rollout_dt_s, ra = in.radius_m + hp.safety_margin_m;
  const std::size_t n_nb = in.neighbours ? in.neighbours->size() : 0;
  for (std::size_t i = 0; i < n_nb; ++i) {
    const NeighbourTrack& nb = (*in.neighbours)[i];
    const bool threat = nb.threat != ThreatState::Safe;  // fence: Safe neighbours do not matter
    if (!threat && !P.sweep_all_neighbours) continue;
    resample_neighbour(nb, in.t_s, dt, K, P.sigma_scale, pts, extra);
    for (int k = 0; k <= K; ++k) extra[std::size_t(k)] += P.deviation_growth_mps * dt * double(k);
    if (threat) add_neighbour(P, in, nb, pts, one, sc);
    sc.emergency = sc.emergency || nb.threat == ThreatState::Emergency;
    bool reach = false;  // conservative: our disc stays within v_hi·t of p0
    for (int k = 0; k <= K && !reach; ++k)
      reach = (pts[std::size_t(k)] - in.self.p_m).norm() - v_hi * dt * double(k) <=
              ra + nb.radius_m + extra[std::size_t(k)];
    if (!reach) continue;
    sc.nb_paths.push_back(SampledPath{0.0, dt, pts});
    sc.nb_radius.push_back(nb.radius_m);
    sc.nb_extra.push_back(extra);
    sc.nb_bound.push_back(bounding_circle(sc.nb_paths.back(),
                                          nb.radius_m + *std::max_element(extra.begin(), extra.end())));
  }
  if (in.obstacles && !in.obstacles->empty()) {
    std::vector<WorldDisc> od;
    obstacle_discs(*in.obstacles, in.self.p_m, in.radius_m, hp.safety_margin_m, hp.rho_n_m,
                   P.obstacle_sample_m, od);
    for (const WorldDisc& d : od) {
      const Vec2 rel = d.c_m - in.self.p_m;
      const double z = influence_zeta(rel.norm(), d.r_rs_m, hp.rho_n_m + d.body_radius_m,
                                      hp.a_influence);
      if (z > 0.0) add_disc(sc.H, rel, d.r_rs_m, certainty(z, hp.C));
      sc.mask_discs.push_back({rel, d.r_rs_m});
    }
  }
  if (sc.emergency) mem.prev_binary.clear();  // immediate replanning: drop the hysteresis
  binary_histogram(sc.H, hp.tau_low, hp.tau_high, mem.prev_binary, sc.binary);
  const double r_turn = std::max(0.0, in.self.v_mps) / in.limits.omega_max_radps;
  masked_histogram(sc.binary, sc.mask_discs, in.self.heading_rad, r_turn, r_turn, sc.masked);
}

/// Analytic first contact of two paths sampled at the same times (the sweep.hpp kernel
/// first_contact_fraction in our own loop: both paths are valid by construction, so the
/// per-call validation of first_contact_time is skipped). Returns the time or +inf.
double analytic_contact(const SampledPath& a, double r0, const SampledPath& b,
                        const std::vector<double>& extra, double t_limit_s) {
  // Segments k run while k + 1 < n; a segment starting after t_limit (k·dt > t_limit - t0)
  // cannot improve an earlier contact already found, so n = floor((t_limit - t0)/dt) + 2.
  std::size_t n = std::min(a.p_m.size(), b.p_m.size());
  const double n_lim = std::floor((t_limit_s - a.t0_s) / a.dt_s) + 2.0;
  if (n_lim < double(n)) n = std::size_t(std::max(n_lim, 1.0));
  double R_k = r0 + extra[0];
  if ((a.p_m[0] - b.p_m[0]).squaredNorm() <= R_k * R_k) return a.t0_s;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double R_next = r0 + extra[k + 1];
    const Vec2 d0 = a.p_m[k] - b.p_m[k];
    const Vec2 dd = (a.p_m[k + 1] - a.p_m[k]) - (b.p_m[k + 1] - b.p_m[k]);
    const double tau = first_contact_fraction(d0, dd, R_k, R_next - R_k);
    if (tau >= 0.0) return a.t0_s + (double(k) + tau) * a.dt_s;
    R_k = R_next;
  }
  return HUGE_VAL;
}

/// Contact time [s from now] of a roll-out: the earliest over all partners when `earliest`,
/// else the first found (any contact rejects the candidate; an upper bound of the earliest);
/// +inf when collision-free.
/// Partners whose bounding circle cannot overlap the roll-out's are skipped.
double contact(const UavfParams& P, const PlanInput& in, const Scene& sc, const SampledPath& path,
               bool earliest) {
  const double ra = in.radius_m + P.hist.safety_margin_m;
  const bool fcl = P.sweep_backend == 1;
  const BoundingCircle bc = bounding_circle(path, ra);
  double t_min = HUGE_VAL;
  const std::size_t n = sc.nb_paths.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (sc.hint + i) % n;
    if (!may_overlap(bc, sc.nb_bound[j])) continue;
    double t = HUGE_VAL;
    if (fcl) {
      const auto r = first_contact_time(path, ra, sc.nb_paths[j], sc.nb_radius[j], sc.nb_extra[j],
                                        SweepBackend::FCL);
      if (r) t = *r;
    } else {
      t = analytic_contact(path, ra + sc.nb_radius[j], sc.nb_paths[j], sc.nb_extra[j], t_min);
    }
    if (std::isinf(t)) continue;
    t_min = std::min(t_min, t);
    if (!earliest) {
      sc.hint = j;
      return t_min;
    }
  }
  if (in.obstacles && !in.obstacles->empty()) {
    const auto t = first_obstacle_contact_time(path, ra, *in.obstacles,
                                               fcl ? SweepBackend::FCL : SweepBackend::Analytic);
    if (t) t_min = std::min(t_min, *t);
  }
  return t_min;
}

struct Scored {
  Candidate c;
  CostTerms terms;
  double cost = 0.0;
  bool pruned = false;
};

/// B(c) of every candidate (analytic: no roll-out needed), pruned by the masked histogram.
void score(const UavfParams& P, const PlanInput& in, const Scene& sc, double prev_dir,
           const std::vector<Candidate>& cands, std::vector<Scored>& out) {
  const double d_goal = (in.goal_m - in.self.p_m).norm();
  const double v_pref = preferred_speed(d_goal, P.v_cruise_mps, P.goal_tolerance_m, in.limits);
  const double beta_t = std::atan2(in.goal_m.y() - in.self.p_m.y(), in.goal_m.x() - in.self.p_m.x());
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

/// Unpruned first, each group by ascending cost; stable so ties keep the generation order
/// (omega ascending: the right turn first).
std::vector<std::size_t> evaluation_order(const std::vector<Scored>& sc_c) {
  std::vector<std::size_t> order(sc_c.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (sc_c[a].pruned != sc_c[b].pruned) return sc_c[b].pruned;
    return sc_c[a].cost < sc_c[b].cost;
  });
  return order;
}

/// Fallback when no candidate is collision-free: the safest primitive, i.e. the one whose
/// roll-out touches last (earliest contact over all partners); among those within
/// kTtcTie_s of that best time the slowest (brake when braking is as safe), then the cheaper.
/// EmergencyStop when even the best contact is within emergency_ttc_s, else
/// NoFeasibleCandidate. `bound[i]` is a contact time already found for candidate i (an upper
/// bound of its earliest contact): candidates are refined in descending bound order and
/// skipped once their bound cannot reach the tie band of the best earliest contact.
constexpr double kTtcTie_s = 0.1;

std::size_t fallback(const UavfParams& P, const PlanInput& in, const Scene& sc,
                     const std::vector<Candidate>& cands, const std::vector<std::size_t>& order,
                     const std::vector<double>& bound, SampledPath& path, PlanStatus& status) {
  std::vector<std::size_t> by_bound = order;
  std::stable_sort(by_bound.begin(), by_bound.end(),
                   [&](std::size_t a, std::size_t b) { return bound[a] > bound[b]; });
  std::vector<double> ttc(cands.size(), -1.0);  // -1: cannot be in the tie band
  double best_t = -1.0;
  for (std::size_t idx : by_bound) {
    if (bound[idx] < best_t - kTtcTie_s) break;
    rollout_candidate(in.self, cands[idx], P.cand, path.p_m.data());
    ttc[idx] = contact(P, in, sc, path, true);
    best_t = std::max(best_t, ttc[idx]);
  }
  std::size_t chosen = order.front();
  bool found = false;
  for (std::size_t idx : order) {  // cost order: the first slowest within the tie band
    if (ttc[idx] < best_t - kTtcTie_s) continue;
    if (!found || cands[idx].v_mps < cands[chosen].v_mps) {
      chosen = idx;
      found = true;
    }
  }
  status = best_t < P.emergency_ttc_s ? PlanStatus::EmergencyStop : PlanStatus::NoFeasibleCandidate;
  return chosen;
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
  if ((in.goal_m - in.self.p_m).norm() <= P.goal_tolerance_m) {
    double v = 0.0, w = 0.0;
    saturate_command(in.limits, in.self.v_mps, in.dt_s, v, w);
    out.v_cmd_mps = v;
    out.omega_cmd_radps = w;
    out.status = PlanStatus::GoalReached;
    return out;
  }
  // Emergency: replan from scratch (no smoothness towards the previous direction).
  const double prev_dir = sc.emergency ? in.self.heading_rad : mem.prev_direction_rad;
  std::vector<Scored> sc_c;
  score(P, in, sc, prev_dir, cands, sc_c);
  const std::vector<std::size_t> order = evaluation_order(sc_c);
  const int K = P.cand.n_steps();
  SampledPath path{0.0, P.cand.rollout_dt_s, std::vector<Vec2>(std::size_t(K + 1))};
  long chosen = -1;
  std::vector<double> bound(sc_c.size(), HUGE_VAL);
  for (std::size_t idx : order) {
    rollout_candidate(in.self, cands[idx], P.cand, path.p_m.data());
    ++out.diag.candidates_evaluated;
    bound[idx] = contact(P, in, sc, path, false);
    if (std::isinf(bound[idx])) {
      chosen = long(idx);
      out.diag.candidates_feasible = 1;
      break;
    }
  }
  if (chosen < 0) chosen = long(fallback(P, in, sc, cands, order, bound, path, out.status));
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
