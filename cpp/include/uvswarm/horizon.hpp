#pragma once
/// @file horizon.hpp
/// @brief Unscented horizon prediction: the mean and 2x2 position covariance of a nonlinear
/// model's state at t0 + k dt, k = 0..n-1, from one set of sigma points of (x, P) at t0, each
/// carried along the model's noise-free flow (fx_step(x, dt) composed k times: exact for the
/// constant-turn flows, which compose). Process noise is added by the caller (closed form).
///
/// Cost: (2N+1) n evaluations of fx_step and one Cholesky, against n Cholesky factorisations
/// and (2N+1) n evaluations for n chained UKF predictions; the result is the unscented
/// transform of the n-step map itself (no re-linearisation at every sample).
#include <Eigen/Core>
#include <vector>

#include "uvswarm/types.hpp"
#include "uvswarm/ukf.hpp"

namespace uvswarm {

/// Positions are the state's first two entries. `xh` supplies residual/mean hooks only for the
/// sigma-point draw (the position mean is a plain weighted sum). Appends nothing: resizes the
/// outputs to n.
template <int N, class FxStep>
void unscented_position_horizon(const Eigen::Matrix<double, N, 1>& x,
                                const Eigen::Matrix<double, N, N>& P, FxStep&& fx_step,
                                double dt_s, std::size_t n, const SigmaPointParams& sp,
                                std::vector<Vec2>& mean_m, std::vector<Mat2>& cov_m2,
                                std::vector<Vec2>* mean_v = nullptr) {
  using VecN = Eigen::Matrix<double, N, 1>;
  const UnscentedKalmanFilter<N> ukf(x, P, sp);  // validates P, gives the weights
  auto X = ukf.sigma_points(x, P);
  const auto& Wm = ukf.Wm();
  const auto& Wc = ukf.Wc();
  mean_m.resize(n);
  cov_m2.resize(n);
  if (mean_v) mean_v->resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    if (k > 0)
      for (int i = 0; i < X.cols(); ++i) X.col(i) = fx_step(VecN(X.col(i)), dt_s);
    Vec2 m = Vec2::Zero();
    for (int i = 0; i < X.cols(); ++i) m += Wm(i) * X.col(i).template head<2>();
    Mat2 c = Mat2::Zero();
    for (int i = 0; i < X.cols(); ++i) {
      const Vec2 d = X.col(i).template head<2>() - m;
      c += Wc(i) * d * d.transpose();
    }
    mean_m[k] = m;
    cov_m2[k] = 0.5 * (c + c.transpose());
    if (mean_v) {
      Vec2 v = Vec2::Zero();
      for (int i = 0; i < X.cols(); ++i) v += Wm(i) * X.col(i).template segment<2>(2);
      (*mean_v)[k] = v;
    }
  }
}

}  // namespace uvswarm
