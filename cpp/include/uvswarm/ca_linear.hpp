#pragma once
/// @file ca_linear.hpp
/// @brief Exact linear-Gaussian operations of the 2D constant-acceleration track (issue 10):
/// the prediction, the Kalman update by a broadcast state message, and the closed-form
/// horizon of position means and covariances. Light header (no UKF).
///
/// The CA model is linear (ca_model.hpp: x' = Phi(T) x + w, w ~ N(0, Q(T))) and a state message
/// z = [p, v] + n, n ~ N(0, R), is a linear measurement z = H x + n with H = [I4 0]. For a linear
/// model the unscented transform is exact, so the UKF's predict and state-message update equal
/// these closed forms up to round-off (tests: cpp/tests/test_ca_linear.cpp against the UKF,
/// tests/test_ca_linear_oracle.py against filterpy's KalmanFilter). docs/algorithm.md,
/// "Performance: exact linear update, closed-form horizon, reachability bound".
#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "uvswarm/types.hpp"

namespace uvswarm {

using CaVec6 = Eigen::Matrix<double, 6, 1>;
using CaMat6 = Eigen::Matrix<double, 6, 6>;

/// x <- Phi(dt) x, P <- sym(Phi P Phi^T + Q(dt, q_jerk)) (white-jerk Q, ca_model.hpp); dt >= 0.
void ca_predict(CaVec6& x, CaMat6& P, double dt_s, double q_jerk);

/// Kalman update by z = [p, v] with R = diag(sigma^2), Joseph form
/// P+ = (I - K H) P (I - K H)^T + K R K^T, K = P H^T S^-1, S = H P H^T + R (solved with the
/// Cholesky factor of S). Returns the normalised innovation squared nu^T S^-1 nu.
/// Throws std::invalid_argument when P is not positive definite (as the UKF's constructor
/// does), std::domain_error when S is not, and leaves x, P untouched in both cases.
double ca_update_state(CaVec6& x, CaMat6& P, const Eigen::Vector4d& z,
                       const Eigen::Vector4d& sigma);

/// Closed-form horizon of a CA track from (x, P) at t0: for tau_k = k dt, k = 0..n-1,
/// mean_k = p + tau v + tau^2/2 a and cov_k = H(tau) P H(tau)^T + q tau^5/20 I with
/// H(tau) = [I, tau I, tau^2/2 I] (the position block of Phi(tau) P Phi(tau)^T + Q(tau):
/// Phi and Q compose exactly, so this equals n chained one-step predictions up to round-off).
/// Resizes the outputs to n (their capacity is reused).
void ca_position_horizon(const CaVec6& x, const CaMat6& P, double q_jerk, double dt_s,
                         std::size_t n, std::vector<Vec2>& mean_m, std::vector<Mat2>& cov_m2);

}  // namespace uvswarm
