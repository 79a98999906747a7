#pragma once
/// @file flow_rule.hpp
/// @brief UAVF roundabout flow rule (docs/algorithm.md §5.20, issue 9 fifth pass): a
/// decentralised right offset of the goal bearing that every drone computes from the state
/// messages it received, so that crossing and opposing traffic is passed on the same side long
/// before the 3 s horizon sees it — a circle swap becomes a vortex around its centre instead
/// of a jam in it. It only moves the reference bearing of sigma_t (a soft preference, like the
/// stuck recovery's rotation, §5.8 rule 3); the braking-safe check and the hard checks are
/// untouched, so §5.7's safety argument does not depend on it.
///
/// For every cooperative neighbour j (an authenticated state message at most coop_age_s old,
/// id >= 0) moving across or against the own goal line (cos of the angle between the own
/// nominal velocity u = v_nom·ĝ and v_j at most cos_max, or j at rest), the straight-line
/// closest approach of p + u·t and p_j + v_j·t over t in (0, min(lookahead_s, d_goal/v_nom)]:
/// at time t*, miss distance m. It is a conflict when m < r_own + r_j + clearance_m; its
/// conflict point lies at distance L = v_nom·t* along the goal line. With n the number of
/// conflicts, the roundabout radius is rho = min(radius_max_m, radius_m + n·spacing_m/(2π))
/// (room for the n conflicting drones on a circle at spacing_m), and conflict j asks for the
/// right rotation phi_j = w_j·asin(min(1, rho/L)) — the bearing that passes a disc of radius rho
/// around the conflict point on its right — faded by w_j = min(1, 2(1 − m/m_c)) so the
/// reference moves continuously as a conflict appears or clears. The rotation is
/// min(max_rad, max_j phi_j) >= 0 (to the right).
#include "uvswarm/flow_gate.hpp"
#include "uvswarm/planner.hpp"

namespace uvswarm {

struct FlowParams {
  int enabled = 0;              ///< flow_rule: 1 on, 0 off (the planner of §5.19; the
                                ///< default: measured slower in random fields, §5.20), {0, 1}
  double lookahead_s = 8.0;     ///< flow_lookahead_s: conflicts up to this far ahead [s], (0, 60]
  double clearance_m = 3.0;     ///< flow_clearance_m: conflict when the straight-line miss is
                                ///< below r_own + r_nb + this [m], [0, 100]
  double radius_m = 6.0;        ///< flow_radius_m: smallest roundabout radius [m], [0, 1e3]
  double spacing_m = 4.0;       ///< flow_spacing_m: room per conflicting drone on the
                                ///< roundabout [m], [0, 100]
  double radius_max_m = 40.0;   ///< flow_radius_max_m: largest roundabout radius [m], [0, 1e4]
  double cos_max = 0.5;         ///< flow_cos_max: only traffic whose direction differs from
                                ///< the own by more than acos(this) counts, [-1, 1]
  double max_rad = 0.6;         ///< flow_max_rad: largest rotation [rad], [0, pi]
  double free_cruise_mps = 0.0;   ///< flow_free_cruise_mps: cruise speed while no tracked
                                  ///< neighbour conflicts with the goal line within the
                                  ///< look-ahead (capped by v_max; 0 = off: v_cruise), [0, 100];
                                  ///< off by default (measured slower in swaps, docs §5.20)
  /// flow_centre_min: the roundabout gate (docs §5.23). 0 = off (every crossing conflict
  /// rotates, the rule of §5.20 bit for bit); n > 0: only conflicts whose conflict points lie
  /// within centre_window_m of each other along the goal line count (the densest such window),
  /// and the rotation is scaled by clamp(S − (n − 1), 0, 1), S = the window's summed fades:
  /// a roundabout needs n conflicts sharing one centre, [0, 1000]
  double centre_min = 0.0;
  double centre_window_m = 16.0;  ///< flow_centre_window_m: length of that window [m], (0, 1e4]
  double hold_max_s = 20.0;  ///< flow_hold_max_s: longest stay in one roundabout, and the
                             ///< pause before joining another [s], (0, 1e3]
  void validate() const;
};

/// What the flow rule found for one decision.
struct FlowDecision {
  double rotation_rad = 0.0;  ///< right rotation of the goal bearing, >= 0
  int n_cross = 0;            ///< cooperative crossing / opposing conflicts (the rotation's)
  int n_any = -1;             ///< straight-line conflicts with any track (-1: not evaluated)
  int n_centre = 0;           ///< conflicts in the densest window (the gate's; 0 = gate off)
  double gate = 1.0;          ///< the gate's factor in [0, 1] (1 when the gate is off)
  Vec2 centre_m{0.0, 0.0};    ///< the detected common centre (gate > 0 only)
  double rho_m = 0.0;         ///< its roundabout radius (gate > 0 only)
};

/// The flow rule for this decision (see the file comment): the right rotation [rad] (>= 0) of
/// the goal bearing, 0 when disabled, at the goal, or without crossing conflicts; v_nom_mps the
/// own nominal speed along the goal line, coop_age_s the largest message age of a cooperative
/// neighbour. n_any also counts conflicts with same-direction and UV-only tracks (an
/// unauthenticated track can only withhold the free-flow speed, never grant it).
FlowDecision flow_decision(const FlowParams& p, const PlanInput& in, double v_nom_mps,
                           double coop_age_s);

/// The rotation to apply: d.rotation_rad with the gate off (centre_min = 0, §5.20); with it
/// (§5.23) the roundabout memory m is joined when the gate is fully open (gate = 1) and no
/// roundabout was left within hold_max_s, and the rotation is roundabout_rotation() about its
/// centre until the drone leaves it (the goal line clears the disc) or hold_max_s has passed.
double flow_rotation(const FlowParams& p, const PlanInput& in, const FlowDecision& d,
                     RoundaboutMemory& m);

/// Cruise speed of the decision: free_cruise_mps when enabled and the decision found no
/// conflict with any track (n_any == 0) and the drone is not recovering, else v_cruise_mps.
double flow_cruise_speed(const FlowParams& p, const FlowDecision& d, double v_cruise_mps,
                         bool recovering);

}  // namespace uvswarm
