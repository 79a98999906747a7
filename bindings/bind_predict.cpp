/// @file bind_predict.cpp
/// @brief Python bindings of the turn-aware prediction: the polar CTRV / CTRA UKFs, the
/// common-state modes and IMM, prediction along an announced intent (oracle tests, bench).
///
/// Vectors and matrices are numpy float64 arrays of the documented shapes (pybind11/eigen:
/// a wrong shape raises TypeError); values are validated by the C++ side (ValueError).
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "uvswarm/check.hpp"
#include "uvswarm/ct_model.hpp"
#include "uvswarm/imm.hpp"
#include "uvswarm/intent.hpp"
#include "uvswarm/predictor.hpp"

namespace py = pybind11;
using namespace uvswarm;

namespace {

using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

ModeKind parse_kind(const std::string& k) {
  if (k == "ca") return ModeKind::CA;
  if (k == "ct") return ModeKind::CT;
  throw std::invalid_argument("mode kind = '" + k + "' (allowed: 'ca', 'ct')");
}

/// Batch predict(dt) + update for each row of z ("position" (K,2), "state" (K,4),
/// "range_bearing" (K,2) with observers (K,2)); returns the final x. GIL released.
template <class Step>
void run_batch(const RowMat& z, const std::string& kind, const RowMat& obs, Step&& step) {
  const int M = kind == "state" ? 4 : 2;
  if (kind != "state" && kind != "position" && kind != "range_bearing")
    throw std::invalid_argument("kind = '" + kind + "' (allowed: position, state, range_bearing)");
  if (z.cols() != M) throw std::invalid_argument("z must have " + std::to_string(M) + " columns");
  if (kind == "range_bearing" && (obs.rows() != z.rows() || obs.cols() != 2))
    throw std::invalid_argument("observers must have shape (K, 2)");
  py::gil_scoped_release release;
  for (long k = 0; k < z.rows(); ++k) step(k);
}

template <class Model>
void bind_polar(py::module_& m, const char* name, const char* doc) {
  using F = PolarTurnUkf<Model>;
  using VecN = typename F::VecN;
  using MatN = typename F::MatN;
  py::class_<F>(m, name, doc)
      .def(py::init([](const VecN& x0, const MatN& P0, double q_acc, double q_yaw, double alpha,
                       double beta, double kappa) {
             return F(x0, P0, q_acc, q_yaw, SigmaPointParams{alpha, beta, kappa});
           }),
           py::arg("x0"), py::arg("P0"), py::arg("q_acc"), py::arg("q_yaw"),
           py::arg("alpha") = 1.0, py::arg("beta") = 2.0, py::arg("kappa") = 0.0)
      .def_property_readonly("x", [](const F& f) { return VecN(f.x()); })
      .def_property_readonly("P", [](const F& f) { return MatN(f.P()); })
      .def("Q", &F::Q, py::arg("dt"), "Process noise of predict(dt) at the current heading.")
      .def("set_state", &F::set_state, py::arg("x"), py::arg("P"))
      .def("predict", &F::predict, py::arg("dt"))
      .def("update_position", &F::update_position, py::arg("z"), py::arg("R"))
      .def("update_state", &F::update_state, py::arg("z"), py::arg("R"))
      .def("update_range_bearing", &F::update_range_bearing, py::arg("z"), py::arg("R"),
           py::arg("observer_m"))
      .def("run_filter",
           [](F& f, const RowMat& z, const RowMat& R, const std::string& kind, double dt,
              const RowMat& obs) {
             F g = f;
             run_batch(z, kind, obs, [&](long k) {
               g.predict(dt);
               if (kind == "state") g.update_state(z.row(k).transpose(), R);
               else if (kind == "position") g.update_position(z.row(k).transpose(), R);
               else g.update_range_bearing(z.row(k).transpose(), R, obs.row(k).transpose());
             });
             f = g;
             return VecN(f.x());
           },
           py::arg("z"), py::arg("R"), py::arg("kind"), py::arg("dt"),
           py::arg("observers") = RowMat(0, 2), "predict(dt) + update per row; final x.");
  const std::string lower = name;
  m.def((std::string(Model::kN == 5 ? "ctrv" : "ctra") + "_fx").c_str(),
        [](const VecN& x, double T) {
          check_all_finite("x", x);
          check_nonnegative("T", T);
          return VecN(Model::fx(x, T));
        }, py::arg("x"), py::arg("T"),
        "Exact arc transition over T.");
  m.def((std::string(Model::kN == 5 ? "ctrv" : "ctra") + "_Q").c_str(),
        [](const VecN& x, double T, double qa, double qy) {
          check_all_finite("x", x);
          check_nonnegative("T", T);
          check_nonnegative("q_acc", qa);
          check_nonnegative("q_yaw", qy);
          return MatN(Model::Q(x, T, qa, qy));
        },
        py::arg("x"), py::arg("T"), py::arg("q_acc"), py::arg("q_yaw"));
}

/// The IMM on the common state (imm.hpp) as a Python object.
struct PyImm {
  ImmState s;
  std::vector<ModeModel> modes;
  SigmaPointParams sp;
  void predict(double dt, const RowMat& Pi) {
    imm_predict(s, modes, Eigen::MatrixXd(Pi), dt, sp);
  }
};

void bind_imm(py::module_& m) {
  py::class_<PyImm>(m, "Imm",
                    "IMM over unscented filters on the common state [px, py, vx, vy, ax, ay, "
                    "omega]; modes = [(kind 'ca'|'ct', q_jerk, q_omega), ...].")
      .def(py::init([](const Vec7& x0, const Mat7& P0, const std::vector<double>& mu0,
                       const std::vector<std::tuple<std::string, double, double>>& modes,
                       double alpha, double beta, double kappa) {
             PyImm f;
             f.sp = SigmaPointParams{alpha, beta, kappa};
             f.sp.validate(7);
             for (const auto& md : modes) {
               ModeModel mm{parse_kind(std::get<0>(md)), std::get<1>(md), std::get<2>(md)};
               mm.validate();
               f.modes.push_back(mm);
             }
             UVSWARM_CHECK(f.modes.size() == mu0.size(), "modes and mu0 must have the same length");
             f.s = make_imm_state(x0, P0, mu0);
             return f;
           }),
           py::arg("x0"), py::arg("P0"), py::arg("mu0"), py::arg("modes"), py::arg("alpha") = 1.0,
           py::arg("beta") = 2.0, py::arg("kappa") = 0.0)
      .def_property_readonly("x", [](const PyImm& f) { return Vec7(f.s.mean()); })
      .def_property_readonly("P", [](const PyImm& f) { return Mat7(f.s.cov()); })
      .def_property_readonly("mu", [](const PyImm& f) { return f.s.mu.to_vector(); })
      .def("mode_x", [](const PyImm& f, std::size_t j) { return Vec7(f.s.x.at(j)); })
      .def("mode_P", [](const PyImm& f, std::size_t j) { return Mat7(f.s.P.at(j)); })
      .def("predict", &PyImm::predict, py::arg("dt"), py::arg("Pi"),
           "Mixing with transition matrix Pi (M, M), then each mode's UKF predict(dt).")
      .def("update_position",
           [](PyImm& f, const Vec2& z, const Mat2& R) { return imm_update(f.s, z, R, PositionModel<2>{}, f.sp); })
      .def("update_state", [](PyImm& f, const Eigen::Vector4d& z, const Eigen::Matrix4d& R) {
             return imm_update(f.s, z, R, StateModel<2>{}, f.sp);
           })
      .def("update_range_bearing", [](PyImm& f, const Vec2& z, const Mat2& R, const Vec2& o) {
             return imm_update(f.s, z, R, RangeBearingModel<2>{o}, f.sp);
           })
      .def("run_filter",
           [](PyImm& f, const RowMat& z, const RowMat& R, const std::string& kind, double dt,
              const RowMat& Pi, const RowMat& obs) {
             PyImm g = f;
             const Eigen::MatrixXd P(Pi);
             run_batch(z, kind, obs, [&](long k) {
               imm_predict(g.s, g.modes, P, dt, g.sp);
               if (kind == "state") imm_update(g.s, Eigen::Vector4d(z.row(k).transpose()), Eigen::Matrix4d(R), StateModel<2>{}, g.sp);
               else if (kind == "position") imm_update(g.s, Vec2(z.row(k).transpose()), Mat2(R), PositionModel<2>{}, g.sp);
               else imm_update(g.s, Vec2(z.row(k).transpose()), Mat2(R), RangeBearingModel<2>{Vec2(obs.row(k).transpose())}, g.sp);
             });
             f = g;
             return Vec7(f.s.mean());
           },
           py::arg("z"), py::arg("R"), py::arg("kind"), py::arg("dt"), py::arg("Pi"),
           py::arg("observers") = RowMat(0, 2));
  m.def("mode_fx", [](const std::string& kind, const Vec7& x, double T) {
        check_all_finite("x", x);
        check_nonnegative("T", T);
        return Vec7(ModeModel{parse_kind(kind), 1.0, 1.0}.fx(x, T));
      }, py::arg("kind"), py::arg("x"), py::arg("T"), "Common-state mode transition over T.");
  m.def("mode_Q", [](const std::string& kind, double T, double q_jerk, double q_omega) {
        ModeModel mm{parse_kind(kind), q_jerk, q_omega};
        mm.validate();
        check_nonnegative("T", T);
        return Mat7(mm.Q(T));
      }, py::arg("kind"), py::arg("T"), py::arg("q_jerk"), py::arg("q_omega"));
  m.def("mode_transition", [](const std::vector<double>& tau, double dt) {
        return Eigen::MatrixXd(mode_transition(tau, dt));
      }, py::arg("sojourn_s"), py::arg("dt"), "Pi(dt) from mean sojourn times.");
}

}  // namespace

