#pragma once
/// @file uavf.hpp
/// @brief UAVF, the seed's enhanced VFH*: a certainty histogram (m = C·zeta²) over the
/// neighbours' PREDICTED positions, candidate motion primitives (v, omega) scored by
/// B(c) = mu1·sigma_t + mu2·sigma_v + mu3·sigma_h + mu4·sigma_d over the horizon, pruned by the
/// masked histogram, sorted by cost and accepted at the first one whose space-time sweep is
/// collision-free against every threatening neighbour's predicted trajectory (inflated by its
/// k-sigma position uncertainty) and the static obstacles.
#include "uvswarm/braking.hpp"
#include "uvswarm/candidates.hpp"
#include "uvswarm/close_range.hpp"
#include "uvswarm/commitment.hpp"
#include "uvswarm/cost.hpp"
#include "uvswarm/flow_rule.hpp"
#include "uvswarm/histogram.hpp"
#include "uvswarm/jerk_profile.hpp"
#include "uvswarm/liveness.hpp"
#include "uvswarm/pass_side.hpp"
#include "uvswarm/planner.hpp"
#include "uvswarm/smoothing.hpp"
#include "uvswarm/speed_plan.hpp"

namespace uvswarm {

struct UavfParams {
  HistogramParams hist;
  CandidateParams cand;
  CostWeights mu;
  double v_cruise_mps = 8.0;       ///< preferred cruise speed [m/s], [0, 100]
  double goal_tolerance_m = 1.0;   ///< goal reached within this distance [m], (0, 100]
  /// Arrival turn rate [rad/s], [0, 100]; 0 = off (docs §5.17): the preferred speed is at most
  /// arrival_omega_radps · r, with r = d_goal / (2 sin min(|e|, π/2)) the radius of the arc that
  /// reaches a goal at distance d_goal and heading error e, so a drone abeam its goal slows
  /// enough to turn onto it instead of orbiting it at the braking speed.
  double arrival_omega_radps = 1.0;
  /// 1: the Emergency replanning of §5.2 (hysteresis and smoothness reference dropped) only
  /// when a neighbour becomes Emergency; 0: at every decision while one is (docs §5.18), [0, 1].
  int emergency_onset = 1;
  double sigma_scale = 2.0;        ///< neighbours inflated by sigma_scale·(1-sigma radius), [0, 10]
  double emergency_ttc_s = 1.0;    ///< fallback: EmergencyStop when even the safest braking
                                   ///< candidate collides within this time [s], [0, 30]
  double deviation_growth_mps = 0.5;  ///< sweep partners inflated by this x look-ahead time:
                                      ///< the prediction's error grows with t [m/s], [0, 10]
  int hist_stride = 5;             ///< every hist_stride-th prediction sample enters the
                                   ///< histogram, [1, 1000]
  int sweep_all_neighbours = 1;    ///< 1: Safe neighbours that can reach us within the horizon
                                   ///< are sweep-checked too (safety net); 0: only
                                   ///< PotentialDanger / Emergency ones, [0, 1]
  int sweep_backend = 0;           ///< 0 analytic, 1 FCL (SweepBackend), [0, 1]
  double obstacle_sample_m = 1.0;  ///< polygon boundary sampling for the histogram [m], [0.05, 100]
  int obstacle_reach = 1;          ///< 1: soft obstacle conflicts over the distance v_pref·T
                                   ///< whatever the candidate's speed (obstacle_reach.hpp,
                                   ///< docs §5.14); 0: over its own roll-out, [0, 1]
  /// Weight of the soft clearance term w·max_j max(0, 1 - m_j/clearance_m) of the selection
  /// score, m_j the roll-out's closest approach to partner j beyond contact (docs §5.22), [0, 1e3];
  /// 0 = off (the default: it trades head-on jerk for S2 turn rate and dense makespan).
  double w_clearance = 0.0;
  double clearance_m = 3.0;        ///< its clearance scale D [m], (0, 100]
  BrakingParams brake;             ///< braking safety (braking.hpp, docs §5.7)
  LivenessParams live;             ///< time-to-contact cost, passing side, stuck recovery (§5.8)
  CommitParams commit;             ///< plan commitment and its hysteresis (commitment.hpp, §5.9)
  SmoothParams smooth;             ///< command smoothness between decisions (smoothing.hpp, §5.10)
  JerkProfileParams profile;       ///< smooth candidate set tried first (jerk_profile.hpp, §5.13)
  FlowParams flow;                 ///< roundabout flow rule (flow_rule.hpp, §5.20)
  SpeedPlanParams speed_plan;      ///< speed-plan candidates (speed_plan.hpp, §5.21)
  PassSideParams pass;             ///< held pass side and clearance (pass_side.hpp, §5.25)
  CloseRangeParams close;          ///< close-range rule at rest (close_range.hpp, §5.26)
  void validate() const;
};

class UavfPlanner final : public Planner {
 public:
  UavfPlanner() = default;
  explicit UavfPlanner(const UavfParams& p);
  std::string name() const override { return "uavf"; }
  std::vector<ParamInfo> params() const override;
  void set_param(const std::string& name, double value) override;
  PlanOutput plan(const PlanInput& in, PlannerMemory& mem) const override;
  /// A Safe neighbour's prediction enters only build_scene's sweep-partner reach test
  /// (sweep_all_neighbours); false when the envelope cannot pass it (uavf_scene.cpp).
  bool needs_prediction(const PlanInput& in, const NeighbourTrack& nb,
                        const PredictionEnvelope& env) const override;
  const UavfParams& parameters() const { return p_; }

 private:
  UavfParams p_;
};

/// Neighbour's positions at t_now + k·dt, k = 0..K (its prediction interpolated, extrapolated
/// linearly past its end; constant acceleration from p, v, a when it has no prediction), and
/// sigma_scale·(1-sigma radius) at the same times (from the prediction's covariances, or
/// pos_cov_m2 when there are none). Used by UAVF's sweeps and by tests.
void resample_neighbour(const NeighbourTrack& nb, double t_now_s, double dt_s, int K,
                        double sigma_scale, std::vector<Vec2>& p_out,
                        std::vector<double>& extra_out);

}  // namespace uvswarm
