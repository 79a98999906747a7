#pragma once
/// @file imm_tracker.hpp
/// @brief The turn-aware track filters behind TrackManager (model "ct": one coordinated-turn
/// UKF; "imm": CA + CT IMM), all on the common state [p, v, a, omega] (imm_state.hpp), and
/// their horizon predictions. Non-template front of imm.hpp (compiled once, imm_tracker.cpp).
#include <Eigen/Core>
#include <vector>

#include "uvswarm/imm_state.hpp"
#include "uvswarm/prediction.hpp"
#include "uvswarm/track_manager.hpp"

namespace uvswarm {

/// A common-state track from a CA estimate (x, P of TrackEstimate): omega = 0 with variance
/// init_omega_sigma_radps^2, every mode at that state, mu = the stationary split.
ImmState turn_track_initialise(const Vec6& x, const Mat6& P, const TrackManagerParams& p);
/// Predict by dt >= 0 (mode mixing with Pi(dt), then each mode's UKF).
void turn_track_predict(ImmState& s, double dt_s, const TrackManagerParams& p);
/// Measurement updates (range + bearing [m, rad] from observer, range only, state message
/// [p, v]); diagonal noise given as sigmas.
void turn_track_update_range_bearing(ImmState& s, const Vec2& z, const Vec2& sigma,
                                     const Vec2& observer_m);
void turn_track_update_range(ImmState& s, double range_m, double sigma_m, const Vec2& observer_m);
void turn_track_update_state(ImmState& s, const Eigen::Vector4d& z, const Eigen::Vector4d& sigma);
/// Mean and position covariance at t0 + k dt: per mode closed form (CA) or the unscented
/// horizon (CT: horizon.hpp's, computed by ct_horizon.hpp in structure-of-arrays form) plus
/// closed-form process noise; modes combined with mu_k = mu Pi(dt)^k (moment matching).
PredictedTrajectory turn_track_trajectory(const ImmState& s, const TrackManagerParams& p,
                                          double t0_s, double horizon_s, double dt_s);
/// Same into `out`, reusing its buffers and per-thread scratch (no allocation once warm,
/// issue 10).
void turn_track_trajectory_into(const ImmState& s, const TrackManagerParams& p, double t0_s,
                                double horizon_s, double dt_s, PredictedTrajectory& out);

}  // namespace uvswarm
