/// @file bind_planner.cpp
/// @brief Bindings for planner.hpp (UAVF, VFH+, VFH* via make_planner): parameters by name,
/// setup / plan with numpy-friendly inputs, outputs and diagnostics, and a C++ timing loop.
/// DroneState, KinematicLimits, Obstacles, PredictedTrajectory and ThreatState are bound in
/// bind_common.cpp / bind_fence.cpp.
#include <chrono>
#include <ctime>
#include <optional>

#include "bind_util.hpp"
#include "uvswarm/planner.hpp"

namespace py = pybind11;
using namespace uvswarm;
using uvswarm_py::DArray;

namespace {

/// PlanInput that owns its neighbours and obstacles (the C++ struct holds pointers).
struct PyPlanInput {
  PlanInput in;
  std::vector<NeighbourTrack> neighbours;
  std::optional<Obstacles> obstacles;
  const PlanInput& view() {
    in.neighbours = &neighbours;
    in.obstacles = obstacles ? &*obstacles : nullptr;
    return in;
  }
};

struct PySetupInput {
  SetupInput in;
  std::optional<Obstacles> obstacles;
  const SetupInput& view() {
    in.obstacles = obstacles ? &*obstacles : nullptr;
    return in;
  }
};

py::array_t<double> to_array(const std::vector<double>& v) {
  py::array_t<double> a(py::ssize_t(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

py::array_t<std::uint8_t> to_array(const std::vector<std::uint8_t>& v) {
  py::array_t<std::uint8_t> a(py::ssize_t(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

/// Neighbour tracks from arrays (n, 2) p, v, a and (n,) radius / threat, with constant
/// acceleration predictions over horizon_s at dt_s from t0_s.
std::vector<NeighbourTrack> tracks_from_arrays(const DArray& p, const DArray& v, const DArray& a,
                                               const DArray& radius, const py::array_t<int>& threat,
                                               double t0_s, double horizon_s, double dt_s) {
  const auto P = uvswarm_py::to_points(p, "p_m"), V = uvswarm_py::to_points(v, "v_mps"),
             A = uvswarm_py::to_points(a, "a_mps2");
  const std::size_t n = P.size();
  if (V.size() != n || A.size() != n || std::size_t(radius.size()) != n ||
      std::size_t(threat.size()) != n)
    throw std::invalid_argument("p_m, v_mps, a_mps2, radius_m, threat must all have n rows");
  std::vector<NeighbourTrack> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    NeighbourTrack& t = out[i];
    t.id = int(i);
    t.p_m = P[i];
    t.v_mps = V[i];
    t.a_mps2 = A[i];
    t.radius_m = radius.data()[i];
    const int th = threat.data()[i];
    if (th < 0 || th > 2) throw std::invalid_argument("threat must be 0, 1 or 2");
    t.threat = ThreatState(th);
    t.prediction = extrapolate_constant_acceleration(t.p_m, t.v_mps, t.a_mps2, t0_s, horizon_s, dt_s);
  }
  return out;
}

void bind_data(py::module_& m) {
  py::enum_<PlanStatus>(m, "PlanStatus")
      .value("Ok", PlanStatus::Ok)
      .value("NoFeasibleCandidate", PlanStatus::NoFeasibleCandidate)
      .value("EmergencyStop", PlanStatus::EmergencyStop)
      .value("GoalReached", PlanStatus::GoalReached);

  py::class_<ParamInfo>(m, "ParamInfo", "A named planner parameter with its inclusive range.")
      .def_readonly("name", &ParamInfo::name)
      .def_readonly("value", &ParamInfo::value)
      .def_readonly("min", &ParamInfo::min)
      .def_readonly("max", &ParamInfo::max)
      .def_readonly("doc", &ParamInfo::doc)
      .def("__repr__", [](const ParamInfo& p) {
        return "ParamInfo(" + p.name + "=" + std::to_string(p.value) + ", [" +
               std::to_string(p.min) + ", " + std::to_string(p.max) + "])";
      });

  py::class_<NeighbourTrack> nt(m, "NeighbourTrack", "What the own drone knows of a neighbour.");
  uvswarm_py::def_kwargs_init(nt);
  nt.def_readwrite("id", &NeighbourTrack::id)
      .def_readwrite("p_m", &NeighbourTrack::p_m)
      .def_readwrite("v_mps", &NeighbourTrack::v_mps)
      .def_readwrite("a_mps2", &NeighbourTrack::a_mps2)
      .def_readwrite("pos_cov_m2", &NeighbourTrack::pos_cov_m2)
      .def_readwrite("radius_m", &NeighbourTrack::radius_m)
      .def_readwrite("prediction", &NeighbourTrack::prediction)
      .def_readwrite("threat", &NeighbourTrack::threat)
      .def_readwrite("msg_age_s", &NeighbourTrack::msg_age_s)
      .def_readwrite("vel_cov_m2ps2", &NeighbourTrack::vel_cov_m2ps2)
      .def_readwrite("uv_age_s", &NeighbourTrack::uv_age_s)  // own UV fix (docs §5.26)
      .def_readwrite("uv_range_m", &NeighbourTrack::uv_range_m)
      .def_readwrite("uv_bearing_rad", &NeighbourTrack::uv_bearing_rad)
      .def_readwrite("uv_range_sigma_m", &NeighbourTrack::uv_range_sigma_m)
      .def_readwrite("uv_bearing_sigma_rad", &NeighbourTrack::uv_bearing_sigma_rad);

  py::class_<PlanDiagnostics>(m, "PlanDiagnostics")
      .def_property_readonly("histogram", [](const PlanDiagnostics& d) { return to_array(d.histogram); })
      .def_property_readonly("blocked", [](const PlanDiagnostics& d) { return to_array(d.blocked); })
      .def_readonly("chosen_direction_rad", &PlanDiagnostics::chosen_direction_rad)
      .def_readonly("cost", &PlanDiagnostics::cost)
      .def_property_readonly("cost_terms", [](const PlanDiagnostics& d) { return to_array(d.cost_terms); })
      .def_readonly("candidates_evaluated", &PlanDiagnostics::candidates_evaluated)
      .def_readonly("candidates_feasible", &PlanDiagnostics::candidates_feasible)
      .def_readonly("replanned", &PlanDiagnostics::replanned)
      .def_readonly("continued", &PlanDiagnostics::continued)
      .def_readonly("plan_v_target_mps", &PlanDiagnostics::plan_v_target_mps)
      .def_readonly("plan_accel_mps2", &PlanDiagnostics::plan_accel_mps2)
      .def_readonly("lookahead_nodes", &PlanDiagnostics::lookahead_nodes);

  py::class_<PlanOutput>(m, "PlanOutput")
      .def_readonly("v_cmd_mps", &PlanOutput::v_cmd_mps)
      .def_readonly("omega_cmd_radps", &PlanOutput::omega_cmd_radps)
      .def_readonly("status", &PlanOutput::status)
      .def_readonly("diag", &PlanOutput::diag);

  py::class_<PlannerMemory> pm(m, "PlannerMemory", "Per-drone planner memory (one per drone).");
  pm.def(py::init<>())
      .def_readwrite("initialised", &PlannerMemory::initialised)
      .def_readwrite("prev_direction_rad", &PlannerMemory::prev_direction_rad)
      .def_readwrite("prev_heading_rad", &PlannerMemory::prev_heading_rad)
      .def_property_readonly("prev_binary", [](const PlannerMemory& s) { return to_array(s.prev_binary); })
      .def_property(
          "global_path_m", [](const PlannerMemory& s) { return uvswarm_py::from_points(s.global_path_m); },
          [](PlannerMemory& s, const DArray& a) { s.global_path_m = uvswarm_py::to_points(a, "global_path_m"); })
      .def_readwrite("next_waypoint", &PlannerMemory::next_waypoint)
      .def_property_readonly("commit_valid", [](const PlannerMemory& s) { return s.commit.valid; })
      .def_property_readonly("commit_t_s", [](const PlannerMemory& s) { return s.commit.t_s; })
      .def_property_readonly("commit_omega_radps",
                             [](const PlannerMemory& s) { return s.commit.omega_radps; })
      .def_property_readonly("commit_turn_s", [](const PlannerMemory& s) { return s.commit.turn_s; })
      .def_property_readonly("commit_omega0_radps",
                             [](const PlannerMemory& s) { return s.commit.omega0_radps; },
                             "UAVF: turn rate at the committed primitive's start, where its ramp "
                             "starts [rad/s].")
      .def_property_readonly("commit_d_omega_step",
                             [](const PlannerMemory& s) { return s.commit.d_omega_step; },
                             "turn-rate change per decision of the committed ramp [rad/s]")
      .def("copy", [](const PlannerMemory& s) { return PlannerMemory(s); });
}

void bind_inputs(py::module_& m) {
  py::class_<PyPlanInput> pi(m, "PlanInput", "Input of one planning decision (owns its lists).");
  uvswarm_py::def_kwargs_init(pi);
  pi.def_property("t_s", [](const PyPlanInput& s) { return s.in.t_s; }, [](PyPlanInput& s, double v) { s.in.t_s = v; })
      .def_property("dt_s", [](const PyPlanInput& s) { return s.in.dt_s; }, [](PyPlanInput& s, double v) { s.in.dt_s = v; })
      .def_property("self_state", [](const PyPlanInput& s) { return s.in.self; }, [](PyPlanInput& s, const DroneState& v) { s.in.self = v; })
      .def_property("radius_m", [](const PyPlanInput& s) { return s.in.radius_m; }, [](PyPlanInput& s, double v) { s.in.radius_m = v; })
      .def_property("goal_m", [](const PyPlanInput& s) { return s.in.goal_m; }, [](PyPlanInput& s, const Vec2& v) { s.in.goal_m = v; })
      .def_property("limits", [](const PyPlanInput& s) { return s.in.limits; }, [](PyPlanInput& s, const KinematicLimits& v) { s.in.limits = v; })
      .def_property("self_id", [](const PyPlanInput& s) { return s.in.self_id; }, [](PyPlanInput& s, int v) { s.in.self_id = v; },
                    "own broadcast id (-1 = unknown; UAVF's right of way, docs §5.19)")
      .def_readwrite("neighbours", &PyPlanInput::neighbours)
      .def_readwrite("obstacles", &PyPlanInput::obstacles)
      .def("set_neighbours_from_arrays",
           [](PyPlanInput& s, const DArray& p, const DArray& v, const DArray& a, const DArray& r,
              const py::array_t<int>& threat, double horizon_s, double dt_s) {
             s.neighbours = tracks_from_arrays(p, v, a, r, threat, s.in.t_s, horizon_s, dt_s);
           },
           py::arg("p_m"), py::arg("v_mps"), py::arg("a_mps2"), py::arg("radius_m"),
           py::arg("threat"), py::arg("horizon_s") = 3.0, py::arg("dt_s") = 0.1,
           "Neighbours from (n, 2) arrays p, v, a and (n,) radius / threat (0 Safe, 1 "
           "PotentialDanger, 2 Emergency), with constant-acceleration predictions from t_s.");

  py::class_<PySetupInput> si(m, "SetupInput", "Once-per-drone planner setup input.");
  uvswarm_py::def_kwargs_init(si);
  si.def_property("start_m", [](const PySetupInput& s) { return s.in.start_m; }, [](PySetupInput& s, const Vec2& v) { s.in.start_m = v; })
      .def_property("goal_m", [](const PySetupInput& s) { return s.in.goal_m; }, [](PySetupInput& s, const Vec2& v) { s.in.goal_m = v; })
      .def_property("radius_m", [](const PySetupInput& s) { return s.in.radius_m; }, [](PySetupInput& s, double v) { s.in.radius_m = v; })
      .def_property("bounds_min_m", [](const PySetupInput& s) { return s.in.bounds_min_m; }, [](PySetupInput& s, const Vec2& v) { s.in.bounds_min_m = v; })
      .def_property("bounds_max_m", [](const PySetupInput& s) { return s.in.bounds_max_m; }, [](PySetupInput& s, const Vec2& v) { s.in.bounds_max_m = v; })
      .def_property("seed", [](const PySetupInput& s) { return s.in.seed; }, [](PySetupInput& s, std::uint64_t v) { s.in.seed = v; })
      .def_readwrite("obstacles", &PySetupInput::obstacles);
}

void bind_planner_class(py::module_& m) {
  py::class_<Planner>(m, "Planner", "A planner (make_planner): const, thread-safe, state in PlannerMemory.")
      .def_property_readonly("name", &Planner::name)
      .def("params", &Planner::params, "Named parameters with their documented ranges.")
      .def("param_dict", [](const Planner& p) {
        py::dict d;
        for (const ParamInfo& i : p.params()) d[py::str(i.name)] = i.value;
        return d;
      })
      .def("set_param", &Planner::set_param, py::arg("name"), py::arg("value"))
      .def("get_param", &Planner::get_param, py::arg("name"))
      .def("setup",
           [](const Planner& p, PySetupInput& in, PlannerMemory& mem) { p.setup(in.view(), mem); },
           py::arg("setup_input"), py::arg("memory"))
      .def("plan",
           [](const Planner& p, PyPlanInput& in, PlannerMemory& mem) {
             const PlanInput& view = in.view();
             py::gil_scoped_release release;
             return p.plan(view, mem);
           },
           py::arg("plan_input"), py::arg("memory"), "One decision; updates `memory` in place.")
      .def("bench_plan",
           [](const Planner& p, PyPlanInput& in, const PlannerMemory& mem0, int n_iter) {
             if (n_iter < 1) throw std::invalid_argument("n_iter must be >= 1");
             const PlanInput& view = in.view();
             double wall_us = 0.0, cpu_us = 0.0;
             {
               py::gil_scoped_release release;
               PlannerMemory mem = mem0;
               p.plan(view, mem);  // warm-up
               timespec c0{}, c1{};
               clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c0);
               const auto t0 = std::chrono::steady_clock::now();
               for (int i = 0; i < n_iter; ++i) p.plan(view, mem);
               const auto t1 = std::chrono::steady_clock::now();
               clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c1);
               wall_us = std::chrono::duration<double, std::micro>(t1 - t0).count() / n_iter;
               cpu_us = (double(c1.tv_sec - c0.tv_sec) * 1e9 + double(c1.tv_nsec - c0.tv_nsec)) /
                        1e3 / n_iter;
             }
             py::dict d;
             d["wall_us"] = wall_us;
             d["cpu_us"] = cpu_us;
             return d;
           },
           py::arg("plan_input"), py::arg("memory"), py::arg("n_iter"),
           "Mean microseconds per plan() call timed in a C++ loop (memory evolves as in use): "
           "{'wall_us': steady clock, 'cpu_us': this thread's CPU time}.");
  m.def("make_planner", &make_planner, py::arg("name"), "Planner by name: uavf, vfh_plus, vfh_star, orca.");
  m.def("planner_names", &planner_names);
}

}  // namespace

void bind_planner(py::module_& m) {
  bind_data(m);
  bind_inputs(m);
  bind_planner_class(m);
}
