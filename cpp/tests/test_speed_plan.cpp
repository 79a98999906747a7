/// @file test_speed_plan.cpp
/// @brief UAVF speed plans (speed_plan.hpp, docs §5.21): every candidate's first step lies in
/// the plant's reachable window and the jerk window; its speed profile stays within the speed
/// limits and the plan's acceleration bounds, changes the acceleration by at most j·dt per step
/// (jerk-limited) and never overshoots its target; the roll-out equals iterated arc_step with
/// the per-step speeds (the seed's G_B); the yielding rule in closed-form geometries.
#include <cmath>
#include <random>
#include <vector>

#include "check_test.hpp"
#include "uvswarm/kinematics.hpp"
#include "uvswarm/speed_plan.hpp"

using namespace uvswarm;

static void test_profiles_within_limits() {
  std::mt19937 rng(20260516);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  KinematicLimits lim;
  CandidateParams cp;
  SpeedPlanParams sp;
  const double dt = 0.1, j = 10.0;
  const int K = cp.n_steps();
  int n_cands = 0, n_slow = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    DroneState s;
    s.p_m = Vec2(200.0 * U(rng) - 100.0, 200.0 * U(rng) - 100.0);
    s.heading_rad = 2.0 * kPi * U(rng) - kPi;
    s.v_mps = lim.v_max_mps * U(rng);
    s.omega_radps = 2.0 * U(rng) - 1.0;
    const double a_prev = lim.a_min_mps2 + (lim.a_max_mps2 - lim.a_min_mps2) * U(rng);
    const double v_pref = lim.v_max_mps * U(rng);
    sp.accel_mps2 = 0.5 + 5.5 * U(rng);
    std::vector<Candidate> c;
    const bool may_slow = U(rng) < 0.7;
    const std::size_t n = add_speed_plans(sp, s, lim, dt, cp, a_prev, j, 4.0, 30.0, v_pref,
                                          may_slow, c);
    EXPECT_TRUE(n == c.size() && n >= 1);
    for (const Candidate& x : c) {
      ++n_cands;
      // first step: reachable in one period, and within the jerk window of a_prev (or, when
      // the window leaves the plant's limits, the admissible acceleration nearest to it)
      EXPECT_TRUE(x.v_mps >= std::max(lim.v_min_mps, s.v_mps + lim.a_min_mps2 * dt) - 1e-9);
      EXPECT_TRUE(x.v_mps <= std::min(lim.v_max_mps, s.v_mps + lim.a_max_mps2 * dt) + 1e-9);
      const double a0 = (x.v_mps - s.v_mps) / dt;
      const bool band = x.v_mps <= lim.v_min_mps + 1e-9 || x.v_mps >= lim.v_max_mps - 1e-9;
      EXPECT_TRUE(band || std::abs(a0 - a_prev) <= j * dt + 1e-9 ||
                  std::abs(a0) <= sp.accel_mps2 + 1e-9);
      EXPECT_TRUE(std::abs(x.omega_cmd_radps - s.omega_radps) <=
                  std::min(4.0, 30.0 / std::max(x.v_mps, 1e-6)) * cp.rollout_dt_s + 1e-9);
      if (!may_slow) EXPECT_TRUE(x.v_plan_mps >= std::min(s.v_mps, v_pref) - 1e-9);
      std::vector<double> v(static_cast<std::size_t>(K));
      speed_plan_profile(x, dt, K, v.data());
      EXPECT_NEAR(v[0], x.v_mps, 0.0);
      double a = x.plan_a0_mps2;
      // the current acceleration carries the speed on for at most a_prev²/(2j) + |a_prev|·dt
      // before the jerk-limited approach turns it (j·dt² of discretisation)
      const double carry = a_prev * a_prev / (2.0 * j) + std::abs(a_prev) * dt + j * dt * dt;
      const double lo = std::min(x.v_plan_mps, x.v_mps) - carry;
      const double hi = std::max(x.v_plan_mps, x.v_mps) + carry;
      bool ok_band = true, ok_jerk = true, ok_acc = true, ok_overshoot = true;
      for (int k = 1; k < K; ++k) {
        const double ak = (v[std::size_t(k)] - v[std::size_t(k - 1)]) / dt;
        ok_band = ok_band && v[std::size_t(k)] >= lim.v_min_mps - 1e-9 &&
                  v[std::size_t(k)] <= lim.v_max_mps + 1e-9;
        // the target's last step may land early (less than j·dt to go): only then larger
        // exempt: the step that lands on the target, and the speed band's edges (the plant's
        // v_min / v_max stop the speed whatever the jerk)
        const double vk = v[std::size_t(k)];
        ok_jerk = ok_jerk && (std::abs(ak - a) <= j * dt + 1e-9 ||
                              std::abs(vk - x.v_plan_mps) <= 1e-9 ||
                              vk <= lim.v_min_mps + 1e-9 || vk >= lim.v_max_mps - 1e-9);
        ok_acc = ok_acc && ak >= x.plan_a_lo_mps2 - 1e-9 && ak <= x.plan_a_hi_mps2 + 1e-9;
        ok_overshoot = ok_overshoot && v[std::size_t(k)] >= lo - 1e-6 &&
                       v[std::size_t(k)] <= hi + 1e-6;
        a = ak;
      }
      EXPECT_TRUE(ok_band);
      EXPECT_TRUE(ok_jerk);
      EXPECT_TRUE(ok_acc);
      EXPECT_TRUE(ok_overshoot);
      EXPECT_TRUE(x.plan_a_lo_mps2 >= lim.a_min_mps2 - 1e-12);
      EXPECT_TRUE(x.plan_a_hi_mps2 <= lim.a_max_mps2 + 1e-12 || x.plan_a_hi_mps2 <= a_prev + 1e-12);
      if (x.v_plan_mps < s.v_mps - 1.0) ++n_slow;
      // roll-out: iterated arc_step with the profile's speeds and turn rates
      std::vector<Vec2> p(static_cast<std::size_t>(K + 1));
      rollout_candidate(s, x, cp, p.data());
      std::vector<double> w;
      candidate_profile(x, cp, w);
      DroneState q = s;
      double err = 0.0;
      for (int k = 0; k < K; ++k) {
        q = arc_step(q, v[std::size_t(k)], w[std::size_t(k)], cp.rollout_dt_s);
        err = std::max(err, (q.p_m - p[std::size_t(k + 1)]).norm());
      }
      EXPECT_TRUE(err <= 1e-9);
    }
  }
  EXPECT_TRUE(n_cands > 10000);
  EXPECT_TRUE(n_slow > 1000);  // the slowing plans were exercised
}

