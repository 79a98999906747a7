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
      UAVF_PARAM("braking_check", brake.enabled, 0, 1, true,
                 "1: candidates must be braking-safe (docs 5.7)"),
      UAVF_PARAM("coop_msg_age_s", brake.coop_msg_age_s, 0, 10, false,
                 "cooperative = state message at most this old [s]"),
      UAVF_PARAM("braking_margin_m", brake.margin_m, 0, 10, false,
                 "extra contact radius of the braking check [m]"),
      UAVF_PARAM("noncoop_range_m", brake.noncoop_range_m, 0, 1e4, false,
                 "UV-only tracks within this range are hard-checked over the horizon [m]"),
      UAVF_PARAM("w_ttc", live.w_ttc, 0, 1e3, false, "weight of the time-to-contact term"),
      UAVF_PARAM("w_side", live.w_side, 0, 1e3, false, "weight of passing on the wrong side"),
      UAVF_PARAM("side_conflict_m", live.side_conflict_m, 0, 100, false,
                 "closest approach within this of contact = conflict [m]"),
      UAVF_PARAM("w_prune", live.w_prune, 0, 1e3, false, "weight of a histogram-blocked direction"),
      UAVF_PARAM("stuck_time_s", live.stuck_time_s, 1e-3, 1e4, false,
                 "no progress for this long = stuck [s]"),
      UAVF_PARAM("stuck_progress_m", live.stuck_progress_m, 1e-3, 1e3, false,
                 "progress that resets the stuck timer [m]"),
      UAVF_PARAM("recovery_time_s", live.recovery_time_s, 0, 1e3, false, "recovery length [s]"),
      UAVF_PARAM("recovery_turn_rad", live.recovery_turn_rad, 0, kPi, false,
                 "goal bearing rotated right during recovery [rad]"),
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

/// Braking manoeuvres are checked over at most this many plant periods (a_min so small that
/// stopping takes longer is outside the guarantee, docs §5.7).
constexpr int kMaxBrakeSamples = 400;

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
  std::vector<std::uint8_t> nb_coop;     ///< 0: hard horizon check (close UV-only track)
  // braking tubes of cooperative neighbours at t_now + k·dt (plant period), k < n_brake
  int n_brake = 0;
  std::vector<std::vector<Vec2>> tube_c;
  std::vector<std::vector<double>> tube_R;  ///< r_own + r_nb + margin + e_k + k·sigma_k
  std::vector<BoundingCircle> tube_bound;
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
  brake.validate();
  live.validate();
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

