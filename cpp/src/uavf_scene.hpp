#pragma once
/// @file uavf_scene.hpp
/// @brief Internal to the UAVF planner: the per-decision scene (histogram, sweep partners,
/// braking tubes) and the contact checks of a candidate's roll-out and braking path
/// (docs/algorithm.md sections 5.3-5.7). Not installed.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "uvswarm/sweep.hpp"
#include "uvswarm/uavf.hpp"

namespace uvswarm::uavf_detail {

/// Largest 1-sigma radius of a 2x2 position covariance [m].
double max_sigma_radius(const Mat2& c);

/// Braking manoeuvres are checked over at most this many plant periods (a_min so small that
/// stopping takes longer is outside the guarantee, docs §5.7).
constexpr int kMaxBrakeSamples = 400;

/// Everything one decision needs that does not depend on the candidate.
struct Scene {
  std::vector<double> H;
  std::vector<std::uint8_t> binary, masked;
  std::vector<PolarDisc> mask_discs;
  // sweep partners, resampled at the roll-out times (relative clock: t0 = 0); the one that
  // blocked the last candidate is checked first (candidates in cost order are similar)
  std::vector<SampledPath> nb_paths;
  std::vector<double> nb_radius;
  std::vector<std::vector<double>> nb_extra;
  std::vector<BoundingCircle> nb_bound;  ///< partner path + radius + max extra
  std::vector<std::uint8_t> nb_coop;     ///< 0: hard horizon check (close UV-only track)
  std::vector<int> nb_id;                ///< the partner's broadcast id (-1: never sent one)
  std::vector<std::uint8_t> nb_soft;     ///< 0: not in the soft terms (right of way, §5.19)
  // braking tubes of cooperative neighbours at t_now + k·dt (plant period), k < n_brake
  int n_brake = 0;
  std::vector<std::vector<Vec2>> tube_c;
  std::vector<std::vector<double>> tube_R;  ///< r_own + r_nb + margin + e_k + k·sigma_k
  std::vector<BoundingCircle> tube_bound;
  bool emergency = false;
  const PassMemory* pass = nullptr;      ///< held passes (§5.25, uavf_pass.hpp); null: none
  /// signed distance [m] of the own centre to the nearest static obstacle at t_now (+inf: none)
  double obstacle_sd_m = HUGE_VAL;
  CloseRangeSet close;  ///< close-range rule at rest (close_range.hpp, §5.26)
  mutable std::size_t hint = 0;
};

/// §5.27: the contact radius against the static obstacles of a path that starts at the own
/// position — r_m, or, when the drone already is within r_m of an obstacle, just under its
/// present clearance (never below 0): a roll-out that goes deeper is in contact when it does,
/// one that moves out (or turns in place) is free. Before, a start inside the margin made every
/// roll-out "in contact at 0": the soft check could not tell out from in (a drone parked at the
/// wall forever), and the braking check ignored the obstacle (a drone flew through it).
inline double obstacle_contact_radius(const Scene& sc, double r_m) {
  constexpr double kInside_m = 1e-6;  // the start sample must not count as a contact
  return std::max(0.0, std::min(r_m, sc.obstacle_sd_m - kInside_m));
}

/// One pass over the neighbours: resample each once, feed the histogram (threatening ones,
/// fence) and the sweep partners (those that can reach us within the horizon), plus the
/// obstacles; fills the binary and masked histograms (prev_binary of mem is the hysteresis).
void build_scene(const UavfParams& P, const PlanInput& in, double v_hi, PlannerMemory& mem,
                 Scene& sc);

/// Earliest contact times [s from now] of a horizon roll-out (+inf when free): `t_all` over
/// every partner and the obstacles, `t_nc` over the non-cooperative partners only.
void horizon_contact(const UavfParams& P, const PlanInput& in, const Scene& sc,
                     const SampledPath& path, double& t_all, double& t_nc);

/// First contact [s from now] of an own braking path (plant period) with the braking tubes and
/// the obstacles; +inf when braking-safe.
double braking_contact(const UavfParams& P, const PlanInput& in, const Scene& sc,
                       const std::vector<Vec2>& own);

/// §5.21: the contact time of a speed plan's roll-out `path` on the look-ahead L =
/// speed_plan.lookahead_s: t_all_s (the horizon check) when finite, else the first contact of
/// the roll-out and every soft cooperative partner continued straight from the horizon's end
/// (radius grown by deviation_growth_mps) up to L; scaled by T/L into the horizon (+inf: free).
double speed_plan_contact(const UavfParams& P, const PlanInput& in, const Scene& sc,
                          const SampledPath& path, double t_all_s);

/// Passing-side rule (liveness.hpp): 1 when the roll-out passes a conflicting partner with
/// that partner on its right, else 0; only the first n_samples samples count (-1: all).
int wrong_side(const UavfParams& P, const PlanInput& in, const Scene& sc, const SampledPath& path,
               int n_samples = -1);

}  // namespace uvswarm::uavf_detail
