/// @file test_obstacle_reach.cpp
/// @brief Speed-independent obstacle look-ahead (obstacle_reach.hpp, docs §5.14): arc-length
/// resampling against closed forms and a brute-force polyline walk, and the soft conflict time
/// of slow candidates in front of a wall (the formation_obstacle_field regression).
#include <cmath>
#include <random>
#include <vector>

#include "check_test.hpp"
#include "uvswarm/obstacle_reach.hpp"

using namespace uvswarm;

namespace {

/// Oracle written independently: subtract segment lengths from s until it falls in one
/// (zero-length segments skipped), else continue along u from the last point.
Vec2 walk_oracle(const std::vector<Vec2>& p, const Vec2& u, double s) {
  double left = s;
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    const double len = (p[i + 1] - p[i]).norm();
    if (left <= len && len > 0.0) return p[i] + (left / len) * (p[i + 1] - p[i]);
    left -= len;
  }
  return p.back() + left * u;
}

void test_straight_and_point_paths() {
  // a point (v = 0: the drone turned in place): the whole reach path is the extension
  const std::vector<Vec2> pt(31, Vec2(2.0, -1.0));
  std::vector<Vec2> q(31);
  reach_path(pt.data(), 31, kPi / 2, 0.8, 31, q.data());
  for (int k = 0; k < 31; ++k) {
    EXPECT_NEAR(q[std::size_t(k)].x(), 2.0, 1e-12);
    EXPECT_NEAR(q[std::size_t(k)].y(), -1.0 + 0.8 * k, 1e-9);
  }
  // a straight roll-out at 3 m/s resampled at 8 m/s: equal spacing 0.8 m along x
  std::vector<Vec2> p(31);
  for (int k = 0; k < 31; ++k) p[std::size_t(k)] = Vec2(0.3 * k, 0.0);
  reach_path(p.data(), 31, 0.0, 0.8, 31, q.data());
  for (int k = 0; k < 31; ++k) EXPECT_NEAR(q[std::size_t(k)].x(), 0.8 * k, 1e-9);
}

void test_random_polylines_match_walk() {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const int n_p = 2 + int(rng() % 20);
    std::vector<Vec2> p(static_cast<std::size_t>(n_p));
    p[0] = Vec2(U(rng), U(rng));
    for (int i = 1; i < n_p; ++i)  // some repeated points (zero-length segments)
      p[std::size_t(i)] = p[std::size_t(i - 1)] +
                          (rng() % 4 == 0 ? Vec2(0.0, 0.0) : Vec2(U(rng), U(rng)));
    const double dir = 3.0 * U(rng), step = 0.05 + std::abs(U(rng));
    const Vec2 u(std::cos(dir), std::sin(dir));
    std::vector<Vec2> q(31);
    reach_path(p.data(), n_p, dir, step, 31, q.data());
    for (int k = 0; k < 31; ++k) {
      const Vec2 o = walk_oracle(p, u, step * k);
      EXPECT_NEAR((q[std::size_t(k)] - o).norm(), 0.0, 1e-9);
    }
  }
}

Obstacles wall() {  // a 22 m wall across the x axis at x = 140 (formation_obstacle_field)
  Obstacles o;
  o.polygons.push_back({{Vec2(140, -30), Vec2(152, -30), Vec2(152, -8), Vec2(140, -8)}});
  return o;
}

void test_slow_candidate_is_not_free_of_a_wall() {
  const Obstacles o = wall();
  const Vec2 goal(260, -12.5);
  const double dt = 0.1, r = 1.0, v_ref = 8.0;
  // at rest 1.23 m in front of the wall, facing it: conflict at (1.23 - 1.0)/8 s
  const std::vector<Vec2> rest(31, Vec2(138.77, -19.23));
  const double t0 = reach_obstacle_contact(rest.data(), 31, 0.0, 0.0, v_ref, dt, r, o, goal, 1.0);
  EXPECT_NEAR(t0, 0.23 / v_ref, 1e-6);
  // the same geometry turned north (parallel to the wall, 0.23 m clear): free
  EXPECT_TRUE(std::isinf(
      reach_obstacle_contact(rest.data(), 31, kPi / 2, 0.0, v_ref, dt, r, o, goal, 1.0)));
  // a candidate at v_ref or faster: its own roll-out covers the distance (not re-checked)
  std::vector<Vec2> fast(31);
  for (int k = 0; k < 31; ++k) fast[std::size_t(k)] = Vec2(120.0 + 0.8 * k, -19.23);
  EXPECT_TRUE(std::isinf(
      reach_obstacle_contact(fast.data(), 31, 0.0, 8.0, v_ref, dt, r, o, goal, 1.0)));
  // 0.5 m/s towards the wall from 10 m: the own 3 s roll-out (1.5 m) is free, at v_ref the
  // contact comes after (10 - 1)/8 s
  std::vector<Vec2> slow(31);
  for (int k = 0; k < 31; ++k) slow[std::size_t(k)] = Vec2(130.0 + 0.05 * k, -19.23);
  EXPECT_NEAR(reach_obstacle_contact(slow.data(), 31, 0.0, 0.5, v_ref, dt, r, o, goal, 1.0),
              9.0 / v_ref, 1e-6);
  // a goal in front of the wall: the drone arrives before the contact, nothing counts
  EXPECT_TRUE(std::isinf(reach_obstacle_contact(slow.data(), 31, 0.0, 0.5, v_ref, dt, r, o,
                                                Vec2(134.0, -19.23), 1.0)));
  // no obstacles: free
  EXPECT_TRUE(std::isinf(
      reach_obstacle_contact(rest.data(), 31, 0.0, 0.0, v_ref, dt, r, Obstacles{}, goal, 1.0)));
}

}  // namespace

int main() {
  test_straight_and_point_paths();
  test_random_polylines_match_walk();
  test_slow_candidate_is_not_free_of_a_wall();
  return uvswarm_test::report("test_obstacle_reach");
}
