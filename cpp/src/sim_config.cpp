/// @file sim_config.cpp
/// @brief SimConfig::validate: every bad value names its field and allowed range.
#include "uvswarm/sim_config.hpp"

#include <cmath>
#include <set>
#include <sstream>

#include "uvswarm/check.hpp"
#include "uvswarm/planner.hpp"
#include "uvswarm/predictor.hpp"

namespace uvswarm {
namespace {

constexpr double kMaxCoord_m = 1e7;         ///< |coordinate| bound [m] (10,000 km)
constexpr double kMaxSteps = 1e6;           ///< simulation steps per run
constexpr double kMaxDroneSteps = 2e7;      ///< steps × drones per run

std::string field(const char* base, std::size_t k, const char* name) {
  std::ostringstream os;
  os << base << "[" << k << "]." << name;
  return os.str();
}

void check_point(const std::string& name, const Vec2& p) {
  // |x|, |y| <= kMaxCoord_m: at 1e15 m a double's spacing is 0.1 m and the trackers' covariances
  // lose positive definiteness ("P0 must be positive definite").
  check_range((name + ".x").c_str(), p.x(), -kMaxCoord_m, kMaxCoord_m);
  check_range((name + ".y").c_str(), p.y(), -kMaxCoord_m, kMaxCoord_m);
}

/// Re-throws an invalid_argument from a sub-struct's validate() with the field prefix.
template <class F>
void with_prefix(const char* prefix, F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string(prefix) + ": " + e.what());
  }
}

void validate_drones(const std::vector<DroneConfig>& drones, const KinematicLimits& lim) {
  UVSWARM_CHECK(!drones.empty(), "drones: at least one drone is required");
  std::set<int> ids;
  for (std::size_t k = 0; k < drones.size(); ++k) {
    const DroneConfig& d = drones[k];
    UVSWARM_CHECK(d.id >= 0, field("drones", k, "id") << " = " << d.id << " (allowed: >= 0)");
    UVSWARM_CHECK(ids.insert(d.id).second, "drones: duplicate drone id " << d.id);
    check_point(field("drones", k, "start_m"), d.start_m);
    check_point(field("drones", k, "goal_m"), d.goal_m);
    UVSWARM_CHECK((d.goal_m - d.start_m).norm() > 0.0,
                  field("drones", k, "goal_m") << ": goal equals start for drone id " << d.id);
    check_finite(field("drones", k, "heading0_rad").c_str(), d.heading0_rad);
    check_positive(field("drones", k, "radius_m").c_str(), d.radius_m);
    check_range(field("drones", k, "v0_mps").c_str(), d.v0_mps, lim.v_min_mps, lim.v_max_mps);
    (void)parse_transceiver_fault(d.transceiver_fault, field("drones", k, "transceiver_fault"));
    (void)parse_adversary(d.adversary, field("drones", k, "adversary"));
    UVSWARM_CHECK(d.cooperative || d.adversary == "none",
                  field("drones", k, "adversary") << " = '" << d.adversary
                                                  << "': a non-cooperative drone never broadcasts");
    UVSWARM_CHECK(d.cooperative || d.v0_mps > 0.0,
                  field("drones", k, "v0_mps") << " = " << d.v0_mps
                                               << ": a non-cooperative drone flies at v0, which "
                                                  "must be > 0");
  }
}

/// steps = t_max/dt and steps × drones are bounded (dt = 1e-6 s used to be accepted and the run
/// never ended; the recorded result alone needs ~60 bytes per drone-step).
void check_step_budget(double t_max_s, double dt_s, std::size_t n_drones) {
  const double steps = t_max_s / dt_s;
  UVSWARM_CHECK(steps <= kMaxSteps, "t_max_s / dt_s = " << t_max_s << " / " << dt_s << " = "
                                        << steps << " steps (allowed: at most " << kMaxSteps
                                        << "; raise dt_s or lower t_max_s)");
  const double work = steps * double(n_drones);
  UVSWARM_CHECK(work <= kMaxDroneSteps,
                "t_max_s / dt_s x drones = " << steps << " x " << n_drones << " = " << work
                    << " drone-steps (allowed: at most " << kMaxDroneSteps
                    << "; raise dt_s, lower t_max_s or split the swarm)");
}

}  // namespace

int SimConfig::steps_for(double h_s) const { return static_cast<int>(std::lround(h_s / dt_s)); }

void SimConfig::validate() const {
  with_prefix("limits", [&] { limits.validate(); });
  validate_drones(drones, limits);
  check_positive("dt_s", dt_s);
  check_range("t_max_s", t_max_s, dt_s, 1e7);
  check_positive("goal_radius_m", goal_radius_m);
  check_nonnegative("safety_margin_m", safety_margin_m);
  check_range("horizon_s", horizon_s, dt_s, 1e4);
  check_step_budget(t_max_s, dt_s, drones.size());
  UVSWARM_CHECK(std::abs(horizon_s / dt_s - std::round(horizon_s / dt_s)) < 1e-6,
                "horizon_s = " << horizon_s << " must be a multiple of dt_s = " << dt_s);
  with_prefix("zones", [&] { zones.validate(); });
  with_prefix("threat", [&] { threat.validate(); });
  with_prefix("link", [&] { link.validate(); });
  with_prefix("tracking", [&] { tracking.validate(); });
  (void)parse_predictor(predictor);
  with_prefix("intent", [&] { intent.validate(); });
  check_range("comms.latency_s", comms.latency_s, 0.0, 10.0);
  with_prefix("faults", [&] { faults.validate(); });
  check_range("comms.loss_prob", comms.loss_prob, 0.0, 1.0);
  with_prefix("sensing.channels", [&] { sensing.channels.validate(); });
  with_prefix("sensing.ranging_channel",
              [&] { (void)sensing.channels.by_name(sensing.ranging_channel); });
  check_range("sensing.bearing_sigma_rad", sensing.bearing_sigma_rad, 0.0, kPi, true, false);
  check_nonnegative("threat_sigma_scale", threat_sigma_scale);
  UVSWARM_CHECK(threads >= 1 && threads <= 256, "threads = " << threads << " (allowed: [1, 256])");
  check_point("bounds_min_m", bounds_min_m);
  check_point("bounds_max_m", bounds_max_m);
  UVSWARM_CHECK(bounds_min_m.x() < bounds_max_m.x() && bounds_min_m.y() < bounds_max_m.y(),
                "bounds_min_m must be < bounds_max_m on both axes");
  for (std::size_t k = 0; k < pred_err_horizons_s.size(); ++k) {
    const double h = pred_err_horizons_s[k];
    const std::string name = "pred_err_horizons_s[" + std::to_string(k) + "]";
    check_range(name.c_str(), h, 0.0, horizon_s, true, false);
    UVSWARM_CHECK(std::abs(h / dt_s - std::round(h / dt_s)) < 1e-6,
                  name << " = " << h << " must be a multiple of dt_s = " << dt_s);
  }
  record_predictions.validate(prediction_sample_count(horizon_s, dt_s));
  with_prefix("obstacles", [&] { obstacles.validate(); });
  // Planner name and overrides: the planner itself knows its names and ranges.
  std::unique_ptr<Planner> p;
  with_prefix("planner", [&] { p = make_planner(planner); });
  for (const auto& kv : planner_params) {
    const std::string prefix = "planner_params['" + kv.first + "']";
    with_prefix(prefix.c_str(), [&] { p->set_param(kv.first, kv.second); });
  }
}

}  // namespace uvswarm
