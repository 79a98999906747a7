/// @file orca_planner.cpp
/// @brief ORCA planner: tracks -> ORCA velocity -> unicycle (v, omega) (docs/algorithm.md §6.3).
#include "uvswarm/orca_planner.hpp"

#include <algorithm>
#include <cmath>

#include "uvswarm/check.hpp"
#include "uvswarm/cost.hpp"
#include "uvswarm/global_path.hpp"

namespace uvswarm {
namespace {

using OSpec = ParamSpec<OrcaParams>;
#define ORCA_PARAM(NAME, FIELD, LO, HI, INT, DOC)                                  \
  OSpec {                                                                         \
    NAME, LO, HI, INT, DOC, [](const OrcaParams& p) { return double(p.FIELD); },  \
        [](OrcaParams& p, double v) { p.FIELD = decltype(p.FIELD)(v); }           \
  }

const std::vector<OSpec>& orca_specs() {
  static const std::vector<OSpec> s = {
      ORCA_PARAM("neighbor_dist_m", agent.neighbor_dist_m, 1e-3, 1e4, false,
                 "agents nearer than this enter ORCA [m]"),
      ORCA_PARAM("max_neighbors", agent.max_neighbors, 1, 1000, true,
                 "at most this many nearest agents"),
      ORCA_PARAM("time_horizon_s", agent.time_horizon_s, 1e-3, 100, false,
                 "ORCA time horizon tau for agents [s]"),
      ORCA_PARAM("time_horizon_obst_s", agent.time_horizon_obst_s, 1e-3, 100, false,
                 "ORCA time horizon for static obstacles [s]"),
      ORCA_PARAM("safety_margin_m", safety_margin_m, 0, 100, false,
                 "s added to the own radius (tracking error of the unicycle) [m]"),
      ORCA_PARAM("k_omega", k_omega, 1e-6, 100, false, "omega gain on the heading error [1/s]"),
      ORCA_PARAM("v_cruise_mps", v_cruise_mps, 0, 100, false, "preferred speed [m/s]"),
      ORCA_PARAM("goal_tolerance_m", goal_tolerance_m, 1e-3, 100, false, "goal radius [m]"),
      ORCA_PARAM("obstacle_sample_m", obstacle_sample_m, 0.05, 100, false,
                 "polygon boundary sampling [m]"),
      ORCA_PARAM("waypoint_radius_m", waypoint_radius_m, 1e-3, 1e3, false,
                 "global-path waypoint passed within [m]"),
      ORCA_PARAM("gp_max_samples", gp_max_samples, 10, 1e7, true, "PRM* roadmap milestones"),
  };
  return s;
}
#undef ORCA_PARAM

/// Next global-path waypoint (the goal when the path is missing or for another goal).
Vec2 next_waypoint(double radius_m, const PlanInput& in, PlannerMemory& mem) {
  if (mem.global_path_m.size() < 2 || (mem.global_path_m.back() - in.goal_m).norm() > 1e-9) {
    mem.global_path_m = {in.self.p_m, in.goal_m};
    mem.next_waypoint = 1;
  }
  while (mem.next_waypoint + 1 < mem.global_path_m.size() &&
         (mem.global_path_m[mem.next_waypoint] - in.self.p_m).norm() <= radius_m)
    ++mem.next_waypoint;
  return mem.global_path_m[std::min(mem.next_waypoint, mem.global_path_m.size() - 1)];
}

}  // namespace

void OrcaPlanner::setup(const SetupInput& in, PlannerMemory& mem) const {
  Planner::setup(in, mem);
  if (in.obstacles && !in.obstacles->empty()) {
    GlobalPathParams gp;
    gp.clearance_m = in.radius_m + p_.safety_margin_m;
    gp.max_samples = p_.gp_max_samples;
    mem.global_path_m = plan_global_path(in.start_m, in.goal_m, *in.obstacles, in.bounds_min_m,
                                         in.bounds_max_m, gp, in.seed);
  }
  mem.next_waypoint = mem.global_path_m.size() > 1 ? 1 : 0;
}

void OrcaParams::validate() const {
  agent.validate();
  check_range("safety_margin_m", safety_margin_m, 0.0, 100.0);
  check_range("k_omega", k_omega, 0.0, 100.0, true, false);
  check_range("v_cruise_mps", v_cruise_mps, 0.0, 100.0);
  check_range("goal_tolerance_m", goal_tolerance_m, 0.0, 100.0, true, false);
  check_range("obstacle_sample_m", obstacle_sample_m, 0.05, 100.0);
  check_range("waypoint_radius_m", waypoint_radius_m, 0.0, 1e3, true, false);
  UVSWARM_CHECK(gp_max_samples >= 10 && gp_max_samples <= 10000000,
                "gp_max_samples = " << gp_max_samples << " (allowed: [10, 1e7])");
}

OrcaPlanner::OrcaPlanner(const OrcaParams& p) : p_(p) { p_.validate(); }

std::vector<ParamInfo> OrcaPlanner::params() const { return describe_params(p_, orca_specs()); }

void OrcaPlanner::set_param(const std::string& name, double value) {
  assign_param(p_, orca_specs(), this->name(), name, value);
}

PlanOutput OrcaPlanner::plan(const PlanInput& in, PlannerMemory& mem) const {
  validate_plan_input(in);
  const OrcaParams& P = p_;
  const KinematicLimits& lim = in.limits;
  PlanOutput out;
  init_memory_if_needed(in, mem);
  const Vec2 to_goal = in.goal_m - in.self.p_m;
  const double d_goal = to_goal.norm();
  if (d_goal <= P.goal_tolerance_m) {
    stop_command(in, PlanStatus::GoalReached, out);
    return out;
  }
  double v = 0.0, w = 0.0;
  std::vector<OrcaNeighbour> agents, discs;
  if (in.neighbours) {
    agents.reserve(in.neighbours->size());
    for (const NeighbourTrack& nb : *in.neighbours) agents.push_back({nb.p_m, nb.v_mps, nb.radius_m});
  }
  OrcaAgentParams A = P.agent;
  A.max_speed_mps = lim.v_max_mps;
  const double r_self = in.radius_m + P.safety_margin_m;
  if (in.obstacles && !in.obstacles->empty()) {
    std::vector<WorldDisc> od;
    const double range = A.time_horizon_obst_s * A.max_speed_mps + r_self;
    obstacle_discs(*in.obstacles, in.self.p_m, in.radius_m, P.safety_margin_m, range,
                   P.obstacle_sample_m, od);
    for (const WorldDisc& d : od) discs.push_back({d.c_m, Vec2::Zero(), d.body_radius_m});
  }
  const double v_p = preferred_speed(d_goal, P.v_cruise_mps, P.goal_tolerance_m, lim);
  const Vec2 to_wp = next_waypoint(P.waypoint_radius_m, in, mem) - in.self.p_m;
  const double d_wp = to_wp.norm();
  const Vec2 v_pref = d_wp > 1e-9 ? Vec2((v_p / d_wp) * to_wp) : Vec2((v_p / d_goal) * to_goal);
  std::vector<OrcaLine> lines;
  const Vec2 v_star = orca_velocity(in.self.p_m, in.self.velocity(), r_self, v_pref, agents, discs,
                                    A, in.dt_s, &lines);
  const double speed = v_star.norm();
  const double dir = speed > 1e-9 ? std::atan2(v_star.y(), v_star.x())
                                  : std::atan2(v_pref.y(), v_pref.x());
  const double err = wrap_angle(dir - in.self.heading_rad);
  w = std::clamp(P.k_omega * err, -lim.omega_max_radps, lim.omega_max_radps);
  v = std::clamp(speed * std::max(0.0, std::cos(err)), lim.v_min_mps, lim.v_max_mps);
  saturate_command(lim, in.self.v_mps, in.dt_s, v, w);
  out.v_cmd_mps = v;
  out.omega_cmd_radps = w;
  out.diag.chosen_direction_rad = wrap_angle(dir);
  out.diag.candidates_evaluated = int(lines.size());
  // Feasible when v* violates no half-plane (else the 3D fallback minimised the violation).
  bool feasible = true;
  for (const OrcaLine& l : lines)
    feasible = feasible && l.direction.x() * (v_star.y() - l.point.y()) -
                                   l.direction.y() * (v_star.x() - l.point.x()) >= -1e-9;
  out.diag.candidates_feasible = feasible ? 1 : 0;
  out.diag.cost = (v_star - v_pref).norm();
  mem.prev_direction_rad = out.diag.chosen_direction_rad;
  mem.prev_heading_rad = in.self.heading_rad;
  return out;
}

}  // namespace uvswarm
