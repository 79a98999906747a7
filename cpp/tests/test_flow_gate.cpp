/// @file test_flow_gate.cpp
/// @brief Roundabout gate of the flow rule (flow_gate.hpp, flow_rule.hpp, docs §5.23): the
/// densest window against a brute-force scan, the gate factor and the roundabout rotation
/// against closed forms, the memory's join / leave / hold, and that unauthenticated or stale
/// tracks never open the gate.
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "check_test.hpp"
#include "uvswarm/flow_rule.hpp"

using namespace uvswarm;

namespace {

void test_densest_window_against_brute_force() {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> L(0.0, 80.0), f(0.0, 1.0);
  std::uniform_int_distribution<int> n(0, 12);
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<FlowConflict> cs(std::size_t(n(rng)));
    for (FlowConflict& c : cs) c = {L(rng), trial % 2 ? 1.0 : f(rng)};
    const std::vector<FlowConflict> orig = cs;
    const double W = 4.0 + 0.01 * trial;
    const FlowWindow w = densest_window(cs, W);
    double best = 0.0;  // brute force: every window starting at a conflict
    for (const FlowConflict& a : orig) {
      double S = 0.0;
      for (const FlowConflict& b : orig)
        if (b.L_m >= a.L_m && b.L_m <= a.L_m + W) S += b.fade;
      best = std::max(best, S);
    }
    EXPECT_NEAR(w.S, best, 1e-9);
    if (orig.empty()) EXPECT_TRUE(w.n == 0 && w.S == 0.0);
    int inside = 0;  // the reported window holds the reported count and sum
    double S = 0.0;
    for (const FlowConflict& b : orig)
      if (b.L_m >= w.L_lo_m && b.L_m <= w.L_hi_m) {
        ++inside;
        S += b.fade;
      }
    EXPECT_TRUE(inside == w.n);
    EXPECT_NEAR(S, w.S, 1e-9);
  }
}

void test_gate_factor() {
  EXPECT_NEAR(flow_gate_factor(4.0, 6.0), 0.0, 0.0);   // below n_min − 1
  EXPECT_NEAR(flow_gate_factor(5.5, 6.0), 0.5, 1e-15); // linear between
  EXPECT_NEAR(flow_gate_factor(6.0, 6.0), 1.0, 0.0);   // open from n_min
  EXPECT_NEAR(flow_gate_factor(30.0, 6.0), 1.0, 0.0);
}

void test_roundabout_rotation_closed_forms() {
  const Vec2 p(0.0, 0.0), goal(80.0, 0.0);
  // centre on the goal line 40 m ahead, rho 10: the right tangent, asin(10/40)
  EXPECT_NEAR(roundabout_rotation(p, goal, Vec2(40.0, 0.0), 10.0, kPi), std::asin(0.25), 1e-12);
  // centre 5 m to the left of the line: bearing(C) − asin(rho/D) below the goal bearing
  const Vec2 cl(40.0, 5.0);
  EXPECT_NEAR(roundabout_rotation(p, goal, cl, 10.0, kPi),
              std::asin(10.0 / cl.norm()) - std::atan2(5.0, 40.0), 1e-12);
  // 5 m to the right: a larger rotation (the centre is always kept on the left)
  const Vec2 cr(40.0, -5.0);
  EXPECT_NEAR(roundabout_rotation(p, goal, cr, 10.0, kPi),
              std::asin(10.0 / cr.norm()) + std::atan2(5.0, 40.0), 1e-12);
  // inside the disc: the tangent, π/2 from the bearing of C; capped by max_rad
  EXPECT_NEAR(roundabout_rotation(p, goal, Vec2(3.0, 0.0), 10.0, kPi), 0.5 * kPi, 1e-12);
  EXPECT_NEAR(roundabout_rotation(p, goal, Vec2(3.0, 0.0), 10.0, 0.6), 0.6, 0.0);
  // leave: the line clear of the disc, the centre behind, beyond the goal, goal in the disc
  EXPECT_TRUE(roundabout_rotation(p, goal, Vec2(40.0, 12.0), 10.0, kPi) < 0.0);
  EXPECT_TRUE(roundabout_rotation(p, goal, Vec2(-5.0, 0.0), 10.0, kPi) < 0.0);
  EXPECT_TRUE(roundabout_rotation(p, goal, Vec2(90.0, 0.0), 10.0, kPi) < 0.0);
  EXPECT_TRUE(roundabout_rotation(p, goal, Vec2(75.0, 0.0), 10.0, kPi) < 0.0);
}

