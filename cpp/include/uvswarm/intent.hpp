#pragma once
/// @file intent.hpp
/// @brief Intent in the state broadcast: the motion primitive a cooperative sender has chosen
/// and flies (speed v held, turn rate omega for turn_s seconds from t_s, then straight), and
/// the receiver's prediction along it.
///
/// Wire format (docs/algorithm.md section 4.5): the state message (float64 timestamp + p, v, a
/// as float32 pairs = 32 bytes) gains a 4-byte flags word (bit 0 "intent present") and five
/// float32 fields: heading, v, omega, turn_s and t_s as an offset to the message timestamp
/// (24 bytes), 56 bytes in all.
#include <limits>

#include "uvswarm/kinematics.hpp"
#include "uvswarm/prediction.hpp"
#include "uvswarm/types.hpp"

namespace uvswarm {

struct Intent {
  double t_s = 0.0;          ///< sender's time at which the primitive started [s]
  double v_mps = 0.0;        ///< speed held over the primitive [m/s]
  double omega_radps = 0.0;  ///< turn rate during the turn [rad/s]
  double turn_s = 0.0;       ///< turn duration from t_s [s], >= 0; straight afterwards
  /// Throws std::invalid_argument naming the field: non-finite values, turn_s < 0, v < 0.
  void validate() const;
};

/// An intent as received: the sender's state-message position and heading at t_msg_s plus the
/// primitive.
struct AnnouncedIntent {
  double t_msg_s = 0.0;
  Vec2 p_m{0.0, 0.0};
  double heading_rad = 0.0;
  Intent intent;
};

/// Parameters of intent-based prediction.
struct IntentParams {
  double max_age_s = 0.5;       ///< an intent older than this (vs. now) is stale [s], >= 0
  double pos_sigma_m = 0.3;     ///< position 1-sigma at the message time [m], > 0
  double q_dev_m2ps3 = 0.2;     ///< white-acceleration density of the deviation from the
                                ///< announced primitive: variance grows q t^3 / 3 [m^2/s^3]
  void validate() const;
};

/// Turn duration of a chosen direction: the time turning at omega takes from heading to
/// direction, wrap(direction - heading) / omega when that is >= 0, in [0, max_s]; 0 when
/// omega = 0 or the direction lies behind the turn. (UAVF: exactly its primitive's tau.)
double turn_duration_s(double direction_rad, double heading_rad, double omega_radps, double max_s);

/// Positions of a sender that was at (p_m, heading_rad) at t_msg_s and flies `intent`, at
/// t0 + k dt (k = 0..n-1, t0 >= t_msg), propagated with the plant's arc step G_B (arc_step) in
/// steps of dt from t_msg, a step split where the turn ends. Exact for a sender flying the
/// primitive with commands held per control period dt. Covariance: (pos_sigma^2 +
/// q_dev t^3/3) I with t = time since the message.
PredictedTrajectory predict_along_intent(const Vec2& p_m, double heading_rad, double t_msg_s,
                                         const Intent& intent, const IntentParams& ip,
                                         double t0_s, double horizon_s, double dt_s);

}  // namespace uvswarm
