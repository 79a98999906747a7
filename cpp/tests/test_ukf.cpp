/// @file test_ukf.cpp
/// @brief UKF against closed forms: a linear model must reproduce the exact Kalman filter; the
/// white-jerk Q against numerical integration. (Long runs, bearing wrap, bad input and sigma-point
/// numerics are in test_ukf_numerics.cpp: two units, so that they compile in parallel.)
#include <Eigen/LU>
#include <algorithm>
#include <random>

#include "check_test.hpp"
#include "uvswarm/ca_model.hpp"

using namespace uvswarm;

namespace {

double rel_err(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / std::max(b.norm(), 1e-300);
}


// The UT is exact for linear models: CA filter + position measurements == textbook KF.
template <int D>
void test_linear_matches_kalman() {
  using M = ConstantAccelerationModel<D>;
  using VecN = typename M::VecN;
  using MatN = typename M::MatN;
  std::mt19937_64 rng(42);
  std::normal_distribution<double> g(0.0, 1.0);
  VecN x0 = VecN::Zero();
  MatN P0 = MatN::Identity() * 4.0;
  const double q = 0.7, dt = 0.1;
  CaUkf<D> f(x0, P0, q, dt);
  VecN x = x0;
  MatN P = P0;
  Eigen::Matrix<double, D, 3 * D> H = Eigen::Matrix<double, D, 3 * D>::Zero();
  H.template leftCols<D>().setIdentity();
  const Eigen::Matrix<double, D, D> R = Eigen::Matrix<double, D, D>::Identity() * 0.25;
  double worst = 0.0;
  for (int k = 0; k < 500; ++k) {
    const double T = (k % 7 == 0) ? 0.35 : dt;  // irregular steps too
    f.predict(T);
    x = M::Phi(T) * x;
    P = M::Phi(T) * P * M::Phi(T).transpose() + M::Q(T, q);
    Eigen::Matrix<double, D, 1> z;
    for (int a = 0; a < D; ++a) z(a) = 3.0 * std::sin(0.01 * k + a) + 0.5 * g(rng);
    f.update_position(z, R);
    const Eigen::Matrix<double, D, D> S = H * P * H.transpose() + R;
    const Eigen::Matrix<double, 3 * D, D> K = P * H.transpose() * S.inverse();
    x = x + K * (z - H * x);
    P = symmetrised(MatN(P - K * S * K.transpose()));
    worst = std::max({worst, rel_err(f.x(), x), rel_err(f.P(), P)});
  }
  EXPECT_TRUE(worst < 1e-10);
}

// Q(T) = int_0^T Phi(s) G G^T Phi(s)^T q ds, G = e_jerk: Simpson with 2000 panels.
void test_Q_closed_form() {
  using M = ConstantAccelerationModel<2>;
  const double T = 0.8, q = 2.5;
  M::MatN Qn = M::MatN::Zero();
  const int n = 2000;
  for (int i = 0; i <= n; ++i) {
    const double s = T * i / n;
    const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    M::MatN G = M::MatN::Zero();
    G(4, 4) = 1.0;
    G(5, 5) = 1.0;
    Qn += w * M::Phi(s) * G * M::Phi(s).transpose();
  }
  Qn *= q * T / (3.0 * n);
  EXPECT_TRUE(rel_err(M::Q(T, q), Qn) < 1e-12);
  // and Phi composes: Phi(a) Phi(b) = Phi(a + b)
  EXPECT_TRUE(rel_err(M::Phi(0.3) * M::Phi(0.5), M::Phi(0.8)) < 1e-15);
}

}  // namespace

int main() {
  test_linear_matches_kalman<2>();
  test_linear_matches_kalman<3>();
  test_Q_closed_form();
  return uvswarm_test::report("test_ukf");
}
