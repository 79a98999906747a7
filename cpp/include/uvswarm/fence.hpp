#pragma once
/// @file fence.hpp
/// @brief The UV virtual fence: three concentric zones per drone, the link state machine, the
/// timestamped state message, and threat states from predicted closest approach.
///
/// Zones (seed): R1 link-establishment / critical (lambda1), R1–R2 communication (lambda2,
/// timestamped state broadcast), R2–R3 warning (lambda3, detect and set up the link).
/// Threat states (reading adopted, see docs/algorithm.md "Threat states"): from the predicted
/// closest approach d over the horizon — Safe: d > R2 or diverging; PotentialDanger:
/// R1 < d <= R2; Emergency: d <= R1 (replan now). Hysteresis avoids flicker.
#include <string>

#include "uvswarm/prediction.hpp"
#include "uvswarm/intent.hpp"
#include "uvswarm/types.hpp"

namespace uvswarm {

/// Fence radii, R1 < R2 < R3 [m].
struct ZoneRadii {
  double R1_m = 10.0;
  double R2_m = 30.0;
  double R3_m = 60.0;
  /// Throws std::invalid_argument unless 0 < R1 < R2 < R3, all finite.
  void validate() const;
};

enum class Zone { Critical = 0, Communication = 1, Warning = 2, OutOfRange = 3 };
const char* to_string(Zone z);

/// Zone of a neighbour at measured range rho: <= R1 critical, (R1, R2] communication,
/// (R2, R3] warning, > R3 out of range. Throws on NaN or negative range.
Zone classify_zone(double range_m, const ZoneRadii& radii);

enum class ThreatState { Safe = 0, PotentialDanger = 1, Emergency = 2 };
const char* to_string(ThreatState s);

/// Predicted closest approach between two trajectories sampled at the same times.
struct ClosestApproach {
  double d_min_m = HUGE_VAL;  ///< minimum centre distance over the horizon [m]
  double t_min_s = 0.0;       ///< time of the minimum [s] (absolute, same clock as t0)
  double d_now_m = HUGE_VAL;  ///< distance at sample 0 [m]
  double range_rate_mps = 0.0;  ///< d|rel|/dt over the first sample interval [m/s]
  bool diverging = true;      ///< range rate at sample 0 >= 0 and minimum at sample 0
};

/// Closest approach of `other` to `self`, with linear interpolation between samples (exact
/// minimum of the piecewise-linear relative motion). Both must share t0 and dt (throws if not).
/// Position uncertainty shrinks d_min by `sigma_scale`·(1-sigma radius of `other`).
ClosestApproach closest_approach(const PredictedTrajectory& self, const PredictedTrajectory& other,
                                 double sigma_scale = 0.0);

struct ThreatParams {
  double hysteresis_m = 1.0;  ///< a state is left only once d clears its bound by this much [m]
  double min_opening_rate_mps = 0.1;  ///< "moving away" needs at least this opening rate [m/s]
  void validate() const;
};

/// Threat state from the closest approach, with hysteresis relative to `previous`.
ThreatState assess_threat(const ClosestApproach& ca, const ZoneRadii& radii,
                          const ThreatParams& params, ThreatState previous);

/// Per-neighbour link state: detect in the warning zone -> link set-up (takes setup_time_s) ->
/// connected (state messages flow while the neighbour is within R2). Link drops after the
/// neighbour has been out of range (> R3) for longer than timeout_s.
enum class LinkState { None = 0, Detected = 1, LinkSetup = 2, Connected = 3 };
const char* to_string(LinkState s);

struct LinkParams {
  double setup_time_s = 0.2;  ///< handshake time over lambda3/lambda2 [s]
  double timeout_s = 1.0;     ///< drop the link after this long out of range [s]
  void validate() const;
};

/// A value type: the machine is advanced by `update` and holds no pointers (copyable, thread-safe
/// per instance).
struct LinkStateMachine {
  LinkState state = LinkState::None;
  double since_s = 0.0;        ///< time the current state was entered
  double last_seen_s = -HUGE_VAL;  ///< last time the neighbour was within R3

  /// Advance to time t with the neighbour currently in zone `z`. Returns the new state.
  LinkState update(Zone z, double t_s, const LinkParams& params);
  /// True when a state message may be exchanged now (connected and within R2).
  bool can_exchange(Zone z) const {
    return state == LinkState::Connected && (z == Zone::Critical || z == Zone::Communication);
  }
};

/// Timestamped motion-state broadcast over the lambda2 link (seed: "timestamped motion states").
struct StateMessage {
  int sender_id = -1;
  double timestamp_s = 0.0;  ///< sender's clock at which the state was valid [s]
  Vec2 p_m{0.0, 0.0};
  Vec2 v_mps{0.0, 0.0};
  Vec2 a_mps2{0.0, 0.0};
  // --- intent (intent.hpp; cooperative senders only, absent by default) ---
  bool has_intent = false;   ///< the fields below are set
  double heading_rad = 0.0;  ///< sender's heading at timestamp_s [rad]
  Intent intent;             ///< the primitive the sender flies
  /// The sender has arrived and leaves the airspace: its last message; the receiver forgets
  /// its track (docs/algorithm.md §5.14). Covered by the MAC (version byte, message_auth.cpp).
  bool leaving = false;
};

}  // namespace uvswarm
