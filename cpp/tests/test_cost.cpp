/// @file test_cost.cpp
/// @brief The seed's cost B(c): weight validation (mu1 > mu2 + mu3 + mu4) and each normalised
/// term against closed forms.
#include <algorithm>
#include <cmath>
#include <vector>
#include <stdexcept>
#include <string>

#include "check_test.hpp"
#include "uvswarm/cost.hpp"

using namespace uvswarm;

static bool throws_mu1(const CostWeights& w) {
  try {
    w.validate();
  } catch (const std::invalid_argument& e) {
    return std::string(e.what()).find("mu1") != std::string::npos;
  }
  return false;
}

int main() {
  CostWeights w;
  w.validate();
  EXPECT_TRUE(throws_mu1({4, 2, 1, 1}));  // mu1 == sum: not strictly greater
  EXPECT_TRUE(throws_mu1({3, 2, 1, 1}));
  EXPECT_THROWS((CostWeights{6, -1, 1, 1}.validate()), std::invalid_argument);
  EXPECT_THROWS((CostWeights{NAN, 1, 1, 1}.validate()), std::invalid_argument);
  CostTerms t{0.1, 0.2, 0.3, 0.4};
  EXPECT_NEAR(t.total(w), 6 * 0.1 + 2 * 0.2 + 0.3 + 0.4, 1e-15);

  // sigma_t: straight at the goal 0, straight away 1, straight at angle psi: psi/pi.
  EXPECT_NEAR(sigma_goal(0.4, 0.0, 0.1, 5, 30, 0.4), 0.0, 1e-15);
  EXPECT_NEAR(sigma_goal(0.4, 0.0, 0.1, 5, 30, 0.4 + kPi), 1.0, 1e-12);
  EXPECT_NEAR(sigma_goal(0.0, 0.0, 0.1, 0, 30, 0.5), 0.5 / kPi, 1e-15);
  // Turning all along from -a to +a symmetric about the goal direction (midpoint sums):
  // omega·dt·K = 2a; mean |theta_k - beta| = a/2 for even K (closed form of the midpoint sum).
  {
    const int K = 20;
    const double a = 0.6, dt = 0.1, om = 2 * a / (dt * K);
    const double s = sigma_goal(-a, om, dt, K, K, 0.0);
    EXPECT_NEAR(s, (a / 2) / kPi, 1e-12);
  }
  // Turn then straight: 5 turning steps of 0.1 rad each from 0, then straight at 0.5 rad,
  // goal at 0.5: sum = sum_k |0.1(k + 1/2) - 0.5| for k < 5 = 1.25 (·1/pi, /30 steps).
  EXPECT_NEAR(sigma_goal(0.0, 1.0, 0.1, 5, 30, 0.5), (0.45 + 0.35 + 0.25 + 0.15 + 0.05) / (30 * kPi),
              1e-12);
  // sigma_h, sigma_d: |wrap| / pi.
  EXPECT_NEAR(sigma_heading(3.0, -3.0), (kTwoPi - 6.0) / kPi, 1e-12);
  EXPECT_NEAR(sigma_direction(1.0, 0.5), 0.5 / kPi, 1e-15);
  EXPECT_NEAR(sigma_heading(kPi / 2, -kPi / 2), 1.0, 1e-15);

  // Preferred speed: cruise far away, the braking speed sqrt(2|a_min|(d - tol)) near the goal.
  KinematicLimits lim;
  EXPECT_NEAR(preferred_speed(100.0, 8.0, 1.0, lim), 8.0, 0.0);
  EXPECT_NEAR(preferred_speed(3.0, 8.0, 1.0, lim), std::sqrt(2 * 6.0 * 2.0), 1e-12);
  EXPECT_NEAR(preferred_speed(0.5, 8.0, 1.0, lim), 0.0, 0.0);
  EXPECT_NEAR(preferred_speed(100.0, 20.0, 1.0, lim), 10.0, 0.0);  // capped at v_max
  // sigma_v: 0 at (v_pref, 0); ½ at omega_max alone; 1 at the farthest speed and omega_max.
  EXPECT_NEAR(sigma_speed(8.0, 0.0, 8.0, lim), 0.0, 0.0);
  EXPECT_NEAR(sigma_speed(8.0, -4.0, 8.0, lim), 0.5, 1e-15);
  EXPECT_NEAR(sigma_speed(0.0, 4.0, 8.0, lim), 1.0, 1e-15);
  EXPECT_NEAR(sigma_speed(10.0, 0.0, 8.0, lim), 0.5 * 2.0 / 8.0, 1e-15);
  EXPECT_NEAR(sigma_speed(4.0, 2.0, 8.0, lim), 0.5 * 0.5 + 0.25, 1e-15);
  // Over a profile: sigma_goal_profile equals sigma_goal for the step profile (omega for
  // n_turn steps, then 0), for random headings, bearings and turn rates.
  {
    double max_d = 0.0;
    for (int i = 0; i < 200; ++i) {
      const double h = -3.0 + 0.03 * i, om = -4.0 + 0.04 * i, beta = 2.5 - 0.025 * i;
      const int nt = i % 31;
      std::vector<double> w(30, 0.0);
      for (int k = 0; k < nt; ++k) w[std::size_t(k)] = om;
      max_d = std::max(max_d, std::abs(sigma_goal_profile(h, w.data(), 0.1, 30, beta) -
                                       sigma_goal(h, om, 0.1, nt, 30, beta)));
    }
    EXPECT_TRUE(max_d < 1e-12);
    // sigma_v over a profile: thirds of speed, mean |omega| and the change from omega_0.
    const std::vector<double> w = {0.8, 1.6, 2.4, 2.4};
    EXPECT_NEAR(sigma_speed_profile(8.0, w.data(), 4, 0.0, 0.8, 8.0, lim),
                (0.0 + 7.2 / 16.0 + 1.0) / 3.0, 1e-15);
    EXPECT_NEAR(sigma_speed_profile(0.0, w.data(), 4, 1.2, 0.8, 8.0, lim),
                (1.0 + 7.2 / 16.0 + 0.5) / 3.0, 1e-15);
    const std::vector<double> z(4, 0.0);
    EXPECT_NEAR(sigma_speed_profile(8.0, z.data(), 4, 0.0, 0.8, 8.0, lim), 0.0, 0.0);
  }
  return uvswarm_test::report("test_cost");
}