static void test_slowing_to_a_stop_lands_on_the_target() {
  KinematicLimits lim;
  CandidateParams cp;
  cp.horizon_s = 10.0;  // long enough to finish the manoeuvre
  SpeedPlanParams sp;
  DroneState s;
  s.v_mps = 8.0;
  std::vector<Candidate> c;
  add_speed_plans(sp, s, lim, 0.1, cp, 0.0, 10.0, 4.0, 30.0, 8.0, true, c);
  bool found = false;
  for (const Candidate& x : c) {
    if (!(x.v_plan_mps == 0.0) || x.omega_radps != 0.0) continue;
    found = true;
    std::vector<double> v(static_cast<std::size_t>(cp.n_steps()));
    speed_plan_profile(x, 0.1, cp.n_steps(), v.data());
    EXPECT_NEAR(v.back(), 0.0, 1e-9);
    // jerk-limited: the deceleration builds up, 0 -> -3 m/s² at 10 m/s³ takes 0.3 s
    EXPECT_NEAR(v[0], 8.0 - 0.1 * 1.0, 1e-9);
    EXPECT_TRUE(v[1] > 8.0 - 0.1 - 0.2 - 1e-9);
    // continuous time-optimal stop 8/3 + 3/10 s ≈ 2.97 s; the discrete one within a period or so
    int k_stop = 0;
    while (k_stop < int(v.size()) && v[std::size_t(k_stop)] > 1e-9) ++k_stop;
    // v[k] is the speed after k + 1 periods
    EXPECT_TRUE((k_stop + 1) * 0.1 >= 2.9 - 1e-9 && (k_stop + 1) * 0.1 <= 3.3);
  }
  EXPECT_TRUE(found);
}

