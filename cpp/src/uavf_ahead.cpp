/// @file uavf_ahead.cpp
/// @brief Look-ahead of neighbour conflicts past the roll-out horizon (docs/algorithm.md §5.18).
#include "uavf_ahead.hpp"

#include <algorithm>
#include <cmath>

#include "uvswarm/check.hpp"

namespace uvswarm {

void AheadParams::validate() const {
  check_range("w_ahead", w_ahead, 0.0, 1e3);
  check_range("lookahead_s", lookahead_s, 0.0, 60.0);
}

namespace uavf_detail {

void build_lookahead(const UavfParams& P, const PlanInput& in, Lookahead& la) {
  la.paths.clear();
  la.radius.clear();
  la.extra.clear();
  la.n_samples = 0;
  const double L = P.ahead.lookahead_s, dt = P.cand.rollout_dt_s;
  if (!(P.ahead.w_ahead > 0.0) || !(L > P.cand.horizon_s) || !in.neighbours) return;
  const int K_L = int(std::lround(L / dt));
  la.n_samples = K_L + 1;
  std::vector<Vec2> pts;
  std::vector<double> extra;
  for (const NeighbourTrack& nb : *in.neighbours) {
    if (nb.threat == ThreatState::Safe) continue;
    resample_neighbour(nb, in.t_s, dt, K_L, P.sigma_scale, pts, extra);
    const double sp = P.sigma_scale * max_sigma_radius(nb.pos_cov_m2);
    const double sv = P.sigma_scale * max_sigma_radius(nb.vel_cov_m2ps2);
    for (int k = 0; k <= K_L; ++k)
      extra[std::size_t(k)] = sp + (sv + P.deviation_growth_mps) * dt * double(k);
    la.paths.push_back(SampledPath{0.0, dt, pts});
    la.radius.push_back(nb.radius_m);
    la.extra.push_back(extra);
  }
}

double ahead_cost(const UavfParams& P, const PlanInput& in, const Lookahead& la,
                  const SampledPath& path) {
  if (la.paths.empty() || path.p_m.size() < 2) return 0.0;
  thread_local SampledPath ext;
  ext.t0_s = path.t0_s;
  ext.dt_s = path.dt_s;
  ext.p_m.assign(path.p_m.begin(), path.p_m.end());
  const std::size_t m = path.p_m.size();
  const Vec2 step = path.p_m[m - 1] - path.p_m[m - 2];
  while (ext.p_m.size() < std::size_t(la.n_samples)) ext.p_m.push_back(ext.p_m.back() + step);
  const double ra = in.radius_m + P.hist.safety_margin_m;
  double t = HUGE_VAL;
  for (std::size_t j = 0; j < la.paths.size(); ++j) {
    const auto c = first_contact_time(ext, ra, la.paths[j], la.radius[j], la.extra[j]);
    if (c) t = std::min(t, *c);
  }
  const double L = P.ahead.lookahead_s;
  return std::isfinite(t) ? P.ahead.w_ahead * (1.0 - std::min(t, L) / L) : 0.0;
}

}  // namespace uavf_detail
}  // namespace uvswarm
