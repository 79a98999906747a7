/// @file test_braking.cpp
/// @brief Braking safety (braking.hpp, docs §5.7): braking distances in closed form, tube
/// containment of every admissible one-period command followed by braking (random property
/// test), contact kernel cases, and closed-loop random pairs and triples of UAVF drones with
/// messages delivered (exact states) that must never touch while braking-safety holds.
#include <cmath>
#include <random>
#include <vector>

#include "check_test.hpp"
#include "uvswarm/braking.hpp"
#include "uvswarm/uavf.hpp"

using namespace uvswarm;

namespace {

void test_braking_distance_closed_form() {
  KinematicLimits lim;
  const double dt = 0.1;
  EXPECT_TRUE(braking_steps(0.0, lim, dt) == 0);
  EXPECT_TRUE(braking_steps(6.0, lim, dt) == 10);
  EXPECT_TRUE(braking_steps(10.0, lim, dt) == 17);
  // Straight braking from 6 m/s after one period at 6 m/s: 6·0.1 + sum_{j=1..10} (6-0.6j)·0.1.
  DroneState s;
  s.p_m = {0, 0};
  s.heading_rad = 0.0;
  std::vector<Vec2> p(14);
  own_braking_path(s, 6.0, 0.0, 0.0, dt, lim, 14, p.data());
  double D = 0.6;
  for (int j = 1; j <= 10; ++j) D += std::max(0.0, 6.0 - 0.6 * j) * dt;
  EXPECT_NEAR(p.back().x(), D, 1e-9);
  EXPECT_NEAR(p.back().y(), 0.0, 1e-12);
  EXPECT_NEAR(p[12].x(), p[13].x(), 1e-12);  // stopped
}

/// Every admissible first-period command followed by straight braking stays in the tube.
void test_tube_contains_every_admissible_manoeuvre() {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  KinematicLimits lim;
  const double dt = 0.1;
  const int n = braking_steps(lim.v_max_mps, lim, dt) + 2;
  std::vector<Vec2> c(static_cast<std::size_t>(n)), path(static_cast<std::size_t>(n));
  std::vector<double> e(static_cast<std::size_t>(n));
  int worst_ok = 0, cases = 0;
  for (int it = 0; it < 2000; ++it) {
    DroneState s;
    s.p_m = {100 * U(rng) - 50, 100 * U(rng) - 50};
    s.heading_rad = kTwoPi * U(rng) - kPi;
    s.v_mps = (it % 10 == 0) ? 0.0 : lim.v_max_mps * U(rng);
    neighbour_braking_tube(s.p_m, s.velocity(), lim, dt, n, c.data(), e.data());
    const double v_lo = std::max(lim.v_min_mps, s.v_mps + lim.a_min_mps2 * dt);
    const double v_hi = std::min(lim.v_max_mps, s.v_mps + lim.a_max_mps2 * dt);
    for (double fv : {0.0, 1.0, U(rng)}) {
      for (double fw : {-1.0, 1.0, 2 * U(rng) - 1}) {
        own_braking_path(s, v_lo + fv * (v_hi - v_lo), fw * lim.omega_max_radps, 0.0, dt, lim,
                         n, path.data());
        bool inside = true;
        for (int k = 0; k < n; ++k)
          inside = inside && (path[std::size_t(k)] - c[std::size_t(k)]).norm() <=
                                 e[std::size_t(k)] + 1e-9;
        worst_ok += inside;
        ++cases;
      }
    }
  }
  EXPECT_TRUE(worst_ok == cases);
}

void test_contact_kernel() {
  // Two discs closing head-on at 2 m/s from 5 m, R = 1: contact at 2 s.
  std::vector<Vec2> a, b;
  std::vector<double> R;
  for (int k = 0; k <= 40; ++k) {
    a.push_back({0.1 * k, 0.0});
    b.push_back({5.0 - 0.1 * k, 0.0});
    R.push_back(1.0);
  }
  EXPECT_NEAR(braking_contact_time(a.data(), b.data(), R.data(), 41, 0.1), 2.0, 1e-9);
  // Already within R and separating: no contact (only deepening counts).
  std::vector<Vec2> a2, b2;
  for (int k = 0; k <= 10; ++k) {
    a2.push_back({-0.1 * k, 0.0});
    b2.push_back({0.5 + 0.1 * k, 0.0});
  }
  EXPECT_TRUE(std::isinf(braking_contact_time(a2.data(), b2.data(), R.data(), 11, 0.1)));
  // Within R and closing: contact at once.
  EXPECT_TRUE(braking_contact_time(b2.data(), a2.data(), R.data(), 11, 0.1) >= 0.0);
  EXPECT_TRUE(braking_contact_time(a2.data(), a2.data(), R.data(), 11, 0.1) == HUGE_VAL);
}

struct Drone {
  DroneState s;
  Vec2 goal;
  PlannerMemory mem;
};

/// Closed loop of UAVF drones with exact, delivered states (msg_age 0, zero covariance, no
/// noise); returns the smallest centre distance over the run (checked along each step's chords).
double closed_loop_min_distance(std::vector<Drone> ds, double t_end_s) {
  UavfPlanner pl;
  KinematicLimits lim;
  const double dt = 0.1, r = 0.5;
  double d_min = HUGE_VAL;
  for (double t = 0.0; t < t_end_s; t += dt) {
    std::vector<std::pair<double, double>> cmd(ds.size());
    for (std::size_t i = 0; i < ds.size(); ++i) {
      std::vector<NeighbourTrack> nbs;
      for (std::size_t j = 0; j < ds.size(); ++j) {
        if (j == i) continue;
        NeighbourTrack nb;
        nb.id = int(j);
        nb.p_m = ds[j].s.p_m;
        nb.v_mps = ds[j].s.velocity();
        nb.radius_m = r;
        nb.msg_age_s = 0.0;
        nb.threat = ThreatState::PotentialDanger;
        nb.prediction = extrapolate_constant_acceleration(nb.p_m, nb.v_mps, {0, 0}, t, 3.0, dt);
        nbs.push_back(nb);
      }
      PlanInput in;
      in.t_s = t;
      in.dt_s = dt;
      in.self = ds[i].s;
      in.radius_m = r;
      in.goal_m = ds[i].goal;
      in.neighbours = &nbs;
      in.limits = lim;
      const PlanOutput o = pl.plan(in, ds[i].mem);
      cmd[i] = {o.v_cmd_mps, o.omega_cmd_radps};
    }
    std::vector<DroneState> next(ds.size());
    for (std::size_t i = 0; i < ds.size(); ++i) {
      double v = cmd[i].first, w = cmd[i].second;
      saturate_command(lim, ds[i].s.v_mps, dt, v, w);
      next[i] = arc_step(ds[i].s, v, w, dt);
      next[i].v_mps = v;
      next[i].omega_radps = w;
    }
    for (std::size_t i = 0; i < ds.size(); ++i)
      for (std::size_t j = i + 1; j < ds.size(); ++j)
        for (int q = 0; q <= 10; ++q) {  // along the chords
          const double f = q / 10.0;
          const Vec2 pi = ds[i].s.p_m + f * (next[i].p_m - ds[i].s.p_m);
          const Vec2 pj = ds[j].s.p_m + f * (next[j].p_m - ds[j].s.p_m);
          d_min = std::min(d_min, (pi - pj).norm());
        }
    for (std::size_t i = 0; i < ds.size(); ++i) ds[i].s = next[i];
  }
  return d_min;
}

/// Random pairs and triples converging on a common point from > 20 m at random speeds and
/// times: bodies (radius 0.5) never touch.
void test_random_pairs_and_triples_never_touch() {
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  double worst = HUGE_VAL;
  for (int it = 0; it < 24; ++it) {
    const int n = it % 2 == 0 ? 2 : 3;
    std::vector<Drone> ds;
    for (int i = 0; i < n; ++i) {
      const double a = kTwoPi * U(rng);
      const double d = 20.0 + 15.0 * U(rng);
      Drone dr;
      dr.s.p_m = Vec2(d * std::cos(a), d * std::sin(a)) + Vec2(2 * U(rng) - 1, 2 * U(rng) - 1);
      dr.s.heading_rad = a + kPi + 0.2 * (U(rng) - 0.5);
      dr.s.v_mps = 10.0 * U(rng);
      dr.goal = -dr.s.p_m + Vec2(4 * U(rng) - 2, 4 * U(rng) - 2);
      ds.push_back(dr);
    }
    worst = std::min(worst, closed_loop_min_distance(ds, 9.0));
  }
  std::cout << "closed loop: smallest centre distance " << worst << " m\n";
  EXPECT_TRUE(worst > 1.0);
}

void test_exact_head_on_pair() {
  // Exactly symmetric head-on at full speed from 30 m (no lateral offset).
  std::vector<Drone> ds(2);
  ds[0].s.p_m = {0, 0};
  ds[0].s.heading_rad = 0.0;
  ds[0].s.v_mps = 10.0;
  ds[0].goal = {60, 0};
  ds[1].s.p_m = {30, 0};
  ds[1].s.heading_rad = kPi;
  ds[1].s.v_mps = 10.0;
  ds[1].goal = {-30, 0};
  EXPECT_TRUE(closed_loop_min_distance(ds, 10.0) > 1.0);
}

}  // namespace

int main() {
  test_braking_distance_closed_form();
  test_tube_contains_every_admissible_manoeuvre();
  test_contact_kernel();
  test_exact_head_on_pair();
  test_random_pairs_and_triples_never_touch();
  return uvswarm_test::report("test_braking");
}
