/// @file degraded_mode.cpp
/// @brief The blind drone's policy (degraded_mode.hpp, docs/algorithm.md section 7b).
#include "uvswarm/degraded_mode.hpp"

#include <algorithm>
#include <cmath>

#include "uvswarm/check.hpp"

namespace uvswarm {

BlindPolicy parse_blind_policy(const std::string& name, const std::string& field) {
  if (name == "hold") return BlindPolicy::Hold;
  if (name == "messages") return BlindPolicy::Messages;
  UVSWARM_CHECK(false, field << " = '" << name << "' (known: hold, messages)");
  return BlindPolicy::Hold;
}

HoldCommand blind_hold_command(double v_now_mps, double dt_s, const KinematicLimits& lim) {
  lim.validate();
  check_positive("dt_s", dt_s);
  check_finite("v_now_mps", v_now_mps);
  check_nonnegative("v_now_mps", v_now_mps);
  HoldCommand c;
  // beta (section 5.7): the speed falls by |a_min| dt per period at omega = 0, exactly the
  // plant's saturate_command applied to a command of v_min.
  c.v_cmd_mps = std::max(lim.v_min_mps, v_now_mps + lim.a_min_mps2 * dt_s);
  c.omega_cmd_radps = 0.0;
  c.v_target_mps = lim.v_min_mps;
  c.accel_mps2 = v_now_mps > lim.v_min_mps ? -lim.a_min_mps2 : 0.0;
  return c;
}

}  // namespace uvswarm
