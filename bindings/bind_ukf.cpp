/// @file bind_ukf.cpp
/// @brief Python bindings for the UKF area: the 2D / 3D constant-acceleration UKF (CaUkf2D,
/// CaUkf3D) with a GIL-free batch API, the white-jerk model matrices, and the TrackManager.
///
/// Arrays are taken as float64 numpy arrays and their shapes checked here: a wrong shape or a
/// non-finite entry raises ValueError naming the argument (std::invalid_argument).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <sstream>
#include <string>

#include "bind_cast.hpp"
#include "uvswarm/ca_model.hpp"
#include "uvswarm/track_manager.hpp"

namespace py = pybind11;
using namespace uvswarm;
using uvswarm_py::cast_arg;

namespace {

using DArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

std::string shape_str(const DArray& a) {
  std::ostringstream os;
  os << "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) os << (i ? ", " : "") << a.shape(i);
  os << (a.ndim() == 1 ? ",)" : ")");
  return os.str();
}

/// numpy array -> fixed-size Eigen (R x C; C == 1 accepts a 1-D array of length R).
template <int R, int C>
Eigen::Matrix<double, R, C> to_fixed(const DArray& a, const char* name) {
  const bool ok = (C == 1) ? (a.ndim() == 1 && a.shape(0) == R)
                           : (a.ndim() == 2 && a.shape(0) == R && a.shape(1) == C);
  if (!ok) {
    std::ostringstream os;
    os << name << " must have shape (" << R;
    if (C != 1) os << ", " << C;
    os << (C == 1 ? ",)" : ")") << ", got " << shape_str(a);
    throw std::invalid_argument(os.str());
  }
  Eigen::Matrix<double, R, C> m;
  const double* d = a.data();
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < C; ++j) m(i, j) = d[i * C + j];
  return m;
}

template <class Derived>
py::array_t<double> to_numpy(const Eigen::MatrixBase<Derived>& m, bool vector) {
  const py::ssize_t r = m.rows(), c = m.cols();
  py::array_t<double> out = vector ? py::array_t<double>({r}) : py::array_t<double>({r, c});
  double* d = out.mutable_data();
  for (py::ssize_t i = 0; i < r; ++i)
    for (py::ssize_t j = 0; j < c; ++j) d[i * c + j] = m(i, j);
  return out;
}

enum class BatchKind { Position, RangeBearing, State, Range };

BatchKind parse_kind(const std::string& k) {
  if (k == "position") return BatchKind::Position;
  if (k == "range_bearing") return BatchKind::RangeBearing;
  if (k == "state") return BatchKind::State;
  if (k == "range") return BatchKind::Range;
  throw std::invalid_argument("kind = '" + k +
                              "' (allowed: 'position', 'range_bearing', 'state', 'range')");
}

