#pragma once
/// @file sim_result.hpp
/// @brief What a run records: per step x drone arrays (row-major, step-major), events, and
/// UKF estimation / horizon-prediction errors. Observation only: nothing here feeds back.
#include <cstdint>
#include <string>
#include <map>
#include <string>
#include <vector>

#include "uvswarm/prediction_log.hpp"

namespace uvswarm {

enum class EventKind {
  ThreatChange = 0,       ///< value = new ThreatState of `other` as seen by `drone`
  Replan = 1,             ///< planner reported diag.replanned (UAVF emergency replanning)
  NearMiss = 2,           ///< centre distance fell below r_i + r_j + margin; value = distance
  Collision = 3,          ///< centre distance fell below r_i + r_j; value = distance
  ObstacleCollision = 4,  ///< body overlaps a static obstacle; other = -1, value = signed dist
  Arrived = 5,            ///< drone reached its goal; other = -1, value = travel time [s]
};
const char* to_string(EventKind k);

struct SimEvent {
  double t_s = 0.0;
  int drone = -1;  ///< drone id
  int other = -1;  ///< other drone id (or -1)
  EventKind kind = EventKind::ThreatChange;
  double value = 0.0;
};

/// One estimation-error sample: observer's track of target at t vs the truth at t.
struct PredErrorRow {
  double t_s = 0.0;
  int observer = -1;
  int target = -1;
  double err_dist_m = 0.0;    ///< |p_hat - p|
  double err_vel_mps = 0.0;   ///< |v_hat - v|
  double err_acc_mps2 = 0.0;  ///< |a_hat - a| (a = backward difference of true velocity)
};

/// One horizon-prediction sample: the prediction made at t - h for time t vs the truth at t.
struct PredHorizonRow {
  double t_s = 0.0;
  int observer = -1;
  int target = -1;
  double horizon_s = 0.0;
  double err_dist_m = 0.0;
};

struct SimResult {
  int n_drones = 0;
  int n_samples = 0;                 ///< T: recorded instants t_0 = 0 .. t_end
  std::vector<int> ids;              ///< (N) in config order
  std::vector<double> radius_m;      ///< (N)
  std::vector<double> goal_m;        ///< (N, 2)
  std::vector<double> t_s;           ///< (T)
  std::vector<double> p_m;           ///< (T, N, 2)
  std::vector<double> heading_rad;   ///< (T, N) turn rate at t (same convention)
  std::vector<double> v_mps;         ///< (T, N) speed at t (held over the step ending at t)
  std::vector<double> omega_radps;   ///< (T, N) turn rate at t (same convention)
  std::vector<std::int8_t> threat;   ///< (T, N) max ThreatState over neighbours at t
  std::vector<std::int8_t> status;   ///< (T, N) PlanStatus of the decision at t (-1: none)
  std::vector<double> plan_time_us;  ///< (T, N) thread CPU time of plan() [µs], NaN = none
  std::vector<std::uint8_t> active;  ///< (T, N) 1 while not yet arrived
  std::vector<double> arrived_s;     ///< (N) arrival time, NaN = never
  std::vector<SimEvent> events;      ///< sorted by (t, drone, other, kind)
  std::vector<PredErrorRow> pred_err;
  std::vector<PredHorizonRow> pred_err_horizon;
  /// (T, N, 10) the intent each cooperative drone flies from t (decided at t, announced from
  /// t + dt): t_s, v, omega, turn_s, t_v_s, v_target, accel, omega0, turn_accel (intent.hpp)
  /// and 1 (present); all NaN when none. Recorded only with pred_err_horizons_s (the
  /// perfect-intent floor of docs/algorithm.md §4.8); empty otherwise.
  std::vector<double> intent_log;
  /// The predictions the planners used (SimConfig::record_predictions; empty when off).
  PredictionLog predictions;
  double wall_time_s = 0.0;          ///< wall time of the whole run [s]
  /// Message-integrity counters summed over receivers (auth_*, rej_*, restart_*, flags_*;
  /// docs/threat-model.md), filled by run().
  std::map<std::string, std::uint64_t> counters;
  double t_end_s = 0.0;
  bool all_arrived = false;
};

}  // namespace uvswarm
