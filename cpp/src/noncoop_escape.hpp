#pragma once
/// @file noncoop_escape.hpp
/// @brief Internal to the UAVF planner (docs/algorithm.md §5.22): deferring the hard check of a
/// close UV-only track while an escape from it stays open. Not installed.
#include "uavf_scene.hpp"

namespace uvswarm::uavf_detail {

/// True when, after candidate c's first period, one of the escape turns — ±omega_max held for
/// kEscapeTurn_s[i], then straight, at c's speed — keeps clear of every close UV-only track
/// (the hard partners of the scene) over their look-ahead (noncoop_horizon_s).
bool noncoop_escape_exists(const UavfParams& P, const PlanInput& in, const Scene& sc,
                           const Candidate& c);

/// §5.22: a candidate whose horizon roll-out meets a close UV-only track first at t_nc_s may
/// still be flown when t_nc_s >= noncoop_defer_s (> 0, braking check on) and an escape exists
/// (noncoop_escape_exists): the conflict then stays in the soft time-to-contact term at its
/// time t_nc_s, while the escape keeps the 8 s look-ahead hard.
bool noncoop_deferrable(const UavfParams& P, const PlanInput& in, const Scene& sc,
                        const Candidate& c, double t_nc_s);

}  // namespace uvswarm::uavf_detail
