/// @file bind_common.cpp
/// @brief Bindings for types.hpp, kinematics.hpp, obstacles.hpp, prediction.hpp.
#include "bind_util.hpp"
#include "uvswarm/check.hpp"
#include "uvswarm/kinematics.hpp"
#include "uvswarm/obstacles.hpp"
#include "uvswarm/prediction.hpp"

namespace py = pybind11;
using namespace uvswarm;
using uvswarm_py::DArray;

static void bind_kinematics(py::module_& m) {
  py::class_<DroneState> ds(m, "DroneState", "Planar drone state in the inertial frame {E}.");
  uvswarm_py::def_kwargs_init(ds);
  ds.def_readwrite("p_m", &DroneState::p_m)
      .def_readwrite("heading_rad", &DroneState::heading_rad)
      .def_readwrite("v_mps", &DroneState::v_mps)
      .def_readwrite("omega_radps", &DroneState::omega_radps)
      .def("velocity", &DroneState::velocity)
      .def("__repr__", [](const DroneState& s) {
        return "DroneState(p_m=[" + std::to_string(s.p_m.x()) + ", " + std::to_string(s.p_m.y()) +
               "], heading_rad=" + std::to_string(s.heading_rad) + ", v_mps=" +
               std::to_string(s.v_mps) + ", omega_radps=" + std::to_string(s.omega_radps) + ")";
      });
  py::class_<KinematicLimits> kl(m, "KinematicLimits",
                                 "Seed limits: v (0, 10) m/s, a (-6, 6) m/s², |omega| <= 4 rad/s.");
  uvswarm_py::def_kwargs_init(kl);
  kl.def_readwrite("v_min_mps", &KinematicLimits::v_min_mps)
      .def_readwrite("v_max_mps", &KinematicLimits::v_max_mps)
      .def_readwrite("a_min_mps2", &KinematicLimits::a_min_mps2)
      .def_readwrite("a_max_mps2", &KinematicLimits::a_max_mps2)
      .def_readwrite("omega_max_radps", &KinematicLimits::omega_max_radps)
      .def("validate", &KinematicLimits::validate);
  // arc_step is a hot inner-loop function in C++; its arguments are checked here, at the
  // Python boundary (finite state and command, dt_s >= 0).
  auto checked = [](DroneState (*f)(const DroneState&, double, double, double)) {
    return [f](const DroneState& s, double v, double w, double dt) {
      UVSWARM_CHECK(s.p_m.allFinite(), "state.p_m is not finite");
      check_finite("state.heading_rad", s.heading_rad);
      check_finite("v_mps", v);
      check_finite("omega_radps", w);
      check_nonnegative("dt_s", dt);
      return f(s, v, w, dt);
    };
  };
  m.def("arc_step", checked(&arc_step), py::arg("state"), py::arg("v_mps"),
        py::arg("omega_radps"), py::arg("dt_s"), "Seed G_B arc motion over dt at constant (v, omega).");
  m.def("arc_step_exact", checked(&arc_step_exact), py::arg("state"), py::arg("v_mps"),
        py::arg("omega_radps"), py::arg("dt_s"), "Exact circular-arc endpoint (oracle).");
  m.def(
      "saturate_command",
      [](const KinematicLimits& lim, double v_now, double dt, double v_cmd, double w_cmd) {
        saturate_command(lim, v_now, dt, v_cmd, w_cmd);
        return py::make_tuple(v_cmd, w_cmd);
      },
      py::arg("limits"), py::arg("v_now_mps"), py::arg("dt_s"), py::arg("v_cmd_mps"),
      py::arg("omega_cmd_radps"), "Feasible (v, omega) nearest to the command under the limits.");
  m.def("wrap_angle", [](double angle_rad) {
        check_finite("angle_rad", angle_rad);
        return wrap_angle(angle_rad);
      }, py::arg("angle_rad"), "Wrap to (-pi, pi].");
}

