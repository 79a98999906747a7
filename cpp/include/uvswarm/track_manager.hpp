#pragma once
/// @file track_manager.hpp
/// @brief One UKF per neighbour id, fed by UV range+bearing, range-only and timestamped state
/// messages; predictions over a horizon for the fence and the planners.
///
/// Track state (world frame, constant-acceleration model): x = [px, py, vx, vy, ax, ay].
/// The API below is the contract the simulator and planners code against; the UKF work
/// implements it (cpp/src/track_manager.cpp) and may add members, not change these.
#include <Eigen/Core>
#include <cmath>
#include <deque>
#include <map>
#include <set>
#include <vector>

#include "uvswarm/fence.hpp"
#include "uvswarm/imm_state.hpp"
#include "uvswarm/intent.hpp"
#include "uvswarm/message_gate.hpp"
#include "uvswarm/prediction.hpp"
#include "uvswarm/types.hpp"

namespace uvswarm {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

/// UV range (Lambert-W ranging, with its range-dependent sigma) plus angle of arrival.
struct RangeBearingMeasurement {
  int id = -1;                  ///< neighbour id
  double t_s = 0.0;             ///< measurement time [s]
  double range_m = 0.0;
  double range_sigma_m = 1.0;
  double bearing_rad = 0.0;     ///< world-frame bearing from observer to neighbour
  double bearing_sigma_rad = 0.02;
  Vec2 observer_p_m{0.0, 0.0};  ///< observer position at t_s (own navigation)
};

struct TrackManagerParams {
  double q_jerk = 1.0;            ///< white-jerk spectral density [m²/s⁵]
  double timeout_s = 2.0;         ///< drop a track not updated for this long, and restart it
                                  ///< after a longer gap, (0, 60] s
  double init_vel_sigma_mps = 5.0;
  double init_acc_sigma_mps2 = 3.0;
  double msg_pos_sigma_m = 0.3;   ///< noise of a broadcast position [m]
  double msg_vel_sigma_mps = 0.1; ///< noise of a broadcast velocity [m/s]
  double max_msg_age_s = 0.5;     ///< messages older than this (vs. track time) are rejected,
                                  ///< [0, 60] s
  // --- turn-aware models (imm_tracker.hpp, docs/algorithm.md section 4.4) ---
  TrackModel model = TrackModel::CA;  ///< CA (default), CT or IMM (CA + CT)
  double ct_q_jerk = 0.3;             ///< white jerk of the CT mode [m²/s⁵]
  double q_omega = 2.0;               ///< white turn acceleration of CA/CT modes [rad²/s³]
  double init_omega_sigma_radps = 1.0;
  double sojourn_ca_s = 2.0;          ///< IMM mean sojourn time in CA [s]
  double sojourn_ct_s = 2.0;          ///< IMM mean sojourn time in CT [s]
  /// Horizon prediction of CT / IMM tracks (docs/algorithm.md §4.7): the acceleration and the
  /// turn rate decay over the horizon with these time constants (first-order Markov / Singer
  /// reading of a manoeuvre: drones turn for a while, then fly straight), [0, 1e3] s, 0 = held
  /// constant (the plain CA / CT extrapolation). The filters themselves are unchanged.
  double horizon_tau_acc_s = 0.5;
  double horizon_tau_omega_s = 0.5;
  /// The same time constant for both, for a track with no accepted state message within
  /// max_msg_age_s (a UV-only track: its acceleration and turn-rate estimates are mostly range
  /// noise, docs/algorithm.md §4.8), [0, 1e3] s; < 0 (default -1) = the two above.
  double horizon_tau_uv_s = -1.0;
  // --- message integrity and numerics (docs/threat-model.md, docs/algorithm.md section 4b) ---
  /// State messages stamped more than this after the receiver's clock are rejected, [0, 10] s.
  double max_future_s = 0.1;
  /// At most this many measurements buffered per track for out-of-sequence re-filtering
  /// (bounds the cost of one late measurement to O(max_buffered)), [1, 10000].
  int max_buffered = 256;
  /// Chi-square probability of the state-message gates (track position: 2 dof, UV cross-check: 2 dof),
  /// (0, 1]; 1 switches the gates off.
  double gate_prob = 0.999;
  /// Chi-square probability of the gate of the own UV range/bearing against the track; a UV
  /// measurement outside it restarts the track from UV (the track was poisoned), (0, 1].
  double uv_restart_prob = 0.99999;
  int flag_after_failures = 3;    ///< consecutive gate failures that flag a sender, [1, 1000]
  int unflag_after_passes = 10;   ///< consecutive passes that clear the flag, [1, 1000]
  void validate() const;
};

struct TrackEstimate {
  int id = -1;
  double t_s = 0.0;
  Vec6 x = Vec6::Zero();
  Mat6 P = Mat6::Identity();
  /// CT / IMM tracks: the per-mode common states (x, P above are their combination's first
  /// six entries); empty for CA tracks.
  ImmState turn;
  Vec2 p_m() const { return x.segment<2>(0); }
  Vec2 v_mps() const { return x.segment<2>(2); }
  Vec2 a_mps2() const { return x.segment<2>(4); }
};

class TrackManager {
 public:
  explicit TrackManager(const TrackManagerParams& params = {});
  /// Creates the track if new (initialised from the measurement), else predicts to z.t_s and
  /// updates. NaN or non-positive sigmas throw std::invalid_argument; the filter is untouched.
  void update_range_bearing(const RangeBearingMeasurement& z);
  /// Range-only update (neighbour that does not broadcast and no angle of arrival).
  void update_range_only(int id, double t_s, double range_m, double range_sigma_m,
                         const Vec2& observer_p_m);
  /// Broadcast state (position, velocity) applied at its own timestamp.
  /// Out-of-sequence policy (all three update_* share it): t >= track time -> predict and
  /// update; track time - max_msg_age_s <= t < track time -> inserted in time order and the
  /// buffered later measurements re-filtered (== in-order result; reprocessed_count());
  /// older, or before the track's creation -> rejected, counted in rejected_count().
  /// Integrity checks before a message is applied (counted per reason in rejections()): stamped
  /// more than max_future_s after the receiver's clock (the newest own UV measurement,
  /// drop_stale() or receiver_t_s time), a timestamp already applied for that sender
  /// (replay / duplicate), outside the chi-square track gate, inconsistent with the own UV
  /// range/bearing of that neighbour, or from a flagged sender.
  void update_state_message(const StateMessage& msg);
  /// Same, with the receiver's clock at delivery (advances the clock first).
  void update_state_message(const StateMessage& msg, double receiver_t_s);
  /// Drops tracks whose last update is older than timeout_s at time t.
  void drop_stale(double t_s);
  /// Forgets neighbour id's track (its authenticated departure notice, docs §5.14).
  void forget(int id);
  bool has(int id) const;
  std::vector<int> ids() const;
  std::size_t size() const;
  /// The estimate predicted to time t (const: does not change the track).
  TrackEstimate estimate(int id, double t_s) const;
  /// Means and position covariances at t, t+dt, ..., t+horizon.
  PredictedTrajectory predict_trajectory(int id, double t_s, double horizon_s, double dt_s) const;
  /// Same into `out`, reusing its buffers (no allocation once their capacity suffices; issue 10).
  void predict_trajectory_into(int id, double t_s, double horizon_s, double dt_s,
                               PredictedTrajectory& out) const;
  /// Same from `est`, which must be estimate(id, t_s) (the caller has it: the simulator's
  /// threat loop; issue 10, sixth pass: the estimate was computed twice). Bitwise the above.
  void predict_trajectory_into(int id, const TrackEstimate& est, double t_s, double horizon_s,
                               double dt_s, PredictedTrajectory& out) const;

