#pragma once
/// @file cost.hpp
/// @brief The seed's candidate cost B(c) = mu1·sigma_t + mu2·sigma_v + mu3·sigma_h + mu4·sigma_d
/// (weights (6, 2, 1, 1), mu1 > mu2 + mu3 + mu4), each sigma normalised to [0, 1].
#include "uvswarm/kinematics.hpp"
#include "uvswarm/types.hpp"

namespace uvswarm {

struct CostWeights {
  double mu1 = 6.0;  ///< goal direction, [0, 1e3]
  double mu2 = 2.0;  ///< speed / turn rate, [0, 1e3]
  double mu3 = 1.0;  ///< change of heading, [0, 1e3]
  double mu4 = 1.0;  ///< change of direction vs the previous choice, [0, 1e3]
  /// Throws std::invalid_argument naming mu1 unless mu1 > mu2 + mu3 + mu4 (seed), and any mu_i
  /// outside [0, 1e3].
  void validate() const;
};

struct CostTerms {
  double sigma_t = 0.0;
  double sigma_v = 0.0;
  double sigma_h = 0.0;
  double sigma_d = 0.0;
  double total(const CostWeights& w) const {
    return w.mu1 * sigma_t + w.mu2 * sigma_v + w.mu3 * sigma_h + w.mu4 * sigma_d;
  }
};

/// sigma_t(c, k_t) over the horizon: the mean over the K roll-out segments of
/// |wrap(theta_k - beta_t)| / pi, theta_k the G_B chord direction of segment k of the
/// turn-then-straight primitive (alpha + omega·dt·(k + 1/2) while turning for n_turn steps,
/// alpha + omega·dt·n_turn after) and beta_t the goal direction k_t seen from the current
/// position. In [0, 1]: 0 = straight at the goal all along, 1 = straight away. Independent of
/// the speed (a time-sampled deviation along the path would reward slowing down).
double sigma_goal(double heading_rad, double omega_radps, double dt_s, int n_turn_steps,
                  int n_steps, double goal_bearing_rad);

/// Preferred speed: min(v_cruise, v_max, sqrt(2·|a_min|·max(0, d_goal - tol))), so the drone
/// can stop at the goal with the braking limit.
double preferred_speed(double d_goal_m, double v_cruise_mps, double goal_tolerance_m,
                       const KinematicLimits& lim);

/// sigma_v(v, omega) = ½·|v - v_pref| / max(v_pref - v_min, v_max - v_pref) + ½·|omega| /
/// omega_max, in [0, 1]. The seed's "penalises high speeds and turn rates" read as speed away
/// from v_pref (a pure high-speed penalty makes v_min optimal for every direction, so the drone
/// would never leave) plus turn-rate magnitude.
double sigma_speed(double v_mps, double omega_radps, double v_pref_mps, const KinematicLimits& lim);

/// sigma_t over a primitive's turn-rate profile w_0..w_{K-1} (candidates.hpp
/// turn_rate_profile): the mean over the K roll-out steps of |wrap(theta_k + w_k·dt/2 -
/// beta_t)|/pi, theta_k = heading + dt·(w_0 + ... + w_{k-1}) the G_B chord direction of step k.
/// Equals sigma_goal for the step profile (w = omega for n_turn steps, then 0).
double sigma_goal_profile(double heading_rad, const double* w, double dt_s, int n_steps,
                          double goal_bearing_rad);

/// sigma_v over the horizon for a turn-rate profile, in [0, 1]:
///   (|v - v_pref|/max(v_pref - v_min, v_max - v_pref) + mean_k |w_k|/omega_max
///    + |w_0 - omega_0|/d_omega_max) / 3,
/// the seed's "high speeds and turn rates" (speed away from v_pref, turn rate over the horizon)
/// plus the change of the turn rate between two decisions (omega_0 = the current turn rate,
/// d_omega_max the largest change per period, so the term is in [0, 1]).
double sigma_speed_profile(double v_mps, const double* w, int n_steps, double omega0_radps,
                           double d_omega_max_radps, double v_pref_mps,
                           const KinematicLimits& lim);

/// sigma_h(c, phi_i/phi_{i-1}) = |wrap(direction - heading)| / pi, in [0, 1].
double sigma_heading(double direction_rad, double heading_rad);

/// sigma_d(c, k_{n,i-1}) = |wrap(direction - previous direction)| / pi, in [0, 1].
double sigma_direction(double direction_rad, double prev_direction_rad);

}  // namespace uvswarm
