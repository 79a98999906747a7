// Spatial grid hash vs brute-force neighbour search on random sets (dense, sparse, clustered,
// huge coordinates forcing hash-slot collisions), include masks and bad input.
#include <algorithm>
#include <random>
#include <vector>

#include "check_test.hpp"
#include "uvswarm/spatial_index.hpp"

using namespace uvswarm;

namespace {

/// Grid and brute force must return the same ascending index lists for every point.
bool agrees(const std::vector<Vec2>& p, const std::vector<std::uint8_t>& inc, double cell,
            double radius) {
  SpatialGrid g(cell);
  g.build(p, inc);
  std::vector<int> a, b;
  for (std::size_t k = 0; k < p.size(); ++k) {
    g.query(p[k], radius, a, static_cast<int>(k));
    brute_force_neighbours(p, inc, p[k], radius, b, static_cast<int>(k));
    if (a != b) return false;
  }
  return true;
}

std::vector<Vec2> random_points(std::mt19937_64& rng, int n, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  std::vector<Vec2> p(n);
  for (auto& q : p) q = Vec2(u(rng), u(rng));
  return p;
}

}  // namespace

int main() {
  std::mt19937_64 rng(42);
  // Dense and sparse uniform sets, radius = cell and radius < cell, negative coordinates.
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 50 + 97 * trial;
    const double side = 20.0 + 40.0 * trial;
    auto p = random_points(rng, n, -side, side);
    EXPECT_TRUE(agrees(p, {}, 60.0, 60.0));
    EXPECT_TRUE(agrees(p, {}, 60.0, 17.5));
  }
  // Points exactly on cell borders and at exactly the query radius (<= is inclusive).
  {
    std::vector<Vec2> p = {{0, 0}, {10, 0}, {-10, 0}, {0, 10}, {10, 10}, {20, 0}, {-0.0, -10}};
    EXPECT_TRUE(agrees(p, {}, 10.0, 10.0));
    SpatialGrid g(10.0);
    g.build(p);
    std::vector<int> out;
    g.query({0, 0}, 10.0, out, 0);
    EXPECT_TRUE((out == std::vector<int>{1, 2, 3, 6}));
  }
  // Huge spread: many distinct cells share hash slots; no duplicates, nothing missed.
  {
    auto p = random_points(rng, 3000, -1e6, 1e6);
    auto q = random_points(rng, 3000, -5.0, 5.0);  // plus one dense cluster
    p.insert(p.end(), q.begin(), q.end());
    EXPECT_TRUE(agrees(p, {}, 1.0, 1.0));
    EXPECT_TRUE(agrees(p, {}, 3.0, 2.0));
  }
  // Include mask: excluded points are never reported.
  {
    auto p = random_points(rng, 800, 0, 100);
    std::vector<std::uint8_t> inc(p.size());
    std::bernoulli_distribution coin(0.6);
    for (auto& f : inc) f = coin(rng);
    EXPECT_TRUE(agrees(p, inc, 15.0, 15.0));
    SpatialGrid g(15.0);
    g.build(p, inc);
    std::size_t included = 0;
    for (auto f : inc) included += f;
    EXPECT_TRUE(g.size() == included);
  }
  // Rebuild reuses the object; the empty grid answers nothing.
  {
    SpatialGrid g(5.0);
    std::vector<int> out{1, 2};
    g.build({});
    g.query({0, 0}, 5.0, out);
    EXPECT_TRUE(out.empty());
  }
  // Huge coordinates (issue 12): floor(x / cell) beyond int64 was undefined behaviour (UBSan)
  // and the query then missed the point itself. Every point must find itself.
  {
    const std::vector<Vec2> p = {Vec2(1e300, -1e300), Vec2(-1e300, 1e300), Vec2(9.3e18, 9.3e18),
                                 Vec2(-9.3e18, 0.0), Vec2(1.7e308, 1.7e308), Vec2(0.0, 0.0)};
    for (double cell : {1e-3, 1.0, 1e3}) {
      SpatialGrid g(cell);
      g.build(p);
      std::vector<int> out;
      for (std::size_t k = 0; k < p.size(); ++k) {
        g.query(p[k], 0.0, out);
        EXPECT_TRUE(std::find(out.begin(), out.end(), int(k)) != out.end());
      }
    }
  }
  // Bad input.
  EXPECT_THROWS(SpatialGrid(0.0), std::invalid_argument);
  EXPECT_THROWS(SpatialGrid(-1.0), std::invalid_argument);
  {
    SpatialGrid g(5.0);
    EXPECT_THROWS(g.build({Vec2(0, 0), Vec2(std::nan(""), 0)}), std::invalid_argument);
    EXPECT_THROWS(g.build({Vec2(0, 0)}, {1, 1}), std::invalid_argument);
    g.build({Vec2(0, 0)});
    std::vector<int> out;
    EXPECT_THROWS(g.query({0, 0}, 6.0, out), std::invalid_argument);
    EXPECT_THROWS(g.query({0, 0}, -1.0, out), std::invalid_argument);
  }
  return uvswarm_test::report("test_spatial_index");
}
