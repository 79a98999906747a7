/// @file test_pass_side.cpp
/// @brief Pass-side memory (pass_side.hpp, docs §5.25): the closest-approach geometry against
/// closed forms and its pair symmetry, that the two drones of random opposing pairs choose the
/// same side and that their two held halves add up to exactly the miss the pair needs, the
/// memory's engage / hold / release, the shortfall's closed form, and parameter validation.
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "check_test.hpp"
#include "uvswarm/pass_side.hpp"

using namespace uvswarm;

namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

void test_geometry_closed_form_and_symmetry() {
  // head-on, B 40 m ahead and 2 m to A's left, closing at 16 m/s
  const PassGeometry g = pass_geometry({0, 0}, {8, 0}, {40, 2}, {-8, 0});
  EXPECT_NEAR(g.t_cpa_s, 2.5, 1e-12);
  EXPECT_NEAR(g.miss_m, 2.0, 1e-12);
  const PassGeometry h = pass_geometry({40, 2}, {-8, 0}, {0, 0}, {8, 0});
  EXPECT_NEAR(h.miss_m, 2.0, 1e-12);  // seen from B: the same signed miss
  EXPECT_TRUE(std::isinf(pass_geometry({0, 0}, {3, 1}, {5, 5}, {3, 1}).t_cpa_s));
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-50.0, 50.0), s(-10.0, 10.0);
  for (int i = 0; i < 2000; ++i) {
    const Vec2 pa(u(rng), u(rng)), pb(u(rng), u(rng)), va(s(rng), s(rng)), vb(s(rng), s(rng));
    const PassGeometry a = pass_geometry(pa, va, pb, vb), b = pass_geometry(pb, vb, pa, va);
    EXPECT_NEAR(a.t_cpa_s, b.t_cpa_s, 1e-9 * (1.0 + std::abs(a.t_cpa_s)));
    EXPECT_NEAR(a.miss_m, b.miss_m, 1e-9 * (1.0 + std::abs(a.miss_m)));
    // |miss| is the distance at t_cpa of the constant-velocity motion
    const Vec2 d = (pb + vb * a.t_cpa_s) - (pa + va * a.t_cpa_s);
    EXPECT_NEAR(std::abs(a.miss_m), d.norm(), 1e-7 * (1.0 + d.norm()));
  }
  EXPECT_TRUE(choose_pass_side(0.0, 1.5) == 1 && choose_pass_side(-1.4, 1.5) == 1);
  EXPECT_TRUE(choose_pass_side(-1.6, 1.5) == -1 && choose_pass_side(9.0, 1.5) == 1);
}

/// Both drones of random opposing pairs engage; they hold the same side, and moving each by its
/// own held offset along its n0 makes the pair's signed miss exactly r_c + D on that side.
void test_pairs_agree_and_halves_add_up() {
  PassSideParams p;
  p.cos_max = 0.0;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ang(-M_PI, M_PI), spd(3.0, 10.0), off(-3.0, 3.0),
      t(0.5, 2.9);
  int engaged = 0;
  for (int i = 0; i < 3000; ++i) {
    const double ha = ang(rng), hb = ha + M_PI + 0.9 * (ang(rng) / M_PI) * (M_PI / 2);
    const Vec2 va = spd(rng) * Vec2(std::cos(ha), std::sin(ha));
    const Vec2 vb = spd(rng) * Vec2(std::cos(hb), std::sin(hb));
    const Vec2 v_rel = va - vb;
    const Vec2 n_rel = Vec2(-v_rel.y(), v_rel.x()).normalized();
    const Vec2 pa(ang(rng), ang(rng));
    const double tc = t(rng), m = off(rng);
    const Vec2 pb = pa + v_rel * tc + n_rel * m;  // closest approach at tc, signed miss m
    const double r_c = 1.5 + 0.5 * (i % 3);
    PassMemory ma, mb;
    update_pass_memory(p, 1.0, pa, va, {{2, pb, vb, r_c}}, ma);
    update_pass_memory(p, 1.0, pb, vb, {{1, pa, va, r_c}}, mb);
    EXPECT_TRUE(ma.held.size() == mb.held.size());
    if (ma.held.empty() || mb.held.empty()) continue;
    ++engaged;
    const HeldPass &a = ma.held[0], &b = mb.held[0];
    EXPECT_TRUE(a.side == b.side && a.side == choose_pass_side(m, r_c));
    EXPECT_NEAR(a.t_cpa_s, 1.0 + tc, 1e-9);
    EXPECT_TRUE(a.offset_m > 0.0 && b.offset_m > 0.0);
    const Vec2 pa2 = pa + a.n0 * a.offset_m, pb2 = pb + b.n0 * b.offset_m;
    EXPECT_NEAR(double(a.side) * cross(v_rel, pb2 - pa2) / v_rel.norm(), r_c + p.offset_m, 1e-9);
  }
  EXPECT_TRUE(engaged > 1000);
}

