/// @file vfh_plus.cpp
/// @brief Baseline VFH+ (Ulrich & Borenstein 1998) on current neighbour positions.
#include "uvswarm/vfh_plus.hpp"

#include <algorithm>
#include <cmath>

#include "uvswarm/check.hpp"

namespace uvswarm {

using VSpec = ParamSpec<VfhPlusParams>;
#define VFH_PARAM(FIELD, LO, HI, INT, DOC)                                             \
  VSpec {                                                                              \
    #FIELD, LO, HI, INT, DOC, [](const VfhPlusParams& p) { return double(p.FIELD); },  \
        [](VfhPlusParams& p, double v) { p.FIELD = decltype(p.FIELD)(v); }             \
  }

const std::vector<ParamSpec<VfhPlusParams>>& vfh_plus_param_specs() {
  static const std::vector<VSpec> s = {
      VFH_PARAM(n_sectors, 8, 720, true, "polar histogram sectors n"),
      VFH_PARAM(window_radius_m, 1e-3, 1e4, false, "active window radius d_max [m]"),
      VFH_PARAM(b, 1e-9, 1e3, false, "VFH+ b in m = a - b·d² [1/m²] (a = 1 + b·d_max²)"),
      VFH_PARAM(tau_low, 0, 1e6, false, "binary histogram low threshold"),
      VFH_PARAM(tau_high, 0, 1e6, false, "binary histogram high threshold"),
      VFH_PARAM(s_max, 1, 720, true, "wide-valley width [sectors]"),
      VFH_PARAM(mu1, 0, 1e3, false, "target direction weight (> mu2 + mu3)"),
      VFH_PARAM(mu2, 0, 1e3, false, "current heading weight"),
      VFH_PARAM(mu3, 0, 1e3, false, "previous direction weight"),
      VFH_PARAM(safety_margin_m, 0, 100, false, "s in r_{r+s} [m]"),
      VFH_PARAM(k_omega, 1e-6, 100, false, "omega gain on the heading error [1/s]"),
      VFH_PARAM(h_m, 1e-9, 1e6, false, "speed control density for a full stop"),
      VFH_PARAM(v_cruise_mps, 0, 100, false, "reference speed of the speed control [m/s]"),
      VFH_PARAM(goal_tolerance_m, 1e-3, 100, false, "goal radius [m]"),
      VFH_PARAM(obstacle_sample_m, 0.05, 100, false, "polygon boundary sampling [m]"),
      VFH_PARAM(window_time_s, 0, 60, false,
                "window sizing: d_max = T·v_max + v_max²/(2|a_min|), b scaled to keep a "
                "(0: window_radius_m and b as given) [s]"),
  };
  return s;
}
#undef VFH_PARAM

void VfhPlusParams::validate() const {
  UVSWARM_CHECK(n_sectors >= 8 && n_sectors <= 720,
                "n_sectors = " << n_sectors << " (allowed: [8, 720])");
  check_range("window_radius_m", window_radius_m, 0.0, 1e4, true, false);
  check_range("b", b, 0.0, 1e3, true, false);
  check_range("tau_low", tau_low, 0.0, 1e6);
  check_range("tau_high", tau_high, tau_low, 1e6);
  UVSWARM_CHECK(s_max >= 1 && s_max <= n_sectors,
                "s_max = " << s_max << " (allowed: [1, n_sectors = " << n_sectors << "])");
  check_range("mu1", mu1, 0.0, 1e3);
  check_range("mu2", mu2, 0.0, 1e3);
  check_range("mu3", mu3, 0.0, 1e3);
  UVSWARM_CHECK(mu1 > mu2 + mu3, "mu1 = " << mu1 << " must exceed mu2 + mu3 = " << (mu2 + mu3)
                                          << " (VFH+: goal-oriented)");
  check_range("safety_margin_m", safety_margin_m, 0.0, 100.0);
  check_range("k_omega", k_omega, 0.0, 100.0, true, false);
  check_range("h_m", h_m, 0.0, 1e6, true, false);
  check_range("v_cruise_mps", v_cruise_mps, 0.0, 100.0);
  check_range("goal_tolerance_m", goal_tolerance_m, 0.0, 100.0, true, false);
  check_range("obstacle_sample_m", obstacle_sample_m, 0.05, 100.0);
  check_range("window_time_s", window_time_s, 0.0, 60.0);
}

VfhPlusParams vfh_window(const VfhPlusParams& P, const KinematicLimits& lim) {
  if (P.window_time_s <= 0.0) return P;
  VfhPlusParams E = P;
  const double v = lim.v_max_mps;
  const double brake = lim.a_min_mps2 < 0.0 ? v * v / (2.0 * std::abs(lim.a_min_mps2)) : 0.0;
  E.window_radius_m = std::clamp(P.window_time_s * v + brake, 1e-3, 1e4);
  E.b = (P.a() - 1.0) / (E.window_radius_m * E.window_radius_m);
  return E;
}

void baseline_discs(const PlanInput& in, const Vec2& p_m, double margin_m, double range_m,
                    double obstacle_sample_m, std::vector<WorldDisc>& out) {
  if (in.neighbours) {
    for (const NeighbourTrack& nb : *in.neighbours) {
      if ((nb.p_m - p_m).norm() - nb.radius_m > range_m) continue;
      out.push_back({nb.p_m, nb.radius_m, in.radius_m + nb.radius_m + margin_m});
    }
  }
  if (in.obstacles && !in.obstacles->empty())
    obstacle_discs(*in.obstacles, p_m, in.radius_m, margin_m, range_m, obstacle_sample_m, out);
}

void vfh_primary_histogram(const VfhPlusParams& P, const Vec2& p_m,
                           const std::vector<WorldDisc>& discs, std::vector<double>& H,
                           std::vector<PolarDisc>& mask_out) {
  H.assign(std::size_t(P.n_sectors), 0.0);
  mask_out.clear();
  const double a = P.a();
  for (const WorldDisc& d : discs) {
    const Vec2 rel = d.c_m - p_m;
    const double dist = std::max(0.0, rel.norm() - d.body_radius_m);
    if (dist > P.window_radius_m) continue;
    add_disc(H, rel, d.r_rs_m, a - P.b * dist * dist);  // c* = 1: a tracked neighbour is certain
    mask_out.push_back({rel, d.r_rs_m});
  }
}

int vfh_select(const VfhPlusParams& P, const std::vector<int>& candidates, int k_t,
               double heading_rad, int k_prev, double* cost_out) {
  const int n = P.n_sectors;
  const int k_h = sector_of(heading_rad, n);
  int best = -1;
  double best_g = HUGE_VAL, best_off = HUGE_VAL;
  for (int c : candidates) {
    const double g = P.mu1 * sector_distance(c, k_t, n) + P.mu2 * sector_distance(c, k_h, n) +
                     P.mu3 * sector_distance(c, k_prev, n);
    const double off = wrap_angle(sector_angle(c, n) - heading_rad);  // < 0: to the right
    if (g < best_g - 1e-9 || (std::abs(g - best_g) <= 1e-9 && off < best_off)) {
      best = c;
      best_g = g;
      best_off = off;
    }
  }
  if (cost_out) *cost_out = best < 0 ? 0.0 : best_g;
  return best;
}

VfhPlusPlanner::VfhPlusPlanner(const VfhPlusParams& p) : p_(p) { p_.validate(); }

std::vector<ParamInfo> VfhPlusPlanner::params() const {
  return describe_params(p_, vfh_plus_param_specs());
}

void VfhPlusPlanner::set_param(const std::string& name, double value) {
  assign_param(p_, vfh_plus_param_specs(), this->name(), name, value);
}

PlanOutput VfhPlusPlanner::plan(const PlanInput& in, PlannerMemory& mem) const {
  validate_plan_input(in);
  const VfhPlusParams P = vfh_window(p_, in.limits);
  PlanOutput out;
  init_memory_if_needed(in, mem);
  const Vec2 to_goal = in.goal_m - in.self.p_m;
  const double d_goal = to_goal.norm();
  std::vector<WorldDisc> discs;
  baseline_discs(in, in.self.p_m, P.safety_margin_m, P.window_radius_m, P.obstacle_sample_m, discs);
  std::vector<PolarDisc> mask;
  std::vector<std::uint8_t> binary, masked;
  vfh_primary_histogram(P, in.self.p_m, discs, out.diag.histogram, mask);
  binary_histogram(out.diag.histogram, P.tau_low, P.tau_high, mem.prev_binary, binary);
  const double r_turn = std::max(0.0, in.self.v_mps) / in.limits.omega_max_radps;
  masked_histogram(binary, mask, in.self.heading_rad, r_turn, r_turn, masked);
  out.diag.blocked = masked;
  mem.prev_binary = binary;
  if (d_goal <= P.goal_tolerance_m) {
    stop_command(in, PlanStatus::GoalReached, out);
    return out;
  }
  double v = 0.0, w = 0.0;
  const int n = P.n_sectors;
  const int k_t = sector_of(std::atan2(to_goal.y(), to_goal.x()), n);
  std::vector<Valley> valleys;
  std::vector<int> cands;
  find_valleys(masked, valleys);
  candidate_directions(valleys, k_t, P.s_max, n, cands);
  out.diag.candidates_evaluated = int(cands.size());
  const int c = vfh_select(P, cands, k_t, in.self.heading_rad, sector_of(mem.prev_direction_rad, n),
                           &out.diag.cost);
  if (c < 0) {  // every direction blocked: brake on the current heading
    bool touching = false;
    for (const PolarDisc& d : mask) touching = touching || d.rel_m.norm() <= d.r_rs_m;
    saturate_command(in.limits, in.self.v_mps, in.dt_s, v, w);
    out.status = touching ? PlanStatus::EmergencyStop : PlanStatus::NoFeasibleCandidate;
    out.v_cmd_mps = v;
    out.omega_cmd_radps = w;
    out.diag.chosen_direction_rad = in.self.heading_rad;
    return out;
  }
  out.diag.candidates_feasible = int(cands.size());
  vfh_steer(P, c, d_goal, in, out, mem);
  return out;
}

void vfh_steer(const VfhPlusParams& P, int sector, double d_goal_m, const PlanInput& in,
               PlanOutput& out, PlannerMemory& mem) {
  const int n = P.n_sectors;
  const double dir = wrap_angle(sector_angle(sector, n));
  const double h_c = out.diag.histogram[std::size_t(sector_of(in.self.heading_rad, n))];
  double v = 0.0, w = 0.0;
  direction_to_command(dir, h_c, P.h_m, P.k_omega, P.v_cruise_mps, d_goal_m, P.goal_tolerance_m,
                       in, v, w);
  out.v_cmd_mps = v;
  out.omega_cmd_radps = w;
  out.diag.chosen_direction_rad = dir;
  mem.prev_direction_rad = dir;
  mem.prev_heading_rad = in.self.heading_rad;
}

}  // namespace uvswarm
