/// @file test_ukf_numerics.cpp
/// @brief UKF numerics: the covariance stays symmetric positive definite over 1e6 steps, bearing
/// wrap, bad input leaves the state untouched, sigma points and Cholesky recovery. (The
/// closed-form checks are in test_ukf.cpp.)
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <random>

#include "check_test.hpp"
#include "uvswarm/ca_model.hpp"

using namespace uvswarm;

namespace {

double rel_err(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / std::max(b.norm(), 1e-300);
}


// Covariance stays symmetric PD over 1e6 steps with a tiny process noise.
template <int D>
void test_long_run_pd(long steps, double q) {
  using VecN = typename CaUkf<D>::VecN;
  using MatN = typename CaUkf<D>::MatN;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0.0, 1.0);
  CaUkf<D> f(VecN::Zero(), MatN::Identity(), q, 0.1);
  const Eigen::Matrix<double, D, D> R = Eigen::Matrix<double, D, D>::Identity() * 0.01;
  bool ok = true;
  double min_eig = HUGE_VAL;
  for (long k = 0; k < steps && ok; ++k) {
    f.predict();
    Eigen::Matrix<double, D, 1> z;
    for (int a = 0; a < D; ++a) z(a) = 0.1 * g(rng);
    f.update_position(z, R);
    if (k % 10000 == 0 || k == steps - 1) {
      const MatN& P = f.P();
      ok = P.allFinite() && (P - P.transpose()).cwiseAbs().maxCoeff() == 0.0;
      Eigen::SelfAdjointEigenSolver<MatN> es(P);
      min_eig = std::min(min_eig, es.eigenvalues().minCoeff());
      ok = ok && es.eigenvalues().minCoeff() > 0.0;
    }
  }
  EXPECT_TRUE(ok);
  EXPECT_TRUE(min_eig > 0.0);
  EXPECT_TRUE(f.ukf().jitter_count() == 0);
  std::cout << "  D=" << D << " steps=" << steps << " q=" << q << " min eig(P)=" << min_eig
            << " jitter=" << f.ukf().jitter_count() << "\n";
}

// Neighbour at bearing ~ +pi, measurement just across the cut at -pi + 0.01.
void test_bearing_wrap() {
  using VecN = CaUkf2::VecN;
  VecN x0 = VecN::Zero();
  x0(0) = -10.0;
  x0(1) = 0.01;  // bearing ~ pi - 0.001
  CaUkf2 f(x0, CaUkf2::MatN::Identity() * 0.5, 1.0, 0.1);
  const Vec2 z(10.0, -kPi + 0.01);  // true bearing pi + 0.01 (wrapped)
  const Mat2 R = Vec2(0.01, 1e-4).asDiagonal();
  f.update_range_bearing(z, R, Vec2::Zero());
  const double b = std::atan2(f.x()(1), f.x()(0));
  EXPECT_TRUE(std::abs(wrap_angle(b - z(1))) < 0.011);  // moved towards z across the cut
  EXPECT_TRUE(std::abs(f.x()(0) + 10.0) < 0.1);          // not flipped to the other side
  EXPECT_TRUE(f.x()(1) < 0.0);                           // now slightly below the axis
  // the weighted circular mean of angles straddling the cut
  Eigen::Matrix<double, 2, 3> Z;
  Z << 1, 1, 1, kPi - 0.1, -kPi + 0.1, kPi;
  const Eigen::Vector3d w(0.25, 0.25, 0.5);
  EXPECT_NEAR(std::abs(RangeBearingModel<2>::mean(Z, w)(1)), kPi, 1e-12);
}