void bind_predict(py::module_& m) {
  bind_polar<CtrvModel>(m, "CtrvUkf", "Polar CTRV UKF, x = [px, py, v, theta, omega].");
  bind_polar<CtraModel>(m, "CtraUkf", "Polar CTRA UKF, x = [px, py, v, theta, omega, a].");
  bind_imm(m);
  m.def("turn_duration_s",
        [](double direction_rad, double heading_rad, double omega_radps, double max_s) {
          check_finite("direction_rad", direction_rad);
          check_finite("heading_rad", heading_rad);
          check_finite("omega_radps", omega_radps);
          check_nonnegative("max_s", max_s);
          return turn_duration_s(direction_rad, heading_rad, omega_radps, max_s);
        },
        py::arg("direction_rad"), py::arg("heading_rad"), py::arg("omega_radps"),
        py::arg("max_s"), "Time to turn from heading to direction at omega, capped at max_s.");
  m.def("predict_along_intent",
        [](const Vec2& p, double heading, double t_msg, const Intent& in, double t0, double horizon,
           double dt, double pos_sigma_m, double q_dev) {
          IntentParams ip;
          ip.pos_sigma_m = pos_sigma_m;
          ip.q_dev_m2ps3 = q_dev;
          ip.validate();
          return predict_along_intent(p, heading, t_msg, in, ip, t0, horizon, dt);
        },
        py::arg("p_m"), py::arg("heading_rad"), py::arg("t_msg_s"), py::arg("intent"),
        py::arg("t0_s"), py::arg("horizon_s"), py::arg("dt_s"), py::arg("pos_sigma_m") = 0.3,
        py::arg("q_dev_m2ps3") = 0.2);
  m.attr("PREDICTORS") = predictor_names();
}
