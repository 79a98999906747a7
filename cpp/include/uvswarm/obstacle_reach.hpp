#pragma once
/// @file obstacle_reach.hpp
/// @brief Speed-independent look-ahead against static obstacles (docs/algorithm.md §5.14).
///
/// A horizon roll-out flown at speed v covers v·T: against a *static* obstacle the time to
/// contact of a slow candidate grows as 1/v, so with v_min = 0 "slow down until the contact
/// leaves the horizon" is always conflict-free, and the time-to-contact selection of §5.8 parks
/// a drone at rest in front of any wall that lies across its goal line (waiting never clears a
/// static obstacle). The reach path fixes the look-ahead *distance* instead: the candidate's
/// own roll-out (its turn included, at its own speed) continued straight along its final
/// direction, resampled by arc length at v_ref·dt, so sample k is where a drone flying that
/// geometry at v_ref would be at k·dt. Its first obstacle contact is the soft conflict time at
/// the reference speed.
#include "uvswarm/obstacles.hpp"
#include "uvswarm/types.hpp"

namespace uvswarm {

/// Writes n samples q[k] at arc length k·step_m along the polyline p[0..n_p-1] continued past
/// its end along the unit direction (cos, sin)(dir_rad). step_m >= 0; n, n_p >= 1.
void reach_path(const Vec2* p, int n_p, double dir_rad, double step_m, int n, Vec2* q);

/// Soft conflict time [s] of a candidate against the static obstacles at the reference speed:
/// the first contact (disc of radius r_m) of the reach path of its roll-out p[0..n-1] (sampled
/// every dt_s, final direction dir_rad) at v_ref_mps, or +inf when it is free, when the
/// candidate flies at least v_ref (its roll-out already covers v_ref·T) or when the reach path
/// passes within goal_tol_m of the goal before the contact (the drone has arrived there).
double reach_obstacle_contact(const Vec2* p, int n, double dir_rad, double v_cand_mps,
                              double v_ref_mps, double dt_s, double r_m,
                              const Obstacles& obstacles, const Vec2& goal_m, double goal_tol_m);

}  // namespace uvswarm