/// Runs predict(dt) + update for each row of z on a copy of the filter; the filter is replaced
/// only when every step succeeded. Returns (xs (K, N), Ps (K, N, N)) or the final (x, P).
template <int D>
py::tuple run_filter(CaUkf<D>& f, const DArray& z, const DArray& R, const std::string& kind_s,
                     py::object observers_o, double dt_s, bool history) {
  constexpr int N = 3 * D;
  const BatchKind kind = parse_kind(kind_s);
  const int M = kind == BatchKind::State ? 2 * D : kind == BatchKind::Range ? 1 : D;
  check_positive("dt_s", dt_s);
  if (z.ndim() != 2 || z.shape(1) != M)
    throw std::invalid_argument("z must have shape (K, " + std::to_string(M) + ") for kind '" +
                                kind_s + "', got " + shape_str(z));
  const py::ssize_t K = z.shape(0);
  const bool per_step_R = R.ndim() == 3;
  if (!((R.ndim() == 2 && R.shape(0) == M && R.shape(1) == M) ||
        (per_step_R && R.shape(0) == K && R.shape(1) == M && R.shape(2) == M)))
    throw std::invalid_argument("R must have shape (" + std::to_string(M) + ", " +
                                std::to_string(M) + ") or (K, M, M), got " + shape_str(R));
  const bool needs_obs = kind == BatchKind::RangeBearing || kind == BatchKind::Range;
  DArray obs;
  if (needs_obs) {
    if (observers_o.is_none()) throw std::invalid_argument("observers (K, D) required for '" + kind_s + "'");
    obs = cast_arg<DArray>(observers_o, "observers");
    if (obs.ndim() != 2 || obs.shape(0) != K || obs.shape(1) != D)
      throw std::invalid_argument("observers must have shape (K, " + std::to_string(D) +
                                  "), got " + shape_str(obs));
  }
  py::array_t<double> xs(history ? std::vector<py::ssize_t>{K, N} : std::vector<py::ssize_t>{N});
  py::array_t<double> Ps(history ? std::vector<py::ssize_t>{K, N, N}
                                 : std::vector<py::ssize_t>{N, N});
  const double* zd = z.data();
  const double* Rd = R.data();
  const double* od = needs_obs ? obs.data() : nullptr;
  double* xd = xs.mutable_data();
  double* Pd = Ps.mutable_data();
  CaUkf<D> g = f;
  {
    py::gil_scoped_release release;
    for (py::ssize_t k = 0; k < K; ++k) {
      g.predict(dt_s);
      const double* zk = zd + k * M;
      const double* Rk = Rd + (per_step_R ? k * M * M : 0);
      using VecD = Eigen::Matrix<double, D, 1>;
      using MatD = Eigen::Matrix<double, D, D>;
      if (kind == BatchKind::Position) {
        g.update_position(Eigen::Map<const VecD>(zk), Eigen::Map<const MatD>(Rk));
      } else if (kind == BatchKind::RangeBearing) {
        g.update_range_bearing(Eigen::Map<const VecD>(zk), Eigen::Map<const MatD>(Rk),
                               Eigen::Map<const VecD>(od + k * D));
      } else if (kind == BatchKind::State) {
        using V = Eigen::Matrix<double, 2 * D, 1>;
        using Mm = Eigen::Matrix<double, 2 * D, 2 * D>;
        g.update_state(Eigen::Map<const V>(zk), Eigen::Map<const Mm>(Rk));
      } else {
        g.update_range(zk[0], Rk[0], Eigen::Map<const VecD>(od + k * D));
      }
      if (history || k == K - 1) {
        const py::ssize_t o = history ? k : 0;
        Eigen::Map<Eigen::Matrix<double, N, 1>>(xd + o * N) = g.x();
        // row-major numpy (N, N) == column-major of P^T == P (symmetric)
        Eigen::Map<Eigen::Matrix<double, N, N>>(Pd + o * N * N) = g.P();
      }
    }
  }
  if (K == 0 && !history) {
    Eigen::Map<Eigen::Matrix<double, N, 1>> x_out(xd);
    Eigen::Map<Eigen::Matrix<double, N, N>> P_out(Pd);
    x_out = f.x();
    P_out = f.P();
  }
  f = g;
  return py::make_tuple(xs, Ps);
}

