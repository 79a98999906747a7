/// @file orca.cpp
/// @brief ORCA half-planes and the 2D / 3D linear programs (van den Berg et al. 2011, §4–5).
#include "uvswarm/orca.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "uvswarm/check.hpp"

namespace uvswarm {
namespace {

/// 2D cross product det(a, b) = a.x·b.y - a.y·b.x.
inline double det2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// How far v lies on the forbidden (right) side of line l (> 0: violated).
inline double violation(const OrcaLine& l, const Vec2& v) { return det2(l.direction, l.point - v); }

/// 1D program on line i: v = point_i + t·direction_i within the speed disc and the half-planes
/// of lines 0..i-1; nearest to v_pref (or furthest along it). False when empty.
bool lp1(const std::vector<OrcaLine>& lines, std::size_t i, double R, const Vec2& v_pref,
         bool optimise_direction, Vec2& result) {
  const OrcaLine& li = lines[i];
  const double dot = li.point.dot(li.direction);
  const double disc = dot * dot + R * R - li.point.squaredNorm();
  if (disc < 0.0) return false;  // the line misses the speed disc
  const double s = std::sqrt(disc);
  double t_left = -dot - s, t_right = -dot + s;
  for (std::size_t j = 0; j < i; ++j) {
    const OrcaLine& lj = lines[j];
    const double den = det2(li.direction, lj.direction);
    const double num = det2(lj.direction, li.point - lj.point);
    if (std::abs(den) <= kOrcaEpsilon) {  // parallel: all or nothing
      if (num < 0.0) return false;
      continue;
    }
    const double t = num / den;
    if (den >= 0.0) t_right = std::min(t_right, t);
    else t_left = std::max(t_left, t);
    if (t_left > t_right) return false;
  }
  double t;
  if (optimise_direction) {
    t = v_pref.dot(li.direction) > 0.0 ? t_right : t_left;
  } else {
    t = std::clamp(li.direction.dot(v_pref - li.point), t_left, t_right);
  }
  result = li.point + t * li.direction;
  return true;
}

}  // namespace

OrcaLine orca_half_plane(const Vec2& p_a_m, const Vec2& v_a_mps, double r_a_m,
                         const OrcaNeighbour& b, double tau_s, double dt_s, double share) {
  const Vec2 p = b.p_m - p_a_m;
  const Vec2 v = v_a_mps - b.v_mps;
  const double r = r_a_m + b.radius_m;
  const double p2 = p.squaredNorm(), r2 = r * r;
  OrcaLine line;
  Vec2 u;
  if (p2 > r2) {
    const Vec2 w = v - p / tau_s;  // from the cut-off centre p/tau to v
    const double w2 = w.squaredNorm();
    const double wp = w.dot(p);
    if (wp < 0.0 && wp * wp > r2 * w2) {  // nearest boundary point on the cut-off circle
      const double wl = std::sqrt(w2);
      const Vec2 n = w / wl;
      line.direction = Vec2(n.y(), -n.x());
      u = (r / tau_s - wl) * n;
    } else {  // nearest boundary point on a leg of the cone
      const double leg = std::sqrt(p2 - r2);
      if (det2(p, w) > 0.0) {  // left leg: p rotated by +asin(r/|p|), scaled to unit
        line.direction = Vec2(p.x() * leg - p.y() * r, p.x() * r + p.y() * leg) / p2;
      } else {  // right leg, pointing back so that the permitted side stays on the left
        line.direction = -Vec2(p.x() * leg + p.y() * r, -p.x() * r + p.y() * leg) / p2;
      }
      u = v.dot(line.direction) * line.direction - v;
    }
  } else {  // overlapping: cut-off disc of one period
    const Vec2 w = v - p / dt_s;
    const double wl = w.norm();
    const Vec2 n = w / wl;
    line.direction = Vec2(n.y(), -n.x());
    u = (r / dt_s - wl) * n;
  }
  line.point = v_a_mps + share * u;
  return line;
}

std::size_t orca_lp2(const std::vector<OrcaLine>& lines, double max_speed_mps, const Vec2& v_pref,
                     bool optimise_direction, Vec2& result) {
  const double R = max_speed_mps;
  if (optimise_direction) result = v_pref * R;  // v_pref is a unit direction here
  else if (v_pref.squaredNorm() > R * R) result = v_pref.normalized() * R;
  else result = v_pref;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (violation(lines[i], result) <= 0.0) continue;
    const Vec2 keep = result;
    if (!lp1(lines, i, R, v_pref, optimise_direction, result)) {
      result = keep;
      return i;
    }
  }
  return lines.size();
}

