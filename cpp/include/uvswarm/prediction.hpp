#pragma once
/// @file prediction.hpp
/// @brief A predicted trajectory: means and covariances at t0 + k·dt, k = 0..n-1.
///
/// Produced by the UKF track manager (ukf issue) or by constant-acceleration extrapolation;
/// consumed by the virtual-fence threat assessment and the planners.
#include <vector>

#include "uvswarm/types.hpp"

namespace uvswarm {

struct PredictedTrajectory {
  double t0_s = 0.0;            ///< time of sample 0 [s]
  double dt_s = 0.1;            ///< sample spacing [s]
  std::vector<Vec2> mean_m;     ///< predicted positions [m]
  std::vector<Mat2> cov_m2;     ///< position covariances [m²] (same length as mean_m, or empty)

  std::size_t size() const { return mean_m.size(); }
  /// Horizon covered [s].
  double horizon_s() const { return mean_m.empty() ? 0.0 : dt_s * double(mean_m.size() - 1); }
  /// Linear interpolation of the mean at time t (clamped to the ends).
  Vec2 position_at(double t_s) const;
  /// 1-sigma radius of the largest covariance eigenvalue at sample k (0 when no covariances).
  double sigma_radius_m(std::size_t k) const;
};

/// Samples k = 0..n-1 of a trajectory covering horizon_s at dt_s: n = floor(horizon/dt) + 1.
/// Throws std::invalid_argument for dt_s <= 0, horizon_s < 0 or n > 1e7 (a horizon/dt typo such
/// as 1e7 s / 0.1 s would otherwise exhaust memory: bad_alloc).
std::size_t prediction_sample_count(double horizon_s, double dt_s);

/// Constant-acceleration extrapolation (seed: rho(k) = rho(k-1) + T·V + ½T²·a,
/// V(k) = V(k-1) + T·a) with zero covariance: the fallback predictor.
PredictedTrajectory extrapolate_constant_acceleration(const Vec2& p_m, const Vec2& v_mps,
                                                      const Vec2& a_mps2, double t0_s,
                                                      double horizon_s, double dt_s);

/// Constant-turn extrapolation of a unicycle (the own drone's planned motion at fixed v, omega).
PredictedTrajectory extrapolate_arc(const Vec2& p_m, double heading_rad, double v_mps,
                                    double omega_radps, double t0_s, double horizon_s,
                                    double dt_s);

}  // namespace uvswarm