template <int D>
void bind_ca_ukf(py::module_& m, const char* name) {
  using F = CaUkf<D>;
  constexpr int N = 3 * D;
  py::class_<F>(m, name,
                "Constant-acceleration UKF (state [p, v, a], white-jerk Q of spectral density q) "
                "with Van der Merwe scaled sigma points. See docs/algorithm.md section 4.")
      .def(py::init([](const DArray& x0, const DArray& P0, double q, double dt, double alpha,
                       double beta, double kappa) {
             SigmaPointParams sp{alpha, beta, kappa};
             return F(to_fixed<N, 1>(x0, "x0"), to_fixed<N, N>(P0, "P0"), q, dt, sp);
           }),
           py::arg("x0"), py::arg("P0"), py::arg("q"), py::arg("dt"), py::arg("alpha") = 1.0,
           py::arg("beta") = 2.0, py::arg("kappa") = 0.0)
      .def_property_readonly("x", [](const F& f) { return to_numpy(f.x(), true); })
      .def_property_readonly("P", [](const F& f) { return to_numpy(f.P(), false); })
      .def_property_readonly("q", &F::q_jerk)
      .def_property_readonly("dt", &F::dt_s)
      .def_property_readonly("jitter_count", [](const F& f) { return f.ukf().jitter_count(); })
      .def_property_readonly("Wm", [](const F& f) { return to_numpy(f.ukf().Wm(), true); })
      .def_property_readonly("Wc", [](const F& f) { return to_numpy(f.ukf().Wc(), true); })
      .def("set_state",
           [](F& f, const DArray& x, const DArray& P) {
             f.set_state(to_fixed<N, 1>(x, "x"), to_fixed<N, N>(P, "P"));
           },
           py::arg("x"), py::arg("P"))
      .def("predict", [](F& f, py::object dt) { dt.is_none() ? f.predict() : f.predict(cast_arg<double>(dt, "dt")); },
           py::arg("dt") = py::none(), "Predict by dt [s] (default: the constructor's dt).")
      .def("update_position",
           [](F& f, const DArray& z, const DArray& R) {
             return f.update_position(to_fixed<D, 1>(z, "z"), to_fixed<D, D>(R, "R"));
           },
           py::arg("z"), py::arg("R"), "Position update; returns the NIS.")
      .def("update_state",
           [](F& f, const DArray& z, const DArray& R) {
             return f.update_state(to_fixed<2 * D, 1>(z, "z"), to_fixed<2 * D, 2 * D>(R, "R"));
           },
           py::arg("z"), py::arg("R"), "Position + velocity update; returns the NIS.")
      .def("update_range_bearing",
           [](F& f, const DArray& z, const DArray& R, const DArray& obs) {
             return f.update_range_bearing(to_fixed<D, 1>(z, "z"), to_fixed<D, D>(R, "R"),
                                           to_fixed<D, 1>(obs, "observer"));
           },
           py::arg("z"), py::arg("R"), py::arg("observer"),
           "Range + bearing (2D) / range + azimuth + elevation (3D) update; returns the NIS.")
      .def("update_range",
           [](F& f, double r, double var, const DArray& obs) {
             return f.update_range(r, var, to_fixed<D, 1>(obs, "observer"));
           },
           py::arg("range_m"), py::arg("var_m2"), py::arg("observer"))
      .def("run_filter", &run_filter<D>, py::arg("z"), py::arg("R"), py::arg("kind") = "position",
           py::arg("observers") = py::none(), py::arg("dt") = 0.1, py::arg("history") = true,
           "predict(dt) + update for each row of z, in C++ without the GIL. kind: 'position', "
           "'range_bearing', 'state' or 'range'. Returns (xs, Ps) per step, or the final (x, P) "
           "when history=False. All-or-nothing: on an error the filter is unchanged.");
}

Vec2 to_vec2(const DArray& a, const char* name) { return to_fixed<2, 1>(a, name); }

