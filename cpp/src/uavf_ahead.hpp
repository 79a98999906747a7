#pragma once
/// @file uavf_ahead.hpp
/// @brief Internal to the UAVF planner: the look-ahead of neighbour conflicts past the roll-out
/// horizon (docs/algorithm.md §5.18, issue 13). Not installed.
///
/// The time-to-contact term of §5.8 sees a conflict only once it is within the horizon T
/// (3 s): before, every candidate is "free". In a crossing at 8 m/s each (closing ≈ 11 m/s) a
/// conflict enters the horizon 35 m away; the cheapest candidate then pushes it just past T
/// again, every period, until the braking check forces a sharp swerve at ≈ 12 m (S1 seed 6:
/// every smooth candidate braking-unsafe, a 1.44 rad/s seed-set turn, Σω² ×3). Here each
/// candidate's roll-out is continued straight (its last chord) to `lookahead_s`, the
/// threatening neighbours' predictions are continued the same way (resample_neighbour: linear
/// past the prediction's end), and the first contact t_a (same radii as the horizon check:
/// r_own + r_nb + s + the estimate's k·sigma, + deviation_growth·t) adds the soft cost
/// w_ahead·(1 − min(t_a, L)/L) to the selection score J. It is soft (never a hard check) and
/// ≥ 0, so J's lower bound B + w_prune·[pruned] and every safety check are unchanged.
#include <vector>

#include "uavf_scene.hpp"

namespace uvswarm::uavf_detail {

/// The threatening neighbours' predictions over the look-ahead (filled by build_lookahead).
struct Lookahead {
  int n_samples = 0;                        ///< samples of each path (L / roll-out dt + 1)
  std::vector<SampledPath> paths;
  std::vector<double> radius;               ///< neighbour body radius [m]
  std::vector<std::vector<double>> extra;   ///< k·sigma + deviation growth per sample [m]
};

/// Fills la for the neighbours above Safe (none when P.ahead.w_ahead or lookahead_s is 0).
void build_lookahead(const UavfParams& P, const PlanInput& in, Lookahead& la);

/// w_ahead·(1 − min(t_a, L)/L) for the roll-out `path` (K + 1 samples at the roll-out dt),
/// continued straight to the look-ahead; 0 when nothing conflicts.
double ahead_cost(const UavfParams& P, const PlanInput& in, const Lookahead& la,
                  const SampledPath& path);

}  // namespace uvswarm::uavf_detail