NeighbourTrack coop(int id, Vec2 p, Vec2 v) {
  NeighbourTrack nb;
  nb.id = id;
  nb.p_m = p;
  nb.v_mps = v;
  nb.msg_age_s = 0.1;
  return nb;
}

/// n drones on the circle of radius R around (R, 0) flying at 8 m/s to its centre, seen by
/// the own drone at the origin flying to (2R, 0): every path crosses the goal line at C.
std::vector<NeighbourTrack> swap_ring(int n, double R) {
  std::vector<NeighbourTrack> nbs;
  for (int k = 1; k <= n; ++k) {
    const double a = kPi + 0.15 * (k % 2 ? k : -k);  // around the own start, both sides
    const Vec2 pk = Vec2(R, 0.0) + R * Vec2(std::cos(a), std::sin(a));
    nbs.push_back(coop(k, pk, 8.0 * (Vec2(R, 0.0) - pk).normalized()));
  }
  return nbs;
}

void test_detection_and_memory() {
  FlowParams p;
  p.enabled = 1;
  p.centre_min = 6.0;
  p.max_rad = kPi;
  const std::vector<NeighbourTrack> ring = swap_ring(8, 40.0);
  PlanInput in;
  in.goal_m = Vec2(80.0, 0.0);
  in.neighbours = &ring;
  FlowDecision d = flow_decision(p, in, 8.0, 1.5);
  EXPECT_TRUE(d.n_centre == 8 && d.gate == 1.0);
  EXPECT_NEAR(d.centre_m.x(), 40.0, 1e-9);
  EXPECT_NEAR(d.centre_m.y(), 0.0, 1e-9);
  const double rho = p.radius_m + 8.0 * p.spacing_m / (2.0 * kPi);
  EXPECT_NEAR(d.rho_m, rho, 1e-12);
  RoundaboutMemory m;
  EXPECT_NEAR(flow_rotation(p, in, d, m), std::asin(rho / 40.0), 1e-9);  // joined
  EXPECT_TRUE(m.valid);
  // the memory holds without the detection (the ring gone), until the line clears the disc
  const std::vector<NeighbourTrack> none;
  in.neighbours = &none;
  in.t_s = 1.0;
  const FlowDecision d0 = flow_decision(p, in, 8.0, 1.5);
  EXPECT_TRUE(d0.gate == 0.0);
  EXPECT_NEAR(flow_rotation(p, in, d0, m), std::asin(rho / 40.0), 1e-9);
  in.self.p_m = Vec2(40.0, -rho - 1.0);  // gone round: the goal line clears the disc
  in.t_s = 2.0;
  EXPECT_NEAR(flow_rotation(p, in, d0, m), 0.0, 0.0);
  EXPECT_TRUE(!m.valid);
  // no new roundabout within hold_max_s of leaving, one after it
  in.self.p_m = Vec2(0.0, 0.0);
  in.neighbours = &ring;
  in.t_s = 2.0 + 0.5 * p.hold_max_s;
  EXPECT_NEAR(flow_rotation(p, in, flow_decision(p, in, 8.0, 1.5), m), 0.0, 0.0);
  in.t_s = 2.0 + 1.5 * p.hold_max_s;
  EXPECT_TRUE(flow_rotation(p, in, flow_decision(p, in, 8.0, 1.5), m) > 0.0);
  // the hold limit: a roundabout is left after hold_max_s however it looks
  in.t_s += p.hold_max_s + 0.1;
  in.neighbours = &none;
  EXPECT_NEAR(flow_rotation(p, in, flow_decision(p, in, 8.0, 1.5), m), 0.0, 0.0);
  // fewer conflicts than the gate asks: nothing
  const std::vector<NeighbourTrack> few = swap_ring(4, 40.0);
  in.neighbours = &few;
  RoundaboutMemory m2;
  EXPECT_NEAR(flow_rotation(p, in, flow_decision(p, in, 8.0, 1.5), m2), 0.0, 0.0);
  EXPECT_TRUE(!m2.valid);
}