void orca_lp3(const std::vector<OrcaLine>& lines, std::size_t first_agent_line,
              std::size_t begin_line, double max_speed_mps, Vec2& result) {
  double worst = 0.0;  // largest violation of the agent lines seen so far
  std::vector<OrcaLine> proj;
  for (std::size_t i = begin_line; i < lines.size(); ++i) {
    const OrcaLine& li = lines[i];
    if (violation(li, result) <= worst) continue;
    // Minimise the violation of line i subject to violating no earlier agent line more: in the
    // plane, the earlier agent lines become their bisectors with line i (equal violation).
    proj.assign(lines.begin(), lines.begin() + long(first_agent_line));
    for (std::size_t j = first_agent_line; j < i; ++j) {
      const OrcaLine& lj = lines[j];
      OrcaLine b;
      const double d = det2(li.direction, lj.direction);
      if (std::abs(d) <= kOrcaEpsilon) {
        if (li.direction.dot(lj.direction) > 0.0) continue;  // same direction: implied
        b.point = 0.5 * (li.point + lj.point);                 // opposite: the mid line
      } else {
        b.point = li.point + (det2(lj.direction, li.point - lj.point) / d) * li.direction;
      }
      b.direction = (lj.direction - li.direction).normalized();
      proj.push_back(b);
    }
    const Vec2 keep = result;
    const Vec2 away(-li.direction.y(), li.direction.x());  // into line i's permitted side
    if (orca_lp2(proj, max_speed_mps, away, true, result) < proj.size()) result = keep;
    worst = violation(li, result);
  }
}

void OrcaAgentParams::validate() const {
  check_range("neighbor_dist_m", neighbor_dist_m, 0.0, 1e4, true, false);
  UVSWARM_CHECK(max_neighbors >= 1 && max_neighbors <= 1000,
                "max_neighbors = " << max_neighbors << " (allowed: [1, 1000])");
  check_range("time_horizon_s", time_horizon_s, 0.0, 100.0, true, false);
  check_range("time_horizon_obst_s", time_horizon_obst_s, 0.0, 100.0, true, false);
  check_range("max_speed_mps", max_speed_mps, 0.0, 1e3);
}

Vec2 orca_velocity(const Vec2& p_m, const Vec2& v_mps, double radius_m, const Vec2& v_pref_mps,
                   const std::vector<OrcaNeighbour>& agents,
                   const std::vector<OrcaNeighbour>& static_discs, const OrcaAgentParams& P,
                   double dt_s, std::vector<OrcaLine>* lines_out) {
  P.validate();
  UVSWARM_CHECK(p_m.allFinite(), "orca p_m (allowed: finite)");
  UVSWARM_CHECK(v_mps.allFinite(), "orca v_mps (allowed: finite)");
  UVSWARM_CHECK(v_pref_mps.allFinite(), "orca v_pref_mps (allowed: finite)");
  check_nonnegative("orca radius_m", radius_m);
  check_range("orca dt_s", dt_s, 0.0, 10.0, true, false);
  for (const auto* set : {&agents, &static_discs})
    for (const OrcaNeighbour& b : *set) {
      UVSWARM_CHECK(b.p_m.allFinite() && b.v_mps.allFinite(),
                    "orca neighbour p_m / v_mps (allowed: finite)");
      check_nonnegative("orca neighbour radius_m", b.radius_m);
    }
  std::vector<OrcaLine> lines;
  lines.reserve(static_discs.size() + std::size_t(P.max_neighbors));
  const double obst_range = P.time_horizon_obst_s * P.max_speed_mps + radius_m;
  for (const OrcaNeighbour& b : static_discs) {
    if ((b.p_m - p_m).norm() - b.radius_m >= obst_range) continue;
    lines.push_back(orca_half_plane(p_m, v_mps, radius_m, b, P.time_horizon_obst_s, dt_s, 1.0));
  }
  const std::size_t n_static = lines.size();
  // The max_neighbors nearest agents strictly within neighbor_dist, by distance.
  std::vector<std::size_t> idx;
  std::vector<double> d2(agents.size());
  const double range2 = P.neighbor_dist_m * P.neighbor_dist_m;
  for (std::size_t j = 0; j < agents.size(); ++j) {
    d2[j] = (agents[j].p_m - p_m).squaredNorm();
    if (d2[j] < range2) idx.push_back(j);
  }
  std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return d2[a] < d2[b]; });
  if (idx.size() > std::size_t(P.max_neighbors)) idx.resize(std::size_t(P.max_neighbors));
  for (std::size_t j : idx)
    lines.push_back(orca_half_plane(p_m, v_mps, radius_m, agents[j], P.time_horizon_s, dt_s, 0.5));
  Vec2 v_new;
  const std::size_t fail = orca_lp2(lines, P.max_speed_mps, v_pref_mps, false, v_new);
  if (fail < lines.size()) orca_lp3(lines, n_static, fail, P.max_speed_mps, v_new);
  if (lines_out) *lines_out = std::move(lines);
  return v_new;
}

}  // namespace uvswarm
