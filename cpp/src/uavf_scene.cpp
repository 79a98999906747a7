/// @file uavf_scene.cpp
/// @brief UAVF's per-decision scene and contact checks (docs/algorithm.md sections 5.3-5.7).
#include "uavf_scene.hpp"

#include <algorithm>
#include <cmath>

#include "uvswarm/emergency_onset.hpp"

namespace uvswarm {
namespace uavf_detail {

double max_sigma_radius(const Mat2& c) {
  const double tr2 = 0.5 * (c(0, 0) + c(1, 1));
  const double det = c(0, 0) * c(1, 1) - c(0, 1) * c(1, 0);
  const double lam = tr2 + std::sqrt(std::max(0.0, tr2 * tr2 - det));
  return std::sqrt(std::max(0.0, lam));
}

}  // namespace uavf_detail

using uavf_detail::max_sigma_radius;

namespace {

/// resample_neighbour; with_extra false leaves the prediction-sample sigma radii out of
/// extra_out (sized, values unspecified): build_scene overwrites them for every partner but
/// the close UV-only ones (issue 10: two square roots per sample saved).
void resample(const NeighbourTrack& nb, double t_now_s, double dt_s, int K, double sigma_scale,
              bool with_extra, std::vector<Vec2>& p_out, std::vector<double>& extra_out) {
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
    if (with_extra)
      extra_out[std::size_t(k)] =
          sigma_scale * (tr.cov_m2.empty() ? sigma0 : tr.sigma_radius_m(idx));
  }
}

}  // namespace

void resample_neighbour(const NeighbourTrack& nb, double t_now_s, double dt_s, int K,
                        double sigma_scale, std::vector<Vec2>& p_out,
                        std::vector<double>& extra_out) {
  resample(nb, t_now_s, dt_s, K, sigma_scale, true, p_out, extra_out);
}

namespace uavf_detail {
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
  // The velocity error moves the neighbour only while it moves: from a true speed of at most
  // |v| + sig_v it has stopped by t_stop (first period at a_max, then |a_min|), so the error
  // term stops growing there (§5.12; without the cap two drones at rest 1.4 m apart stayed
  // inside each other's growing tube and froze).
  const double t_stop = (nb.v_mps.norm() + sig_v + in.limits.a_max_mps2 * dt) /
                            std::abs(in.limits.a_min_mps2) + 2.0 * dt;
  double r_max = 0.0;
  double D_max = 0.0, v_b = in.limits.v_max_mps;  // §5.18: reach of any braking neighbour
  for (int k = 0; k < n; ++k) {
    e[std::size_t(k)] += r0 + sig + sig_v * std::min(dt * double(k), t_stop);
    if (P.brake.tube_reach_cap)
      e[std::size_t(k)] = std::min(e[std::size_t(k)],
                                   r0 + sig + D_max + (c[std::size_t(k)] - nb.p_m).norm());
    D_max += v_b * dt;
    v_b = braked_speed(v_b, 1, in.limits, dt);
    r_max = std::max(r_max, e[std::size_t(k)]);
  }
  SampledPath cp{0.0, dt, c};
  sc.tube_bound.push_back(bounding_circle(cp, r_max));
  sc.tube_c.push_back(std::move(c));
  sc.tube_R.push_back(std::move(e));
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


/// `path` continued past its end along its last chord (constant velocity) to n samples.
void extend_straight(const SampledPath& path, std::size_t n, SampledPath& out) {
  out.t0_s = path.t0_s;
  out.dt_s = path.dt_s;
  out.p_m.assign(path.p_m.begin(), path.p_m.end());
  const std::size_t m = path.p_m.size();
  const Vec2 step = m >= 2 ? Vec2(path.p_m[m - 1] - path.p_m[m - 2]) : Vec2(0.0, 0.0);
  while (out.p_m.size() < n) out.p_m.push_back(out.p_m.back() + step);
}

}  // namespace