void test_unauthenticated_never_opens_the_gate() {
  FlowParams p;
  p.enabled = 1;
  p.centre_min = 2.0;
  std::vector<NeighbourTrack> ring = swap_ring(12, 40.0);
  for (std::size_t k = 0; k < ring.size(); ++k)
    if (k % 2) ring[k].id = -1;                 // UV-only: no authenticated message
    else ring[k].msg_age_s = 5.0;               // stale beyond the cooperative age
  PlanInput in;
  in.goal_m = Vec2(80.0, 0.0);
  in.neighbours = &ring;
  const FlowDecision d = flow_decision(p, in, 8.0, 1.5);
  EXPECT_TRUE(d.n_centre == 0 && d.gate == 0.0);
  RoundaboutMemory m;
  EXPECT_NEAR(flow_rotation(p, in, d, m), 0.0, 0.0);
  EXPECT_TRUE(!m.valid);
}

void test_bounds_on_random_scenes() {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> pos(-40.0, 40.0), vel(-10.0, 10.0);
  FlowParams p;
  p.enabled = 1;
  p.centre_min = 3.0;
  p.max_rad = 1.2;
  RoundaboutMemory m;
  int joined = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<NeighbourTrack> nbs;
    for (int k = 0; k < 10; ++k) nbs.push_back(coop(k, Vec2(pos(rng), pos(rng)),
                                                     Vec2(vel(rng), vel(rng))));
    PlanInput in;
    in.t_s = 0.1 * trial;
    in.self.p_m = Vec2(pos(rng), pos(rng));
    in.goal_m = Vec2(pos(rng), pos(rng));
    in.neighbours = &nbs;
    const FlowDecision d = flow_decision(p, in, 8.0, 1.5);
    EXPECT_TRUE(d.gate >= 0.0 && d.gate <= 1.0 && d.n_centre <= 10);
    EXPECT_TRUE(!(d.gate > 0.0) || d.rho_m <= p.radius_max_m);
    const double rot = flow_rotation(p, in, d, m);
    EXPECT_TRUE(rot >= 0.0 && rot <= p.max_rad);  // a bounded right offset, never more
    joined += m.valid;
  }
  EXPECT_TRUE(joined > 0);
}

void test_validation() {
  FlowParams p;
  p.centre_min = -1.0;
  EXPECT_THROWS(p.validate(), std::invalid_argument);
  p = FlowParams{};
  p.centre_window_m = 0.0;
  EXPECT_THROWS(p.validate(), std::invalid_argument);
  p = FlowParams{};
  p.hold_max_s = std::nan("");
  EXPECT_THROWS(p.validate(), std::invalid_argument);
  p = FlowParams{};
  p.centre_min = 2000.0;
  EXPECT_THROWS(p.validate(), std::invalid_argument);
}

}  // namespace

int main() {
  test_densest_window_against_brute_force();
  test_gate_factor();
  test_roundabout_rotation_closed_forms();
  test_detection_and_memory();
  test_unauthenticated_never_opens_the_gate();
  test_bounds_on_random_scenes();
  test_validation();
  return uvswarm_test::report("test_flow_gate");
}
