/// @file kinematics.cpp
/// @brief Seed arc kinematics G_B, exact-arc oracle, limit saturation.
#include "uvswarm/kinematics.hpp"

#include <algorithm>

#include "uvswarm/check.hpp"

namespace uvswarm {

void KinematicLimits::validate() const {
  // Physical upper bounds (a multirotor or fixed-wing drone, with a wide margin): v_max_mps =
  // 1e100 used to pass and freeze every drone (arcs of 1e100 m), so each limit is bounded.
  check_range("v_min_mps", v_min_mps, 0.0, kMaxSpeed_mps);
  check_range("v_max_mps", v_max_mps, 0.0, kMaxSpeed_mps, true, false);
  UVSWARM_CHECK(v_min_mps <= v_max_mps, "v_min_mps = " << v_min_mps << " must be <= v_max_mps = "
                                                       << v_max_mps);
  check_range("a_min_mps2", a_min_mps2, -kMaxAccel_mps2, 0.0, false, true);
  check_range("a_max_mps2", a_max_mps2, 0.0, kMaxAccel_mps2, true, false);
  check_range("omega_max_radps", omega_max_radps, 0.0, kMaxTurnRate_radps, true, false);
}

DroneState arc_step(const DroneState& s, double v_mps, double omega_radps, double dt_s) {
  const double dtheta = omega_radps * dt_s;  // seed: Δθ = ω·Δt
  const double mid = s.heading_rad + 0.5 * dtheta;
  DroneState out = s;
  out.p_m = s.p_m + v_mps * dt_s * Vec2(std::cos(mid), std::sin(mid));
  out.heading_rad = wrap_angle(s.heading_rad + dtheta);
  out.v_mps = v_mps;
  out.omega_radps = omega_radps;
  return out;
}

DroneState arc_step_exact(const DroneState& s, double v_mps, double omega_radps, double dt_s) {
  const double dtheta = omega_radps * dt_s;
  const double half = 0.5 * dtheta;
  // chord = v·dt·sinc(Δθ/2); sinc → 1 as Δθ → 0 (series avoids 0/0).
  const double sinc = std::abs(half) < 1e-6 ? 1.0 - half * half / 6.0 : std::sin(half) / half;
  const double mid = s.heading_rad + half;
  DroneState out = s;
  out.p_m = s.p_m + v_mps * dt_s * sinc * Vec2(std::cos(mid), std::sin(mid));
  out.heading_rad = wrap_angle(s.heading_rad + dtheta);
  out.v_mps = v_mps;
  out.omega_radps = omega_radps;
  return out;
}

void saturate_command(const KinematicLimits& lim, double v_now_mps, double dt_s, double& v_cmd_mps,
                      double& omega_cmd_radps) {
  check_finite("v_cmd_mps", v_cmd_mps);
  check_finite("omega_cmd_radps", omega_cmd_radps);
  check_positive("dt_s", dt_s);
  check_range("v_now_mps", v_now_mps, 0.0, kMaxSpeed_mps);  // a speed, physically bounded
  lim.validate();
  const double v_lo = std::max(lim.v_min_mps, v_now_mps + lim.a_min_mps2 * dt_s);
  const double v_hi = std::min(lim.v_max_mps, v_now_mps + lim.a_max_mps2 * dt_s);
  // If the current speed is outside [v_min, v_max] the reachable window may be empty: move
  // toward the admissible band as fast as the acceleration limits allow.
  if (v_lo <= v_hi) {
    v_cmd_mps = std::clamp(v_cmd_mps, v_lo, v_hi);
  } else {
    v_cmd_mps = v_now_mps > lim.v_max_mps ? v_now_mps + lim.a_min_mps2 * dt_s
                                          : v_now_mps + lim.a_max_mps2 * dt_s;
  }
  omega_cmd_radps = std::clamp(omega_cmd_radps, -lim.omega_max_radps, lim.omega_max_radps);
}

}  // namespace uvswarm
