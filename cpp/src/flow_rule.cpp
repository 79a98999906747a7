/// @file flow_rule.cpp
/// @brief UAVF roundabout flow rule (flow_rule.hpp, docs/algorithm.md §5.20).
#include "uvswarm/flow_rule.hpp"

#include <algorithm>
#include <cmath>

#include "uvswarm/check.hpp"

namespace uvswarm {

void FlowParams::validate() const {
  UVSWARM_CHECK(enabled == 0 || enabled == 1, "flow_rule = " << enabled << " (allowed: 0 or 1)");
  check_range("flow_lookahead_s", lookahead_s, 0.0, 60.0, true, false);
  check_range("flow_clearance_m", clearance_m, 0.0, 100.0);
  check_range("flow_radius_m", radius_m, 0.0, 1e3);
  check_range("flow_spacing_m", spacing_m, 0.0, 100.0);
  check_range("flow_radius_max_m", radius_max_m, 0.0, 1e4);
  check_range("flow_cos_max", cos_max, -1.0, 1.0);
  check_range("flow_max_rad", max_rad, 0.0, kPi);
  check_range("flow_free_cruise_mps", free_cruise_mps, 0.0, 100.0);
}

namespace {

struct Conflict {
  double L_m;   ///< distance of the conflict point along the goal line [m]
  double fade;  ///< w_j in [0, 1]
};

/// Straight-line conflict of the own goal line (p, u) with neighbour nb over (0, t_end];
/// with crossing_only, traffic in the own direction (within acos(cos_max)) is no conflict.
bool conflict_of(const FlowParams& p, const PlanInput& in, const Vec2& u, double v_nom,
                 double t_end, const NeighbourTrack& nb, bool crossing_only, Conflict& c) {
  const double vj = nb.v_mps.norm();
  if (crossing_only && vj > 0.3 && nb.v_mps.dot(u) > p.cos_max * vj * v_nom) return false;
  const Vec2 r = nb.p_m - in.self.p_m, w = nb.v_mps - u;
  const double q = w.squaredNorm();
  if (!(q > 0.0)) return false;
  const double t_star = -r.dot(w) / q;
  if (!(t_star > 0.0) || t_star > t_end) return false;
  const double m = (r + t_star * w).norm();
  const double m_c = in.radius_m + nb.radius_m + p.clearance_m;
  if (!(m < m_c)) return false;
  c.L_m = std::max(v_nom * t_star, 1e-6);
  c.fade = std::min(1.0, 2.0 * (1.0 - m / m_c));
  return true;
}

}  // namespace

FlowDecision flow_decision(const FlowParams& p, const PlanInput& in, double v_nom_mps,
                           double coop_age_s) {
  FlowDecision d;
  if (p.enabled == 0 || !(v_nom_mps > 0.0)) return d;
  d.n_any = 0;
  const Vec2 to_goal = in.goal_m - in.self.p_m;
  const double d_goal = to_goal.norm();
  if (!in.neighbours || !(d_goal > 0.0)) return d;
  const Vec2 u = to_goal * (v_nom_mps / d_goal);
  const double t_end = std::min(p.lookahead_s, d_goal / v_nom_mps);
  Conflict c{};
  auto coop = [&](const NeighbourTrack& nb) { return nb.id >= 0 && nb.msg_age_s <= coop_age_s; };
  // Two passes: the radius needs the number of conflicts, the rotation each conflict's distance.
  for (const NeighbourTrack& nb : *in.neighbours) {
    if (conflict_of(p, in, u, v_nom_mps, t_end, nb, false, c)) ++d.n_any;
    if (coop(nb) && conflict_of(p, in, u, v_nom_mps, t_end, nb, true, c)) ++d.n_cross;
  }
  if (d.n_cross == 0) return d;
  const double rho =
      std::min(p.radius_max_m, p.radius_m + double(d.n_cross) * p.spacing_m / (2.0 * kPi));
  double best = 0.0;
  for (const NeighbourTrack& nb : *in.neighbours)
    if (coop(nb) && conflict_of(p, in, u, v_nom_mps, t_end, nb, true, c))
      best = std::max(best, c.fade * std::asin(std::min(1.0, rho / c.L_m)));
  d.rotation_rad = std::min(p.max_rad, best);
  return d;
}

double flow_cruise_speed(const FlowParams& p, const FlowDecision& d, double v_cruise_mps,
                         bool recovering) {
  if (recovering || p.enabled == 0 || !(p.free_cruise_mps > 0.0) || d.n_any != 0)
    return v_cruise_mps;
  return std::max(v_cruise_mps, p.free_cruise_mps);
}

}  // namespace uvswarm
