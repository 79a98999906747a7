/// @file vfh_star.cpp
/// @brief Baseline VFH* (Ulrich & Borenstein 2000): VFH+ with A* look-ahead verification,
/// steered by the OMPL global path.
#include "uvswarm/vfh_star.hpp"

#include <algorithm>
#include <cmath>
#include <queue>

#include "uvswarm/check.hpp"
#include "uvswarm/global_path.hpp"

namespace uvswarm {
namespace {

using SSpec = ParamSpec<VfhStarParams>;

#define STAR_PARAM(FIELD, LO, HI, INT, DOC)                                            \
  SSpec {                                                                              \
    #FIELD, LO, HI, INT, DOC, [](const VfhStarParams& p) { return double(p.FIELD); },  \
        [](VfhStarParams& p, double v) { p.FIELD = decltype(p.FIELD)(v); }             \
  }

const std::vector<SSpec>& vfh_star_specs() {
  static const std::vector<SSpec> s = [] {
    std::vector<SSpec> v;
    for (const auto& b : vfh_plus_param_specs()) {
      auto get = b.get;
      auto set = b.set;
      v.push_back({b.name, b.min, b.max, b.integer, b.doc,
                   [get](const VfhStarParams& p) { return get(p.base); },
                   [set](VfhStarParams& p, double x) { set(p.base, x); }});
    }
    v.push_back(STAR_PARAM(n_g, 1, 12, true, "goal depth n_g (look-ahead steps)"));
    v.push_back(STAR_PARAM(d_s_m, 1e-3, 1e3, false, "projection step d_s [m]"));
    v.push_back(STAR_PARAM(lambda, 1e-6, 1, false, "discount factor lambda"));
    v.push_back(STAR_PARAM(max_nodes, 1, 1e6, true, "A* expansion budget"));
    v.push_back(STAR_PARAM(waypoint_radius_m, 1e-3, 1e3, false, "waypoint passed within [m]"));
    v.push_back(STAR_PARAM(gp_solve_time_s, 1e-3, 60, false, "OMPL safety time cap [s]"));
    v.push_back(STAR_PARAM(gp_max_samples, 10, 1e7, true, "PRM* roadmap milestones"));
    v.push_back(STAR_PARAM(gp_resolution_m, 1e-3, 100, false, "OMPL motion resolution [m]"));
    return v;
  }();
  return s;
}
#undef STAR_PARAM

struct Node {
  Vec2 p;
  double theta;
  int c;       ///< sector flown to reach this node (-1: root)
  int depth;
  int first;   ///< primary candidate of the branch
  double off;  ///< its offset from the heading (ties: keep right, smaller first)
  double g;
  double f;
};

/// VFH+ candidate directions at a (projected) pose.
void candidates_at(const VfhPlusParams& P, const std::vector<WorldDisc>& discs, const Vec2& p,
                   double theta, double r_turn, const std::vector<std::uint8_t>& prev, int k_t,
                   std::vector<double>& H, std::vector<std::uint8_t>& binary,
                   std::vector<int>& out) {
  std::vector<PolarDisc> mask;
  std::vector<std::uint8_t> masked;
  std::vector<Valley> valleys;
  vfh_primary_histogram(P, p, discs, H, mask);
  binary_histogram(H, P.tau_low, P.tau_high, prev, binary);
  masked_histogram(binary, mask, theta, r_turn, r_turn, masked);
  find_valleys(masked, valleys);
  candidate_directions(valleys, k_t, P.s_max, P.n_sectors, out);
}

int target_sector(const Vec2& from, const Vec2& target, int n) {
  const Vec2 d = target - from;
  return sector_of(std::atan2(d.y(), d.x()), n);
}

/// A* over projected positions (VFH* 2000): nodes, the goal node (depth n_g, or the best open
/// node when the budget is spent, or the deepest cheapest when every branch dead-ended) and
/// the number of expansions.
struct Lookahead {
  std::vector<Node> nodes;
  int goal_node = -1;
  int expanded = 0;
};

Lookahead lookahead(const VfhStarParams& P, const std::vector<WorldDisc>& discs,
                    const DroneState& self, double r_turn, const Vec2& target,
                    const std::vector<std::uint8_t>& root_binary, std::vector<int> cands,
                    int k_prev) {
  const VfhPlusParams& B = P.base;
  const int n = B.n_sectors;
  std::vector<double> H;
  std::vector<std::uint8_t> binary;
  Lookahead la;
  std::vector<Node>& nodes = la.nodes;
  int& goal_node = la.goal_node;
  int& expanded = la.expanded;
  nodes.reserve(std::size_t(P.max_nodes) * 4 + 16);
  auto cmp = [&](int a, int b) {
    const Node& x = nodes[std::size_t(a)];
    const Node& y = nodes[std::size_t(b)];
    if (std::abs(x.f - y.f) > 1e-9) return x.f > y.f;
    if (x.off != y.off) return x.off > y.off;
    return a > b;
  };
  std::priority_queue<int, std::vector<int>, decltype(cmp)> open(cmp);
  nodes.push_back({self.p_m, self.heading_rad, -1, 0, -1, 0.0, 0.0, 0.0});
  open.push(0);
  while (!open.empty()) {
    const int ni = open.top();
    open.pop();
    const Node nd = nodes[std::size_t(ni)];
    if (nd.depth == P.n_g) {
      goal_node = ni;
      break;
    }
    if (expanded >= P.max_nodes) {
      goal_node = ni;  // budget spent: best open node
      break;
    }
    ++expanded;
    const int k_t = target_sector(nd.p, target, n);
    if (ni != 0)
      candidates_at(B, discs, nd.p, nd.theta, r_turn, root_binary, k_t, H, binary, cands);
    const double lam = std::pow(P.lambda, nd.depth);
    const int k_h = sector_of(nd.theta, n);
    const int k_last = nd.c < 0 ? k_prev : nd.c;
    for (int c : cands) {
      Node ch;
      vfh_star_project(nd.p, nd.theta, sector_angle(c, n), r_turn, P.d_s_m, ch.p, ch.theta);
      ch.c = c;
      ch.depth = nd.depth + 1;
      ch.first = nd.depth == 0 ? c : nd.first;
      ch.off = nd.depth == 0 ? wrap_angle(sector_angle(c, n) - self.heading_rad) : nd.off;
      ch.g = nd.g + lam * (B.mu1 * sector_distance(c, k_t, n) + B.mu2 * sector_distance(c, k_h, n) +
                           B.mu3 * sector_distance(c, k_last, n));
      double h = 0.0;
      if (ch.depth < P.n_g) {
        const int kt_c = target_sector(ch.p, target, n);
        h = lam * P.lambda *
            (B.mu2 * sector_distance(kt_c, sector_of(ch.theta, n), n) +
             B.mu3 * sector_distance(kt_c, c, n));
      }
      ch.f = ch.g + h;
      nodes.push_back(ch);
      open.push(int(nodes.size()) - 1);
    }
  }
  if (goal_node <= 0) {  // every branch dead-ended: the deepest, cheapest node
    goal_node = 0;
    for (std::size_t i = 1; i < nodes.size(); ++i) {
      const Node& a = nodes[i];
      const Node& b = nodes[std::size_t(goal_node)];
      if (goal_node == 0 || a.depth > b.depth || (a.depth == b.depth && a.f < b.f))
        goal_node = int(i);
    }
  }
  return la;
}

/// The next waypoint of the global path (passed within waypoint_radius); without a (matching)
/// setup the path is the straight segment to the goal.
Vec2 current_target(double waypoint_radius_m, const PlanInput& in, PlannerMemory& mem) {
  if (mem.global_path_m.size() < 2 || (mem.global_path_m.back() - in.goal_m).norm() > 1e-9) {
    mem.global_path_m = {in.self.p_m, in.goal_m};
    mem.next_waypoint = 1;
  }
  while (mem.next_waypoint + 1 < mem.global_path_m.size() &&
         (mem.global_path_m[mem.next_waypoint] - in.self.p_m).norm() <= waypoint_radius_m)
    ++mem.next_waypoint;
  return mem.global_path_m[std::min(mem.next_waypoint, mem.global_path_m.size() - 1)];
}

}  // namespace

void VfhStarParams::validate() const {
  base.validate();
  UVSWARM_CHECK(n_g >= 1 && n_g <= 12, "n_g = " << n_g << " (allowed: [1, 12])");
  check_range("d_s_m", d_s_m, 0.0, 1e3, true, false);
  check_range("lambda", lambda, 0.0, 1.0, true, false);
  UVSWARM_CHECK(max_nodes >= 1 && max_nodes <= 1000000,
                "max_nodes = " << max_nodes << " (allowed: [1, 1e6])");
  check_range("waypoint_radius_m", waypoint_radius_m, 0.0, 1e3, true, false);
  check_range("gp_solve_time_s", gp_solve_time_s, 0.0, 60.0, true, false);
  check_range("gp_resolution_m", gp_resolution_m, 0.0, 100.0, true, false);
  UVSWARM_CHECK(gp_max_samples >= 10 && gp_max_samples <= 10000000,
                "gp_max_samples = " << gp_max_samples << " (allowed: [10, 1e7])");
}

VfhStarPlanner::VfhStarPlanner(const VfhStarParams& p) : p_(p) { p_.validate(); }

std::vector<ParamInfo> VfhStarPlanner::params() const { return describe_params(p_, vfh_star_specs()); }

void VfhStarPlanner::set_param(const std::string& name, double value) {
  assign_param(p_, vfh_star_specs(), this->name(), name, value);
}

void VfhStarPlanner::setup(const SetupInput& in, PlannerMemory& mem) const {
  Planner::setup(in, mem);
  if (in.obstacles && !in.obstacles->empty()) {
    GlobalPathParams gp;
    gp.clearance_m = in.radius_m + p_.base.safety_margin_m;
    gp.solve_time_s = p_.gp_solve_time_s;
    gp.resolution_m = p_.gp_resolution_m;
    gp.max_samples = p_.gp_max_samples;
    mem.global_path_m = plan_global_path(in.start_m, in.goal_m, *in.obstacles, in.bounds_min_m,
                                         in.bounds_max_m, gp, in.seed);
  }
  mem.next_waypoint = mem.global_path_m.size() > 1 ? 1 : 0;
}

void vfh_star_project(const Vec2& p_m, double theta_rad, double dir_rad, double r_m, double d_s_m,
                      Vec2& p_out, double& theta_out) {
  const double dth = wrap_angle(dir_rad - theta_rad);
  const double t = std::abs(dth), sgn = dth < 0 ? -1.0 : 1.0;
  double lx, ly;  // in the frame of the current pose
  if (r_m > 0.0 && d_s_m <= t * r_m) {  // the turn is not finished within d_s
    const double t2 = d_s_m / r_m;
    lx = r_m * std::sin(t2);
    ly = sgn * r_m * (1.0 - std::cos(t2));
    theta_out = wrap_angle(theta_rad + sgn * t2);
  } else {
    const double rest = d_s_m - t * r_m;
    lx = r_m * std::sin(t) + rest * std::cos(t);
    ly = sgn * (r_m * (1.0 - std::cos(t)) + rest * std::sin(t));
    theta_out = wrap_angle(dir_rad);
  }
  const double c = std::cos(theta_rad), s = std::sin(theta_rad);
  p_out = p_m + Vec2(c * lx - s * ly, s * lx + c * ly);
}

PlanOutput VfhStarPlanner::plan(const PlanInput& in, PlannerMemory& mem) const {
  validate_plan_input(in);
  VfhStarParams E = p_;  // the window sized from the limits (vfh_window), same for every node
  E.base = vfh_window(p_.base, in.limits);
  const VfhPlusParams& B = E.base;
  PlanOutput out;
  init_memory_if_needed(in, mem);
  const Vec2 target = current_target(p_.waypoint_radius_m, in, mem);
  const double d_goal = (in.goal_m - in.self.p_m).norm();
  const int n = B.n_sectors;
  const double r_turn = std::max(0.0, in.self.v_mps) / in.limits.omega_max_radps;
  std::vector<WorldDisc> discs;
  baseline_discs(in, in.self.p_m, B.safety_margin_m, B.window_radius_m + p_.n_g * p_.d_s_m,
                 B.obstacle_sample_m, discs);
  std::vector<double> H;
  std::vector<std::uint8_t> root_binary, binary;
  std::vector<int> cands;
  const int k_t0 = target_sector(in.self.p_m, target, n);
  candidates_at(B, discs, in.self.p_m, in.self.heading_rad, r_turn, mem.prev_binary, k_t0,
                out.diag.histogram, root_binary, cands);
  {  // diagnostics: the root's masked histogram
    std::vector<PolarDisc> mask;
    vfh_primary_histogram(B, in.self.p_m, discs, H, mask);
    masked_histogram(root_binary, mask, in.self.heading_rad, r_turn, r_turn, out.diag.blocked);
  }
  mem.prev_binary = root_binary;
  if (d_goal <= B.goal_tolerance_m || cands.empty()) {
    stop_command(in, d_goal <= B.goal_tolerance_m ? PlanStatus::GoalReached
                                                  : PlanStatus::NoFeasibleCandidate, out);
    out.diag.chosen_direction_rad = in.self.heading_rad;
    return out;
  }
  const Lookahead la = lookahead(E, discs, in.self, r_turn, target, root_binary, cands,
                                 sector_of(mem.prev_direction_rad, n));
  const int expanded = la.expanded;
  const std::vector<Node>& nodes = la.nodes;
  const int goal_node = la.goal_node;
  out.diag.lookahead_nodes = expanded;
  out.diag.candidates_evaluated = int(nodes.size()) - 1;
  out.diag.candidates_feasible = goal_node > 0 ? 1 : 0;
  const int c0 = nodes[std::size_t(goal_node)].first;
  out.diag.cost = nodes[std::size_t(goal_node)].g;
  vfh_steer(B, c0, d_goal, in, out, mem);
  return out;
}

}  // namespace uvswarm
