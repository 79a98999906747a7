/// @file cost.cpp
/// @brief Seed cost B(c) terms, each normalised to [0, 1].
#include "uvswarm/cost.hpp"

#include <algorithm>
#include <cmath>

#include "uvswarm/check.hpp"
#include "uvswarm/histogram.hpp"

namespace uvswarm {

void CostWeights::validate() const {
  check_range("mu1", mu1, 0.0, 1e3);
  check_range("mu2", mu2, 0.0, 1e3);
  check_range("mu3", mu3, 0.0, 1e3);
  check_range("mu4", mu4, 0.0, 1e3);
  UVSWARM_CHECK(mu1 > mu2 + mu3 + mu4, "mu1 = " << mu1 << " must exceed mu2 + mu3 + mu4 = "
                                                << (mu2 + mu3 + mu4) << " (seed: goal first)");
}

double sigma_goal(double heading_rad, double omega_radps, double dt_s, int n_turn_steps,
                  int n_steps, double goal_bearing_rad) {
  if (n_steps <= 0) return 0.0;
  const int nt = std::clamp(n_turn_steps, 0, n_steps);
  double sum = 0.0;
  for (int k = 0; k < nt; ++k)
    sum += std::abs(wrap_near(heading_rad + omega_radps * dt_s * (k + 0.5) - goal_bearing_rad));
  const double straight = heading_rad + omega_radps * dt_s * nt;
  sum += double(n_steps - nt) * std::abs(wrap_near(straight - goal_bearing_rad));
  return std::clamp(sum / (kPi * double(n_steps)), 0.0, 1.0);
}

double preferred_speed(double d_goal_m, double v_cruise_mps, double goal_tolerance_m,
                       const KinematicLimits& lim) {
  const double d = std::max(0.0, d_goal_m - goal_tolerance_m);
  const double v_stop = std::sqrt(2.0 * std::abs(lim.a_min_mps2) * d);
  return std::clamp(std::min(v_cruise_mps, v_stop), lim.v_min_mps, lim.v_max_mps);
}

double sigma_speed(double v_mps, double omega_radps, double v_pref_mps, const KinematicLimits& lim) {
  const double span = std::max(v_pref_mps - lim.v_min_mps, lim.v_max_mps - v_pref_mps);
  const double sv = span > 0.0 ? std::min(1.0, std::abs(v_mps - v_pref_mps) / span) : 0.0;
  const double sw =
      lim.omega_max_radps > 0.0 ? std::min(1.0, std::abs(omega_radps) / lim.omega_max_radps) : 0.0;
  return 0.5 * sv + 0.5 * sw;
}

double sigma_goal_profile(double heading_rad, const double* w, double dt_s, int n_steps,
                          double goal_bearing_rad) {
  if (n_steps <= 0) return 0.0;
  double th = wrap_angle(heading_rad - goal_bearing_rad), sum = 0.0;
  for (int k = 0; k < n_steps; ++k) {
    const double half = 0.5 * w[k] * dt_s;
    sum += std::abs(wrap_near(th + half));
    th = wrap_near(th + 2.0 * half);
  }
  return std::clamp(sum / (kPi * double(n_steps)), 0.0, 1.0);
}

double sigma_speed_profile(double v_mps, const double* w, int n_steps, double omega0_radps,
                           double d_omega_max_radps, double v_pref_mps,
                           const KinematicLimits& lim) {
  const double span = std::max(v_pref_mps - lim.v_min_mps, lim.v_max_mps - v_pref_mps);
  const double sv = span > 0.0 ? std::min(1.0, std::abs(v_mps - v_pref_mps) / span) : 0.0;
  double sw = 0.0;
  for (int k = 0; k < n_steps; ++k) sw += std::abs(w[k]);
  sw = n_steps > 0 && lim.omega_max_radps > 0.0
           ? std::min(1.0, sw / (double(n_steps) * lim.omega_max_radps)) : 0.0;
  const double dw = n_steps > 0 && d_omega_max_radps > 0.0
                        ? std::min(1.0, std::abs(w[0] - omega0_radps) / d_omega_max_radps) : 0.0;
  return (sv + sw + dw) / 3.0;
}

double sigma_heading(double direction_rad, double heading_rad) {
  return std::abs(wrap_near(direction_rad - heading_rad)) / kPi;
}

double sigma_direction(double direction_rad, double prev_direction_rad) {
  return std::abs(wrap_near(direction_rad - prev_direction_rad)) / kPi;
}

}  // namespace uvswarm
