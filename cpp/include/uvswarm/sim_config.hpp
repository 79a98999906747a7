#pragma once
/// @file sim_config.hpp
/// @brief Everything one simulation run needs: drones, obstacles, timing, fence, limits,
/// comms, sensing, tracking, planner choice and parameters, seed and threads.
///
/// The simulator knows nothing of scenario files: the Python front end (uvswarm.simulate)
/// translates a Scenario into this struct. `validate()` names the first bad field and its
/// allowed range (std::invalid_argument, ValueError in Python).
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "uvswarm/channel.hpp"
#include "uvswarm/faults.hpp"
#include "uvswarm/fence.hpp"
#include "uvswarm/kinematics.hpp"
#include "uvswarm/obstacles.hpp"
#include "uvswarm/prediction_log.hpp"
#include "uvswarm/track_manager.hpp"
#include "uvswarm/types.hpp"

namespace uvswarm {

/// One drone of the swarm.
struct DroneConfig {
  int id = 0;                    ///< stable id (unique, >= 0): keys RNG streams, tracks, events
  Vec2 start_m{0.0, 0.0};
  Vec2 goal_m{10.0, 0.0};
  double heading0_rad = kPi / 2; ///< initial heading (seed: pi/2)
  double v0_mps = 0.0;           ///< initial speed; cruise speed of a non-cooperative drone
  double radius_m = 0.5;         ///< body radius [m]
  bool cooperative = true;       ///< false: flies straight to goal at v0, no broadcast, no avoid
  /// Failed transceiver (faults.hpp): none | no_broadcast | no_ranging | unrangeable.
  std::string transceiver_fault = "none";
  /// Adversarial broadcasts (faults.hpp): none | forge | replay | future | outsider.
  std::string adversary = "none";
};

/// State-message link over lambda2.
struct CommsConfig {
  /// Delivery delay of a state message, [0, 10] s. The receivers' out-of-sequence window is
  /// max(tracking.max_msg_age_s, latency_s + 2 dt_s) and their track timeout at least
  /// latency_s + 2 dt_s, so a late message is applied, never silently dropped.
  double latency_s = 0.0;
  double loss_prob = 0.0;  ///< independent loss probability per message, [0, 1]
};

/// UV ranging (channel.hpp) and angle-of-arrival noise.
struct SensingConfig {
  /// The fence's three UV channels (lead's calibrated defaults: reach 10, 30, 60 m).
  ChannelSet channels = ChannelSet::defaults();
  /// Channel used for ranging every neighbour within R3: "lambda1" | "lambda2" | "lambda3".
  std::string ranging_channel = "lambda3";
  /// Rescale each channel's Pt so its detection range equals its fence radius (lambda1 -> R1,
  /// lambda2 -> R2, lambda3 -> R3), keeping the channels consistent with custom zone radii.
  bool calibrate_to_zones = true;
  double bearing_sigma_rad = 0.01;  ///< angle-of-arrival noise (1 sigma) [rad]
  bool noisy = true;                ///< false: exact range and bearing (sigma still reported)
};

struct SimConfig {
  std::vector<DroneConfig> drones;
  Obstacles obstacles;

  double dt_s = 0.1;             ///< control period [s]
  double t_max_s = 120.0;        ///< the run stops here if not all drones arrived [s]
  double goal_radius_m = 1.0;    ///< a drone has arrived once within this of its goal [m]
  double safety_margin_m = 0.5;  ///< near miss: centre distance < r_i + r_j + margin [m]
  double horizon_s = 3.0;        ///< prediction / threat horizon [s] (>= dt)

  ZoneRadii zones;
  ThreatParams threat;
  LinkParams link;
  KinematicLimits limits;
  CommsConfig comms;
  SensingConfig sensing;
  TrackManagerParams tracking;
  FaultConfig faults;  ///< drop-outs, ranging bias, authentication, attack and degraded mode
  /// k in closest_approach(..., sigma_scale): shrink d_min by k x 1-sigma of the neighbour.
  double threat_sigma_scale = 1.0;
  /// Own predicted motion for the closest approach: false = hold the current course (straight
  /// at the current speed, the classic CPA; default), true = the current arc (v, omega).
  bool threat_self_turning = false;

  /// Neighbour predictor (predictor.hpp): "ca" | "ct" | "imm" | "intent".
  std::string predictor = "ca";
  IntentParams intent;  ///< intent-based prediction (predictor "intent")

  std::string planner = "uavf";                     ///< make_planner name
  std::map<std::string, double> planner_params;     ///< applied with Planner::set_param

  std::uint64_t seed = 0;
  int threads = 1;               ///< worker threads over drones (results do not depend on it)

  /// Workspace bounds for global planning (VFH*); min < max per axis.
  Vec2 bounds_min_m{-1e3, -1e3};
  Vec2 bounds_max_m{1e3, 1e3};

  /// Record per-track estimation errors and horizon-prediction errors (memory grows with
  /// drones x neighbours x steps; switch off for large benchmarks).
  bool record_prediction_errors = true;
  /// Horizons [s] at which prediction errors are recorded (each in (0, horizon_s], a multiple
  /// of dt_s); empty = {horizon_s}.
  std::vector<double> pred_err_horizons_s;
  /// Time the phases of every step into SimResult::counters "prof_ns_<phase>" (issue 10,
  /// cpp/src/phase_profile.hpp); off: no clock is read.
  bool profile_phases = false;
  /// Leave the horizon prediction of a CT / IMM track empty when it provably changes nothing:
  /// the neighbour stays Safe and the planner reads none of it (issue 10, docs/algorithm.md
  /// "Performance, fourth pass"; counted in SimResult::counters "horizons_skipped"). Only with
  /// record_prediction_errors off and on steps whose predictions are not recorded. Results are
  /// identical either way (the switch exists for that test).
  bool thin_far_horizons = true;
  /// Record the neighbour predictions every planner used (prediction_log.hpp; off by default:
  /// every_steps = 0). Memory: 16 + 48 samples bytes per (step, observer, neighbour).
  PredictionLogParams record_predictions;

  /// Throws std::invalid_argument naming the bad field (e.g. "drones[3].radius_m = -1 ...",
  /// "duplicate drone id 7", "planner = 'foo' (known: uavf, vfh_plus, vfh_star)").
  void validate() const;
  /// Number of control steps to cover horizon h (rounded; h must be a multiple of dt).
  int steps_for(double h_s) const;
};

}  // namespace uvswarm