void bind_tracks(py::module_& m) {
  py::class_<TrackManagerParams>(m, "TrackManagerParams", "TrackManager parameters (validated).")
      .def(py::init([](double q_jerk, double timeout_s, double init_vel_sigma_mps,
                       double init_acc_sigma_mps2, double msg_pos_sigma_m,
                       double msg_vel_sigma_mps, double max_msg_age_s, double max_future_s,
                       int max_buffered, double gate_prob, double uv_restart_prob,
                       int flag_after_failures, int unflag_after_passes) {
             TrackManagerParams p{q_jerk, timeout_s, init_vel_sigma_mps, init_acc_sigma_mps2,
                                  msg_pos_sigma_m, msg_vel_sigma_mps, max_msg_age_s};
             p.max_future_s = max_future_s;
             p.max_buffered = max_buffered;
             p.gate_prob = gate_prob;
             p.uv_restart_prob = uv_restart_prob;
             p.flag_after_failures = flag_after_failures;
             p.unflag_after_passes = unflag_after_passes;
             p.validate();
             return p;
           }),
           py::arg("q_jerk") = 1.0, py::arg("timeout_s") = 2.0,
           py::arg("init_vel_sigma_mps") = 5.0, py::arg("init_acc_sigma_mps2") = 3.0,
           py::arg("msg_pos_sigma_m") = 0.3, py::arg("msg_vel_sigma_mps") = 0.1,
           py::arg("max_msg_age_s") = 0.5, py::arg("max_future_s") = 0.1,
           py::arg("max_buffered") = 256, py::arg("gate_prob") = 0.999,
           py::arg("uv_restart_prob") = 0.99999, py::arg("flag_after_failures") = 3,
           py::arg("unflag_after_passes") = 10)
      .def_readwrite("q_jerk", &TrackManagerParams::q_jerk)
      .def_readwrite("timeout_s", &TrackManagerParams::timeout_s)
      .def_readwrite("init_vel_sigma_mps", &TrackManagerParams::init_vel_sigma_mps)
      .def_readwrite("init_acc_sigma_mps2", &TrackManagerParams::init_acc_sigma_mps2)
      .def_readwrite("msg_pos_sigma_m", &TrackManagerParams::msg_pos_sigma_m)
      .def_readwrite("msg_vel_sigma_mps", &TrackManagerParams::msg_vel_sigma_mps)
      .def_readwrite("max_msg_age_s", &TrackManagerParams::max_msg_age_s)
      .def_property(
          "model",
          [](const TrackManagerParams& p) {
            return std::string(p.model == TrackModel::CA ? "ca" : p.model == TrackModel::CT ? "ct" : "imm");
          },
          [](TrackManagerParams& p, const std::string& s) {
            if (s == "ca") p.model = TrackModel::CA;
            else if (s == "ct") p.model = TrackModel::CT;
            else if (s == "imm") p.model = TrackModel::IMM;
            else throw std::invalid_argument("model = '" + s + "' (allowed: 'ca', 'ct', 'imm')");
          },
          "track model: 'ca' (default), 'ct' or 'imm' (CA + CT)")
      .def_readwrite("ct_q_jerk", &TrackManagerParams::ct_q_jerk)
      .def_readwrite("q_omega", &TrackManagerParams::q_omega)
      .def_readwrite("init_omega_sigma_radps", &TrackManagerParams::init_omega_sigma_radps)
      .def_readwrite("sojourn_ca_s", &TrackManagerParams::sojourn_ca_s)
      .def_readwrite("sojourn_ct_s", &TrackManagerParams::sojourn_ct_s)
      .def_readwrite("horizon_tau_acc_s", &TrackManagerParams::horizon_tau_acc_s)
      .def_readwrite("horizon_tau_omega_s", &TrackManagerParams::horizon_tau_omega_s)
      .def_readwrite("horizon_tau_uv_s", &TrackManagerParams::horizon_tau_uv_s)
      .def_readwrite("max_future_s", &TrackManagerParams::max_future_s)
      .def_readwrite("max_buffered", &TrackManagerParams::max_buffered)
      .def_readwrite("gate_prob", &TrackManagerParams::gate_prob)
      .def_readwrite("uv_restart_prob", &TrackManagerParams::uv_restart_prob)
      .def_readwrite("flag_after_failures", &TrackManagerParams::flag_after_failures)
      .def_readwrite("unflag_after_passes", &TrackManagerParams::unflag_after_passes)
      .def("validate", &TrackManagerParams::validate);

  py::class_<RejectionCounts>(m, "RejectionCounts", "Measurements not applied, by reason.")
      .def_readonly("stale", &RejectionCounts::stale)
      .def_readonly("future", &RejectionCounts::future)
      .def_readonly("duplicate", &RejectionCounts::duplicate)
      .def_readonly("gate_track", &RejectionCounts::gate_track)
      .def_readonly("gate_uv", &RejectionCounts::gate_uv)
      .def_readonly("flagged", &RejectionCounts::flagged)
      .def_readonly("no_track", &RejectionCounts::no_track)
      .def("total", &RejectionCounts::total);
  py::class_<TrackEventCounts>(m, "TrackEventCounts", "Track restarts and flag changes.")
      .def_readonly("restart_gap", &TrackEventCounts::restart_gap)
      .def_readonly("restart_uv", &TrackEventCounts::restart_uv)
      .def_readonly("restart_numeric", &TrackEventCounts::restart_numeric)
      .def_readonly("flags_raised", &TrackEventCounts::flags_raised)
      .def_readonly("flags_cleared", &TrackEventCounts::flags_cleared);

  using RB = RangeBearingMeasurement;
  py::class_<RB>(m, "RangeBearingMeasurement", "UV range + world-frame bearing from an observer.")
      .def(py::init([](int id, double t_s, double range_m, double range_sigma_m,
                       double bearing_rad, double bearing_sigma_rad, const py::object& obs) {
             const Vec2 o = obs.is_none() ? Vec2::Zero() : to_vec2(cast_arg<DArray>(obs, "observer_p_m"), "observer_p_m");
             return RB{id, t_s, range_m, range_sigma_m, bearing_rad, bearing_sigma_rad, o};
           }),
           py::arg("id") = -1, py::arg("t_s") = 0.0, py::arg("range_m") = 0.0,
           py::arg("range_sigma_m") = 1.0, py::arg("bearing_rad") = 0.0,
           py::arg("bearing_sigma_rad") = 0.02,
           py::arg("observer_p_m") = py::none())
      .def_readwrite("id", &RB::id)
      .def_readwrite("t_s", &RB::t_s)
      .def_readwrite("range_m", &RB::range_m)
      .def_readwrite("range_sigma_m", &RB::range_sigma_m)
      .def_readwrite("bearing_rad", &RB::bearing_rad)
      .def_readwrite("bearing_sigma_rad", &RB::bearing_sigma_rad)
      .def_property("observer_p_m", [](const RB& z) { return to_numpy(z.observer_p_m, true); },
                    [](RB& z, const DArray& a) { z.observer_p_m = to_vec2(a, "observer_p_m"); });

  py::class_<TrackEstimate>(m, "TrackEstimate", "A track's state [px, py, vx, vy, ax, ay] at t_s.")
      .def_readonly("id", &TrackEstimate::id)
      .def_readonly("t_s", &TrackEstimate::t_s)
      .def_property_readonly("x", [](const TrackEstimate& e) { return to_numpy(e.x, true); })
      .def_property_readonly("P", [](const TrackEstimate& e) { return to_numpy(e.P, false); })
      .def_property_readonly("p_m", [](const TrackEstimate& e) { return to_numpy(e.p_m(), true); })
      .def_property_readonly("v_mps", [](const TrackEstimate& e) { return to_numpy(e.v_mps(), true); })
      .def_property_readonly("a_mps2", [](const TrackEstimate& e) { return to_numpy(e.a_mps2(), true); });

  using TM = TrackManager;
  py::class_<TM>(m, "TrackManager", "One constant-acceleration UKF per neighbour id.")
      .def(py::init<const TrackManagerParams&>(), py::arg("params") = TrackManagerParams{})
      .def("update_range_bearing", &TM::update_range_bearing, py::arg("z"))
      .def("update_range_only",
           [](TM& tm, int id, double t_s, double r, double sigma, const DArray& obs) {
             tm.update_range_only(id, t_s, r, sigma, to_vec2(obs, "observer_p_m"));
           },
           py::arg("id"), py::arg("t_s"), py::arg("range_m"), py::arg("range_sigma_m"),
           py::arg("observer_p_m"))
      .def("update_state_message",
           [](TM& tm, const StateMessage& msg, const py::object& receiver_t_s) {
             if (receiver_t_s.is_none()) {
               tm.update_state_message(msg);
             } else {
               tm.update_state_message(msg, receiver_t_s.cast<double>());
             }
           },
           py::arg("msg"), py::arg("receiver_t_s") = py::none(),
           "Apply a broadcast state after the integrity checks (future stamp, replay, chi-square "
           "gates, flagged sender); receiver_t_s advances the receiver's clock first.")
      .def("update_many",
           [](TM& tm, const std::vector<RB>& zs, const std::vector<StateMessage>& msgs) {
             py::gil_scoped_release release;
             for (const RB& z : zs) tm.update_range_bearing(z);
             for (const StateMessage& s : msgs) tm.update_state_message(s);
           },
           py::arg("measurements"), py::arg("messages") = std::vector<StateMessage>{},
           "Apply range-bearing measurements then state messages, in order, without the GIL. On an "
           "error (ValueError) the items before the bad one stay applied.")
      .def("predict_all",
           [](const TM& tm, double t_s, double horizon_s, double dt_s) {
             std::vector<PredictedTrajectory> out;
             {
               py::gil_scoped_release release;
               for (int id : tm.ids()) out.push_back(tm.predict_trajectory(id, t_s, horizon_s, dt_s));
             }
             return out;
           },
           py::arg("t_s"), py::arg("horizon_s"), py::arg("dt_s"),
           "predict_trajectory for every track (in ids() order), without the GIL.")
      .def("drop_stale", &TM::drop_stale, py::arg("t_s"))
      .def("has", &TM::has, py::arg("id"))
      .def("ids", &TM::ids)
      .def("__len__", &TM::size)
      .def("estimate", &TM::estimate, py::arg("id"), py::arg("t_s"))
      .def("predict_trajectory", &TM::predict_trajectory, py::arg("id"), py::arg("t_s"),
           py::arg("horizon_s"), py::arg("dt_s"))
      .def("mode_probabilities", &TM::mode_probabilities, py::arg("id"),
           "IMM mode probabilities [CA, CT] of a track ([1.0] for CT, [] for CA).")
      .def("intent", [](const TM& tm, int id) -> py::object {
             const AnnouncedIntent* a = tm.intent(id);
             if (!a) return py::none();
             py::dict d;
             d["t_msg_s"] = a->t_msg_s;
             d["p_m"] = to_numpy(a->p_m, true);
             d["heading_rad"] = a->heading_rad;
             d["intent"] = a->intent;
             return d;
           }, py::arg("id"), "The latest accepted intent of id (dict) or None.")
      .def_property_readonly("rejected_count", &TM::rejected_count)
      .def_property_readonly("rejections", &TM::rejections)
      .def_property_readonly("track_events", &TM::track_events)
      .def("is_flagged", &TM::is_flagged, py::arg("id"))
      .def("flagged_ids", &TM::flagged_ids)
      .def("last_message_s", &TM::last_message_s, py::arg("id"))
      .def_property_readonly("clock_s", &TM::clock_s)
      .def_property_readonly("reprocessed_count", &TM::reprocessed_count)
      .def_property_readonly("params", &TM::params);
}

}  // namespace