static void test_may_slow() {
  DroneState self;
  self.p_m = Vec2(0.0, 0.0);
  self.heading_rad = 0.0;
  self.v_mps = 8.0;
  auto nb_at = [](Vec2 p, Vec2 v) {
    NeighbourTrack nb;
    nb.p_m = p;
    nb.v_mps = v;
    nb.threat = ThreatState::PotentialDanger;
    nb.msg_age_s = 0.1;
    return nb;
  };
  PlanInput in;
  in.self = self;
  std::vector<NeighbourTrack> nbs;
  in.neighbours = &nbs;
  nbs = {nb_at(Vec2(40.0, -20.0), Vec2(0.0, 8.0))};  // it reaches (40, 0) in 2.5 s, I in 5 s
  EXPECT_TRUE(speed_plan_may_slow(in));
  nbs = {nb_at(Vec2(20.0, -40.0), Vec2(0.0, 8.0))};  // I reach (20, 0) first: go on
  EXPECT_TRUE(!speed_plan_may_slow(in));
  nbs = {nb_at(Vec2(40.0, 0.5), Vec2(-8.0, 0.0))};  // head-on: slowing resolves nothing
  EXPECT_TRUE(!speed_plan_may_slow(in));
  nbs = {nb_at(Vec2(40.0, -20.0), Vec2(0.0, 0.0))};  // at rest
  EXPECT_TRUE(!speed_plan_may_slow(in));
  nbs[0].threat = ThreatState::Safe;  // nothing threatening: no yielding
  EXPECT_TRUE(!speed_plan_may_slow(in));
  SpeedPlanParams sp;
  nbs = {nb_at(Vec2(40.0, -20.0), Vec2(0.0, 8.0))};
  EXPECT_TRUE(speed_plan_wanted(sp, in));
  nbs[0].msg_age_s = 0.6;  // a stale link (lossy, late): the neighbour's plan is not known
  EXPECT_TRUE(!speed_plan_wanted(sp, in));
  nbs[0].msg_age_s = HUGE_VAL;  // a UV-only track: overtake it, do not follow it
  EXPECT_TRUE(!speed_plan_wanted(sp, in));
  sp.enabled = 0;
  nbs[0].msg_age_s = 0.1;
  EXPECT_TRUE(!speed_plan_wanted(sp, in));
}

static void test_bad_params() {
  auto throws = [](SpeedPlanParams p) {
    try {
      p.validate();
    } catch (const std::invalid_argument&) {
      return true;
    }
    return false;
  };
  SpeedPlanParams p;
  EXPECT_TRUE(!throws(p));
  p.accel_mps2 = 0.0;
  EXPECT_TRUE(throws(p));
  p = SpeedPlanParams();
  p.n_levels = 1;
  EXPECT_TRUE(throws(p));
  p = SpeedPlanParams();
  p.lookahead_s = NAN;
  EXPECT_TRUE(throws(p));
  p = SpeedPlanParams();
  p.enabled = 2;
  EXPECT_TRUE(throws(p));
}

int main() {
  test_profiles_within_limits();
  test_slowing_to_a_stop_lands_on_the_target();
  test_may_slow();
  test_bad_params();
  return uvswarm_test::report("test_speed_plan");
}
