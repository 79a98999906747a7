/// @file planner.cpp
/// @brief The planner contract's shared pieces: input validation, obstacle discs, the
/// baselines' direction -> (v, omega) mapping, parameter errors and the factory.
#include "uvswarm/planner.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "uvswarm/check.hpp"
#include "uvswarm/orca_planner.hpp"
#include "uvswarm/uavf.hpp"
#include "uvswarm/vfh_plus.hpp"
#include "uvswarm/vfh_star.hpp"

namespace uvswarm {

const char* to_string(PlanStatus s) {
  switch (s) {
    case PlanStatus::Ok: return "Ok";
    case PlanStatus::NoFeasibleCandidate: return "NoFeasibleCandidate";
    case PlanStatus::EmergencyStop: return "EmergencyStop";
    case PlanStatus::GoalReached: return "GoalReached";
  }
  return "?";
}

double Planner::get_param(const std::string& name) const {
  for (const ParamInfo& p : params())
    if (p.name == name) return p.value;
  std::vector<std::string> known;
  for (const ParamInfo& p : params()) known.push_back(p.name);
  throw_unknown_param(this->name(), name, known);
}

void Planner::setup(const SetupInput& in, PlannerMemory& mem) const {
  check_finite("start_m.x", in.start_m.x());
  check_finite("start_m.y", in.start_m.y());
  check_finite("goal_m.x", in.goal_m.x());
  check_finite("goal_m.y", in.goal_m.y());
  check_positive("radius_m", in.radius_m);
  if (in.obstacles) in.obstacles->validate();
  mem = PlannerMemory{};
  mem.initialised = true;
  const Vec2 d = in.goal_m - in.start_m;
  const double dir = d.squaredNorm() > 0.0 ? std::atan2(d.y(), d.x()) : kPi / 2;
  mem.prev_direction_rad = dir;
  mem.prev_heading_rad = dir;
  mem.global_path_m = {in.start_m, in.goal_m};
  mem.next_waypoint = 1;
}

void init_memory_if_needed(const PlanInput& in, PlannerMemory& mem) {
  if (mem.initialised) return;
  mem.initialised = true;
  mem.prev_direction_rad = in.self.heading_rad;
  mem.prev_heading_rad = in.self.heading_rad;
}

void stop_command(const PlanInput& in, PlanStatus status, PlanOutput& out) {
  double v = 0.0, w = 0.0;
  saturate_command(in.limits, in.self.v_mps, in.dt_s, v, w);
  out.v_cmd_mps = v;
  out.omega_cmd_radps = w;
  out.status = status;
}

void throw_unknown_param(const std::string& planner, const std::string& name,
                         const std::vector<std::string>& known) {
  std::ostringstream os;
  os << "unknown parameter '" << name << "' for planner '" << planner << "' (known:";
  for (const auto& k : known) os << ' ' << k;
  os << ")";
  throw std::invalid_argument(os.str());
}

void throw_bad_param(const std::string& name, double value, double lo, double hi, bool integer) {
  std::ostringstream os;
  os << name << " = " << value << " (allowed: " << (integer ? "an integer in " : "") << "[" << lo
     << ", " << hi << "])";
  throw std::invalid_argument(os.str());
}

[[noreturn]] static void fail_vec(const char* field, const Vec2& v) {
  std::ostringstream os;
  os << field << " = (" << v.x() << ", " << v.y() << ") (allowed: finite)";
  throw std::invalid_argument(os.str());
}

static inline void check_vec(const char* field, const Vec2& v) {
  if (!(std::isfinite(v.x()) && std::isfinite(v.y()))) fail_vec(field, v);
}

/// A 2x2 covariance must be finite, symmetric and positive semi-definite (a negative one would
/// otherwise be clamped to a zero uncertainty radius without notice).
/// Tolerance 1e-9 (1 + max |c_ij|); inline, the message out of line: the planner checks every
/// prediction sample of every neighbour (issue 10).
static inline bool cov_ok(const Mat2& c) {
  const double scale = 1.0 + c.cwiseAbs().maxCoeff();
  const double tol = 1e-9 * scale;
  return c.allFinite() && std::abs(c(0, 1) - c(1, 0)) <= tol && c(0, 0) >= -tol &&
         c(1, 1) >= -tol && c(0, 0) * c(1, 1) - c(0, 1) * c(1, 0) >= -tol * scale;
}

[[gnu::noinline, gnu::cold]] static void cov_error(const char* field, const Mat2& c) {
  UVSWARM_CHECK(false, field << " = [[" << c(0, 0) << ", " << c(0, 1) << "], [" << c(1, 0) << ", "
                          << c(1, 1) << "]] (allowed: finite, symmetric, positive semi-definite)");
}

void validate_plan_input(const PlanInput& in) {
  check_finite("t_s", in.t_s);
  check_range("dt_s", in.dt_s, 0.0, 10.0, true, false);
  check_vec("self.p_m", in.self.p_m);
  check_finite("self.heading_rad", in.self.heading_rad);
  check_finite("self.omega_radps", in.self.omega_radps);
  check_positive("radius_m", in.radius_m);
  check_vec("goal_m", in.goal_m);
  in.limits.validate();
  // The current speed of a drone obeying in.limits: a negative one or 1e308 used to pass and
  // come back as a commanded v = 1e308 (saturate_command moves toward the band from there).
  check_range("self.v_mps", in.self.v_mps, 0.0, in.limits.v_max_mps * (1.0 + 1e-9) + 1e-12);
  if (in.neighbours) {
    for (const NeighbourTrack& n : *in.neighbours) {
      check_vec("neighbour.p_m", n.p_m);
      check_vec("neighbour.v_mps", n.v_mps);
      check_vec("neighbour.a_mps2", n.a_mps2);
      check_nonnegative("neighbour.radius_m", n.radius_m);
      if (!cov_ok(n.pos_cov_m2)) cov_error("neighbour.pos_cov_m2", n.pos_cov_m2);
      validate_uv_measurement(n);
      const PredictedTrajectory& tr = n.prediction;
      if (!tr.mean_m.empty()) {
        check_finite("neighbour.prediction.t0_s", tr.t0_s);
        check_positive("neighbour.prediction.dt_s", tr.dt_s);
        for (const Vec2& m : tr.mean_m) check_vec("neighbour.prediction.mean_m", m);
        UVSWARM_CHECK(tr.cov_m2.empty() || tr.cov_m2.size() == tr.mean_m.size(),
                      "neighbour.prediction.cov_m2 size " << tr.cov_m2.size()
                                                          << " (allowed: 0 or " << tr.mean_m.size()
                                                          << ")");
        for (const Mat2& c : tr.cov_m2)
          if (!cov_ok(c)) cov_error("neighbour.prediction.cov_m2", c);
      }
    }
  }
  if (in.obstacles) in.obstacles->validate();
}

void obstacle_discs(const Obstacles& obs, const Vec2& p_m, double r_own_m, double margin_m,
                    double range_m, double sample_m, std::vector<WorldDisc>& out) {
  for (const CircleObstacle& c : obs.circles) {
    if ((c.center_m - p_m).norm() - c.radius_m > range_m) continue;
    out.push_back({c.center_m, c.radius_m, r_own_m + c.radius_m + margin_m});
  }
  const double r_rs = r_own_m + margin_m;
  for (const PolygonObstacle& poly : obs.polygons) {
    const std::size_t nv = poly.vertices_m.size();
    for (std::size_t i = 0; i < nv; ++i) {
      const Vec2& a = poly.vertices_m[i];
      const Vec2& b = poly.vertices_m[(i + 1) % nv];
      const double len = (b - a).norm();
      // Skip edges entirely out of range (distance from p to the segment).
      const double t = len > 0 ? std::clamp((p_m - a).dot(b - a) / (len * len), 0.0, 1.0) : 0.0;
      if ((a + t * (b - a) - p_m).norm() > range_m) continue;
      const int ns = std::max(1, int(std::ceil(len / sample_m)));
      for (int k = 0; k < ns; ++k) {
        const Vec2 q = a + (double(k) / double(ns)) * (b - a);
        if ((q - p_m).norm() <= range_m) out.push_back({q, 0.0, r_rs});
      }
    }
  }
}

void direction_to_command(double direction_rad, double h_c, double h_m, double k_omega,
                          double v_ref_mps, double d_goal_m, double goal_tolerance_m,
                          const PlanInput& in, double& v_cmd_mps, double& omega_cmd_radps) {
  const KinematicLimits& lim = in.limits;
  const double dpsi = wrap_angle(direction_rad - in.self.heading_rad);
  double w = std::clamp(k_omega * dpsi, -lim.omega_max_radps, lim.omega_max_radps);
  const double v1 = v_ref_mps * (1.0 - std::min(h_c, h_m) / h_m);
  double v = v1 * (1.0 - std::abs(w) / lim.omega_max_radps) + lim.v_min_mps;
  const double d = std::max(0.0, d_goal_m - goal_tolerance_m);
  v = std::min(v, std::sqrt(2.0 * std::abs(lim.a_min_mps2) * d));
  v = std::clamp(v, lim.v_min_mps, lim.v_max_mps);
  saturate_command(lim, in.self.v_mps, in.dt_s, v, w);
  v_cmd_mps = v;
  omega_cmd_radps = w;
}

std::vector<std::string> planner_names() { return {"uavf", "vfh_plus", "vfh_star", "orca"}; }

std::unique_ptr<Planner> make_planner(const std::string& name) {
  if (name == "uavf") return std::make_unique<UavfPlanner>();
  if (name == "vfh_plus") return std::make_unique<VfhPlusPlanner>();
  if (name == "vfh_star") return std::make_unique<VfhStarPlanner>();
  if (name == "orca") return std::make_unique<OrcaPlanner>();
  std::ostringstream os;
  os << "unknown planner '" << name << "' (known:";
  for (const auto& n : planner_names()) os << ' ' << n;
  os << ")";
  throw std::invalid_argument(os.str());
}

}  // namespace uvswarm
