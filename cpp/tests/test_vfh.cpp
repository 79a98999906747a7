/// @file test_vfh.cpp
/// @brief Baselines: VFH+ on current positions (magnitude a - b·d², the choice minimises
/// g(c) over the VFH+ candidates, keep-right ties, speed control), VFH* projection geometry
/// against a dense integration, VFH* with n_g = 1 equals VFH+, the look-ahead follows the
/// global path's waypoints, and both baselines avoid a static obstacle in closed loop.
#include <cmath>
#include <iostream>
#include <vector>

#include "check_test.hpp"
#include "uvswarm/global_path.hpp"
#include "uvswarm/vfh_star.hpp"

using namespace uvswarm;

namespace {

NeighbourTrack track(Vec2 p, Vec2 v) {
  NeighbourTrack nb;
  nb.p_m = p;
  nb.v_mps = v;
  nb.radius_m = 0.5;
  nb.threat = ThreatState::PotentialDanger;
  nb.prediction = extrapolate_constant_acceleration(p, v, {0, 0}, 0.0, 3.0, 0.1);
  return nb;
}

PlanInput input(const std::vector<NeighbourTrack>* nbs) {
  PlanInput in;
  in.self.heading_rad = 0.0;
  in.self.v_mps = 6.0;
  in.goal_m = {100, 0};
  in.neighbours = nbs;
  return in;
}

void test_vfh_plus_histogram_and_choice() {
  VfhPlusPlanner pl;
  // The window sized from the limits (vfh_window, window_time_s = 3 s): d_max = 3·10 + 10²/12.
  const VfhPlusParams P = vfh_window(pl.parameters(), KinematicLimits{});
  EXPECT_NEAR(P.window_radius_m, 30.0 + 100.0 / 12.0, 1e-12);
  EXPECT_NEAR(P.a(), pl.parameters().a(), 1e-12);  // certainty shape a kept, b scaled
  EXPECT_NEAR(P.a() - P.b * P.window_radius_m * P.window_radius_m, 1.0, 1e-12);
  {
    VfhPlusParams fixed = pl.parameters();
    fixed.window_time_s = 0.0;  // the fixed window, as configured
    const VfhPlusParams same = vfh_window(fixed, KinematicLimits{});
    EXPECT_TRUE(same.window_radius_m == fixed.window_radius_m && same.b == fixed.b);
  }
  std::vector<NeighbourTrack> nbs = {track({10, 0}, {-5, 0})};
  PlanInput in = input(&nbs);
  PlannerMemory mem;
  const PlanOutput o = pl.plan(in, mem);
  // Magnitude at surface distance d = 10 - 0.5: a - b d².
  const double d = 9.5, m = P.a() - P.b * d * d;
  EXPECT_NEAR(o.diag.histogram[0], m, 1e-12);
  // Enlargement arcsin(1.5 / 10) = 8.6 deg: sectors -1, 0, 1 (5 deg each) carry m.
  EXPECT_NEAR(o.diag.histogram[1], m, 1e-12);
  EXPECT_NEAR(o.diag.histogram[71], m, 1e-12);
  EXPECT_NEAR(o.diag.histogram[2], 0.0, 0.0);
  EXPECT_TRUE(o.diag.blocked[0] == 1);
  // Chosen = argmin of g over the VFH+ candidates, ties to the right (negative offset).
  std::vector<Valley> v;
  std::vector<int> c;
  find_valleys(o.diag.blocked, v);
  candidate_directions(v, 0, P.s_max, P.n_sectors, c);
  double best = HUGE_VAL;
  for (int k : c)
    best = std::min(best, P.mu1 * sector_distance(k, 0, 72) + P.mu2 * sector_distance(k, 0, 72) +
                              P.mu3 * sector_distance(k, 0, 72));
  EXPECT_NEAR(o.diag.cost, best, 1e-12);
  // wide valley 2..70: candidates k_r + s_max/2 = 10 and k_l - s_max/2 = 62; tie -> right (62)
  EXPECT_NEAR(o.diag.chosen_direction_rad, wrap_angle(sector_angle(70 - P.s_max / 2, 72)), 1e-12);
  EXPECT_TRUE(o.omega_cmd_radps < 0.0);
  // Current positions only: a neighbour outside the window that will cross ahead is ignored.
  std::vector<NeighbourTrack> far = {track({15, -40}, {0, 10})};  // 42.7 m > d_max
  PlanInput in2 = input(&far);
  PlannerMemory mem2;
  const PlanOutput o2 = pl.plan(in2, mem2);
  double s = 0;
  for (double h : o2.diag.histogram) s += h;
  EXPECT_NEAR(s, 0.0, 0.0);
  // Speed control: an obstacle in the heading's sector lowers the commanded speed.
  PlannerMemory mem3, mem4;
  in.self.v_mps = 6.0;
  std::vector<NeighbourTrack> none;
  PlanInput in3 = input(&none);
  const double v_free = pl.plan(in3, mem3).v_cmd_mps;
  std::vector<NeighbourTrack> side = {track({2, 6}, {0, 0})};  // not blocking, but near
  VfhPlusPlanner pl2;
  pl2.set_param("h_m", 1.0);
  std::vector<NeighbourTrack> ahead = {track({18, 0}, {0, 0})};
  PlanInput in4 = input(&ahead);
  EXPECT_TRUE(pl2.plan(in4, mem4).v_cmd_mps < v_free);
  EXPECT_THROWS(([] { VfhPlusParams p; p.mu1 = 4; p.validate(); })(), std::invalid_argument);
  EXPECT_TRUE(vfh_select(P, {}, 0, 0.0, 0, nullptr) == -1);
  EXPECT_TRUE(vfh_select(P, {2, 70}, 0, 0.0, 0, nullptr) == 70);  // tie: the right one
}

void test_projection() {
  // Dense integration: turn at radius r towards dir, then straight, total length d_s.
  for (double dir : {-2.5, -0.7, 0.0, 0.3, 1.9, 3.0}) {
    for (double r : {0.0, 1.5, 4.0}) {
      const Vec2 p0(3, -2);
      const double th0 = 0.4, ds = 5.0;
      Vec2 pe;
      double the;
      vfh_star_project(p0, th0, dir, r, ds, pe, the);
      Vec2 p = p0;
      double th = th0;
      const int N = 200000;
      const double h = ds / N;
      const double turn = wrap_angle(dir - th0);
      double turned = 0.0;
      for (int i = 0; i < N; ++i) {
        double step_turn = 0.0;
        if (r > 0.0 && std::abs(turned) < std::abs(turn)) step_turn = (turn > 0 ? 1 : -1) * h / r;
        if (r == 0.0) th = dir;
        p += h * Vec2(std::cos(th + step_turn / 2), std::sin(th + step_turn / 2));
        th += step_turn;
        turned += step_turn;
      }
      EXPECT_NEAR(pe.x(), p.x(), 2e-3);
      EXPECT_NEAR(pe.y(), p.y(), 2e-3);
      EXPECT_NEAR(wrap_angle(the - th), 0.0, 2e-3);
    }
  }
}

void test_star_depth_one_equals_plus() {
  VfhStarPlanner star;
  star.set_param("n_g", 1);
  VfhPlusPlanner plus;
  for (double y : {-1.0, 0.0, 0.7, 3.0}) {
    std::vector<NeighbourTrack> nbs = {track({10, y}, {-3, 0}), track({14, y + 4}, {0, -2})};
    PlanInput in = input(&nbs);
    PlannerMemory m1, m2;
    const PlanOutput a = star.plan(in, m1), b = plus.plan(in, m2);
    EXPECT_NEAR(a.diag.chosen_direction_rad, b.diag.chosen_direction_rad, 1e-12);
    EXPECT_NEAR(a.v_cmd_mps, b.v_cmd_mps, 1e-12);
    EXPECT_NEAR(a.omega_cmd_radps, b.omega_cmd_radps, 1e-12);
    EXPECT_TRUE(a.diag.lookahead_nodes == 1);
  }
  VfhStarPlanner deep;
  std::vector<NeighbourTrack> nbs = {track({10, 0}, {-3, 0})};
  PlanInput in = input(&nbs);
  PlannerMemory m;
  const PlanOutput o = deep.plan(in, m);
  EXPECT_TRUE(o.diag.lookahead_nodes >= deep.parameters().n_g);
}

void test_waypoints() {
  VfhStarPlanner star;
  PlanInput in = input(nullptr);
  in.self.p_m = {0, 0};
  in.goal_m = {40, 0};
  PlannerMemory mem;
  mem.initialised = true;
  mem.global_path_m = {{0, 0}, {20, 20}, {40, 0}};
  mem.next_waypoint = 1;
  const PlanOutput o = star.plan(in, mem);
  EXPECT_NEAR(o.diag.chosen_direction_rad, kPi / 4, sector_width(72) / 2 + 1e-12);
  EXPECT_TRUE(mem.next_waypoint == 1);
  in.self.p_m = {19, 19};  // within waypoint_radius of the waypoint: advance to the goal
  star.plan(in, mem);
  EXPECT_TRUE(mem.next_waypoint == 2);
}

template <class P>
void closed_loop_obstacle(const P& pl) {
  Obstacles obs;
  obs.circles = {{{20, 0.5}, 3.0}};
  DroneState s;
  s.heading_rad = 0.0;
  PlannerMemory mem;
  SetupInput si;
  si.start_m = s.p_m;
  si.goal_m = {45, 0};
  si.obstacles = &obs;
  si.bounds_min_m = {-10, -30};
  si.bounds_max_m = {60, 30};
  pl.setup(si, mem);
  double min_clear = HUGE_VAL;
  bool arrived = false;
  for (int i = 0; i < 400 && !arrived; ++i) {
    PlanInput in;
    in.t_s = 0.1 * i;
    in.self = s;
    in.goal_m = si.goal_m;
    in.obstacles = &obs;
    const PlanOutput o = pl.plan(in, mem);
    arrived = o.status == PlanStatus::GoalReached && s.v_mps == 0.0;
    s = arc_step(s, o.v_cmd_mps, o.omega_cmd_radps, 0.1);
    s.v_mps = o.v_cmd_mps;
    min_clear = std::min(min_clear, obs.signed_distance(s.p_m));
  }
  std::cout << "  " << pl.name() << " obstacle: min clearance " << min_clear << " m\n";
  EXPECT_TRUE(arrived);
  EXPECT_TRUE(min_clear > 0.5);
}

/// setup() plans the OMPL global path around a blocking obstacle; plan() follows its waypoints.
void test_setup_global_path() {
  VfhStarPlanner star;
  Obstacles obs;
  obs.circles = {{{20, 0}, 5.0}};
  SetupInput si;
  si.start_m = {0, 0};
  si.goal_m = {40, 0};
  si.obstacles = &obs;
  si.bounds_min_m = {-10, -30};
  si.bounds_max_m = {50, 30};
  si.seed = 3;
  PlannerMemory mem;
  star.setup(si, mem);
  EXPECT_TRUE(mem.global_path_m.size() >= 3);  // the straight segment is blocked
  EXPECT_TRUE(path_is_clear(mem.global_path_m, obs, 0.5 + star.parameters().base.safety_margin_m));
  EXPECT_TRUE(mem.next_waypoint == 1);
  PlannerMemory mem2;
  star.setup(si, mem2);
  EXPECT_TRUE(mem2.global_path_m == mem.global_path_m);  // same seed, same path
  // Without obstacles: the straight segment, no OMPL call.
  SetupInput free_si = si;
  free_si.obstacles = nullptr;
  PlannerMemory m3;
  star.setup(free_si, m3);
  EXPECT_TRUE(m3.global_path_m.size() == 2);
  // Start inside an obstacle: a clear domain_error from the global planner.
  SetupInput bad = si;
  bad.start_m = {20, 0};
  PlannerMemory m4;
  EXPECT_THROWS(star.setup(bad, m4), std::domain_error);
}

}  // namespace

int main() {
  test_vfh_plus_histogram_and_choice();
  test_projection();
  test_star_depth_one_equals_plus();
  test_waypoints();
  test_setup_global_path();
  closed_loop_obstacle(VfhPlusPlanner{});
  closed_loop_obstacle(VfhStarPlanner{});
  return uvswarm_test::report("test_vfh");
}
