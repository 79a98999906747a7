/// @file test_ct_horizon.cpp
/// @brief ct_mode_position_horizon (ct_horizon.hpp, issue 10) equals the generic unscented
/// horizon of horizon.hpp with the IMM's CT flow and decays bit for bit, on random states
/// (turn rates from 0 through the series branch |omega T| < 1e-3 to 3 rad/s, random
/// covariances, decays, sample spacings and lengths), and rejects a bad covariance the same way.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <random>
#include <stdexcept>

#include "check_test.hpp"
#include "uvswarm/ct_horizon.hpp"
#include "uvswarm/ct_horizon_generic.hpp"
#include "uvswarm/horizon.hpp"
#include "uvswarm/imm.hpp"

using namespace uvswarm;

namespace {

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

/// The reference: horizon.hpp's generic template with the closure imm_tracker.cpp used.
void reference(const Vec7& x, const Mat7& P, double f_a, double f_w, double dt, std::size_t n,
               std::vector<Vec2>& m, std::vector<Mat2>& c, std::vector<Vec2>& v) {
  ct_mode_position_horizon_generic(x, P, f_a, f_w, dt, n, m, c, v);
}

}  // namespace

int main() {
  std::mt19937_64 rng(20261216);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int cases = 0, mismatches = 0;
  for (int trial = 0; trial < 400; ++trial) {
    Vec7 x;
    for (int i = 0; i < 7; ++i) x(i) = 20.0 * g(rng);
    const int regime = trial % 4;  // omega: 0, tiny (series branch), moderate, fast
    x(6) = regime == 0 ? 0.0 : regime == 1 ? 1e-4 * g(rng) : regime == 2 ? 0.5 * g(rng) : 3.0 * g(rng);
    Eigen::Matrix<double, 7, 7> A;
    for (int i = 0; i < 7; ++i)
      for (int j = 0; j < 7; ++j) A(i, j) = g(rng);
    const double scale = std::pow(10.0, -4.0 + 5.0 * u(rng));
    Mat7 P = scale * (A * A.transpose()) + 1e-6 * Mat7::Identity();
    if (regime == 1) {  // sigma points stay in the series branch: omega's spread ~1e-5
      P.row(6) *= 1e-5;
      P.col(6) *= 1e-5;
    }
    P = symmetrised(P);
    const double f_a = trial % 5 == 0 ? 1.0 : std::exp(-u(rng));
    const double f_w = trial % 7 == 0 ? 1.0 : std::exp(-u(rng));
    const double dt = trial % 3 == 0 ? 0.1 : 0.01 + 0.5 * u(rng);
    const std::size_t n = std::size_t(1 + trial % 41);
    std::vector<Vec2> m0, v0, m1, v1;
    std::vector<Mat2> c0, c1;
    reference(x, P, f_a, f_w, dt, n, m0, c0, v0);
    ct_mode_position_horizon(x, P, f_a, f_w, dt, n, m1, c1, v1);
    ++cases;
    if (!(same_bits(m0, m1) && same_bits(c0, c1) && same_bits(v0, v1))) ++mismatches;
  }
  EXPECT_TRUE(cases == 400);
  EXPECT_TRUE(mismatches == 0);
  if (mismatches) std::cerr << mismatches << " of " << cases << " cases differ\n";
  // Sixth pass: sigma points with bitwise-equal turn rates share their sines and cosines.
  // A turn rate uncorrelated with some state components (a new track; P's row 6 zero there)
  // gives such points; also omega = -0 at the centre (its +-0 columns have other bits).
  int dup_cases = 0, dup_mismatches = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Vec7 x;
    for (int i = 0; i < 7; ++i) x(i) = 20.0 * g(rng);
    x(6) = trial % 5 == 0 ? -0.0 : trial % 5 == 1 ? 1e-4 * g(rng) : 1.5 * g(rng);
    // P = B B^T, B lower triangular with B(6, j) = 0 for j < m: omega is uncorrelated with
    // components 0..m-1, so the Cholesky factor's row 6 is exactly zero in those columns
    Eigen::Matrix<double, 7, 7> B = Eigen::Matrix<double, 7, 7>::Zero();
    for (int i = 0; i < 7; ++i) {
      for (int j = 0; j < i; ++j) B(i, j) = g(rng);
      B(i, i) = 0.2 + std::abs(g(rng));
    }
    const int m = 1 + trial % 6;
    for (int j = 0; j < m; ++j) B(6, j) = 0.0;
    Mat7 P = std::pow(10.0, -3.0 + 4.0 * u(rng)) * (B * B.transpose()) + 1e-6 * Mat7::Identity();
    if (trial % 5 == 1) {
      P.row(6) *= 1e-5;
      P.col(6) *= 1e-5;
    }
    P = symmetrised(P);
    const UnscentedKalmanFilter<7> ukf(x, P);
    const auto S = ukf.sigma_points(x, P);
    int same = 0;
    for (int i = 1; i < 15; ++i) same += std::memcmp(&S(6, i), &S(6, 0), sizeof(double)) == 0;
    dup_cases += same > 0;
    const double f_a = std::exp(-u(rng)), f_w = trial % 3 == 0 ? 1.0 : std::exp(-u(rng));
    const double dt = 0.01 + 0.3 * u(rng);
    const std::size_t n = std::size_t(2 + trial % 40);
    std::vector<Vec2> m0, v0, m1, v1;
    std::vector<Mat2> c0, c1;
    reference(x, P, f_a, f_w, dt, n, m0, c0, v0);
    ct_mode_position_horizon(x, P, f_a, f_w, dt, n, m1, c1, v1);
    if (!(same_bits(m0, m1) && same_bits(c0, c1) && same_bits(v0, v1))) ++dup_mismatches;
  }
  EXPECT_TRUE(dup_cases >= 150);  // the shared-trig path is exercised
  EXPECT_TRUE(dup_mismatches == 0);
  if (dup_mismatches) std::cerr << dup_mismatches << " of 200 shared-turn-rate cases differ\n";
  // outputs are resized, not appended to
  std::vector<Vec2> m(50, Vec2(1, 1)), v;
  std::vector<Mat2> c(3);
  ct_mode_position_horizon(Vec7::Zero(), Mat7::Identity(), 1.0, 1.0, 0.1, 31, m, c, v);
  EXPECT_TRUE(m.size() == 31 && c.size() == 31 && v.size() == 31);
  // a non-positive-definite covariance or a non-finite state is rejected as by the UKF
  Mat7 bad = Mat7::Identity();
  bad(3, 3) = -1.0;
  EXPECT_THROWS(ct_mode_position_horizon(Vec7::Zero(), bad, 1.0, 1.0, 0.1, 31, m, c, v),
                std::invalid_argument);
  Vec7 nan_x = Vec7::Zero();
  nan_x(2) = std::nan("");
  EXPECT_THROWS(ct_mode_position_horizon(nan_x, Mat7::Identity(), 1.0, 1.0, 0.1, 31, m, c, v),
                std::invalid_argument);
  return uvswarm_test::report("test_ct_horizon");
}