void bind_ukf(py::module_& m) {
  bind_ca_ukf<2>(m, "CaUkf2D");
  bind_ca_ukf<3>(m, "CaUkf3D");
  m.def("ca_phi", [](double dt, int dim) {
        check_nonnegative("dt", dt);
        if (dim == 2) return to_numpy(ConstantAccelerationModel<2>::Phi(dt), false);
        if (dim == 3) return to_numpy(ConstantAccelerationModel<3>::Phi(dt), false);
        throw std::invalid_argument("dim = " + std::to_string(dim) + " (allowed: 2, 3)");
      }, py::arg("dt"), py::arg("dim") = 2, "Constant-acceleration transition matrix Phi(dt).");
  m.def("ca_Q", [](double dt, double q, int dim) {
        check_nonnegative("dt", dt);
        check_positive("q", q);
        if (dim == 2) return to_numpy(ConstantAccelerationModel<2>::Q(dt, q), false);
        if (dim == 3) return to_numpy(ConstantAccelerationModel<3>::Q(dt, q), false);
        throw std::invalid_argument("dim = " + std::to_string(dim) + " (allowed: 2, 3)");
      }, py::arg("dt"), py::arg("q"), py::arg("dim") = 2, "White-jerk process noise Q(dt; q).");
  bind_tracks(m);
}