void test_engage_hold_release() {
  PassSideParams p;  // defaults: engage within 3 s, cos <= -0.5
  PassMemory m;
  const double r_c = 1.5;
  // 60 m apart, closing at 16 m/s: t_cpa 3.75 s > 3 s, not yet
  update_pass_memory(p, 0.0, {0, 0}, {8, 0}, {{4, {60, 0.5}, {-8, 0}, r_c}}, m);
  EXPECT_TRUE(m.held.empty());
  // 40 m: engages, keep right (n0 = own right), offset (r_c + D - miss)/2
  update_pass_memory(p, 1.0, {0, 0}, {8, 0}, {{4, {40, 0.5}, {-8, 0}, r_c}}, m);
  EXPECT_TRUE(m.held.size() == 1 && m.held[0].side == 1 && held_side(m, 4) == 1);
  EXPECT_NEAR(m.held[0].n0.y(), -1.0, 1e-12);
  EXPECT_NEAR(m.held[0].offset_m, (r_c + p.offset_m - 0.5) / 2.0, 1e-12);
  // the track's miss flips sign by noise: the held side and target do not move
  update_pass_memory(p, 1.1, {0.8, 0}, {8, 0}, {{4, {37, -2.9}, {-8, 0.3}, r_c}}, m);
  EXPECT_TRUE(m.held.size() == 1 && m.held[0].side == 1);
  EXPECT_NEAR(m.held[0].offset_m, (r_c + p.offset_m - 0.5) / 2.0, 1e-12);
  // passed (the neighbour is behind): released
  update_pass_memory(p, 3.6, {29, -1}, {8, 0}, {{4, {27, 0.5}, {-8, 0}, r_c}}, m);
  EXPECT_TRUE(m.held.empty() && held_side(m, 4) == 0);
  // same direction (overtaking): never engages; a neighbour on the clear side beyond r_c + D
  // neither; a clearly-left miss holds the left side
  update_pass_memory(p, 4.0, {0, 0}, {8, 0}, {{5, {20, 0}, {2, 0}, r_c}}, m);
  update_pass_memory(p, 4.1, {0, 0}, {8, 0}, {{6, {40, 3.6}, {-8, 0}, r_c}}, m);
  EXPECT_TRUE(m.held.empty());
  update_pass_memory(p, 4.2, {0, 0}, {8, 0}, {{6, {40, -2.0}, {-8, 0}, r_c}}, m);
  EXPECT_TRUE(m.held.size() == 1 && m.held[0].side == -1 && m.held[0].n0.y() > 0.99);
  // not tracked for more than 1 s: forgotten; time backwards or w = 0: cleared
  update_pass_memory(p, 5.3, {0, 0}, {8, 0}, {}, m);
  EXPECT_TRUE(m.held.empty());
  update_pass_memory(p, 6.0, {0, 0}, {8, 0}, {{6, {40, 0.0}, {-8, 0}, r_c}}, m);
  EXPECT_TRUE(m.held.size() == 1);
  update_pass_memory(p, 5.0, {0, 0}, {8, 0}, {}, m);
  EXPECT_TRUE(m.held.empty());
  update_pass_memory(p, 6.0, {0, 0}, {8, 0}, {{6, {40, 0.0}, {-8, 0}, r_c}}, m);
  PassSideParams off;
  off.w_pass = 0.0;
  update_pass_memory(off, 6.1, {0, 0}, {8, 0}, {{6, {40, 0.0}, {-8, 0}, r_c}}, m);
  EXPECT_TRUE(m.held.empty());
  // id -1 (never identified) never engages
  update_pass_memory(p, 7.0, {0, 0}, {8, 0}, {{-1, {40, 0.0}, {-8, 0}, r_c}}, m);
  EXPECT_TRUE(m.held.empty());
}

void test_shortfall_closed_form() {
  PassMemory m;
  m.held.push_back({3, 1, 0.0, 0.0, 1.0, {0, 0}, {0, -1}, 2.0});  // CPA at t = 1 s
  std::vector<Vec2> path(31);
  for (double y : {0.0, -0.5, -1.0, -2.0, -3.0, 0.7}) {
    for (int k = 0; k <= 30; ++k) path[std::size_t(k)] = Vec2(0.8 * k, k >= 10 ? y : 0.0);
    EXPECT_NEAR(pass_shortfall(m, path.data(), 31, 0.0, 0.1),
                std::clamp(1.0 + y / 2.0, 0.0, 1.0), 1e-12);
  }
  EXPECT_NEAR(pass_shortfall(PassMemory{}, path.data(), 31, 0.0, 0.1), 0.0, 0.0);
  EXPECT_NEAR(pass_shortfall(m, path.data(), 1, 0.0, 0.1), 0.0, 0.0);
}

void test_validation() {
  PassSideParams p;
  p.validate();
  p.w_pass = -1.0;
  EXPECT_THROWS(p.validate(), std::invalid_argument);
  p = PassSideParams{};
  p.offset_m = 0.0;
  EXPECT_THROWS(p.validate(), std::invalid_argument);
  p = PassSideParams{};
  p.engage_s = std::nan("");
  EXPECT_THROWS(p.validate(), std::invalid_argument);
  p = PassSideParams{};
  p.cos_max = 1.5;
  EXPECT_THROWS(p.validate(), std::invalid_argument);
}

}  // namespace

int main() {
  test_geometry_closed_form_and_symmetry();
  test_pairs_agree_and_halves_add_up();
  test_engage_hold_release();
  test_shortfall_closed_form();
  test_validation();
  return uvswarm_test::report("test_pass_side");
}
