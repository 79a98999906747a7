#pragma once
/// @file orca_planner.hpp
/// @brief ORCA (van den Berg et al. 2011) as the fourth planner behind the planner contract:
/// the same tracks as every planner (each NeighbourTrack's current estimated position and
/// velocity, no prediction, no threat filter), static obstacles as static discs, and the
/// holonomic ORCA velocity turned into a unicycle command (v, omega) within the same kinematic
/// limits (docs/algorithm.md §6.3):
///   v_A  = v·(cos alpha, sin alpha)            (the unicycle's current velocity = v_opt)
///   v_pref = v_p·(w - p)/|w - p|,  v_p = preferred_speed(d_goal, v_cruise, tol, limits),
///            w = the next waypoint of the global path (setup), the goal at the end
///   v*  = orca_velocity(p, v_A, r + s, v_pref, neighbours, discs)
///   omega = clamp(k_omega·wrap(atan2 v* - alpha), ±omega_max)
///   v   = |v*|·max(0, cos(atan2 v* - alpha)), then saturate_command
/// (the speed of v* projected on the heading: never faster than ORCA allows along the way the
/// drone actually flies). The safety margin s enlarges the own radius, as for the histograms'
/// r_{r+s}: it absorbs the unicycle's tracking error of v* (the role of the enlarged radius in
/// Alonso-Mora et al.'s NH-ORCA).
#include "uvswarm/orca.hpp"
#include "uvswarm/planner.hpp"

namespace uvswarm {

struct OrcaParams {
  OrcaAgentParams agent;           ///< neighbour range / count, time horizons (max speed = v_max)
  double safety_margin_m = 0.5;    ///< s added to the own radius [m], [0, 100]
  double k_omega = 2.0;            ///< omega = k·(heading error) [1/s], (0, 100]
  double v_cruise_mps = 8.0;       ///< preferred speed [m/s], [0, 100]
  double goal_tolerance_m = 1.0;   ///< (0, 100]
  double obstacle_sample_m = 1.0;  ///< polygon boundary sampling [m], [0.05, 100]
  double waypoint_radius_m = 3.0;  ///< a global-path waypoint is passed within this [m], (0, 1e3]
  int gp_max_samples = 1000;       ///< PRM* milestones of the global path, [10, 1e7]
  void validate() const;
};

class OrcaPlanner final : public Planner {
 public:
  OrcaPlanner() = default;
  explicit OrcaPlanner(const OrcaParams& p);
  std::string name() const override { return "orca"; }
  std::vector<ParamInfo> params() const override;
  void set_param(const std::string& name, double value) override;
  /// The global path around the static obstacles (plan_global_path, clearance = radius +
  /// margin, as VFH*'s): v_pref points at its next waypoint, as in RVO2's roadmap example
  /// (ORCA alone stalls in front of an obstacle across its straight line). The straight
  /// segment without obstacles. Throws std::domain_error when no path exists.
  void setup(const SetupInput& in, PlannerMemory& mem) const override;
  PlanOutput plan(const PlanInput& in, PlannerMemory& mem) const override;
  /// It reads no neighbour prediction at all (positions, velocities and radii only).
  bool needs_prediction(const PlanInput&, const NeighbourTrack&,
                        const PredictionEnvelope&) const override {
    return false;
  }
  const OrcaParams& parameters() const { return p_; }

 private:
  OrcaParams p_;
};

}  // namespace uvswarm