void test_bad_input_keeps_state() {
  CaUkf2 f(CaUkf2::VecN::Zero(), CaUkf2::MatN::Identity(), 1.0, 0.1);
  f.predict();
  const CaUkf2::VecN x = f.x();
  const CaUkf2::MatN P = f.P();
  EXPECT_THROWS(f.update_position(Vec2(NAN, 0.0), Mat2::Identity()), std::invalid_argument);
  EXPECT_THROWS(f.update_position(Vec2(1.0, 0.0), -Mat2::Identity()), std::invalid_argument);
  Mat2 Ra;
  Ra << 1, 0.5, 0.4, 1;
  EXPECT_THROWS(f.update_position(Vec2(1.0, 0.0), Ra), std::invalid_argument);
  EXPECT_THROWS(f.predict(-0.1), std::invalid_argument);
  EXPECT_THROWS(f.predict(NAN), std::invalid_argument);
  EXPECT_THROWS(f.update_range_bearing(Vec2(1, 0), Mat2::Identity(), Vec2(NAN, 0)),
                std::invalid_argument);
  EXPECT_THROWS(f.update_range(1.0, 0.0, Vec2::Zero()), std::invalid_argument);
  EXPECT_TRUE(f.x() == x && f.P() == P);
  EXPECT_THROWS(CaUkf2(CaUkf2::VecN::Zero(), CaUkf2::MatN::Identity(), 0.0, 0.1),
                std::invalid_argument);
  EXPECT_THROWS(CaUkf2(CaUkf2::VecN::Zero(), -CaUkf2::MatN::Identity(), 1.0, 0.1),
                std::invalid_argument);
  SigmaPointParams sp;
  sp.alpha = 0.0;
  EXPECT_THROWS(CaUkf2(CaUkf2::VecN::Zero(), CaUkf2::MatN::Identity(), 1.0, 0.1, sp),
                std::invalid_argument);
}

// Sigma points: mean and covariance reproduced; semi-definite P recovers with jitter;
// an indefinite P throws std::domain_error.
void test_sigma_points_and_recovery() {
  using F = UnscentedKalmanFilter<6>;
  SigmaPointParams sp;
  sp.alpha = 0.5;
  sp.kappa = -3.0;
  F f(F::VecN::Ones(), F::MatN::Identity(), sp);
  F::MatN A = F::MatN::Random();
  const F::MatN P = A * A.transpose() + F::MatN::Identity();
  const F::VecN x = F::VecN::Random();
  const F::SigmaN X = f.sigma_points(x, P);
  const F::VecN m = X * f.Wm();
  F::MatN C = F::MatN::Zero();
  for (int i = 0; i < F::kS; ++i) C += f.Wc()(i) * (X.col(i) - m) * (X.col(i) - m).transpose();
  C -= (1.0 - sp.alpha * sp.alpha + sp.beta) * (X.col(0) - m) * (X.col(0) - m).transpose();
  EXPECT_TRUE(rel_err(m, x) < 1e-12);
  EXPECT_TRUE(rel_err(C, P) < 1e-12);
  EXPECT_NEAR(f.Wm().sum(), 1.0, 1e-12);
  F::MatN Psd = F::MatN::Identity();
  Psd(5, 5) = 0.0;  // semi-definite
  bool jit = false;
  f.sigma_points(x, Psd, &jit);
  EXPECT_TRUE(jit);
  // generic predict: a non-PSD / asymmetric / NaN Q is rejected, the state untouched
  F g(F::VecN::Ones(), F::MatN::Identity());
  auto fx = [](const F::VecN& v) { return v; };
  F::MatN Qbad = F::MatN::Identity() * 1e-3;
  Qbad(2, 2) = -1e-3;
  EXPECT_THROWS(g.predict(fx, Qbad), std::invalid_argument);
  Qbad = F::MatN::Zero();
  Qbad(0, 1) = 1e-3;
  EXPECT_THROWS(g.predict(fx, Qbad), std::invalid_argument);
  Qbad(0, 1) = NAN;
  EXPECT_THROWS(g.predict(fx, Qbad), std::invalid_argument);
  EXPECT_TRUE(g.x() == F::VecN::Ones() && g.P() == F::MatN::Identity());
  F::MatN Qpsd = F::MatN::Zero();
  Qpsd(0, 0) = 1.0;  // singular PSD is fine
  g.predict(fx, Qpsd);
  EXPECT_NEAR(g.P()(0, 0), 2.0, 1e-12);
  F::MatN Pind = F::MatN::Identity();
  Pind(5, 5) = -1.0;
  EXPECT_THROWS(f.sigma_points(x, Pind), std::domain_error);
}

}  // namespace

int main() {
  test_long_run_pd<2>(1000000, 1e-12);
  test_long_run_pd<3>(300000, 1e-12);
  test_bearing_wrap();
  test_bad_input_keeps_state();
  test_sigma_points_and_recovery();
  return uvswarm_test::report("test_ukf_numerics");
}
