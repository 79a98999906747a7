/// @file test_ct_reach.cpp
/// @brief ct_mode_bounds (ct_reach.hpp, issue 10 fifth pass) holds the CT-mode horizon it
/// bounds: on thousands of random states (turn rates 0 to 5 rad/s, strong and weak turn-rate
/// correlations, covariances from 1e-8 to 1e4 in scale, decays 0 / 0.5 / 3 s, spacings
/// 0.05-0.25 s, 2-61 samples; every pair by Taylor, every pair flown exactly, and the
/// simulator's threshold) every sample's mean lies within e of ref and cov - C has its largest
/// eigenvalue below the slack; a covariance that is not positive definite throws as the
/// horizon does. An independent oracle: ct_mode_position_horizon (bitwise the generic unscented
/// horizon, test_ct_horizon.cpp) plus the closed-form noise of turn_track_trajectory_into.
#include <cmath>
#include <random>
#include <stdexcept>

#include "check_test.hpp"
#include "uvswarm/ct_horizon.hpp"
#include "uvswarm/ct_reach.hpp"

using namespace uvswarm;

namespace {

double lambda_max(const Mat2& C) {
  const double h = 0.5 * (C(0, 0) - C(1, 1)), b = 0.5 * (C(0, 1) + C(1, 0));
  return 0.5 * (C(0, 0) + C(1, 1)) + std::sqrt(h * h + b * b);
}

struct Case {
  Vec7 x;
  Mat7 P;
  double f_a, f_w, dt;
  std::size_t n;
};

Case random_case(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Case c;
  for (int i = 0; i < 7; ++i) c.x(i) = 5.0 * g(rng);
  const double w_scale[4] = {0.0, 1e-4, 0.5, 5.0};
  c.x(6) = w_scale[rng() % 4] * (2.0 * u(rng) - 1.0);
  Mat7 A;
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 7; ++j) A(i, j) = g(rng) * std::pow(10.0, -2.0 * u(rng));
  if (rng() % 2) {  // the simulator's far tracks: turn rate weakly correlated, about 1 rad/s
    A.row(6) *= 0.05;
    A(6, 6) = 1.0;
  }
  const double scale = std::pow(10.0, -8.0 + 12.0 * u(rng));
  c.P = scale * A * A.transpose() + 1e-12 * Mat7::Identity();
  c.P = (0.5 * (c.P + c.P.transpose())).eval();
  const double taus[3] = {0.0, 0.5, 3.0}, dts[3] = {0.05, 0.1, 0.25};
  c.dt = dts[rng() % 3];
  const double ta = taus[rng() % 3], tw = taus[rng() % 3];
  c.f_a = ta > 0.0 ? std::exp(-c.dt / ta) : 1.0;
  c.f_w = tw > 0.0 ? std::exp(-c.dt / tw) : 1.0;
  c.n = 2 + rng() % 60;
  return c;
}

int g_claims = 0;

/// One case against the horizon; returns false on a violation (printed).
bool holds(const Case& c, double exact_rotation, double q_jerk, double q_omega) {
  std::vector<Vec2> mean, vel;
  std::vector<Mat2> cov;
  ct_mode_position_horizon(c.x, c.P, c.f_a, c.f_w, c.dt, c.n, mean, cov, vel);
  std::vector<CtSampleBound> b;
  CtReachScale s;
  if (!ct_mode_bounds(c.x, c.P, q_jerk, q_omega, c.f_a, c.f_w, c.dt, c.n, exact_rotation, b, s))
    return true;  // no claim is never wrong
  ++g_claims;
  for (std::size_t k = 0; k < c.n; ++k) {
    const double t = c.dt * double(k), t5 = std::pow(t, 5) / 20.0;
    Mat2 Ck = cov[k];
    if (k > 0) {
      const Vec2 jv(-vel[k].y(), vel[k].x());
      Ck += q_jerk * t5 * Mat2::Identity() + q_omega * t5 * jv * jv.transpose();
    }
    Mat2 C;
    C << b[k].c00, b[k].c01, b[k].c01, b[k].c11;
    // round-off allowance: far below the envelope's 1e-8 relative margins
    const double mag = 1.0 + mean[k].norm() + s.v_max * t + s.a_max * t * t;
    const double tol_m = 1e-10 * mag, tol_m2 = 1e-9 * (lambda_max(Ck) + 1e-12 + mag * 1e-4);
    const double de = (mean[k] - b[k].ref_m).norm() - b[k].e_m;
    const double dl = lambda_max(Ck - C) - b[k].slack_m2;
    if (de > tol_m || dl > tol_m2) {
      std::printf("violation k=%zu/%zu: mean off by %.3g (tol %.3g), cov excess %.3g (tol %.3g)\n",
                  k, c.n, de, tol_m, dl, tol_m2);
      return false;
    }
  }
  return true;
}

}  // namespace

int main() {
  std::mt19937_64 rng(20261216);
  int cases = 0, bad = 0;
  const double thresholds[3] = {0.0, kCtExactPairRotation, HUGE_VAL};
  for (int t = 0; t < 3000; ++t) {
    const Case c = random_case(rng);
    const double th = thresholds[t % 3];
    const double q_omega = (t % 5 == 0) ? 0.0 : 2.0;
    ++cases;
    if (!holds(c, th, 0.3, q_omega)) ++bad;
  }
  EXPECT_TRUE(bad == 0);
  EXPECT_TRUE(g_claims >= cases * 9 / 10);  // finite states: a claim is expected (not vacuous)
  std::printf("%d random CT states, %d claims, %d violations\n", cases, g_claims, bad);
  // the bound is tight where nothing turns: a quiet straight track's sigma within 1 %
  {
    Case c;
    c.x << 0, 0, 5, 0, 0, 0, 0;
    c.P = 0.01 * Mat7::Identity();
    c.P(6, 6) = 1e-6;
    c.f_a = c.f_w = std::exp(-0.2);
    c.dt = 0.1;
    c.n = 31;
    std::vector<Vec2> mean, vel;
    std::vector<Mat2> cov;
    ct_mode_position_horizon(c.x, c.P, c.f_a, c.f_w, c.dt, c.n, mean, cov, vel);
    std::vector<CtSampleBound> b;
    CtReachScale s;
    EXPECT_TRUE(ct_mode_bounds(c.x, c.P, 0.0, 0.0, c.f_a, c.f_w, c.dt, c.n, HUGE_VAL, b, s));
    Mat2 C;
    C << b.back().c00, b.back().c01, b.back().c01, b.back().c11;
    EXPECT_TRUE(std::sqrt(lambda_max(C) + b.back().slack_m2) <=
                   1.01 * std::sqrt(lambda_max(cov.back())));
  }
  // not positive definite: throws like the horizon (the envelope turns it into "no claim")
  {
    Vec7 x = Vec7::Zero();
    Mat7 P = Mat7::Identity();
    P(3, 3) = -1.0;
    std::vector<CtSampleBound> b;
    CtReachScale s;
    bool threw = false;
    try {
      ct_mode_bounds(x, P, 0.3, 2.0, 1.0, 1.0, 0.1, 10, kCtExactPairRotation, b, s);
    } catch (const std::invalid_argument&) {
      threw = true;
    }
    EXPECT_TRUE(threw);
  }
  return uvswarm_test::report("test_ct_reach");
}
