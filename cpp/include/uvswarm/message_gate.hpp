#pragma once
/// @file message_gate.hpp
/// @brief Mahalanobis (chi-square) gates that decide whether a broadcast state message is
/// believed, the per-reason rejection counters, and the per-sender integrity record that flags a
/// neighbour whose messages keep failing (docs/threat-model.md, docs/algorithm.md section 4b).
///
/// Two independent tests, both normalised innovations squared (NIS) against a chi-square
/// quantile at probability `gate_prob` (Bar-Shalom, Li & Kirubarajan 2001, Sec. 5.4.2):
///  1. track gate (2 dof, position): nu = p - H x(t), S = H P(t) H^T + R_p, p the message's
///     position and x(t), P(t) the track predicted to the message time (the CA model is linear,
///     so this is the UKF's own innovation, exact). Velocity is not gated: an agile drone's
///     acceleration jumps (up to v omega_max, tens of m/s^2) move its velocity far outside a
///     white-jerk prediction between two honest messages; a velocity lie shows in the next
///     positions;
///  2. UV cross-check (2 dof): the claimed state carried to the time t_uv of the receiver's own
///     UV range/bearing of that neighbour, p* = p + v dt + a dt^2 / 2, against that measurement:
///     nu = [r - |p* - o|, wrap(b - atan2(p* - o))], S = J Sigma* J^T + diag(sr^2, sb^2), J the
///     Jacobian of (range, bearing) at p*, Sigma* = sp^2 I + dt^2 sv^2 I + (dt^2/2)^2 sa^2 I.
/// The UV measurement is a physical observation the sender cannot forge (threat model), so the
/// cross-check bounds how far a lying member with the swarm key can drag a track.
#include <Eigen/Core>
#include <cmath>
#include <cstddef>

#include "uvswarm/types.hpp"

namespace uvswarm {

/// Measurements not applied, by reason (TrackManager::rejections()).
struct RejectionCounts {
  std::size_t stale = 0;       ///< older than the window / the track's creation / the buffer
  std::size_t future = 0;      ///< stamped more than max_future_s after the receiver's clock
  std::size_t duplicate = 0;   ///< a timestamp already applied for that sender (replay, dup)
  std::size_t gate_track = 0;  ///< state message outside the track gate (4 dof)
  std::size_t gate_uv = 0;     ///< state message inconsistent with the own UV range/bearing
  std::size_t flagged = 0;     ///< state message from a sender flagged as non-cooperative
  std::size_t no_track = 0;    ///< range-only for an unknown id (cannot start a track)
  std::size_t total() const {
    return stale + future + duplicate + gate_track + gate_uv + flagged + no_track;
  }
};

/// Track restarts and flag changes (TrackManager::track_events()).
struct TrackEventCounts {
  std::size_t restart_gap = 0;      ///< measurement after a gap > timeout_s: track restarted
  std::size_t restart_uv = 0;       ///< own UV measurement outside the restart gate, or the track
                                    ///< stamped ahead of every trusted time: restarted from UV
  std::size_t restart_numeric = 0;  ///< update left a non-finite / non-PSD covariance: restarted
  std::size_t flags_raised = 0;     ///< senders flagged non-cooperative
  std::size_t flags_cleared = 0;    ///< flagged senders consistent again
};

/// Per-sender record of the gate outcomes.
struct SenderIntegrity {
  int consecutive_failures = 0;
  int consecutive_passes = 0;
  bool flagged = false;  ///< messages not applied (tracked by UV only) until consistent again
  double last_applied_s = -HUGE_VAL;  ///< stamp of the newest message applied
  /// Records a gate outcome; returns +1 when the sender becomes flagged, -1 when cleared, else 0.
  int record(bool passed, int flag_after_failures, int unflag_after_passes);
};

/// Chi-square quantile at probability prob (0 < prob < 1) for dof degrees of freedom
/// (Boost.Math); prob = 1 gives +inf (gate off).
double chi2_gate(int dof, double prob);

/// Test 1: NIS of the position part of a state message z = [p, v] (sigma per component)
/// against the track (x, P) already predicted to the message time (2 dof).
double state_message_nis(const Eigen::Matrix<double, 6, 1>& x, const Eigen::Matrix<double, 6, 6>& P,
                         const Eigen::Vector4d& z, const Eigen::Vector4d& sigma);

/// NIS of a range/bearing (r, b) from observer o against a position estimate (p, P_pos),
/// linearised at p: S = J P_pos J^T + diag(sr^2, sb^2). +inf when p is on the observer.
double range_bearing_nis(const Vec2& p_m, const Eigen::Matrix2d& P_pos_m2, double range_m,
                         double range_sigma_m, double bearing_rad, double bearing_sigma_rad,
                         const Vec2& observer_p_m);

/// A claimed kinematic state with per-component sigmas (position, velocity, acceleration).
struct ClaimedState {
  double t_s = 0.0;
  Vec2 p_m{0.0, 0.0}, v_mps{0.0, 0.0}, a_mps2{0.0, 0.0};
  double p_sigma_m = 0.3, v_sigma_mps = 0.1, a_sigma_mps2 = 3.0;
};

/// Test 2: NIS of the receiver's UV range/bearing (r, b, sigmas, observer o, time t_uv) against
/// the claimed state carried to t_uv. Returns +inf when the claim puts the neighbour on the
/// observer (no bearing).
double uv_crosscheck_nis(const ClaimedState& c, double t_uv_s, double range_m,
                         double range_sigma_m, double bearing_rad, double bearing_sigma_rad,
                         const Vec2& observer_p_m);

}  // namespace uvswarm
