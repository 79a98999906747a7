#pragma once
/// @file uavf_pass.hpp
/// @brief Internal to the UAVF planner (docs/algorithm.md §5.25): the pass-side memory of
/// pass_side.hpp applied to one decision's scene. Not installed.
#include "uavf_scene.hpp"
#include "uvswarm/pass_side.hpp"

namespace uvswarm::uavf_detail {

/// Updates the held passes from the decision's tracks (update_pass_memory; a neighbour's
/// needed miss r_c = own radius + margin + its radius + sigma_scale·(its position 1-sigma
/// radius)) and points sc.pass at them (null: none held, w_pass_side = 0, or in liveness
/// recovery).
void mark_held_passes(const UavfParams& P, const PlanInput& in, bool recovering, PassMemory& m,
                      Scene& sc);

/// pass_shortfall of the roll-out `path` (first n_samples samples) against sc.pass; 0 when
/// null. In [0, 1].
double held_pass_shortfall(const UavfParams& P, const PlanInput& in, const Scene& sc,
                           const SampledPath& path, int n_samples);

}  // namespace uvswarm::uavf_detail