/// One pass over the neighbours: resample each once, feed the histogram (threatening ones,
/// fence) and the sweep partners (those that can reach us within the horizon).
void build_scene(const UavfParams& P, const PlanInput& in, double v_hi, PlannerMemory& mem,
                 Scene& sc) {
  const HistogramParams& hp = P.hist;
  sc.H.assign(std::size_t(hp.n_sectors), 0.0);
  thread_local std::vector<double> one;  // scratch reused between decisions (issue 10)
  thread_local std::vector<Vec2> pts;
  thread_local std::vector<double> extra;
  one.assign(std::size_t(hp.n_sectors), 0.0);
  const int K = P.cand.n_steps();
  const double dt = P.cand.rollout_dt_s, ra = in.radius_m + hp.safety_margin_m;
  const std::size_t n_nb = in.neighbours ? in.neighbours->size() : 0;
  sc.n_brake = std::min(kMaxBrakeSamples,
                        braking_steps(std::max(v_hi, in.limits.v_max_mps), in.limits, in.dt_s) + 2);
  for (std::size_t i = 0; i < n_nb; ++i) {
    const NeighbourTrack& nb = (*in.neighbours)[i];
    const bool threat = nb.threat != ThreatState::Safe;  // fence: Safe neighbours do not matter
    const bool coop = P.brake.enabled && nb.msg_age_s <= P.brake.coop_msg_age_s;
    // Every neighbour that ever sent an accepted state message gets a braking tube, fresh
    // messages or not (§5.12): a UAVF drone whose messages are late or lost still obeys the
    // braking rule, and its tube is built from the track (UV ranging keeps it current; the
    // covariance inflates the tube). A track that never sent one (an intruder) has no tube: it
    // does not brake, so its tube would only force braking where evading is right.
    if (P.brake.enabled && std::isfinite(nb.msg_age_s)) add_tube(P, in, nb, v_hi, sc);
    if (!threat && !P.sweep_all_neighbours) continue;
    // Hard horizon check only for a UV-only track within noncoop_range_m (inside R2 a
    // cooperative drone broadcasts, so a silent one there is an intruder); its look-ahead is
    // noncoop_horizon_s (>= the horizon), §5.12.
    // (§5.16: not during the grace after it entered that range — a cooperative drone's first
    // message arrives a link period after it crosses R2, and its silence then is no intrusion)
    const Vec2 rel_nc = nb.p_m - in.self.p_m;
    const bool hard_nc =
        !coop && rel_nc.norm() <= P.brake.noncoop_range_m &&
        (rel_nc - (nb.v_mps - in.self.velocity()) * P.brake.noncoop_grace_s).norm() <=
            P.brake.noncoop_range_m;
    const int K_nb = hard_nc ? std::max(K, int(std::lround(P.brake.noncoop_horizon_s / dt))) : K;
    // the sample sigmas enter only the hard check of a close UV-only track (below)
    resample(nb, in.t_s, dt, K_nb, P.sigma_scale, hard_nc, pts, extra);
    const double sp = P.sigma_scale * max_sigma_radius(nb.pos_cov_m2);
    if (coop) {  // a cooperative neighbour's manoeuvres are bounded by its braking tube (hard
                 // check); its soft look-ahead uses the estimate's error, not process noise
      const double sv = P.sigma_scale * max_sigma_radius(nb.vel_cov_m2ps2);
      for (int k = 0; k <= K; ++k) extra[std::size_t(k)] = sp + sv * dt * double(k);
    } else if (!hard_nc) {  // far UV-only track: soft look-ahead at its current error
      std::fill(extra.begin(), extra.end(), sp);
    } else if (P.brake.noncoop_estimate_sigma) {  // §5.22: the estimate's error, straight on
      const double sv = P.sigma_scale * max_sigma_radius(nb.vel_cov_m2ps2);
      for (int k = 0; k <= K_nb; ++k)
        extra[std::size_t(k)] = std::min(extra[std::size_t(k)], sp + sv * dt * double(k));
    }
    for (int k = 0; k <= K_nb; ++k)
      extra[std::size_t(k)] += P.deviation_growth_mps * dt * double(std::min(k, K));
    if (threat) add_neighbour(P, in, nb, pts, one, sc);
    sc.emergency = sc.emergency || nb.threat == ThreatState::Emergency;
    bool reach = false;  // conservative: our disc stays within v_hi·t of p0
    for (int k = 0; k <= K_nb && !reach; ++k)
      reach = (pts[std::size_t(k)] - in.self.p_m).norm() - v_hi * dt * double(k) <=
              ra + nb.radius_m + extra[std::size_t(k)];
    if (!reach) continue;
    sc.nb_paths.push_back(SampledPath{0.0, dt, pts});
    sc.nb_radius.push_back(nb.radius_m);
    sc.nb_coop.push_back(hard_nc ? 0 : 1);
    // the id of a drone that never sent an authenticated message is not trusted (right of way)
    sc.nb_id.push_back(std::isfinite(nb.msg_age_s) ? nb.id : -1);
    sc.nb_soft.push_back(1);
    sc.nb_extra.push_back(extra);
    sc.nb_bound.push_back(bounding_circle(sc.nb_paths.back(),
                                          nb.radius_m + *std::max_element(extra.begin(), extra.end())));
  }
  if (in.obstacles && !in.obstacles->empty()) {
    sc.obstacle_sd_m = in.obstacles->signed_distance(in.self.p_m);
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
  // §5.18: the immediate replanning of §5.2 at the onset of an Emergency only
  sc.emergency = emergency_replan(in.neighbours, in.t_s, in.dt_s, P.emergency_onset != 0,
                                  mem.emergency);
  if (sc.emergency) mem.prev_binary.clear();  // immediate replanning: drop the hysteresis
  binary_histogram(sc.H, hp.tau_low, hp.tau_high, mem.prev_binary, sc.binary);
  const double r_turn = std::max(0.0, in.self.v_mps) / in.limits.omega_max_radps;
  masked_histogram(sc.binary, sc.mask_discs, in.self.heading_rad, r_turn, r_turn, sc.masked);
}

}  // namespace uavf_detail