  // --- added by the ukf work (see docs/algorithm.md section 4, "Out-of-sequence data") ---
  /// Measurements not applied: older than max_msg_age_s behind the track time, older than the
  /// track's creation, or range-only for an unknown id (a range alone cannot place a track).
  std::size_t rejected_count() const { return rejections_.total(); }
  /// Rejections by reason (rejected_count() is their total).
  const RejectionCounts& rejections() const { return rejections_; }
  /// Track restarts (gap, poisoned, numeric) and flag changes.
  const TrackEventCounts& track_events() const { return events_; }
  /// True while `id`'s state messages keep failing the gates (tracked by UV only).
  bool is_flagged(int id) const;
  std::vector<int> flagged_ids() const;
  /// Time of the newest state message applied for `id` (-inf if none).
  double last_message_s(int id) const;
  /// Receiver clock: newest own-measurement / drop_stale / delivery time (-inf before any).
  double clock_s() const { return clock_s_; }
  /// Out-of-sequence measurements (older than the track, within max_msg_age_s) applied by
  /// re-filtering from the buffered snapshot just before them.
  std::size_t reprocessed_count() const { return reprocessed_; }
  const TrackManagerParams& params() const { return params_; }

  // --- added by the predict work (docs/algorithm.md section 4.5) ---
  /// The latest intent announced by neighbour `id` in an accepted state message, or nullptr.
  const AnnouncedIntent* intent(int id) const;
  /// Mode probabilities of an IMM track (one entry for CT, empty for CA).
  std::vector<double> mode_probabilities(int id) const;
  /// params_ with the horizon decay of a UV-only track when id has no accepted state message
  /// within max_msg_age_s of t_s (horizon_tau_uv_s >= 0), else params_: the parameters of
  /// predict_trajectory(id, t_s, ...) (public for its envelope, imm_reach.hpp; issue 10).
  TrackManagerParams horizon_params(int id, double t_s) const;

 private:
  struct Impl;
  /// A buffered measurement: kind, time, value, noise, observer, and the estimate after it.
  struct Buffered {
    int kind = 0;  ///< 0 range+bearing, 1 range only, 2 state message
    double t_s = 0.0;
    Eigen::Vector4d z = Eigen::Vector4d::Zero();
    Eigen::Vector4d sigma = Eigen::Vector4d::Ones();
    Vec2 observer_p_m{0.0, 0.0};
    Vec2 msg_a_mps2{0.0, 0.0};  ///< a state message's acceleration (used to start a track)
    TrackEstimate post;
  };
  /// The snapshot before the buffered window and the measurements inside it (time order; a
  /// deque: trimming the oldest entries does not move the rest, issue 10).
  struct History {
    TrackEstimate anchor;
    std::deque<Buffered> entries;
    bool uv_seen = false;  ///< an own range(+bearing) measurement has been applied
  };
  TrackManagerParams params_;
  std::map<int, TrackEstimate> tracks_;  ///< filter state per neighbour id (time = last update)
  std::map<int, double> last_update_s_;
  std::map<int, History> history_;
  std::map<int, AnnouncedIntent> intents_;
  std::map<int, SenderIntegrity> integrity_;  ///< gate record per sender (survives track drops)
  std::map<int, std::set<double>> msg_times_;  ///< applied state-message stamps in the window
  std::map<int, Buffered> last_uv_;            ///< newest own range+bearing per id
  double clock_s_ = -HUGE_VAL;
  RejectionCounts rejections_;
  TrackEventCounts events_;
  std::size_t reprocessed_ = 0;
};

}  // namespace uvswarm
