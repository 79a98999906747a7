#pragma once
/// @file clearance_cost.hpp
/// @brief Internal to the UAVF planner (docs/algorithm.md §5.22): a soft clearance term, so
/// the cheapest conflict-free candidate does not graze the inflated contact radius (where
/// track noise flips it into conflict and back between decisions). Not installed.
#include "uavf_scene.hpp"

namespace uvswarm::uavf_detail {

/// max over the soft partners of max(0, 1 - m_j/D), m_j = closest approach of the roll-out
/// `path` and partner j's predicted path over the first n_samples samples minus the contact
/// radius (own radius + margin + partner radius + the partner's extra at the horizon's middle),
/// D = clearance_m; 0 when no partner comes within D of contact. In [0, 1].
double clearance_shortfall(const UavfParams& P, const PlanInput& in, const Scene& sc,
                           const SampledPath& path, int n_samples, double clearance_m);

}  // namespace uvswarm::uavf_detail
