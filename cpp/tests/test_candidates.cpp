/// @file test_candidates.cpp
/// @brief UAVF candidate set and roll-outs: reachable speed window, the (v, omega) grid, and
/// the turn-then-straight roll-out against iterated arc_step (the seed's G_B) and the closed
/// form of the G_B chord sum.
#include <cmath>
#include <complex>
#include <random>
#include <vector>

#include "check_test.hpp"
#include "uvswarm/candidates.hpp"

using namespace uvswarm;

static void test_reachable() {
  KinematicLimits lim;
  double lo, hi;
  reachable_speeds(lim, 5.0, 0.1, lo, hi);
  EXPECT_NEAR(lo, 4.4, 1e-12);
  EXPECT_NEAR(hi, 5.6, 1e-12);
  reachable_speeds(lim, 0.2, 0.1, lo, hi);
  EXPECT_NEAR(lo, 0.0, 0.0);
  EXPECT_NEAR(hi, 0.8, 1e-12);
  reachable_speeds(lim, 9.9, 0.1, lo, hi);
  EXPECT_NEAR(hi, 10.0, 0.0);
  reachable_speeds(lim, 12.0, 0.1, lo, hi);  // above v_max: clamped to the limit
  EXPECT_TRUE(lo <= hi && hi <= 10.0);
}

static void test_grid() {
  KinematicLimits lim;
  CandidateParams p;
  p.omega_accel_max_radps2 = 1e4;  // step profile: the seed's constant-omega primitives
  DroneState s;
  s.heading_rad = 0.3;
  s.v_mps = 5.0;
  std::vector<Candidate> c;
  generate_candidates(s, lim, 0.1, p, c);
  EXPECT_TRUE(int(c.size()) == p.n_speeds * p.n_turn_rates);
  bool has_zero = false, has_max = false, has_min = false, in_window = true, dir_ok = true;
  for (const Candidate& k : c) {
    has_zero = has_zero || k.omega_radps == 0.0;
    has_max = has_max || std::abs(k.omega_radps - 4.0) < 1e-12;
    has_min = has_min || std::abs(k.omega_radps + 4.0) < 1e-12;
    in_window = in_window && k.v_mps >= 4.4 - 1e-12 && k.v_mps <= 5.6 + 1e-12 &&
                std::abs(k.omega_radps) <= 4.0 + 1e-12;
    dir_ok = dir_ok && std::abs(wrap_angle(k.direction_rad - (0.3 + k.omega_radps * 0.5))) < 1e-12;
  }
  EXPECT_TRUE(has_zero && has_max && has_min && in_window && dir_ok);
  EXPECT_NEAR(c.front().v_mps, 4.4, 1e-12);
  EXPECT_NEAR(c.back().v_mps, 5.6, 1e-12);
  // Quadratic spacing: with 11 levels the smallest nonzero |omega| is omega_max/25.
  EXPECT_NEAR(c[6].omega_radps, 4.0 / 25.0, 1e-12);
  s.v_mps = 0.0;
  KinematicLimits stuck;
  stuck.v_max_mps = 0.0;
  generate_candidates(s, stuck, 0.1, p, c);
  EXPECT_TRUE(int(c.size()) == p.n_turn_rates);  // a point window: one speed level
  EXPECT_THROWS(([] { CandidateParams q; q.n_speeds = 0; q.validate(); })(), std::invalid_argument);
  EXPECT_THROWS(([] { CandidateParams q; q.horizon_s = -1; q.validate(); })(), std::invalid_argument);
  EXPECT_TRUE(p.n_steps() == 30 && p.n_turn_steps() == 5);
  EXPECT_THROWS(([] { CandidateParams q; q.omega_accel_max_radps2 = 0; q.validate(); })(),
                std::invalid_argument);
}

