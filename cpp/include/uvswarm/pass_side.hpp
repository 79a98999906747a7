#pragma once
/// @file pass_side.hpp
/// @brief UAVF pass-side memory (docs/algorithm.md §5.25, issue 13): at the first conflict with
/// a neighbour a drone fixes the side on which the two pass and a clearance target, and holds
/// both until the closest approach has passed. Not in the seed (it re-decides every period).
///
/// Both drones of a pair derive the same side without a message: the side is the sign of the
/// closest-approach miss in the *relative* frame, sign(v_rel × r), r = p_nb − p, v_rel = v − v_nb,
/// which is the same number seen from either drone (both vectors change sign). The rule keeps
/// right (+1: the neighbour passes on the left of the relative motion, as the w_side rule of
/// §5.8) unless the constant-velocity miss already lies clearly on the other side (below
/// −band), so only a track error larger than the band can make the two disagree.
///
/// Each drone also fixes, at engagement, its own half of the lateral offset the pair needs
/// (measured from its own straight line then, so later track noise does not move the target)
/// and a candidate whose roll-out lies short of it at the closest approach pays
/// w·clamp(1 − y/offset, 0, 1). The held side and target enter only the soft selection score J
/// (a penalty, never a hard check): the braking check, the hard horizon checks and the
/// fallbacks of §5.7 decide safety exactly as without the rule.
#include <cmath>
#include <vector>

#include "uvswarm/types.hpp"

namespace uvswarm {

/// Parameters of the pass-side rule (UAVF parameters `w_pass_side`, `pass_offset_m`,
/// `pass_engage_s`, `pass_cos_max`).
struct PassSideParams {
  /// Weight of the held-pass shortfall in J, [0, 1e3]; 0 = off (the planner before §5.25).
  double w_pass = 1.0;
  /// Clearance margin D [m], (0, 100]: the pair's held miss is r_c + D, r_c the contact radius
  /// grown by k·sigma of the track at engagement, so the chosen plans stay D clear of the
  /// conflict boundary that track noise moves (they no longer graze it).
  double offset_m = 2.0;
  /// A neighbour engages when its constant-velocity closest approach is within this time and
  /// within contact + D [s], (0, 60] (3 s: the planner's horizon, where the conflict enters).
  double engage_s = 3.0;
  /// Only pairs whose velocities make an angle with cosine at most this engage, [-1, 1]
  /// (−0.5: head-on and wide crossings; 1: every geometry).
  double cos_max = -0.5;
  /// Throws std::invalid_argument naming the field and its range.
  void validate() const;
};

/// One neighbour whose pass is held (PlannerMemory::pass): the side, and the own lateral
/// offset from the own straight line at engagement (p0 + u0·s) that the drone keeps at the
/// closest approach — its half of the miss the pair needs, fixed from the engagement's
/// geometry so that later track noise does not move it.
struct HeldPass {
  int id = -1;               ///< the neighbour's track id
  int side = 1;              ///< +1: it passes on the left of the relative motion; −1: right
  double t_engaged_s = 0.0;  ///< when the side was fixed [s]
  double t_seen_s = 0.0;     ///< last decision at which it was tracked [s]
  double t_cpa_s = 0.0;      ///< absolute time of the closest approach at engagement [s]
  Vec2 p0_m{0.0, 0.0};       ///< own position at engagement [m]
  Vec2 n0{0.0, 1.0};         ///< unit normal of the own straight line, towards the held offset
  double offset_m = 0.0;     ///< target offset along n0 at the closest approach [m], > 0
};

/// Held passes of one drone (value type, owned by the caller with the rest of PlannerMemory).
struct PassMemory {
  std::vector<HeldPass> held;
  double t_last_s = -HUGE_VAL;  ///< time of the last update (time running backwards clears)
};

/// Constant-velocity closest approach of a neighbour: time t_cpa [s] (negative: passed) and
/// the signed miss [m], > 0 when the neighbour passes on the left of the relative motion
/// (pair-symmetric: both drones compute the same value).
struct PassGeometry {
  double t_cpa_s = HUGE_VAL;
  double miss_m = HUGE_VAL;
};
PassGeometry pass_geometry(const Vec2& p_m, const Vec2& v_mps, const Vec2& p_nb_m,
                           const Vec2& v_nb_mps);

/// The side fixed at engagement: +1 (keep right) unless miss_m < −band_m.
int choose_pass_side(double miss_m, double band_m);

/// One neighbour as the rule sees it: id, position, velocity, the miss the pair needs r_c
/// (own radius + its radius + margin + k·sigma of its track) [m].
struct PassNeighbour {
  int id = -1;
  Vec2 p_m{0.0, 0.0};
  Vec2 v_mps{0.0, 0.0};
  double r_c_m = 0.0;
};

/// Per decision at t_s, before the candidates are scored: drops held passes whose closest
/// approach has passed (constant-velocity t_cpa < 0), that were not tracked for more than 1 s,
/// or all of them when time ran backwards or w_pass = 0; engages every other neighbour (id >=
/// 0) in conflict — 0 < t_cpa <= engage_s, |miss| < r_c + D, velocity cosine <= cos_max, both
/// moving — with side s = choose_pass_side(miss, r_c), n0 the own line's normal on the side
/// that moves the miss towards s (the own displacement −s·n_rel, n_rel the left normal of
/// v_rel), and offset (r_c + D − s·miss) / (2 |n0·n_rel|): half of what the pair needs, each
/// drone moving its half (not engaged when |n0·n_rel| < 0.3: a lateral move barely changes
/// the miss).
void update_pass_memory(const PassSideParams& p, double t_s, const Vec2& p_m, const Vec2& v_mps,
                        const std::vector<PassNeighbour>& nbs, PassMemory& m);

/// Shortfall of a roll-out (samples p_k at t_s + k·dt_s, k < n) against the held passes: max
/// over them of clamp(1 − y/offset, 0, 1), y = (p_k − p0)·n0 at the sample nearest the held
/// closest approach (clamped to [1, n − 1]). 0 without held passes. In [0, 1].
double pass_shortfall(const PassMemory& m, const Vec2* p_m, int n, double t_s, double dt_s);

/// Held side of neighbour id (0: none).
int held_side(const PassMemory& m, int id);

}  // namespace uvswarm
