/// @file prediction.cpp
/// @brief Predicted trajectories: interpolation, uncertainty radius, CA and arc extrapolation.
#include "uvswarm/prediction.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>

#include "uvswarm/check.hpp"
#include "uvswarm/kinematics.hpp"

namespace uvswarm {

Vec2 PredictedTrajectory::position_at(double t_s) const {
  UVSWARM_CHECK(!mean_m.empty(), "position_at: empty trajectory");
  check_finite("t_s", t_s);
  const double u = (t_s - t0_s) / dt_s;
  if (u <= 0.0) return mean_m.front();
  const std::size_t k = static_cast<std::size_t>(u);
  if (k + 1 >= mean_m.size()) return mean_m.back();
  const double f = u - double(k);
  return (1.0 - f) * mean_m[k] + f * mean_m[k + 1];
}

double PredictedTrajectory::sigma_radius_m(std::size_t k) const {
  if (cov_m2.empty() || k >= cov_m2.size()) return 0.0;
  // Largest eigenvalue of a symmetric 2x2 in closed form.
  const Mat2& c = cov_m2[k];
  const double a = c(0, 0), d = c(1, 1), b = 0.5 * (c(0, 1) + c(1, 0));
  const double lmax = 0.5 * (a + d) + std::sqrt(0.25 * (a - d) * (a - d) + b * b);
  return std::sqrt(std::max(0.0, lmax));
}

namespace {
constexpr double kMaxSamples = 1e7;  ///< guards against a horizon/dt typo exhausting memory

void check_finite_vec(const char* field, const Vec2& v) {
  UVSWARM_CHECK(v.allFinite(), field << " = (" << v.x() << ", " << v.y()
                                     << ") (allowed: finite values)");
}

}  // namespace

std::size_t prediction_sample_count(double horizon_s, double dt_s) {
  check_positive("dt_s", dt_s);
  check_nonnegative("horizon_s", horizon_s);
  const double n = std::floor(horizon_s / dt_s + 1e-9) + 1.0;
  UVSWARM_CHECK(n <= kMaxSamples, "horizon_s / dt_s = " << horizon_s << " / " << dt_s << " gives "
                                      << n << " samples (allowed: at most " << kMaxSamples << ")");
  return static_cast<std::size_t>(n);
}

PredictedTrajectory extrapolate_constant_acceleration(const Vec2& p_m, const Vec2& v_mps,
                                                      const Vec2& a_mps2, double t0_s,
                                                      double horizon_s, double dt_s) {
  check_finite_vec("p_m", p_m);
  check_finite_vec("v_mps", v_mps);
  check_finite_vec("a_mps2", a_mps2);
  check_finite("t0_s", t0_s);
  PredictedTrajectory out;
  out.t0_s = t0_s;
  out.dt_s = dt_s;
  const std::size_t n = prediction_sample_count(horizon_s, dt_s);
  out.mean_m.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = dt_s * double(k);
    out.mean_m.push_back(p_m + t * v_mps + 0.5 * t * t * a_mps2);  // ρ + T·V + ½T²·a
  }
  return out;
}

PredictedTrajectory extrapolate_arc(const Vec2& p_m, double heading_rad, double v_mps,
                                    double omega_radps, double t0_s, double horizon_s,
                                    double dt_s) {
  check_finite_vec("p_m", p_m);
  check_finite("heading_rad", heading_rad);
  check_finite("v_mps", v_mps);
  check_finite("omega_radps", omega_radps);
  check_finite("t0_s", t0_s);
  PredictedTrajectory out;
  out.t0_s = t0_s;
  out.dt_s = dt_s;
  const std::size_t n = prediction_sample_count(horizon_s, dt_s);
  out.mean_m.reserve(n);
  DroneState s;
  s.p_m = p_m;
  s.heading_rad = heading_rad;
  out.mean_m.push_back(p_m);
  for (std::size_t k = 1; k < n; ++k) {
    s = arc_step(s, v_mps, omega_radps, dt_s);
    out.mean_m.push_back(s.p_m);
  }
  return out;
}

}  // namespace uvswarm
