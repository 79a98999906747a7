/// @file uavf_depth.cpp
/// @brief Penetration depths and the fallbacks' tie-break (uavf_depth.hpp, docs §5.15).
#include "uavf_depth.hpp"

#include <algorithm>
#include <cmath>

namespace uvswarm::uavf_detail {

double braking_depth(const Scene& sc, const std::vector<Vec2>& own) {
  double depth = -HUGE_VAL;
  const std::size_t n = std::min(own.size(), std::size_t(std::max(sc.n_brake, 0)));
  for (std::size_t j = 0; j < sc.tube_c.size(); ++j)
    for (std::size_t k = 1; k < n && k < sc.tube_c[j].size(); ++k)
      depth = std::max(depth, sc.tube_R[j][k] - (own[k] - sc.tube_c[j][k]).norm());
  return depth;
}

double noncoop_depth(const UavfParams& P, const PlanInput& in, const Scene& sc,
                     const SampledPath& path) {
  double depth = -HUGE_VAL;
  const double ra = in.radius_m + P.hist.safety_margin_m;
  for (std::size_t j = 0; j < sc.nb_paths.size(); ++j) {
    if (sc.nb_coop[j] != 0) continue;
    const std::vector<Vec2>& q = sc.nb_paths[j].p_m;
    const std::size_t n = std::min(path.p_m.size(), q.size());
    for (std::size_t k = 1; k < n; ++k)
      depth = std::max(depth, ra + sc.nb_radius[j] + sc.nb_extra[j][k] - (path.p_m[k] - q[k]).norm());
  }
  return depth;
}

namespace {

/// Adds to e the push out of a disc (centre c, radius R) on p: (R - d)/d (p - c) while
/// 1e-9 <= d = |p - c| < R, else nothing.
void add_push_out(const Vec2& p_m, const Vec2& c_m, double R_m, Vec2& e) {
  const Vec2 away = p_m - c_m;
  const double d = away.norm();
  if (d < R_m && d >= 1e-9) e += (R_m - d) / d * away;
}

}  // namespace

Vec2 escape_direction(const Scene& sc, const Vec2& p_m, double ra_m) {
  Vec2 e(0.0, 0.0);
  for (std::size_t j = 0; ra_m >= 0.0 && j < sc.nb_paths.size(); ++j)
    if (sc.nb_coop[j] == 0 && !sc.nb_paths[j].p_m.empty())
      add_push_out(p_m, sc.nb_paths[j].p_m[0], ra_m + sc.nb_radius[j] + sc.nb_extra[j][0], e);
  for (std::size_t j = 0; j < sc.tube_c.size(); ++j)
    if (!sc.tube_c[j].empty())
      add_push_out(p_m, sc.tube_c[j][0],
                   *std::max_element(sc.tube_R[j].begin(), sc.tube_R[j].end()), e);
  const double n = e.norm();
  return n > 1e-12 ? Vec2(e / n) : Vec2(0.0, 0.0);
}

bool fallback_better(const FallbackKey& a, const FallbackKey& b, double tie_s,
                     double depth_tie_m) {
  if (a.t_s > b.t_s + tie_s) return true;
  if (a.t_s < b.t_s - tie_s) return false;
  if (std::isfinite(std::min(a.t_s, b.t_s))) {  // both in contact: move out, do not wait in
    if (a.depth_m < b.depth_m - depth_tie_m) return true;
    if (a.depth_m > b.depth_m + depth_tie_m) return false;
    if (a.escape > b.escape + 1e-3) return true;
    if (a.escape < b.escape - 1e-3) return false;
  }
  if (a.v_mps != b.v_mps) return a.v_mps < b.v_mps;
  return a.w_abs_radps < b.w_abs_radps;
}

}  // namespace uvswarm::uavf_detail