/// Issue 10: a Safe neighbour's prediction enters build_scene only through the sweep-partner
/// reach test (with sweep_all_neighbours; the histogram and the fence take threatening ones,
/// the braking tubes, the profile and the commitment read p, v and the covariances). That test
/// fails for every prediction in env when, at each roll-out sample k on the fast path of
/// resample (roll-out times on the prediction's samples), the envelope's nearest point stays
/// beyond v_hi k dt + ra + radius + extra_k, with v_hi the top of reachable_speeds' band (every
/// candidate's speed before build_scene is in it, candidates.cpp) and extra_k exactly as build_scene builds it for a
/// partner that is not a close UV-only track (those need the samples' sigmas: true).
bool UavfPlanner::needs_prediction(const PlanInput& in, const NeighbourTrack& nb,
                                   const PredictionEnvelope& env) const {
  const UavfParams& P = p_;
  if (nb.threat != ThreatState::Safe) return true;
  if (!P.sweep_all_neighbours) return false;
  const bool coop = P.brake.enabled && nb.msg_age_s <= P.brake.coop_msg_age_s;
  const Vec2 rel_nc = nb.p_m - in.self.p_m;
  if (!coop && rel_nc.norm() <= P.brake.noncoop_range_m &&
      (rel_nc - (nb.v_mps - in.self.velocity()) * P.brake.noncoop_grace_s).norm() <=
          P.brake.noncoop_range_m)
    return true;  // hard_nc of build_scene
  const int K = P.cand.n_steps();
  const double dt = P.cand.rollout_dt_s;
  if (!(std::abs(env.dt_s - dt) < 1e-12)) return true;
  const double f = (in.t_s - env.t0_s) / dt;
  const long off = std::lround(f);
  if (off < 0 || !(std::abs(f - double(off)) < 1e-9) || std::size_t(off + K) >= env.size())
    return true;
  const double ra = in.radius_m + P.hist.safety_margin_m;
  const double sp = P.sigma_scale * max_sigma_radius(nb.pos_cov_m2);
  const double sv = coop ? P.sigma_scale * max_sigma_radius(nb.vel_cov_m2ps2) : 0.0;
  // build_scene's v_hi is the last candidate's speed, drawn (UavfPlanner::plan) from
  // generate_candidates' band [v_lo, v_hi] of reachable_speeds (hold and heading-law
  // candidates copy those speeds): at most that v_hi, up to the band's interpolation round-off
  double v_lo = 0.0, v_top = 0.0;
  reachable_speeds(in.limits, in.self.v_mps, in.dt_s, v_lo, v_top);
  const double v_hi = std::max(v_lo, v_top) * (1.0 + 1e-9) + 1e-12;
  for (int k = 0; k <= K; ++k) {
    const std::size_t j = std::size_t(off + k);
    const double extra = sp + sv * dt * double(k) + P.deviation_growth_mps * dt * double(k);
    const double d = (env.ref_m[j] - in.self.p_m).norm() - env.e_m[j] - v_hi * dt * double(k);
    const double margin = 1e-9 * (1.0 + env.ref_m[j].norm() + in.self.p_m.norm() + extra);
    if (!(d - margin > ra + nb.radius_m + extra)) return true;
  }
  return false;
}