/// Braking tube of a cooperative neighbour (braking.hpp) when it can reach the own braking
/// manoeuvre: both stay within v·dt·n_brake of where they are.
void add_tube(const UavfParams& P, const PlanInput& in, const NeighbourTrack& nb, double v_hi,
              Scene& sc) {
  const int n = sc.n_brake;
  const double dt = in.dt_s;
  const double reach = (v_hi + std::max(in.limits.v_max_mps, nb.v_mps.norm())) * dt * n;
  const double r0 = in.radius_m + nb.radius_m + P.brake.margin_m;
  const double sig = P.sigma_scale * max_sigma_radius(nb.pos_cov_m2);
  if ((nb.p_m - in.self.p_m).norm() > reach + r0 + sig + 5.0) return;
  std::vector<Vec2> c(static_cast<std::size_t>(n));
  std::vector<double> e(static_cast<std::size_t>(n));
  neighbour_braking_tube(nb.p_m, nb.v_mps, in.limits, dt, n, c.data(), e.data());
  // The tube already holds every manoeuvre: only the estimate's own error enters.
  const double sig_v = P.sigma_scale * max_sigma_radius(nb.vel_cov_m2ps2);
  double r_max = 0.0;
  for (int k = 0; k < n; ++k) {
    e[std::size_t(k)] += r0 + sig + sig_v * dt * double(k);
    r_max = std::max(r_max, e[std::size_t(k)]);
  }
  SampledPath cp{0.0, dt, c};
  sc.tube_bound.push_back(bounding_circle(cp, r_max));
  sc.tube_c.push_back(std::move(c));
  sc.tube_R.push_back(std::move(e));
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
  sc.n_brake = std::min(kMaxBrakeSamples,
                        braking_steps(std::max(v_hi, in.limits.v_max_mps), in.limits, in.dt_s) + 2);
  for (std::size_t i = 0; i < n_nb; ++i) {
    const NeighbourTrack& nb = (*in.neighbours)[i];
    const bool threat = nb.threat != ThreatState::Safe;  // fence: Safe neighbours do not matter
    const bool coop = P.brake.enabled && nb.msg_age_s <= P.brake.coop_msg_age_s;
    if (coop) add_tube(P, in, nb, v_hi, sc);
    if (!threat && !P.sweep_all_neighbours) continue;
    resample_neighbour(nb, in.t_s, dt, K, P.sigma_scale, pts, extra);
    // Hard horizon check only for a UV-only track within noncoop_range_m (inside R2 a
    // cooperative drone broadcasts, so a silent one there is an intruder).
    const bool hard_nc = !coop && (nb.p_m - in.self.p_m).norm() <= P.brake.noncoop_range_m;
    const double sp = P.sigma_scale * max_sigma_radius(nb.pos_cov_m2);
    if (coop) {  // a cooperative neighbour's manoeuvres are bounded by its braking tube (hard
                 // check); its soft look-ahead uses the estimate's error, not process noise
      const double sv = P.sigma_scale * max_sigma_radius(nb.vel_cov_m2ps2);
      for (int k = 0; k <= K; ++k) extra[std::size_t(k)] = sp + sv * dt * double(k);
    } else if (!hard_nc) {  // far UV-only track: soft look-ahead at its current error
      std::fill(extra.begin(), extra.end(), sp);
    }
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
    sc.nb_coop.push_back(hard_nc ? 0 : 1);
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

/// Earliest contact times [s from now] of a horizon roll-out (+inf when free), partners whose
/// bounding circle cannot overlap the roll-out's skipped: `t_all` over every partner and the
/// obstacles (safety margin included: the time-to-contact of the soft cost); `t_nc` over the
/// non-cooperative partners only (they do not brake: their horizon check is hard).
void horizon_contact(const UavfParams& P, const PlanInput& in, const Scene& sc,
                     const SampledPath& path, double& t_all, double& t_nc) {
  const double ra = in.radius_m + P.hist.safety_margin_m;
  const bool fcl = P.sweep_backend == 1;
  const BoundingCircle bc = bounding_circle(path, ra);
  t_all = t_nc = HUGE_VAL;
  const std::size_t n = sc.nb_paths.size();
  for (std::size_t j = 0; j < n; ++j) {
    if (!may_overlap(bc, sc.nb_bound[j])) continue;
    const bool coop = sc.nb_coop[j] != 0;
    double t = HUGE_VAL;
    if (fcl) {
      const auto r = first_contact_time(path, ra, sc.nb_paths[j], sc.nb_radius[j], sc.nb_extra[j],
                                        SweepBackend::FCL);
      if (r) t = *r;
    } else {
      t = analytic_contact(path, ra + sc.nb_radius[j], sc.nb_paths[j], sc.nb_extra[j],
                           coop ? t_all : std::max(t_all, t_nc));
    }
    t_all = std::min(t_all, t);
    if (!coop) t_nc = std::min(t_nc, t);
  }
  if (in.obstacles && !in.obstacles->empty()) {
    const auto t = first_obstacle_contact_time(path, ra, *in.obstacles,
                                               fcl ? SweepBackend::FCL : SweepBackend::Analytic);
    if (t) t_all = std::min(t_all, *t);
  }
}

/// First contact [s from now] of an own braking path (plant period) with the cooperative
/// neighbours' braking tubes and the static obstacles (braking.hpp); +inf when braking-safe.
double braking_contact(const UavfParams& P, const PlanInput& in, const Scene& sc,
                       const std::vector<Vec2>& own) {
  const int n = sc.n_brake;
  const SampledPath op{0.0, in.dt_s, own};
  const BoundingCircle bc = bounding_circle(op, 0.0);
  double t = HUGE_VAL;
  for (std::size_t j = 0; j < sc.tube_c.size(); ++j) {
    if (!may_overlap(bc, sc.tube_bound[j])) continue;
    t = std::min(t, braking_contact_time(own.data(), sc.tube_c[j].data(), sc.tube_R[j].data(), n,
                                         in.dt_s));
  }
  if (in.obstacles && !in.obstacles->empty()) {
    const auto to = first_obstacle_contact_time(op, in.radius_m + P.brake.margin_m, *in.obstacles);
    if (to && *to > 0.0) t = std::min(t, *to);  // already within the margin: do not freeze
  }
  return t;
}

/// Passing-side rule (liveness.hpp): 1 when the roll-out passes a conflicting partner (closest
/// approach within side_conflict_m of contact) with that partner on its right, else 0.
int wrong_side(const UavfParams& P, const PlanInput& in, const Scene& sc, const SampledPath& path) {
  if (P.live.w_side <= 0.0) return 0;
  const double ra = in.radius_m + P.hist.safety_margin_m;
  BoundingCircle bc = bounding_circle(path, ra + P.live.side_conflict_m);
  const int n = int(path.p_m.size());
  for (std::size_t j = 0; j < sc.nb_paths.size(); ++j) {
    if (!may_overlap(bc, sc.nb_bound[j])) continue;
    int side = 0;
    const double d = closest_approach_side(path.p_m.data(), sc.nb_paths[j].p_m.data(),
                                           std::min(n, int(sc.nb_paths[j].p_m.size())), side);
    if (d < ra + sc.nb_radius[j] + P.live.side_conflict_m && side < 0) return 1;
  }
  return 0;
}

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
  std::size_t best = 0;
  double best_t = -1.0;
  for (std::size_t i = 0; i < cands.size() && cands[i].v_mps == v_lo; ++i) {
    const double w = cands[i].omega_cmd_radps;  // the first period's turn rate
    own_braking_path(in.self, v_lo, w, w, in.dt_s, in.limits, sc.n_brake, own.data());
    double t = braking_contact(P, in, sc, own);
    own_braking_path(in.self, v_lo, w, w, dtr, in.limits, K + 1, hp.p_m.data());
    double t_all = HUGE_VAL, t_nc = HUGE_VAL;
    horizon_contact(P, in, sc, hp, t_all, t_nc);
    t = std::min(t, t_nc);
    const bool better = t > best_t + kTtcTie_s ||
                        (t >= best_t - kTtcTie_s && std::abs(w) < std::abs(cands[best].omega_cmd_radps));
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
    const double J = lb[idx] + P.live.w_ttc * (1.0 - std::min(t_all, T) / T) +
                     P.live.w_side * wrong_side(P, in, sc, path);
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
