/// @file flow_rule.cpp
/// @brief UAVF roundabout flow rule (flow_rule.hpp, docs/algorithm.md §5.20).
#include "uvswarm/flow_rule.hpp"

#include <algorithm>
#include <cmath>

#include "uvswarm/check.hpp"
#include "uvswarm/flow_gate.hpp"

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
  check_range("flow_centre_min", centre_min, 0.0, 1000.0);
  check_range("flow_centre_window_m", centre_window_m, 0.0, 1e4, true, false);
  check_range("flow_hold_max_s", hold_max_s, 0.0, 1e3, true, false);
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

/// §5.23: where neighbour j's straight path crosses the own goal line: the own distance
/// s = L along the goal line, ahead of both (0 < s ≤ s_end, 0 < s_j ≤ |v_j|·lookahead);
/// false for a neighbour at rest (≤ 0.3 m/s) or a path (nearly) parallel to the goal line.
bool path_crossing(const FlowParams& p, const PlanInput& in, const Vec2& g_hat, double s_end,
                   const NeighbourTrack& nb, double& L_m) {
  const double vj = nb.v_mps.norm();
  if (!(vj > 0.3)) return false;
  const Vec2 e = nb.v_mps / vj, r = nb.p_m - in.self.p_m;
  const double den = g_hat.x() * e.y() - g_hat.y() * e.x();  // cross(g, e)
  if (!(std::abs(den) > 1e-3)) return false;
  // p + s g = p_j + s_j e  ->  s = cross(r, e) / cross(g, e), s_j = cross(r, g) / cross(g, e)
  const double s = (r.x() * e.y() - r.y() * e.x()) / den;
  const double s_j = (r.x() * g_hat.y() - r.y() * g_hat.x()) / den;
  if (!(s > 0.0 && s <= s_end && s_j > 0.0 && s_j <= vj * p.lookahead_s)) return false;
  L_m = s;
  return true;
}

/// §5.23: the gated roundabout rotation. The conflicts are the cooperative neighbours' path
/// crossings with the own goal line; the densest window of length centre_window_m is the
/// common centre C at L_c (the window's mean crossing) ahead; the rotation is
/// gate·asin(min(1, rho/L_c)), rho = min(radius_max, radius + n·spacing/(2π)), capped.
void gated_rotation(const FlowParams& p, const PlanInput& in, const Vec2& g_hat, double s_end,
                    double coop_age_s, FlowDecision& d) {
  std::vector<FlowConflict> cs;
  double L = 0.0;
  for (const NeighbourTrack& nb : *in.neighbours)
    if (nb.id >= 0 && nb.msg_age_s <= coop_age_s && path_crossing(p, in, g_hat, s_end, nb, L))
      cs.push_back({L, 1.0});
  const FlowWindow w = densest_window(cs, p.centre_window_m);
  d.n_centre = w.n;
  d.gate = flow_gate_factor(w.S, p.centre_min);
  if (!(d.gate > 0.0)) return;
  double L_sum = 0.0;
  for (const FlowConflict& k : cs)
    if (k.L_m >= w.L_lo_m && k.L_m <= w.L_hi_m) L_sum += k.L_m;
  const double L_c = std::max(L_sum / double(w.n), 1e-6);
  d.rho_m = std::min(p.radius_max_m, p.radius_m + double(w.n) * p.spacing_m / (2.0 * kPi));
  d.centre_m = in.self.p_m + L_c * g_hat;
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
  if (p.centre_min > 0.0) {  // §5.23: the roundabout gate replaces the per-conflict rotation
    gated_rotation(p, in, to_goal / d_goal, std::min(d_goal, v_nom_mps * p.lookahead_s),
                   coop_age_s, d);
    return d;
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

double flow_rotation(const FlowParams& p, const PlanInput& in, const FlowDecision& d,
                     RoundaboutMemory& m) {
  if (p.enabled == 0 || !(p.centre_min > 0.0)) return d.rotation_rad;
  if (m.valid && in.t_s - m.t_join_s > p.hold_max_s) {
    m.valid = false;
    m.t_left_s = in.t_s;
  }
  if (!m.valid && d.gate >= 1.0 && in.t_s - m.t_left_s > p.hold_max_s) {
    m.valid = true;
    m.centre_m = d.centre_m;
    m.rho_m = d.rho_m;
    m.t_join_s = in.t_s;
  }
  if (!m.valid) return 0.0;
  const double rot = roundabout_rotation(in.self.p_m, in.goal_m, m.centre_m, m.rho_m, p.max_rad);
  if (rot >= 0.0) return rot;
  m.valid = false;  // gone round: the goal line is clear of the disc
  m.t_left_s = in.t_s;
  return 0.0;
}

double flow_cruise_speed(const FlowParams& p, const FlowDecision& d, double v_cruise_mps,
                         bool recovering) {
  if (recovering || p.enabled == 0 || !(p.free_cruise_mps > 0.0) || d.n_any != 0)
    return v_cruise_mps;
  return std::max(v_cruise_mps, p.free_cruise_mps);
}

}  // namespace uvswarm
