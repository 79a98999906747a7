#pragma once
/// @file uavf_depth.hpp
/// @brief Internal to the UAVF planner: penetration depth of a path into the braking tubes and
/// the non-cooperative partners' hard discs, and the tie-break of the braking fallback when
/// every option is already in contact (docs/algorithm.md §5.15). Not installed.
#include <cstddef>
#include <vector>

#include "uavf_scene.hpp"

namespace uvswarm::uavf_detail {

/// Deepest sampled penetration [m] of an own braking path (plant period, sc.n_brake samples)
/// into the cooperative neighbours' braking tubes: max over tubes j and samples k of
/// R_jk − |own_k − c_jk|, k >= 1 (sample 0 is the same for every option; positive = inside;
/// −inf without tubes).
double braking_depth(const Scene& sc, const std::vector<Vec2>& own);

/// Deepest sampled penetration [m] of a horizon path (roll-out period) into the hard discs of
/// the non-cooperative partners (radius r_own + safety margin + r_nb + extra_k), samples k >= 1;
/// −inf if none.
double noncoop_depth(const UavfParams& P, const PlanInput& in, const Scene& sc,
                     const SampledPath& path);

/// Direction [unit vector, or zero] in which a drone at p_m leaves the braking tubes it is
/// inside of: the sum over those tubes (|p - c_j0| below the tube's largest radius) of the unit
/// vector away from the tube's centre, weighted by how deep p lies inside the largest radius.
/// With ra_m >= 0 (own radius + safety margin) also the hard discs of the non-cooperative
/// partners at sample 0 (radius ra_m + r_nb + extra_0; §5.19: close starts before the link).
Vec2 escape_direction(const Scene& sc, const Vec2& p_m, double ra_m = -1.0);

/// One option of a fallback: first contact t_s [s] (+inf = none), penetration depth_m [m],
/// escape = cosine between the heading after the first period and escape_direction (0 when
/// there is none), first-period speed v_mps and |omega| w_abs_radps.
struct FallbackKey {
  double t_s = -1.0;
  double depth_m = 0.0;
  double escape = 0.0;
  double v_mps = 0.0;
  double w_abs_radps = 0.0;
};

/// True when option a beats option b: a later first contact by more than tie_s; within the tie
/// and with a finite contact, a shallower penetration by more than depth_tie_m (it moves away
/// from what it already touches instead of waiting inside it: two drones at rest inside each
/// other's tubes froze); then (still in contact) the heading that points out of the tubes (a drone at
/// rest facing the neighbour it touches turns away in place before it can move away); then the
/// slower, then the smaller |omega| (the straight brake of §5.7).
bool fallback_better(const FallbackKey& a, const FallbackKey& b, double tie_s,
                     double depth_tie_m = 0.01);

}  // namespace uvswarm::uavf_detail