static void bind_obstacles(py::module_& m) {
  py::class_<CircleObstacle> c(m, "CircleObstacle");
  uvswarm_py::def_kwargs_init(c);
  c.def(py::init([](const Vec2& center, double r) { return CircleObstacle{center, r}; }),
        py::arg("center_m"), py::arg("radius_m"))
      .def_readwrite("center_m", &CircleObstacle::center_m)
      .def_readwrite("radius_m", &CircleObstacle::radius_m);
  py::class_<PolygonObstacle> p(m, "PolygonObstacle");
  p.def(py::init([](const DArray& v) { return PolygonObstacle{uvswarm_py::to_points(v, "vertices_m")}; }),
        py::arg("vertices_m"))
      .def_property(
          "vertices_m", [](const PolygonObstacle& o) { return uvswarm_py::from_points(o.vertices_m); },
          [](PolygonObstacle& o, const DArray& v) { o.vertices_m = uvswarm_py::to_points(v, "vertices_m"); });
  py::class_<Obstacles>(m, "Obstacles", "Static obstacles: circles and simple polygons.")
      .def(py::init<>())
      .def(py::init([](std::vector<CircleObstacle> cs, std::vector<PolygonObstacle> ps) {
             Obstacles o{std::move(cs), std::move(ps)};
             o.validate();
             return o;
           }),
           py::arg("circles") = std::vector<CircleObstacle>{},
           py::arg("polygons") = std::vector<PolygonObstacle>{})
      .def_readwrite("circles", &Obstacles::circles)
      .def_readwrite("polygons", &Obstacles::polygons)
      .def("validate", &Obstacles::validate)
      .def("empty", &Obstacles::empty)
      .def("signed_distance", &Obstacles::signed_distance, py::arg("p_m"))
      .def("closest_point", &Obstacles::closest_point, py::arg("p_m"));
}

static void bind_prediction(py::module_& m) {
  py::class_<PredictedTrajectory>(m, "PredictedTrajectory",
                                  "Predicted means (n, 2) and covariances (n, 2, 2) at t0 + k·dt.")
      .def(py::init<>())
      .def_readwrite("t0_s", &PredictedTrajectory::t0_s)
      .def_readwrite("dt_s", &PredictedTrajectory::dt_s)
      .def_property(
          "mean_m", [](const PredictedTrajectory& t) { return uvswarm_py::from_points(t.mean_m); },
          [](PredictedTrajectory& t, const DArray& a) { t.mean_m = uvswarm_py::to_points(a, "mean_m"); })
      .def_property(
          "cov_m2",
          [](const PredictedTrajectory& t) {
            py::array_t<double> out({py::ssize_t(t.cov_m2.size()), py::ssize_t(2), py::ssize_t(2)});
            auto w = out.mutable_unchecked<3>();
            for (std::size_t k = 0; k < t.cov_m2.size(); ++k)
              for (int i = 0; i < 2; ++i)
                for (int j = 0; j < 2; ++j) w(py::ssize_t(k), i, j) = t.cov_m2[k](i, j);
            return out;
          },
          [](PredictedTrajectory& t, const DArray& a) {
            if (a.ndim() != 3 || a.shape(1) != 2 || a.shape(2) != 2)
              throw std::invalid_argument("cov_m2 must have shape (n, 2, 2)");
            auto r = a.unchecked<3>();
            t.cov_m2.assign(std::size_t(a.shape(0)), Mat2::Zero());
            for (py::ssize_t k = 0; k < a.shape(0); ++k)
              for (int i = 0; i < 2; ++i)
                for (int j = 0; j < 2; ++j) t.cov_m2[std::size_t(k)](i, j) = r(k, i, j);
          })
      .def("__len__", &PredictedTrajectory::size)
      .def("horizon_s", &PredictedTrajectory::horizon_s)
      .def("position_at", &PredictedTrajectory::position_at, py::arg("t_s"))
      .def("sigma_radius_m", &PredictedTrajectory::sigma_radius_m, py::arg("k"));
  m.def("extrapolate_constant_acceleration", &extrapolate_constant_acceleration, py::arg("p_m"),
        py::arg("v_mps"), py::arg("a_mps2"), py::arg("t0_s"), py::arg("horizon_s"), py::arg("dt_s"),
        "Seed CA kinematics rho + T·V + ½T²·a over the horizon.");
  m.def("extrapolate_arc", &extrapolate_arc, py::arg("p_m"), py::arg("heading_rad"),
        py::arg("v_mps"), py::arg("omega_radps"), py::arg("t0_s"), py::arg("horizon_s"),
        py::arg("dt_s"), "Constant-turn (seed G_B) rollout over the horizon.");
}

void bind_common(py::module_& m) {
  bind_kinematics(m);
  bind_obstacles(m);
  bind_prediction(m);
}