namespace uavf_detail {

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
  // the roll-out continued straight at its last chord (non-cooperative check), built once per
  // roll-out: a longer extension has the same prefix and analytic_contact stops at the
  // shorter path, so every partner sees the same samples (issue 10: it was rebuilt per partner)
  thread_local SampledPath ext;
  bool ext_built = false;
  for (std::size_t j = 0; j < n; ++j) {
    const bool coop = sc.nb_coop[j] != 0;
    if (!coop && sc.nb_paths[j].p_m.size() > path.p_m.size()) {
      if (!ext_built || ext.p_m.size() < sc.nb_paths[j].p_m.size()) {
        extend_straight(path, sc.nb_paths[j].p_m.size(), ext);
        ext_built = true;
      }
      // issue 10, sixth pass: a contact in a segment starting after max(t_all, t_nc) lowers
      // neither (as below); the 1e-9 margin keeps that true through the limit's rounding
      const double t_lim = std::max(t_all, t_nc);
      const double t = analytic_contact(
          ext, ra + sc.nb_radius[j], sc.nb_paths[j], sc.nb_extra[j],
          t_lim + 1e-9 * (std::abs(t_lim) + std::abs(ext.t0_s) + ext.dt_s));
      t_nc = std::min(t_nc, t);
      t_all = std::min(t_all, t);
      continue;
    }
    if (!may_overlap(bc, sc.nb_bound[j]) || (coop && !sc.nb_soft[j])) continue;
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
    const auto t = first_obstacle_contact_time(path, obstacle_contact_radius(sc, ra), *in.obstacles,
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
    const auto to = first_obstacle_contact_time(
        op, obstacle_contact_radius(sc, in.radius_m + P.brake.margin_m), *in.obstacles);
    if (to && *to > 0.0) t = std::min(t, *to);  // centre already inside: do not freeze
  }
  return t;
}

/// True when the mean directions of the first n samples of a and b make an angle whose cosine
/// is at most cos_max (b nearly at rest counts as opposing: the rule applies).
static bool opposing(const std::vector<Vec2>& a, const std::vector<Vec2>& b, int n, double cos_max) {
  if (cos_max >= 1.0) return true;
  const int m = std::min(n, int(b.size())) - 1;
  const Vec2 da = a[std::size_t(m)] - a[0], db = b[std::size_t(m)] - b[0];
  const double na = da.norm(), nb = db.norm();
  if (na < 1e-6 || nb < 1e-6) return true;
  return da.dot(db) <= cos_max * na * nb;
}

/// Passing-side rule (liveness.hpp): 1 when the roll-out passes a conflicting partner (closest
/// approach within side_conflict_m of contact) with that partner on its right, else 0.
int wrong_side(const UavfParams& P, const PlanInput& in, const Scene& sc, const SampledPath& path,
               int n_samples) {
  if (P.live.w_side <= 0.0) return 0;
  const double ra = in.radius_m + P.hist.safety_margin_m;
  BoundingCircle bc = bounding_circle(path, ra + P.live.side_conflict_m);
  const int n = n_samples < 0 ? int(path.p_m.size()) : std::min(n_samples, int(path.p_m.size()));
  if (n < 2) return 0;
  for (std::size_t j = 0; j < sc.nb_paths.size(); ++j) {
    if (!may_overlap(bc, sc.nb_bound[j]) || !sc.nb_soft[j]) continue;
    int side = 0;
    const double d = closest_approach_side(path.p_m.data(), sc.nb_paths[j].p_m.data(),
                                           std::min(n, int(sc.nb_paths[j].p_m.size())), side);
    if (d >= ra + sc.nb_radius[j] + P.live.side_conflict_m || side >= 0) continue;
    if (opposing(path.p_m, sc.nb_paths[j].p_m, n, P.live.side_cos_max)) return 1;
  }
  return 0;
}
}  // namespace uavf_detail
}  // namespace uvswarm
