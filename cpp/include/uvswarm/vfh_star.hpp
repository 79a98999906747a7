#pragma once
/// @file vfh_star.hpp
/// @brief Baseline VFH* (Ulrich & Borenstein 2000): VFH+ plus an A* look-ahead over projected
/// positions. From the current position the VFH+ primary candidates are projected a step d_s
/// along the trajectory the drone would fly (turn at the minimum turning radius towards the
/// candidate, then straight); at each projected position a new VFH+ histogram gives the next
/// candidates, up to the goal depth n_g. Costs (k_t = next waypoint's sector at that node):
///   g(c_0) = mu1·D(c, k_t) + mu2·D(c, theta_0/alpha) + mu3·D(c, k_{n,i-1})           (depth 0)
///   g(c_i) = lambda^i·[mu1·D(c, k_t) + mu2·D(c, theta_i/alpha) + mu3·D(c, c_{i-1})]  (depth i)
///   h(n_i) = lambda^i·[mu2·D(k_t, theta_i/alpha) + mu3·D(k_t, c_i)] (the cost of continuing
///            towards the target next, goal term 0), h = 0 at depth n_g.
/// The primary candidate on the cheapest branch reaching depth n_g is chosen. The target is the
/// next waypoint of the OMPL global path computed in setup (global_path.hpp).
#include "uvswarm/vfh_plus.hpp"

namespace uvswarm {

struct VfhStarParams {
  VfhPlusParams base;
  int n_g = 4;                     ///< goal depth (look-ahead steps), [1, 12]
  double d_s_m = 4.0;              ///< projection step distance [m], (0, 1e3]
  double lambda = 0.8;             ///< discount factor of projected costs, (0, 1]
  int max_nodes = 400;             ///< A* expansion budget, [1, 1e6]
  double waypoint_radius_m = 3.0;  ///< a waypoint is passed within this distance [m], (0, 1e3]
  double gp_solve_time_s = 2.0;    ///< OMPL safety cap in setup [s], (0, 60]
  int gp_max_samples = 1000;       ///< PRM* roadmap milestones (deterministic stop), [10, 1e7]
  double gp_resolution_m = 0.25;   ///< OMPL motion validation resolution [m], (0, 100]
  void validate() const;
};

class VfhStarPlanner final : public Planner {
 public:
  VfhStarPlanner() = default;
  explicit VfhStarPlanner(const VfhStarParams& p);
  std::string name() const override { return "vfh_star"; }
  std::vector<ParamInfo> params() const override;
  void set_param(const std::string& name, double value) override;
  /// Computes the global path (plan_global_path; straight segment without obstacles) into
  /// mem.global_path_m. Throws std::domain_error if start/goal are blocked or no path exists.
  void setup(const SetupInput& in, PlannerMemory& mem) const override;
  PlanOutput plan(const PlanInput& in, PlannerMemory& mem) const override;
  /// It reads no neighbour prediction at all (positions, velocities and radii only).
  bool needs_prediction(const PlanInput&, const NeighbourTrack&,
                        const PredictionEnvelope&) const override {
    return false;
  }
  const VfhStarParams& parameters() const { return p_; }

 private:
  VfhStarParams p_;
};

/// One projected step of VFH*: from (p, theta) towards direction `dir`, turning at radius r
/// (r = 0: turn in place) then straight, total path length d_s. Writes the new pose.
void vfh_star_project(const Vec2& p_m, double theta_rad, double dir_rad, double r_m, double d_s_m,
                      Vec2& p_out, double& theta_out);

}  // namespace uvswarm
