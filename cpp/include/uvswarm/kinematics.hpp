#pragma once
/// @file kinematics.hpp
/// @brief Unicycle drone state, kinematic limits and the seed's arc motion G_B.
#include <string>
#include <vector>

#include "uvswarm/types.hpp"

namespace uvswarm {

/// Planar state of one drone in the inertial frame {E}.
struct DroneState {
  Vec2 p_m{0.0, 0.0};        ///< position (x, y) [m]
  double heading_rad = kPi / 2;  ///< heading alpha, seed's initial value pi/2 [rad]
  double v_mps = 0.0;        ///< forward speed [m/s]
  double omega_radps = 0.0;  ///< turn rate [rad/s]
  /// Velocity vector v·[cos alpha, sin alpha] [m/s].
  Vec2 velocity() const { return v_mps * Vec2(std::cos(heading_rad), std::sin(heading_rad)); }
};

/// Upper bounds of KinematicLimits (physically sensible for any drone, with a wide margin):
/// speed 1000 m/s (≈ Mach 3), acceleration 1000 m/s² (≈ 100 g), turn rate 100 rad/s.
inline constexpr double kMaxSpeed_mps = 1000.0;
inline constexpr double kMaxAccel_mps2 = 1000.0;
inline constexpr double kMaxTurnRate_radps = 100.0;

/// Kinematic limits of the seed's parameter table: v in (0, 10) m/s, a in (-6, 6) m/s²,
/// |omega| up to 4 rad/s (the seed's (0.1, 4) rad/s is read as magnitudes; 0 = straight is
/// allowed, sign = turn direction; see docs/algorithm.md).
struct KinematicLimits {
  double v_min_mps = 0.0;
  double v_max_mps = 10.0;
  double a_min_mps2 = -6.0;
  double a_max_mps2 = 6.0;
  double omega_max_radps = 4.0;
  /// Throws std::invalid_argument naming the bad field and its allowed range.
  void validate() const;
};

/// Seed equation G_B (arc motion at constant v and omega over dt):
///   x = x0 + v·dt·cos(alpha + dtheta/2), y = y0 + v·dt·sin(alpha + dtheta/2),
///   dtheta = omega·dt; heading becomes alpha + dtheta.
/// The chord form is exact for the endpoint up to the chord length: see docs/algorithm.md.
/// @param s  start state (its v_mps/omega_radps are ignored)
/// @param v_mps, omega_radps  commanded speed and turn rate held over dt
DroneState arc_step(const DroneState& s, double v_mps, double omega_radps, double dt_s);

/// Exact circular-arc endpoint (chord length 2 v/omega sin(dtheta/2)); differs from the seed's
/// G_B by the factor sinc(dtheta/2) in distance. Used as an oracle and by `exact_arc` option.
DroneState arc_step_exact(const DroneState& s, double v_mps, double omega_radps, double dt_s);

/// Applies limits: speed command reachable in dt under [a_min, a_max] and inside
/// [v_min, v_max]; |omega| <= omega_max. Returns the feasible (v, omega) nearest to the command.
/// This is the plant's saturation, not input validation (commands from planners are trusted
/// to be finite; non-finite values throw).
void saturate_command(const KinematicLimits& lim, double v_now_mps, double dt_s, double& v_cmd_mps,
                      double& omega_cmd_radps);

}  // namespace uvswarm
