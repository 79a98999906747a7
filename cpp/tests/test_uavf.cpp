/// @file test_uavf.cpp
/// @brief UAVF specifics: fence threat states select the neighbours, the histogram uses
/// PREDICTED positions, Emergency triggers replanning, the chosen primitive is collision-free by
/// an independent dense check, position uncertainty inflates neighbours, the fallback brakes,
/// and static obstacles are avoided in closed loop.
#include <cmath>
#include <vector>

#include "check_test.hpp"
#include "uvswarm/candidates.hpp"
#include "uvswarm/uavf.hpp"

using namespace uvswarm;

namespace {

NeighbourTrack track(Vec2 p, Vec2 v, ThreatState th, double t0 = 0.0) {
  NeighbourTrack nb;
  nb.p_m = p;
  nb.v_mps = v;
  nb.radius_m = 0.5;
  nb.threat = th;
  nb.prediction = extrapolate_constant_acceleration(p, v, {0, 0}, t0, 3.0, 0.1);
  return nb;
}

PlanInput base_input(const std::vector<NeighbourTrack>* nbs) {
  PlanInput in;
  in.self.p_m = {0, 0};
  in.self.heading_rad = 0.0;
  in.self.v_mps = 8.0;
  in.goal_m = {100, 0};
  in.neighbours = nbs;
  return in;
}

double hist_sum(const PlanOutput& o) {
  double s = 0;
  for (double h : o.diag.histogram) s += h;
  return s;
}

/// Independent dense check: min distance between the chosen primitive (arc_step, turn for
/// tau then straight) and a constant-velocity neighbour over the horizon.
double min_gap(const PlanInput& in, const PlanOutput& o, const NeighbourTrack& nb) {
  const UavfParams P;
  DroneState s = in.self;
  double gap = HUGE_VAL;
  const int sub = 20;
  const double dt = P.cand.rollout_dt_s / sub;
  for (int k = 0; k <= P.cand.n_steps() * sub; ++k) {
    const double t = k * dt;
    gap = std::min(gap, (s.p_m - (nb.p_m + t * nb.v_mps)).norm());
    s = arc_step(s, o.v_cmd_mps, t < P.cand.direction_time_s - 1e-9 ? o.omega_cmd_radps : 0.0, dt);
  }
  return gap;
}

void test_threat_filter_and_prediction() {
  UavfPlanner pl;
  // Neighbour now 25 m away (beyond rho_n = 20 m), predicted to cross 15 m ahead at t = 2 s.
  std::vector<NeighbourTrack> nbs = {track({15, -20}, {0, 10}, ThreatState::Safe)};
  PlanInput in = base_input(&nbs);
  PlannerMemory mem;
  EXPECT_NEAR(hist_sum(pl.plan(in, mem)), 0.0, 0.0);  // Safe: not in the histogram
  nbs[0].threat = ThreatState::PotentialDanger;
  PlannerMemory mem2;
  const PlanOutput o = pl.plan(in, mem2);
  EXPECT_TRUE(hist_sum(o) > 0.0);  // only its predicted positions are within rho_n
  EXPECT_TRUE(o.diag.histogram[0] > 0.0);  // ... straight ahead, where it will cross
  EXPECT_TRUE(!o.diag.replanned);
  // Same neighbour with no motion: nothing within rho_n, histogram empty.
  std::vector<NeighbourTrack> still = {track({15, -20}, {0, 0}, ThreatState::PotentialDanger)};
  PlanInput in2 = base_input(&still);
  PlannerMemory mem3;
  EXPECT_NEAR(hist_sum(pl.plan(in2, mem3)), 0.0, 0.0);
  // Emergency: immediate replanning flagged and hysteresis memory dropped.
  nbs[0].threat = ThreatState::Emergency;
  PlannerMemory mem4;
  mem4.prev_binary.assign(72, 1);
  const PlanOutput e = pl.plan(in, mem4);
  EXPECT_TRUE(e.diag.replanned);
  int blocked = 0;
  for (auto b : mem4.prev_binary) blocked += b;
  EXPECT_TRUE(blocked < 72);
}

void test_chosen_is_collision_free(int backend) {
  UavfPlanner pl;
  pl.set_param("sweep_backend", backend);  // 0 analytic, 1 FCL
  pl.set_param("noncoop_range_m", 1e4);  // UV-only tracks at any range: hard horizon check
  pl.set_param("noncoop_defer_s", 0.0);  // always hard: no deferral while an escape is open (§5.22)
  for (double vy : {6.0, 8.0, 10.0}) {
    // Crossing neighbour on a collision course with straight flight (meets at (24, 0) at 3 s).
    std::vector<NeighbourTrack> nbs = {track({24, -3 * vy}, {0, vy}, ThreatState::PotentialDanger)};
    PlanInput in = base_input(&nbs);
    in.goal_m = {24 + 60, 0};
    PlannerMemory mem;
    const PlanOutput o = pl.plan(in, mem);
    EXPECT_TRUE(o.status == PlanStatus::Ok);
    EXPECT_TRUE(o.diag.candidates_evaluated >= 1 && o.diag.candidates_feasible == 1);
    EXPECT_TRUE(min_gap(in, o, nbs[0]) > 1.0 + 0.5 - 1e-6);  // ra + rb = (0.5+0.5 margin) + 0.5
    EXPECT_TRUE(o.diag.cost_terms.size() == 4);
    for (double s : o.diag.cost_terms) EXPECT_TRUE(s >= 0.0 && s <= 1.0);
  }
}

void test_uncertainty_inflation() {
  // Head-on neighbour offset 2.2 m laterally: straight flight passes at 2.2 m > 1.5 m.
  std::vector<NeighbourTrack> nbs = {track({40, 2.2}, {-8, 0}, ThreatState::PotentialDanger)};
  PlanInput in = base_input(&nbs);
  UavfPlanner pl;
  pl.set_param("rho_n_m", 5.0);  // keep the histogram out of it: only the sweep decides
  pl.set_param("noncoop_range_m", 1e4);  // the neighbour (40 m, UV only) is hard-checked
  pl.set_param("deviation_growth_mps", 0.0);  // isolate the covariance inflation
  // the prediction's covariance, not the estimate's error (the track has none), no deferral
  pl.set_param("noncoop_estimate_sigma", 0.0);
  pl.set_param("noncoop_defer_s", 0.0);
  PlannerMemory m1;
  const PlanOutput o1 = pl.plan(in, m1);
  EXPECT_TRUE(o1.omega_cmd_radps == 0.0);
  // 1-sigma 0.6 m, k = 2: the neighbour is inflated by 1.2 m -> straight now collides.
  nbs[0].prediction.cov_m2.assign(nbs[0].prediction.size(), 0.36 * Mat2::Identity());
  PlannerMemory m2;
  const PlanOutput o2 = pl.plan(in, m2);
  EXPECT_TRUE(o2.omega_cmd_radps != 0.0 || o2.v_cmd_mps != o1.v_cmd_mps);
  EXPECT_TRUE(o2.diag.candidates_evaluated > 1);
  pl.set_param("sigma_scale", 0.0);
  PlannerMemory m3;
  EXPECT_TRUE(pl.plan(in, m3).omega_cmd_radps == 0.0);
}

void test_fallback() {
  // Ring of 12 neighbours 3 m away, all converging at 6 m/s: no primitive escapes.
  std::vector<NeighbourTrack> nbs;
  for (int i = 0; i < 12; ++i) {
    const double a = kTwoPi * i / 12;
    const Vec2 dir(std::cos(a), std::sin(a));
    nbs.push_back(track(3.0 * dir, -6.0 * dir, ThreatState::Emergency));
  }
  PlanInput in = base_input(&nbs);
  UavfPlanner pl;
  PlannerMemory mem;
  const PlanOutput o = pl.plan(in, mem);
  EXPECT_TRUE(o.status == PlanStatus::EmergencyStop || o.status == PlanStatus::NoFeasibleCandidate);
  EXPECT_TRUE(o.v_cmd_mps <= 8.0 + 1e-12);  // never faster (docs §5.7 fallback)
  EXPECT_TRUE(o.diag.candidates_feasible == 0);
  EXPECT_TRUE(o.diag.replanned);
}

void test_obstacle_closed_loop() {
  UavfPlanner pl;
  Obstacles obs;
  obs.circles = {{{20, 0}, 3.0}};
  obs.polygons = {{{{35, 4}, {40, 4}, {40, 12}, {35, 12}}}};
  DroneState s;
  s.p_m = {0, 0};
  s.heading_rad = 0.0;
  PlannerMemory mem;
  double min_clear = HUGE_VAL;
  bool arrived = false;
  for (int i = 0; i < 400 && !arrived; ++i) {
    PlanInput in;
    in.t_s = 0.1 * i;
    in.self = s;
    in.goal_m = {50, 2};
    in.obstacles = &obs;
    const PlanOutput o = pl.plan(in, mem);
    arrived = o.status == PlanStatus::GoalReached && s.v_mps == 0.0;
    s = arc_step(s, o.v_cmd_mps, o.omega_cmd_radps, 0.1);
    s.v_mps = o.v_cmd_mps;
    min_clear = std::min(min_clear, obs.signed_distance(s.p_m));
  }
  EXPECT_TRUE(arrived);
  EXPECT_TRUE(min_clear > 0.5);  // the body never touches an obstacle
}

}  // namespace

int main() {
  test_threat_filter_and_prediction();
  test_chosen_is_collision_free(0);
  test_chosen_is_collision_free(1);
  test_uncertainty_inflation();
  test_fallback();
  test_obstacle_closed_loop();
  UavfParams bad;
  bad.mu.mu1 = 3.9;
  EXPECT_THROWS(UavfPlanner{bad}, std::invalid_argument);
  return uvswarm_test::report("test_uavf");
}
