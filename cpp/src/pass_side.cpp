/// @file pass_side.cpp
/// @brief UAVF pass-side memory (pass_side.hpp, docs/algorithm.md §5.25) and its soft term in
/// the selection score (uavf_pass.hpp).
#include "uvswarm/pass_side.hpp"

#include <algorithm>
#include <cmath>

#include "uavf_pass.hpp"
#include "uvswarm/check.hpp"

namespace uvswarm {

void PassSideParams::validate() const {
  check_range("w_pass_side", w_pass, 0.0, 1e3);
  check_range("pass_offset_m", offset_m, 0.0, 100.0, true, false);
  check_range("pass_engage_s", engage_s, 0.0, 60.0, true, false);
  check_range("pass_cos_max", cos_max, -1.0, 1.0);
}

namespace {

/// A neighbour not tracked for longer than this is forgotten [s].
constexpr double kForget_s = 1.0;
/// Speeds below this carry no direction for the geometry test [m/s].
constexpr double kMoving_mps = 0.5;
/// Below this |n0·n_rel| a lateral move barely changes the miss: no engagement.
constexpr double kMinLeverage = 0.3;

Vec2 left_normal(const Vec2& u) { return Vec2(-u.y(), u.x()); }

/// The held pass of a newly conflicting neighbour (update_pass_memory's engagement), or id -1.
HeldPass engage(const PassSideParams& p, double t_s, const Vec2& p_m, const Vec2& v_mps,
                const PassNeighbour& nb, const PassGeometry& g) {
  HeldPass h;
  const double sv = v_mps.norm(), sn = nb.v_mps.norm();
  if (!(sv > kMoving_mps && sn > kMoving_mps)) return h;
  if (v_mps.dot(nb.v_mps) > p.cos_max * sv * sn) return h;
  if (!(g.t_cpa_s > 0.0 && g.t_cpa_s <= p.engage_s)) return h;
  if (!(std::abs(g.miss_m) < nb.r_c_m + p.offset_m)) return h;
  const int s = choose_pass_side(g.miss_m, nb.r_c_m);
  const Vec2 n_rel = left_normal((v_mps - nb.v_mps).normalized());
  Vec2 n0 = left_normal(v_mps / sv);
  double c = n0.dot(-double(s) * n_rel);  // own move along n0 changes s·miss by c per metre
  if (c < 0.0) {
    n0 = -n0;
    c = -c;
  }
  if (!(c >= kMinLeverage)) return h;
  h.id = nb.id;
  h.side = s;
  h.t_engaged_s = h.t_seen_s = t_s;
  h.t_cpa_s = t_s + g.t_cpa_s;
  h.p0_m = p_m;
  h.n0 = n0;
  h.offset_m = (nb.r_c_m + p.offset_m - double(s) * g.miss_m) / (2.0 * c);
  return h;
}

}  // namespace

PassGeometry pass_geometry(const Vec2& p_m, const Vec2& v_mps, const Vec2& p_nb_m,
                           const Vec2& v_nb_mps) {
  const Vec2 r = p_nb_m - p_m, v_rel = v_mps - v_nb_mps;
  const double q = v_rel.squaredNorm();
  if (!(q > 1e-12)) return {};
  return {r.dot(v_rel) / q, (v_rel.x() * r.y() - v_rel.y() * r.x()) / std::sqrt(q)};
}

int choose_pass_side(double miss_m, double band_m) { return miss_m < -band_m ? -1 : 1; }

void update_pass_memory(const PassSideParams& p, double t_s, const Vec2& p_m, const Vec2& v_mps,
                        const std::vector<PassNeighbour>& nbs, PassMemory& m) {
  if (!(p.w_pass > 0.0) || t_s < m.t_last_s) m.held.clear();
  m.t_last_s = t_s;
  if (!(p.w_pass > 0.0)) return;
  for (const PassNeighbour& nb : nbs) {
    if (nb.id < 0) continue;
    const PassGeometry g = pass_geometry(p_m, v_mps, nb.p_m, nb.v_mps);
    auto it = std::find_if(m.held.begin(), m.held.end(),
                           [&](const HeldPass& h) { return h.id == nb.id; });
    if (it != m.held.end()) {
      it->t_seen_s = t_s;
      if (!(g.t_cpa_s >= 0.0)) m.held.erase(it);  // the closest approach has passed
      continue;
    }
    const HeldPass h = engage(p, t_s, p_m, v_mps, nb, g);
    if (h.id >= 0) m.held.push_back(h);
  }
  m.held.erase(std::remove_if(m.held.begin(), m.held.end(),
                              [&](const HeldPass& h) { return t_s - h.t_seen_s > kForget_s; }),
               m.held.end());
}

double pass_shortfall(const PassMemory& m, const Vec2* p_m, int n, double t_s, double dt_s) {
  if (n < 2) return 0.0;
  double worst = 0.0;
  for (const HeldPass& h : m.held) {
    const long k = std::clamp<long>(std::lround((h.t_cpa_s - t_s) / dt_s), 1, long(n) - 1);
    const double y = (p_m[std::size_t(k)] - h.p0_m).dot(h.n0);
    worst = std::max(worst, std::clamp(1.0 - y / h.offset_m, 0.0, 1.0));
  }
  return worst;
}

int held_side(const PassMemory& m, int id) {
  for (const HeldPass& h : m.held)
    if (h.id == id) return h.side;
  return 0;
}

namespace uavf_detail {

void mark_held_passes(const UavfParams& P, const PlanInput& in, bool recovering, PassMemory& m,
                      Scene& sc) {
  sc.pass = nullptr;
  std::vector<PassNeighbour> nbs;
  if (P.pass.w_pass > 0.0 && in.neighbours) {
    const double ra = in.radius_m + P.hist.safety_margin_m;
    for (const NeighbourTrack& nb : *in.neighbours)
      nbs.push_back({nb.id, nb.p_m, nb.v_mps,
                     ra + nb.radius_m + P.sigma_scale * max_sigma_radius(nb.pos_cov_m2)});
  }
  update_pass_memory(P.pass, in.t_s, in.self.p_m, in.self.velocity(), nbs, m);
  if (!recovering && !m.held.empty()) sc.pass = &m;  // a stuck drone recovers without it
}

double held_pass_shortfall(const UavfParams& P, const PlanInput& in, const Scene& sc,
                           const SampledPath& path, int n_samples) {
  if (!sc.pass) return 0.0;
  const int n = std::min(n_samples, int(path.p_m.size()));
  return pass_shortfall(*sc.pass, path.p_m.data(), n, in.t_s, P.cand.rollout_dt_s);
}

}  // namespace uavf_detail
}  // namespace uvswarm
