/// @file test_flow_rule.cpp
/// @brief Roundabout flow rule (flow_rule.hpp, docs §5.20): the rotation against closed forms,
/// the straight-line conflict against a brute-force time scan, its bounds on random scenes,
/// and what unauthenticated tracks can (not) do.
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "check_test.hpp"
#include "uvswarm/flow_rule.hpp"

using namespace uvswarm;

namespace {

NeighbourTrack coop(int id, Vec2 p, Vec2 v) {
  NeighbourTrack nb;
  nb.id = id;
  nb.p_m = p;
  nb.v_mps = v;
  nb.radius_m = 0.5;
  nb.msg_age_s = 0.1;
  return nb;
}

PlanInput input_at_origin(const std::vector<NeighbourTrack>& nbs, Vec2 goal = Vec2(100.0, 0.0)) {
  PlanInput in;
  in.self.p_m = Vec2(0.0, 0.0);
  in.goal_m = goal;
  in.radius_m = 0.5;
  in.neighbours = &nbs;
  return in;
}

void test_head_on_closed_form() {
  FlowParams p;
  p.enabled = 1;
  const std::vector<NeighbourTrack> nbs{coop(3, Vec2(40.0, 0.0), Vec2(-8.0, 0.0))};
  const FlowDecision d = flow_decision(p, input_at_origin(nbs), 8.0, 1.5);
  // t* = 40 / 16 = 2.5 s, conflict point L = 8 · 2.5 = 20 m ahead, miss 0 (fade 1),
  // rho = radius + 1 · spacing / (2π)
  const double rho = p.radius_m + p.spacing_m / (2.0 * kPi);
  EXPECT_NEAR(d.rotation_rad, std::asin(rho / 20.0), 1e-12);
  EXPECT_TRUE(d.n_cross == 1 && d.n_any == 1);
  EXPECT_NEAR(flow_cruise_speed(p, d, 8.0, false), 8.0, 0.0);  // a conflict: ordinary cruise
  // the rotation is capped by max_rad and reaches asin(1) = π/2 when the conflict is within rho
  p.max_rad = kPi;
  const std::vector<NeighbourTrack> close{coop(3, Vec2(8.0, 0.0), Vec2(-8.0, 0.0))};
  EXPECT_NEAR(flow_decision(p, input_at_origin(close), 8.0, 1.5).rotation_rad, 0.5 * kPi, 1e-12);
  p.max_rad = 0.2;
  EXPECT_NEAR(flow_decision(p, input_at_origin(close), 8.0, 1.5).rotation_rad, 0.2, 0.0);
}

void test_fade_and_no_conflict() {
  FlowParams p;
  p.enabled = 1;
  const double m_c = 0.5 + 0.5 + p.clearance_m;
  // passing 3 m to the side: miss 3 < m_c, fade 2(1 − 3/m_c)
  const std::vector<NeighbourTrack> side{coop(1, Vec2(40.0, 3.0), Vec2(-8.0, 0.0))};
  const double rho = p.radius_m + p.spacing_m / (2.0 * kPi);
  EXPECT_NEAR(flow_decision(p, input_at_origin(side), 8.0, 1.5).rotation_rad,
              2.0 * (1.0 - 3.0 / m_c) * std::asin(rho / 20.0), 1e-12);
  // beyond the clearance, behind us, a parallel lane, beyond the look-ahead: no conflict
  const std::vector<NeighbourTrack> none{
      coop(1, Vec2(40.0, m_c + 0.1), Vec2(-8.0, 0.0)), coop(2, Vec2(-20.0, 0.0), Vec2(-8.0, 0.0)),
      coop(4, Vec2(0.0, 5.0), Vec2(8.0, 0.0)), coop(5, Vec2(300.0, 0.0), Vec2(-8.0, 0.0))};
  const FlowDecision d = flow_decision(p, input_at_origin(none, Vec2(400.0, 0.0)), 8.0, 1.5);
  EXPECT_NEAR(d.rotation_rad, 0.0, 0.0);
  EXPECT_TRUE(d.n_any == 0);
  EXPECT_NEAR(flow_cruise_speed(p, d, 8.0, false), 8.0, 0.0);  // off by default
  p.free_cruise_mps = 10.0;
  EXPECT_NEAR(flow_cruise_speed(p, d, 8.0, false), 10.0, 0.0);
  EXPECT_NEAR(flow_cruise_speed(p, d, 8.0, true), 8.0, 0.0);  // recovering: ordinary cruise
  // a conflict beyond the goal does not count (the drone has left by then)
  const std::vector<NeighbourTrack> far{coop(1, Vec2(40.0, 0.0), Vec2(-8.0, 0.0))};
  EXPECT_TRUE(flow_decision(p, input_at_origin(far, Vec2(10.0, 0.0)), 8.0, 1.5).n_any == 0);
}

void test_unauthenticated_gains_nothing() {
  FlowParams p;
  p.enabled = 1;
  p.free_cruise_mps = 10.0;
  NeighbourTrack uv = coop(7, Vec2(40.0, 0.0), Vec2(-8.0, 0.0));
  uv.msg_age_s = HUGE_VAL;  // UV-only: never sent an authenticated message
  NeighbourTrack stale = uv;
  stale.msg_age_s = 5.0;    // older than the cooperative age
  const std::vector<NeighbourTrack> nbs{uv, stale};
  const FlowDecision d = flow_decision(p, input_at_origin(nbs), 8.0, 1.5);
  EXPECT_NEAR(d.rotation_rad, 0.0, 0.0);  // no rotation from an unauthenticated track
  EXPECT_TRUE(d.n_any == 2);              // but it withholds the free-flow speed
  EXPECT_NEAR(flow_cruise_speed(p, d, 8.0, false), 8.0, 0.0);
  p.enabled = 0;
  const FlowDecision off = flow_decision(p, input_at_origin(nbs), 8.0, 1.5);
  EXPECT_TRUE(off.rotation_rad == 0.0 && off.n_any == -1);
  EXPECT_NEAR(flow_cruise_speed(p, off, 8.0, false), 8.0, 0.0);
}

/// Independent oracle: the smallest distance of the two straight lines over a fine time grid.
double miss_oracle(const NeighbourTrack& nb, const Vec2& u, double t_end, double& t_at) {
  double best = HUGE_VAL;
  for (int k = 1; k <= 20000; ++k) {
    const double t = t_end * k / 20000.0;
    const double d = (nb.p_m + t * nb.v_mps - t * u).norm();
    if (d < best) {
      best = d;
      t_at = t;
    }
  }
  return best;
}

void test_random_scenes_against_oracle() {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> pos(-40.0, 40.0), vel(-10.0, 10.0);
  FlowParams p;
  p.enabled = 1;
  p.cos_max = 1.0;  // every direction counts: the conflict test alone
  const double m_c = 1.0 + p.clearance_m, v_nom = 8.0;
  int conflicts = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Vec2 p0(pos(rng), pos(rng)), v0(vel(rng), vel(rng));
    const std::vector<NeighbourTrack> nbs{coop(1, p0, v0)};
    const PlanInput in = input_at_origin(nbs);
    const FlowDecision d = flow_decision(p, in, v_nom, 1.5);
    double t_at = 0.0;
    const double t_end = std::min(p.lookahead_s, 100.0 / v_nom);
    const double miss = miss_oracle(nbs[0], Vec2(v_nom, 0.0), t_end, t_at);
    EXPECT_TRUE(d.rotation_rad >= 0.0 && d.rotation_rad <= p.max_rad);
    // clear cases only: an interior minimum (at the window's start the pair is already
    // separating — no conflict ahead; at its end the approach lies beyond the look-ahead)
    if (miss < m_c - 0.05 && t_at > 1e-2 && t_at < t_end - 1e-2) {
      EXPECT_TRUE(d.n_any == 1);
      ++conflicts;
    }
    if (miss > m_c + 0.05) EXPECT_TRUE(d.n_any == 0 && d.rotation_rad == 0.0);
  }
  EXPECT_TRUE(conflicts > 50);  // the scenes exercise both branches
}

void test_validation() {
  FlowParams p;
  p.enabled = 1;
  p.validate();
  p.lookahead_s = 0.0;
  EXPECT_THROWS(p.validate(), std::invalid_argument);
  p = FlowParams{};
  p.enabled = 1;
  p.enabled = 2;
  EXPECT_THROWS(p.validate(), std::invalid_argument);
  p = FlowParams{};
  p.enabled = 1;
  p.cos_max = 1.5;
  EXPECT_THROWS(p.validate(), std::invalid_argument);
  p = FlowParams{};
  p.enabled = 1;
  p.max_rad = std::nan("");
  EXPECT_THROWS(p.validate(), std::invalid_argument);
}

}  // namespace

int main() {
  test_head_on_closed_form();
  test_fade_and_no_conflict();
  test_unauthenticated_gains_nothing();
  test_random_scenes_against_oracle();
  test_validation();
  return uvswarm_test::report("test_flow_rule");
}