/// Turn-rate profiles: every step (the first from the current omega too) changes omega by at
/// most alpha·dt, the target is held until tau, then omega returns to 0; the candidate's
/// direction and first command come from that profile; its roll-out is iterated arc_step.
static void test_profiles() {
  KinematicLimits lim;
  CandidateParams p;  // alpha = 8 rad/s², dt = 0.1 s: 0.8 rad/s per step
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  bool steps_ok = true, dir_ok = true, cmd_ok = true, ends_ok = true;
  double max_err = 0.0;
  for (int trial = 0; trial < 100; ++trial) {
    DroneState s;
    s.p_m = {5 * u(rng), 5 * u(rng)};
    s.heading_rad = kPi * u(rng);
    s.v_mps = 5.0 + 4.0 * u(rng);
    s.omega_radps = 4.0 * u(rng);
    std::vector<Candidate> cands;
    generate_candidates(s, lim, 0.1, p, cands);
    for (const Candidate& c : cands) {
      std::vector<double> w;
      candidate_profile(c, p, w);
      double prev = s.omega_radps, turned = 0.0;
      for (double wk : w) {
        steps_ok = steps_ok && std::abs(wk - prev) <= p.d_omega_step() + 1e-12;
        prev = wk;
        turned += wk * p.rollout_dt_s;
      }
      ends_ok = ends_ok && std::abs(w.back()) < 1e-12;  // 3 s horizon: back to straight
      dir_ok = dir_ok && std::abs(wrap_angle(c.direction_rad - s.heading_rad - turned)) < 1e-12;
      cmd_ok = cmd_ok && c.omega_cmd_radps == w[0] && c.omega0_radps == s.omega_radps;
      std::vector<Vec2> pos(std::size_t(p.n_steps() + 1));
      rollout_candidate(s, c, p, pos.data());
      DroneState q = s;
      for (int k = 0; k < p.n_steps(); ++k) {
        q = arc_step(q, c.v_mps, w[std::size_t(k)], p.rollout_dt_s);
        max_err = std::max(max_err, (q.p_m - pos[std::size_t(k + 1)]).norm());
      }
    }
  }
  EXPECT_TRUE(steps_ok && dir_ok && cmd_ok && ends_ok);
  // A ramp reaches its target: from 0 to 4 rad/s at 0.8 rad/s per step in 5 steps, held.
  std::vector<double> w(30);
  turn_rate_profile(0.0, 4.0, 0.8, 30, 10, w.data());
  EXPECT_NEAR(w[0], 0.8, 1e-12);
  EXPECT_NEAR(w[4], 4.0, 1e-12);
  EXPECT_NEAR(w[9], 4.0, 1e-12);
  EXPECT_NEAR(w[10], 3.2, 1e-12);
  EXPECT_NEAR(w[14], 0.0, 1e-12);
}

static void test_rollout() {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double max_err = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    DroneState s;
    s.p_m = {10 * u(rng), 10 * u(rng)};
    s.heading_rad = kPi * u(rng);
    const double v = 5.0 + 5.0 * u(rng), w = 4.0 * u(rng), dt = 0.1;
    const int K = 30, nt = trial % 2 ? 5 : K;
    std::vector<Vec2> p(K + 1), dirs(K);
    rollout_arc(s, v, w, dt, K, nt, p.data(), dirs.data());
    DroneState q = s;
    for (int k = 0; k < K; ++k) {
      q = arc_step(q, v, k < nt ? w : 0.0, dt);
      max_err = std::max(max_err, (q.p_m - p[std::size_t(k + 1)]).norm());
    }
    EXPECT_NEAR(dirs[0].norm(), 1.0, 1e-12);
  }
  EXPECT_TRUE(max_err < 1e-10);
  // Closed form of the G_B chord sum for constant omega:
  // p_K = p_0 + v·dt·Re/Im[ e^{i(a + w dt/2)} (1 - e^{i w dt K}) / (1 - e^{i w dt}) ].
  DroneState s;
  s.heading_rad = 0.7;
  const double v = 8.0, w = 1.3, dt = 0.1;
  const int K = 40;
  std::vector<Vec2> p(K + 1);
  rollout_arc(s, v, w, dt, K, K, p.data(), nullptr);
  using C = std::complex<double>;
  const C I(0.0, 1.0);
  const C z = v * dt * std::exp(I * (0.7 + w * dt / 2)) * (1.0 - std::exp(I * (w * dt * K))) /
              (1.0 - std::exp(I * (w * dt)));
  EXPECT_NEAR(p[K].x(), z.real(), 1e-10);
  EXPECT_NEAR(p[K].y(), z.imag(), 1e-10);
  // Zero turning steps: straight along the heading.
  rollout_arc(s, v, w, dt, K, 0, p.data(), nullptr);
  EXPECT_NEAR(p[K].x(), v * dt * K * std::cos(0.7), 1e-9);
  EXPECT_NEAR(p[K].y(), v * dt * K * std::sin(0.7), 1e-9);
}

int main() {
  test_reachable();
  test_grid();
  test_profiles();
  test_rollout();
  return uvswarm_test::report("test_candidates");
}
