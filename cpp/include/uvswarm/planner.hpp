#pragma once
/// @file planner.hpp
/// @brief The one planner contract that UAVF, VFH+ and VFH* honour (OMPL-style: named,
/// range-checked parameters; `setup` once per drone, `plan` once per control period).
///
/// Planners are const and stateless: everything a planner remembers between periods (previous
/// direction, binary-histogram hysteresis, global path) lives in PlannerMemory, owned by the
/// caller, one per drone. So one planner object serves every drone from many threads.
/// Planners see tracks and obstacles, never the world's true states.
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "uvswarm/commitment.hpp"
#include "uvswarm/emergency_onset.hpp"
#include "uvswarm/fence.hpp"
#include "uvswarm/flow_gate.hpp"
#include "uvswarm/kinematics.hpp"
#include "uvswarm/smoothing.hpp"
#include "uvswarm/liveness.hpp"
#include "uvswarm/obstacles.hpp"
#include "uvswarm/pass_side.hpp"
#include "uvswarm/prediction.hpp"
#include "uvswarm/prediction_envelope.hpp"
#include "uvswarm/types.hpp"

namespace uvswarm {

/// What the own drone knows of one neighbour (from its UKF track).
struct NeighbourTrack {
  int id = -1;
  Vec2 p_m{0.0, 0.0};       ///< estimated position [m]
  Vec2 v_mps{0.0, 0.0};     ///< estimated velocity [m/s]
  Vec2 a_mps2{0.0, 0.0};    ///< estimated acceleration [m/s²]
  Mat2 pos_cov_m2 = Mat2::Zero();
  Mat2 vel_cov_m2ps2 = Mat2::Zero();  ///< velocity covariance of the estimate [m²/s²]
  double radius_m = 0.5;    ///< neighbour's body radius [m]
  PredictedTrajectory prediction;  ///< over the planner horizon, t0 = now
  ThreatState threat = ThreatState::Safe;
  /// Age of the newest state message applied to this track [s]; +inf = never (tracked by UV
  /// only: non-cooperative, or no link yet). UAVF's braking check treats a neighbour as
  /// cooperative only while this is at most `coop_msg_age_s`.
  double msg_age_s = HUGE_VAL;
  /// The own UV range+bearing measurement of this neighbour (close_range.hpp, docs §5.26):
  /// its age [s] (+inf = none; the simulator sets 0 for a measurement of this period), range
  /// [m], world-frame bearing from the own position [rad] and their 1-sigma errors.
  double uv_age_s = HUGE_VAL;
  double uv_range_m = 0.0;
  double uv_bearing_rad = 0.0;
  double uv_range_sigma_m = 0.0;
  double uv_bearing_sigma_rad = 0.0;
};

/// Input of one planning decision.
struct PlanInput {
  double t_s = 0.0;          ///< now [s]
  double dt_s = 0.1;         ///< control period [s]
  DroneState self;           ///< own state (own sensors: exact or own estimate)
  double radius_m = 0.5;     ///< own body radius [m]
  Vec2 goal_m{0.0, 0.0};
  const std::vector<NeighbourTrack>* neighbours = nullptr;  ///< may be null = none
  const Obstacles* obstacles = nullptr;                       ///< may be null = none
  KinematicLimits limits;
  /// Own id, as broadcast in the state messages (NeighbourTrack::id of the others); -1 =
  /// unknown. UAVF's right-of-way rule (liveness.hpp rule 5) orders drones by it.
  int self_id = -1;
};

enum class PlanStatus { Ok = 0, NoFeasibleCandidate = 1, EmergencyStop = 2, GoalReached = 3 };
const char* to_string(PlanStatus s);

/// Why the planner chose what it chose (for plots, logs and tests).
struct PlanDiagnostics {
  std::vector<double> histogram;        ///< primary polar histogram (sector 0 = +x, CCW)
  std::vector<std::uint8_t> blocked;    ///< binary / masked histogram (1 = blocked)
  double chosen_direction_rad = 0.0;
  double cost = 0.0;                    ///< B(c) of the chosen candidate (0 if n/a)
  std::vector<double> cost_terms;       ///< e.g. {sigma_t, sigma_v, sigma_h, sigma_d}
  int candidates_evaluated = 0;
  int candidates_feasible = 0;
  bool replanned = false;               ///< UAVF: an Emergency triggered immediate replanning
  bool continued = false;               ///< UAVF: the committed primitive was kept (§5.9)
  int lookahead_nodes = 0;              ///< VFH*: A* nodes expanded
  /// Speed plan of the decision, announced in the intent (intent.hpp, docs §4.7): later periods
  /// move the speed towards plan_v_target_mps by plan_accel_mps2·dt per period. NaN: none (the
  /// speed is announced as held).
  double plan_v_target_mps = std::numeric_limits<double>::quiet_NaN();
  double plan_accel_mps2 = 0.0;         ///< [m/s²], >= 0
};

struct PlanOutput {
  double v_cmd_mps = 0.0;
  double omega_cmd_radps = 0.0;
  PlanStatus status = PlanStatus::Ok;
  PlanDiagnostics diag;
};

/// Per-drone memory carried between periods (value type, owned by the caller).
struct PlannerMemory {
  bool initialised = false;
  double prev_direction_rad = 0.0;       ///< k_{n,i-1}: previously chosen direction
  double prev_heading_rad = 0.0;         ///< phi_{i-1}
  std::vector<std::uint8_t> prev_binary; ///< VFH+ binary-histogram hysteresis
  std::vector<Vec2> global_path_m;       ///< VFH*: waypoints from the OMPL global path
  std::size_t next_waypoint = 0;
  LivenessMemory live;                   ///< UAVF: progress / stuck detection (liveness.hpp)
  CommittedPrimitive commit;             ///< UAVF: the primitive flown and announced (commitment.hpp)
  SmoothMemory smooth;                   ///< UAVF: previous command (smoothing.hpp, §5.10)
  EmergencyMemory emergency;             ///< UAVF: Emergency neighbours (emergency_onset.hpp)
  RoundaboutMemory roundabout;           ///< UAVF: the roundabout joined (flow_gate.hpp, §5.23)
  PassMemory pass;                       ///< UAVF: held pass sides (pass_side.hpp, §5.25)
};

/// A named parameter with its documented allowed range (inclusive).
struct ParamInfo {
  std::string name;
  double value = 0.0;
  double min = 0.0;
  double max = 0.0;
  std::string doc;
};

/// Once per drone before the first `plan` (e.g. VFH* computes its OMPL global path).
struct SetupInput {
  Vec2 start_m{0.0, 0.0};
  Vec2 goal_m{0.0, 0.0};
  double radius_m = 0.5;
  const Obstacles* obstacles = nullptr;
  Vec2 bounds_min_m{-1e3, -1e3};   ///< workspace bounds for global planning
  Vec2 bounds_max_m{1e3, 1e3};
  std::uint64_t seed = 0;
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual std::string name() const = 0;
  /// Named parameters with ranges (OMPL ParamSet-like).
  virtual std::vector<ParamInfo> params() const = 0;
  /// Sets a parameter; throws std::invalid_argument for an unknown name or out-of-range value
  /// (the message names the parameter and its range). Cross-parameter constraints (e.g.
  /// mu1 > mu2 + mu3 + mu4) are checked here too.
  virtual void set_param(const std::string& name, double value) = 0;
  double get_param(const std::string& name) const;
  /// Once per drone.
  virtual void setup(const SetupInput& in, PlannerMemory& mem) const;
  /// One decision. Const and thread-safe; all state in `mem`. Throws std::invalid_argument on
  /// NaN states or invalid limits.
  virtual PlanOutput plan(const PlanInput& in, PlannerMemory& mem) const = 0;
  /// Whether plan(in) could read the prediction of neighbour nb (complete but for its
  /// prediction, threat state Safe) in a way that matters, knowing only that the prediction
  /// lies in env (prediction_envelope.hpp); `in` is complete but for in.neighbours (not read).
  /// The simulator leaves the prediction of a neighbour that provably stays Safe empty when
  /// this is false (issue 10). Default true; a planner that reads more must say so here.
  virtual bool needs_prediction(const PlanInput& in, const NeighbourTrack& nb,
                                const PredictionEnvelope& env) const {
    (void)in, (void)nb, (void)env;
    return true;
  }
};

// ---- Shared pieces of the three planners (planner.cpp) ------------------------------------

/// Throws std::invalid_argument naming the field unless the input is usable: finite own state
/// (p_m, heading_rad, v_mps, omega_radps), t_s, dt_s > 0, radius_m > 0, valid limits
/// (KinematicLimits::validate), goal finite, every neighbour finite with radius_m >= 0 and
/// finite predictions, obstacles valid (Obstacles::validate).
void validate_plan_input(const PlanInput& in);

/// Sets `mem` from the current heading when setup() was not called (previous direction and
/// heading = heading_rad), so plan() works on a fresh PlannerMemory.
void init_memory_if_needed(const PlanInput& in, PlannerMemory& mem);

/// The stop command (v = 0, omega = 0 saturated by the limits from the current speed) with
/// `status`, written into `out` (diagnostics already in `out` are kept).
void stop_command(const PlanInput& in, PlanStatus status, PlanOutput& out);

/// A disc obstacle in the inertial frame: a neighbour, a static circle or a sample of a
/// polygon boundary (body_radius 0).
struct WorldDisc {
  Vec2 c_m{0.0, 0.0};        ///< centre [m]
  double body_radius_m = 0;  ///< the obstacle's own radius [m]
  double r_rs_m = 0;         ///< inflated radius r_{r+s} = r_own + body + margin [m]
};

/// Static obstacles as discs near p: circles whose boundary is within range_m (r_rs = r_own +
/// r + margin), polygon boundaries sampled every sample_m where within range_m (r_rs = r_own +
/// margin). Appends to out.
void obstacle_discs(const Obstacles& obs, const Vec2& p_m, double r_own_m, double margin_m,
                    double range_m, double sample_m, std::vector<WorldDisc>& out);

/// Baselines' direction -> (v, omega) for the unicycle: omega = clamp(k_omega·wrap(dir - alpha),
/// ±omega_max); speed as in VFH's speed control (Borenstein & Koren 1991, kept by VFH+):
/// v' = v_ref·(1 - min(h_c, h_m)/h_m), v = v'·(1 - |omega|/omega_max) + v_min, with h_c the
/// primary histogram in the current heading's sector; then capped by the stopping speed
/// sqrt(2|a_min|d_goal) and saturated to what is reachable in one period.
void direction_to_command(double direction_rad, double h_c, double h_m, double k_omega,
                          double v_ref_mps, double d_goal_m, double goal_tolerance_m,
                          const PlanInput& in, double& v_cmd_mps, double& omega_cmd_radps);

/// One declared parameter of a planner's parameter struct P (name, inclusive range, doc,
/// accessors); integer parameters must be set to whole numbers.
template <class P>
struct ParamSpec {
  std::string name;
  double min;
  double max;
  bool integer;
  std::string doc;
  std::function<double(const P&)> get;
  std::function<void(P&, double)> set;
};

/// ParamInfo list of a parameter struct.
template <class P>
std::vector<ParamInfo> describe_params(const P& p, const std::vector<ParamSpec<P>>& specs) {
  std::vector<ParamInfo> out;
  out.reserve(specs.size());
  for (const auto& s : specs) out.push_back({s.name, s.get(p), s.min, s.max, s.doc});
  return out;
}

/// Sets one parameter: unknown name -> std::invalid_argument listing the known names; out of
/// range, NaN or non-integer for an integer parameter -> std::invalid_argument with the range;
/// then P::validate() runs on the changed copy (cross-parameter constraints), committed only
/// when valid.
template <class P>
void assign_param(P& p, const std::vector<ParamSpec<P>>& specs, const std::string& planner,
                  const std::string& name, double value);

/// Factory: "uavf", "vfh_plus", "vfh_star", "orca". Throws std::invalid_argument for unknown names
/// (message lists the known ones).
std::unique_ptr<Planner> make_planner(const std::string& name);
std::vector<std::string> planner_names();

// ---- template definitions -----------------------------------------------------------------
[[noreturn]] void throw_unknown_param(const std::string& planner, const std::string& name,
                                      const std::vector<std::string>& known);
[[noreturn]] void throw_bad_param(const std::string& name, double value, double lo, double hi,
                                  bool integer);

template <class P>
void assign_param(P& p, const std::vector<ParamSpec<P>>& specs, const std::string& planner,
                  const std::string& name, double value) {
  for (const auto& s : specs) {
    if (s.name != name) continue;
    const bool ok = std::isfinite(value) && value >= s.min && value <= s.max &&
                    (!s.integer || value == std::floor(value));
    if (!ok) throw_bad_param(name, value, s.min, s.max, s.integer);
    P copy = p;
    s.set(copy, value);
    copy.validate();
    p = copy;
    return;
  }
  std::vector<std::string> known;
  for (const auto& s : specs) known.push_back(s.name);
  throw_unknown_param(planner, name, known);
}

}  // namespace uvswarm
