#pragma once
/// @file close_range.hpp
/// @brief UAVF's close-range rule at rest (docs/algorithm.md §5.26, issue 9): a drone that can
/// stop within one period never commands a motion that shortens the distance to the position of
/// a close neighbour as its own UV range+bearing measures it this period.
///
/// Why (safety campaign, §5.24): two drones at rest in EmergencyStop 0.3 m apart; one crept at
/// 0.6 m/s into the other because its track of the other (200 ms latency, 20 % loss) was off by
/// more than the 0.13 m gap, so "out of the braking tube" pointed into the real drone. The
/// braking check (§5.7) reasons about tracks; this rule reasons about the measurement.
///
/// Rule. Let the drone be able to stop within the period (reachable speed window starting at 0:
/// max(v_min, v + a_min·dt) = 0). A neighbour j with a range+bearing measurement of this period
/// (range ρ_j, bearing β_j, sigmas σ_ρ, σ_β) is *close* when its measured gap
///     g_j = ρ_j − k_ρ·σ_ρ − r_own − r_j  <  b_j,
///     b_j = clamp(k_σ·σ_p,j + τ_j·(|v̂_j| + k_σ·σ_v,j), band_min_m, band_max_m),
/// with σ_p,j, σ_v,j the largest 1-σ radii of the track's position / velocity covariances, v̂_j
/// its estimated velocity and τ_j the age of its newest state message (0 for a UV-only track):
/// the gap the track cannot resolve. A command (v, ω), saturated as the plant does, moves along
/// the chord direction h = α + ω·dt/2 by v·dt (seed arc G_B). It is *admissible* when v = 0 or,
/// for every close j, the angle between h and β_j is at least π/2 + k_β·σ_β: the chord has no
/// component towards the measured position (and, with the bearing margin, none towards the true
/// one at k_β σ). A chord with d·(m_j − p) ≤ 0 gives |p + d − m_j| ≥ |p − m_j|: the measured
/// distance never shrinks by the own motion.
///
/// Inputs are the own state and the own UV measurement (a physical signal a forged message
/// cannot create, move or delete); the track enters only the band b_j, which is clamped to
/// [band_min_m, band_max_m] (see §5.26 for the hostile-link argument). v = 0 is always
/// admissible, and so is any chord pointing away from every close measurement.
#include <vector>

#include "uvswarm/planner.hpp"
#include "uvswarm/types.hpp"

namespace uvswarm {

struct CloseRangeParams {
  int enabled = 1;            ///< 1 on, 0 off, {0, 1}
  double band_min_m = 0.25;   ///< smallest band b_j [m], [0, 10]
  double band_max_m = 1.5;    ///< largest band b_j (caps the track's part) [m], [band_min, 10]
  double k_sigma = 2.0;       ///< k_σ of the track's errors in the band, [0, 10]
  double k_bearing = 2.0;     ///< k_β of the bearing margin and k_ρ of the range, [0, 10]
  void validate() const;
};

/// One close neighbour: the measured unit direction towards it and the cosine bound (an
/// admissible chord direction d has d·u <= cos_max, cos_max = cos(π/2 + k_β σ_β) <= 0).
struct CloseNeighbour {
  int id = -1;
  Vec2 u{1.0, 0.0};
  double cos_max = 0.0;
  double gap_m = 0.0;  ///< measured gap g_j [m]
};

/// The close neighbours of one decision; empty (inactive) when the drone cannot stop within
/// the period or the rule is off.
struct CloseRangeSet {
  std::vector<CloseNeighbour> near;
  bool active() const { return !near.empty(); }
};

/// The band b_j of one neighbour [m] (see the file comment).
double close_range_band(const CloseRangeParams& P, const NeighbourTrack& nb);

/// The close neighbours of `in` (only neighbours with a measurement of this period,
/// uv_age_s <= dt/2, count).
CloseRangeSet close_range_set(const CloseRangeParams& P, const PlanInput& in);

/// True when the command (v, ω), saturated from in.self as the plant saturates it, has a
/// chord component towards some close neighbour beyond its bearing margin.
bool closes_measured_distance(const CloseRangeSet& cr, const PlanInput& in, double v_cmd_mps,
                              double omega_cmd_radps);

/// Liveness of the rule: when the saturated command (v, ω) rests (v = 0) and the heading it turns
/// to, α + ω·dt, admits no forward motion (it points within π/2 + k_β σ_β of a close
/// measurement), ω is replaced by the turn in place (|ω| <= ω_max) towards the admissible
/// heading nearest to goal_bearing_rad — tangential to or away from the close neighbours — so a
/// drone held at rest by the rule turns to where it may move instead of waiting with its nose at
/// the neighbour. Turning in place moves no part of the disc body. No change when every heading
/// is blocked (close measurements all around) or the rule is inactive. Returns true if changed.
bool close_range_turn(const CloseRangeSet& cr, const PlanInput& in, double goal_bearing_rad,
                      double v_cmd_mps, double& omega_cmd_radps);

struct RangeBearingMeasurement;  // track_manager.hpp

/// Copies the measurement of neighbour nb.id among `fixes` (ids ascending, e.g. one period's)
/// into nb's uv_* fields, its age t_s - z.t_s; leaves them (none) when there is none.
void set_uv_fix(const std::vector<RangeBearingMeasurement>& fixes, double t_s,
                NeighbourTrack& nb);

/// Throws std::invalid_argument naming the field when a neighbour's measurement fields are
/// unusable: uv_age_s NaN or negative; with a finite age, range not in (0, 1e6], bearing not
/// finite, sigmas negative or not finite.
void validate_uv_measurement(const NeighbourTrack& nb);

}  // namespace uvswarm
