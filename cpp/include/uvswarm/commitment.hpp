#pragma once
/// @file commitment.hpp
/// @brief UAVF plan commitment (docs/algorithm.md §5.9): the motion primitive a drone chose is
/// remembered (in PlannerMemory) and flown on — its remaining turn, then straight, at the same
/// speed — while it stays safe and nothing better by a hysteresis margin turns up. The
/// remembered primitive is also what the drone announces as its intent (intent.hpp), stamped
/// with the time it started, so a receiver predicts along what the sender really flies.
#include <utility>
#include <vector>

#include "uvswarm/types.hpp"

namespace uvswarm {

/// Parameters of plan commitment (UAVF parameters `commit`, `commit_margin`).
struct CommitParams {
  /// 0: decide afresh every period (the seed); 1: continue the committed primitive while a
  /// neighbour is threatening (fence state above Safe: others then plan on the announced
  /// primitive); 2: always. [0, 2]
  int mode = 1;
  /// A fresh candidate replaces a safe continuation only when its selection score J is lower by
  /// more than this (hysteresis in the units of B(c), whose goal term mu1·sigma_t is 6 for a
  /// primitive flying straight away from the goal) [-], [0, 100].
  double margin = 0.3;
  void validate() const;
};

/// The primitive a drone flies (per drone, in PlannerMemory): from t_s with turn rate omega0
/// reached towards omega (the turn-rate profile of candidates.hpp, limited by the turn
/// acceleration) for turn_s, then back to straight flight, speed v held.
struct CommittedPrimitive {
  bool valid = false;
  double t_s = 0.0;            ///< when the primitive started (the intent's timestamp) [s]
  double v_mps = 0.0;          ///< speed of the last decision [m/s] (the turn is committed,
                               ///< the speed is chosen afresh every period)
  double omega0_radps = 0.0;   ///< turn rate at t_s, where the profile starts [rad/s]
  double omega_radps = 0.0;    ///< turn rate of the turn [rad/s]
  double turn_s = 0.0;         ///< turn duration from t_s [s]
  double direction_rad = 0.0;  ///< direction of the primitive when chosen [rad]
  Vec2 goal_m{0.0, 0.0};       ///< goal at the decision: a new goal drops the plan
  bool recovering = false;     ///< liveness recovery at the decision: a change drops the plan
  /// (neighbour id, threat level) of every threatening neighbour at the decision: a new threat
  /// or a higher level drops the plan (the fence situation changed).
  std::vector<std::pair<int, int>> threats;
  int kept = 0;                ///< decisions since t_s that continued it (diagnostics)
  /// turn-rate change per roll-out step of its profile [rad/s]; < 0 = the planner's
  /// omega_accel_max·rollout_dt (a smooth-set primitive ramps slower, §5.13)
  double d_omega_step = -1.0;
};

}  // namespace uvswarm
