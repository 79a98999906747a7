/// @file ca_linear.cpp
/// @brief Exact linear CA prediction, state-message update and horizon (ca_linear.hpp).
#include "uvswarm/ca_linear.hpp"

#include <Eigen/Cholesky>

#include "uvswarm/check.hpp"

namespace uvswarm {

namespace {
CaMat6 sym6(const CaMat6& m) { return 0.5 * (m + m.transpose()); }
}  // namespace

void ca_predict(CaVec6& x, CaMat6& P, double dt_s, double q_jerk) {
  if (!(dt_s > 0.0)) return;
  const double T = dt_s, T2 = T * T, h = 0.5 * T2;
  // x' = Phi x per axis: p += T v + T²/2 a, v += T a.
  x.head<2>() += T * x.segment<2>(2) + h * x.segment<2>(4);
  x.segment<2>(2) += T * x.segment<2>(4);
  // Phi P Phi^T by block rows then block columns (Phi is block upper triangular).
  CaMat6 A = P;  // A = Phi P
  A.middleRows<2>(0) += T * P.middleRows<2>(2) + h * P.middleRows<2>(4);
  A.middleRows<2>(2) += T * P.middleRows<2>(4);
  CaMat6 B = A;  // B = A Phi^T
  B.middleCols<2>(0) += T * A.middleCols<2>(2) + h * A.middleCols<2>(4);
  B.middleCols<2>(2) += T * A.middleCols<2>(4);
  const double T3 = T2 * T, T4 = T3 * T, T5 = T4 * T;
  const double q[3][3] = {{T5 / 20.0, T4 / 8.0, T3 / 6.0},
                          {T4 / 8.0, T3 / 3.0, T2 / 2.0},
                          {T3 / 6.0, T2 / 2.0, T}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int a = 0; a < 2; ++a) B(2 * i + a, 2 * j + a) += q_jerk * q[i][j];
  P = sym6(B);
}

double ca_update_state(CaVec6& x, CaMat6& P, const Eigen::Vector4d& z,
                       const Eigen::Vector4d& sigma) {
  UVSWARM_CHECK(Eigen::LLT<CaMat6>(sym6(P)).info() == Eigen::Success && P.allFinite(),
                "P must be positive definite (Cholesky failed)");
  Eigen::Matrix4d S = P.topLeftCorner<4, 4>();
  S.diagonal() += sigma.cwiseProduct(sigma);
  const Eigen::Matrix4d Ss = 0.5 * (S + S.transpose());
  Eigen::LLT<Eigen::Matrix4d> llt(Ss);
  UVSWARM_CHECK_DOMAIN(llt.info() == Eigen::Success,
                       "innovation covariance S is not positive definite");
  const Eigen::Matrix<double, 6, 4> PHt = P.leftCols<4>();
  const Eigen::Matrix<double, 6, 4> K = llt.solve(PHt.transpose()).transpose();
  const Eigen::Vector4d nu = z - x.head<4>();
  // Joseph form: I - K H has the columns of -K in its first four and I in its last two.
  CaMat6 IKH = CaMat6::Identity();
  IKH.leftCols<4>() -= K;
  const CaMat6 Pn =
      sym6(IKH * P * IKH.transpose() + K * sigma.cwiseProduct(sigma).asDiagonal() * K.transpose());
  const CaVec6 xn = x + K * nu;
  UVSWARM_CHECK(xn.allFinite(), "updated state has a non-finite entry");
  UVSWARM_CHECK(Pn.allFinite(), "updated covariance has a non-finite entry");
  x = xn;
  P = Pn;
  return nu.dot(llt.solve(nu));
}

void ca_position_horizon(const CaVec6& x, const CaMat6& P, double q_jerk, double dt_s,
                         std::size_t n, std::vector<Vec2>& mean_m, std::vector<Mat2>& cov_m2) {
  mean_m.resize(n);
  cov_m2.resize(n);
  // H P H^T = C0 + tau C1 + tau² C2 + tau³ C3 + tau⁴ C4 with the 2x2 blocks P_ij of P.
  const Mat2 P00 = P.block<2, 2>(0, 0), P01 = P.block<2, 2>(0, 2), P02 = P.block<2, 2>(0, 4);
  const Mat2 P11 = P.block<2, 2>(2, 2), P12 = P.block<2, 2>(2, 4), P22 = P.block<2, 2>(4, 4);
  const Mat2 C0 = 0.5 * (P00 + P00.transpose());
  const Mat2 C1 = P01 + P01.transpose();
  const Mat2 C2 = 0.5 * (P11 + P11.transpose()) + 0.5 * (P02 + P02.transpose());
  const Mat2 C3 = 0.5 * (P12 + P12.transpose());
  const Mat2 C4 = 0.25 * 0.5 * (P22 + P22.transpose());
  const Vec2 p = x.head<2>(), v = x.segment<2>(2), a = x.segment<2>(4);
  for (std::size_t k = 0; k < n; ++k) {
    const double tau = double(k) * dt_s;
    mean_m[k] = p + tau * v + (0.5 * tau * tau) * a;
    Mat2 c = C0 + tau * (C1 + tau * (C2 + tau * (C3 + tau * C4)));
    c.diagonal().array() += q_jerk * tau * tau * tau * tau * tau / 20.0;
    cov_m2[k] = c;
  }
}

}  // namespace uvswarm
