#pragma once
/// @file intent.hpp
/// @brief Intent in the state broadcast: the plan a cooperative sender has chosen and flies —
/// turn rate omega for turn_s seconds from t_s, then straight, and its speed plan (speed v in the
/// period from t_v_s, then towards v_target by at most accel·dt per control period) — and the
/// receiver's prediction along it.
///
/// Compact wire format (docs/algorithm.md sections 4.5, 4.7, 4.8): the state message (float64
/// timestamp + p, v, a as float32 pairs = 32 bytes) gains a 4-byte flags word (bit 0 "intent
/// present", bit 1 "speed plan present", bit 2 "ramped turn") and ten float32 fields: heading,
/// v, omega, turn_s, v_target, accel, omega0, turn_accel, and t_s, t_v_s as offsets to the
/// message timestamp (40 bytes), 76 bytes in all. The authenticated payload carries them as
/// float64 (message_auth.hpp, version 4).
#include <limits>

#include "uvswarm/commitment.hpp"
#include "uvswarm/kinematics.hpp"
#include "uvswarm/prediction.hpp"
#include "uvswarm/types.hpp"

namespace uvswarm {

struct Intent {
  double t_s = 0.0;          ///< sender's time at which the primitive started [s]
  double v_mps = 0.0;        ///< speed held over the primitive [m/s]
  double omega_radps = 0.0;  ///< turn rate during the turn [rad/s]
  double turn_s = 0.0;       ///< turn duration from t_s [s], >= 0; straight afterwards
  // --- speed plan (issue 8; all zero: the speed v is held) ---
  double t_v_s = 0.0;         ///< start of the control period flown at v_mps (the sender's
                              ///< latest decision) [s]
  double v_target_mps = 0.0;  ///< speed the plan moves towards after that period [m/s], >= 0
  double accel_mps2 = 0.0;    ///< |dv/dt| of the plan: each later period's speed is v moved
                              ///< towards v_target by accel·dt per period [m/s²], [0, 1e3];
                              ///< 0 = speed held
  // --- turn ramp (issue 8, third pass; turn_accel 0: the step profile) ---
  double omega0_radps = 0.0;       ///< turn rate flown just before t_s, where the ramp starts
                                   ///< [rad/s]
  double turn_accel_radps2 = 0.0;  ///< turn acceleration alpha of the ramp [rad/s²], [0, 1e6]:
                                   ///< period k from t_s flies w_k = w_{k-1} moved towards omega
                                   ///< (k < n_turn) or 0 (after) by at most alpha·dt, w_{-1} =
                                   ///< omega0 (turn_rate_profile of candidates.hpp); 0 = step
                                   ///< profile: omega while t < t_s + turn_s, then 0
  /// Speed of the control period [t_v + j·dt, t_v + (j+1)·dt) (j <= 0: v_mps).
  double speed_at_period(long j, double dt_s) const;
  /// True when the turn is announced as a ramp (turn_accel_radps2 > 0).
  bool ramped() const { return turn_accel_radps2 > 0.0; }
  /// Turn periods of a ramped turn: n_turn = ceil(turn_s / dt) (periods starting before
  /// t_s + turn_s; turn_s on the period grid gives turn_s / dt).
  long turn_periods(double dt_s) const;
  /// Turn rate of the control period [t_s + k·dt, t_s + (k+1)·dt) of a ramped turn (closed
  /// form of the ramp: omega0 moved towards omega by (k+1)·alpha·dt while k < n_turn, then
  /// towards 0 by (k - n_turn + 1)·alpha·dt; k < 0: omega0). Step profile (alpha = 0): omega
  /// when the period starts before t_s + turn_s, else 0.
  double omega_at_period(long k, double dt_s) const;
  /// Throws std::invalid_argument naming the field: non-finite values, turn_s < 0, v < 0,
  /// v_target < 0, accel outside [0, 1e3], turn_accel outside [0, 1e6].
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

/// The intent a cooperative sender announces for the period it starts at t_now_s with the
/// (saturated) command (v, omega): UAVF's committed primitive c (its original start time, turn
/// rate, turn duration and its ramp: omega0 and turn acceleration c.d_omega_step / dt, §5.9,
/// §5.13) when c is valid and flown at this speed, else the fresh primitive (t_now, omega,
/// fresh_turn_s, step profile); the speed plan from t_now: towards plan_v_target (NaN: speed
/// held) capped at v_cap, at plan_accel limited to the plant's a_max / |a_min|. dt_s: the
/// control period (c.d_omega_step is the turn-rate change per decision).
Intent sender_intent(const CommittedPrimitive& c, double t_now_s, double v_mps,
                     double omega_radps, double fresh_turn_s, double plan_v_target_mps,
                     double plan_accel_mps2, double v_cap_mps, const KinematicLimits& lim,
                     double dt_s);

/// Positions of a sender that was at (p_m, heading_rad) at t_msg_s and flies `intent`, at
/// t0 + k dt (k = 0..n-1, t0 >= t_msg), propagated with the plant's arc step G_B (arc_step) in
/// steps of dt from t_msg, each step at the speed plan's speed of its control period
/// (Intent::speed_at_period) and the turn rate of its period (Intent::omega_at_period; a step
/// profile's step is split where the turn ends). Exact for a sender flying the primitive, its
/// ramp and the speed plan with commands held per control period dt (t_msg and t0 on the
/// sender's period grid from t_s and t_v_s). Covariance: (pos_sigma^2 + q_dev t^3/3) I with t = time
/// since the message.
PredictedTrajectory predict_along_intent(const Vec2& p_m, double heading_rad, double t_msg_s,
                                         const Intent& intent, const IntentParams& ip,
                                         double t0_s, double horizon_s, double dt_s);

}  // namespace uvswarm
