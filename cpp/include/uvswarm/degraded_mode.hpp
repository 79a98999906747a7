#pragma once
/// @file degraded_mode.hpp
/// @brief The degraded-mode policy of a drone whose own UV ranging receiver has failed
/// (TransceiverFault::NoRanging, known to the drone from its built-in self-test): it "holds"
/// by flying the braking manoeuvre beta of docs/algorithm.md section 5.7 (straight, speed
/// down by |a_min| dt per period, to rest) and stays at rest, or -- only in a closed airspace
/// where every other drone broadcasts -- it flies on state messages alone ("messages").
/// Argument and limits: docs/algorithm.md section 7b, "The blind drone".
#include <string>

#include "uvswarm/kinematics.hpp"

namespace uvswarm {

/// FaultConfig::blind_policy.
enum class BlindPolicy {
  Hold = 0,      ///< "hold": brake straight to rest (beta, section 5.7) and stay there
  Messages = 1,  ///< "messages": plan on state messages only, speed <= degraded_speed_factor v_max
};

/// Throws std::invalid_argument naming `field` and the allowed names (hold, messages).
BlindPolicy parse_blind_policy(const std::string& name, const std::string& field);

/// One period of the hold: the command of beta's next period and the speed plan announced
/// with it (intent.hpp: target 0 m/s reached at |a_min|).
struct HoldCommand {
  double v_cmd_mps = 0.0;       ///< lowest reachable speed, max(v_min, v - |a_min| dt)
  double omega_cmd_radps = 0.0; ///< beta flies straight (omega = 0)
  double v_target_mps = 0.0;    ///< announced speed plan: target v_min ...
  double accel_mps2 = 0.0;      ///< ... at |a_min| (0 once there)
};

/// beta's next period from speed v_now_mps (docs/algorithm.md section 7b). With v_min = 0 the
/// drone is at rest after ceil(v_now / (|a_min| dt)) periods, having flown at most
/// v_now^2 / (2 |a_min|) + v_now dt. Throws std::invalid_argument on a negative or non-finite
/// speed or invalid limits.
HoldCommand blind_hold_command(double v_now_mps, double dt_s, const KinematicLimits& lim);

}  // namespace uvswarm
