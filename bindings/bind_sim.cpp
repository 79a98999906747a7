/// @file bind_sim.cpp
/// @brief Python bindings of the simulator: `run_simulation(config: dict) -> dict` (the GIL is
/// released while the C++ loop runs), `validate_sim_config(config)`, and `SpatialGrid`.
///
/// The config is a plain nested dict (built by uvswarm.simulate from a Scenario); every key is
/// checked, an unknown key or a bad value raises ValueError naming it. Missing keys keep the
/// C++ defaults of sim_config.hpp. The result dict holds numpy arrays (see sim_result.hpp).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <set>
#include <sstream>
#include <string>

#include "bind_cast.hpp"
#include "uvswarm/sim_config.hpp"
#include "uvswarm/simulator.hpp"
#include "uvswarm/spatial_index.hpp"

namespace py = pybind11;
using namespace uvswarm;

namespace {

/// Strict reader of one dict section: every key must be consumed by a `get`.
class Section {
 public:
  Section(const py::handle& obj, std::string name) : name_(std::move(name)) {
    if (!py::isinstance<py::dict>(obj)) throw std::invalid_argument(name_ + " must be a dict");
    d_ = py::reinterpret_borrow<py::dict>(obj);
  }
  template <class T>
  void get(const char* key, T& out) {
    known_.insert(key);
    if (!d_.contains(key)) return;
    try {
      out = d_[key].cast<T>();
    } catch (const py::cast_error&) {
      throw std::invalid_argument(name_ + "." + key + " = " + std::string(py::repr(d_[key])) +
                                  ": wrong type (allowed: " + uvswarm_py::type_label<T>() + ")");
    }
  }
  void get_vec2(const char* key, Vec2& out) {
    known_.insert(key);
    if (!d_.contains(key)) return;
    out = to_vec2(d_[key], name_ + "." + key);
  }
  py::handle raw(const char* key) {
    known_.insert(key);
    return d_.contains(key) ? py::handle(d_[key]) : py::handle();
  }
  /// Throws for keys nobody asked for (typos must not pass silently).
  void finish() const {
    for (auto kv : d_) {
      const std::string k = py::str(kv.first);
      if (!known_.count(k)) {
        std::ostringstream os;
        os << "unknown key '" << k << "' in " << name_ << " (known:";
        for (const auto& n : known_) os << " " << n;
        os << ")";
        throw std::invalid_argument(os.str());
      }
    }
  }
  static Vec2 to_vec2(const py::handle& h, const std::string& what) {
    std::vector<double> v;
    try {
      v = h.cast<std::vector<double>>();
    } catch (const py::cast_error&) {
      throw std::invalid_argument(what + " must be a pair of numbers");
    }
    if (v.size() != 2) throw std::invalid_argument(what + " must have 2 entries");
    return Vec2(v[0], v[1]);
  }

 private:
  std::string name_;
  py::dict d_;
  std::set<std::string> known_;
};

DroneConfig parse_drone(const py::handle& h, std::size_t k) {
  Section s(h, "drones[" + std::to_string(k) + "]");
  DroneConfig d;
  s.get("id", d.id);
  s.get_vec2("start_m", d.start_m);
  s.get_vec2("goal_m", d.goal_m);
  s.get("heading0_rad", d.heading0_rad);
  s.get("v0_mps", d.v0_mps);
  s.get("radius_m", d.radius_m);
  s.get("cooperative", d.cooperative);
  s.get("transceiver_fault", d.transceiver_fault);
  s.get("adversary", d.adversary);
  s.finish();
  return d;
}

void parse_obstacles(Section& top, Obstacles& obs) {
  if (py::handle c = top.raw("circles")) {
    std::size_t k = 0;
    for (auto item : c) {
      Section s(item, "circles[" + std::to_string(k++) + "]");
      CircleObstacle o;
      s.get_vec2("center_m", o.center_m);
      s.get("radius_m", o.radius_m);
      s.finish();
      obs.circles.push_back(o);
    }
  }
  if (py::handle p = top.raw("polygons")) {
    std::size_t k = 0;
    for (auto item : p) {
      PolygonObstacle poly;
      const std::string what = "polygons[" + std::to_string(k++) + "]";
      for (auto v : item) poly.vertices_m.push_back(Section::to_vec2(v, what + " vertex"));
      obs.polygons.push_back(poly);
    }
  }
}

template <class F>
void section(Section& top, const char* key, F&& fill) {
  if (py::handle h = top.raw(key)) {
    Section s(h, key);
    fill(s);
    s.finish();
  }
}

SimConfig parse_config(const py::dict& d) {
  SimConfig c;
  Section top(d, "sim config");
  if (py::handle dr = top.raw("drones")) {
    std::size_t k = 0;
    for (auto item : dr) c.drones.push_back(parse_drone(item, k++));
  }
  parse_obstacles(top, c.obstacles);
  top.get("dt_s", c.dt_s);
  top.get("t_max_s", c.t_max_s);
  top.get("goal_radius_m", c.goal_radius_m);
  top.get("safety_margin_m", c.safety_margin_m);
  top.get("horizon_s", c.horizon_s);
  top.get("threat_sigma_scale", c.threat_sigma_scale);
  top.get("threat_self_turning", c.threat_self_turning);
  top.get("planner", c.planner);
  top.get("predictor", c.predictor);
  top.get("planner_params", c.planner_params);
  top.get("seed", c.seed);
  top.get("threads", c.threads);
  top.get_vec2("bounds_min_m", c.bounds_min_m);
  top.get_vec2("bounds_max_m", c.bounds_max_m);
  top.get("record_prediction_errors", c.record_prediction_errors);
  top.get("pred_err_horizons_s", c.pred_err_horizons_s);
  top.get("profile_phases", c.profile_phases);
  top.get("thin_far_horizons", c.thin_far_horizons);
  top.get("record_predictions_every", c.record_predictions.every_steps);
  top.get("record_predictions_samples", c.record_predictions.samples);
  top.get("record_predictions_max_mb", c.record_predictions.max_mb);
  section(top, "zones", [&](Section& s) {
    s.get("R1_m", c.zones.R1_m);
    s.get("R2_m", c.zones.R2_m);
    s.get("R3_m", c.zones.R3_m);
  });
  section(top, "threat", [&](Section& s) { s.get("hysteresis_m", c.threat.hysteresis_m); });
  section(top, "link", [&](Section& s) {
    s.get("setup_time_s", c.link.setup_time_s);
    s.get("timeout_s", c.link.timeout_s);
  });
  section(top, "limits", [&](Section& s) {
    s.get("v_min_mps", c.limits.v_min_mps);
    s.get("v_max_mps", c.limits.v_max_mps);
    s.get("a_min_mps2", c.limits.a_min_mps2);
    s.get("a_max_mps2", c.limits.a_max_mps2);
    s.get("omega_max_radps", c.limits.omega_max_radps);
  });
  section(top, "comms", [&](Section& s) {
    s.get("latency_s", c.comms.latency_s);
    s.get("loss_prob", c.comms.loss_prob);
  });
  section(top, "sensing", [&](Section& s) {
    s.get("ranging_channel", c.sensing.ranging_channel);
    s.get("calibrate_to_zones", c.sensing.calibrate_to_zones);
    s.get("bearing_sigma_rad", c.sensing.bearing_sigma_rad);
    s.get("noisy", c.sensing.noisy);
  });
  section(top, "faults", [&](Section& s) {
    FaultConfig& f = c.faults;
    s.get("authenticate", f.authenticate);
    s.get("dropout_prob", f.dropout_prob);
    s.get("dropout_duration_s", f.dropout_duration_s);
    s.get("range_bias_m", f.range_bias_m);
    s.get("range_bias_sigma_m", f.range_bias_sigma_m);
    s.get("uv_only_margin_m", f.uv_only_margin_m);
    s.get("degraded_speed_factor", f.degraded_speed_factor);
    s.get("blind_policy", f.blind_policy);
    s.get("forge_offset_m", f.forge_offset_m);
    s.get("replay_lag_s", f.replay_lag_s);
    s.get("future_offset_s", f.future_offset_s);
  });
  section(top, "tracking", [&](Section& s) {
    s.get("q_jerk", c.tracking.q_jerk);
    s.get("timeout_s", c.tracking.timeout_s);
    s.get("init_vel_sigma_mps", c.tracking.init_vel_sigma_mps);
    s.get("init_acc_sigma_mps2", c.tracking.init_acc_sigma_mps2);
    s.get("msg_pos_sigma_m", c.tracking.msg_pos_sigma_m);
    s.get("msg_vel_sigma_mps", c.tracking.msg_vel_sigma_mps);
    s.get("max_msg_age_s", c.tracking.max_msg_age_s);
    s.get("ct_q_jerk", c.tracking.ct_q_jerk);
    s.get("q_omega", c.tracking.q_omega);
    s.get("init_omega_sigma_radps", c.tracking.init_omega_sigma_radps);
    s.get("sojourn_ca_s", c.tracking.sojourn_ca_s);
    s.get("sojourn_ct_s", c.tracking.sojourn_ct_s);
    s.get("horizon_tau_acc_s", c.tracking.horizon_tau_acc_s);
    s.get("horizon_tau_omega_s", c.tracking.horizon_tau_omega_s);
    s.get("horizon_tau_uv_s", c.tracking.horizon_tau_uv_s);
    s.get("max_future_s", c.tracking.max_future_s);
    s.get("max_buffered", c.tracking.max_buffered);
    s.get("gate_prob", c.tracking.gate_prob);
    s.get("uv_restart_prob", c.tracking.uv_restart_prob);
    s.get("flag_after_failures", c.tracking.flag_after_failures);
    s.get("unflag_after_passes", c.tracking.unflag_after_passes);
  });
  section(top, "intent", [&](Section& s) {
    s.get("max_age_s", c.intent.max_age_s);
    s.get("pos_sigma_m", c.intent.pos_sigma_m);
    s.get("q_dev_m2ps3", c.intent.q_dev_m2ps3);
  });
  top.finish();
  return c;
}

template <class T>
py::array_t<T> as_array(const std::vector<T>& v, std::vector<py::ssize_t> shape) {
  py::array_t<T> a(shape);
  if (!v.empty()) std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

/// SimResult::predictions as numpy arrays (prediction_log.hpp; R rows, S samples).
py::dict predictions_dict(const PredictionLog& p) {
  const py::ssize_t R = static_cast<py::ssize_t>(p.size());
  const py::ssize_t S = static_cast<py::ssize_t>(p.samples());
  py::dict d;
  d["every_steps"] = p.every_steps;
  d["offset_s"] = as_array(p.offset_s, {S});
  d["t_s"] = as_array(p.t_s, {R});
  d["observer"] = as_array(p.observer, {R});
  d["target"] = as_array(p.target, {R});
  d["mean_m"] = as_array(p.mean_m, {R, S, 2});
  d["cov_m2"] = as_array(p.cov_m2, {R, S, 2, 2});
  d["truncated_at_s"] = p.truncated_at_s;
  return d;
}

py::dict to_dict(const SimResult& r) {
  const py::ssize_t T = r.n_samples, N = r.n_drones;
  py::dict out;
  out["ids"] = as_array(r.ids, {N});
  out["radius_m"] = as_array(r.radius_m, {N});
  out["goal_m"] = as_array(r.goal_m, {N, 2});
  out["t_s"] = as_array(r.t_s, {T});
  out["p_m"] = as_array(r.p_m, {T, N, 2});
  out["heading_rad"] = as_array(r.heading_rad, {T, N});
  out["v_mps"] = as_array(r.v_mps, {T, N});
  out["omega_radps"] = as_array(r.omega_radps, {T, N});
  out["threat"] = as_array(r.threat, {T, N});
  out["status"] = as_array(r.status, {T, N});
  out["plan_time_us"] = as_array(r.plan_time_us, {T, N});
  out["active"] = as_array(r.active, {T, N});
  out["arrived_s"] = as_array(r.arrived_s, {N});
  const py::ssize_t E = static_cast<py::ssize_t>(r.events.size());
  py::array_t<double> ev_t(E), ev_v(E);
  py::array_t<int> ev_d(E), ev_o(E), ev_k(E);
  for (py::ssize_t k = 0; k < E; ++k) {
    const SimEvent& e = r.events[k];
    ev_t.mutable_at(k) = e.t_s;
    ev_d.mutable_at(k) = e.drone;
    ev_o.mutable_at(k) = e.other;
    ev_k.mutable_at(k) = static_cast<int>(e.kind);
    ev_v.mutable_at(k) = e.value;
  }
  out["event_t_s"] = ev_t;
  out["event_drone"] = ev_d;
  out["event_other"] = ev_o;
  out["event_kind"] = ev_k;
  out["event_value"] = ev_v;
  py::array_t<double> pe({static_cast<py::ssize_t>(r.pred_err.size()), py::ssize_t(6)});
  for (std::size_t k = 0; k < r.pred_err.size(); ++k) {
    const PredErrorRow& e = r.pred_err[k];
    const double row[6] = {e.t_s, double(e.observer), double(e.target), e.err_dist_m,
                           e.err_vel_mps, e.err_acc_mps2};
    for (int c = 0; c < 6; ++c) pe.mutable_at(k, c) = row[c];
  }
  out["pred_err"] = pe;
  py::array_t<double> ph({static_cast<py::ssize_t>(r.pred_err_horizon.size()), py::ssize_t(5)});
  for (std::size_t k = 0; k < r.pred_err_horizon.size(); ++k) {
    const PredHorizonRow& e = r.pred_err_horizon[k];
    const double row[5] = {e.t_s, double(e.observer), double(e.target), e.horizon_s,
                           e.err_dist_m};
    for (int c = 0; c < 5; ++c) ph.mutable_at(k, c) = row[c];
  }
  out["pred_err_horizon"] = ph;
  if (!r.intent_log.empty()) {
    const auto T = static_cast<py::ssize_t>(r.n_samples), N = static_cast<py::ssize_t>(r.n_drones);
    py::array_t<double> il({T, N, py::ssize_t(10)});
    std::copy(r.intent_log.begin(), r.intent_log.end(), il.mutable_data());
    out["intent_log"] = il;
  }
  if (r.predictions.every_steps > 0) out["predictions"] = predictions_dict(r.predictions);
  out["wall_time_s"] = r.wall_time_s;
  py::dict counters;
  for (const auto& kv : r.counters) counters[py::str(kv.first)] = kv.second;
  out["counters"] = counters;
  out["t_end_s"] = r.t_end_s;
  out["all_arrived"] = r.all_arrived;
  return out;
}

}  // namespace

void bind_sim(py::module_& m) {
  py::list kinds;
  for (int k = 0; k <= static_cast<int>(EventKind::Arrived); ++k)
    kinds.append(to_string(static_cast<EventKind>(k)));
  m.attr("EVENT_KINDS") = kinds;

  m.def(
      "validate_sim_config", [](const py::dict& cfg) { parse_config(cfg).validate(); },
      py::arg("config"),
      "Parses and validates a simulator config dict; raises ValueError naming the bad field.");

  m.def(
      "run_simulation",
      [](const py::dict& cfg) {
        const SimConfig c = parse_config(cfg);
        SimResult r;
        {
          py::gil_scoped_release release;
          r = run_simulation(c);
        }
        return to_dict(r);
      },
      py::arg("config"),
      "Runs one simulation (GIL released) and returns a dict of numpy arrays: ids, radius_m, "
      "goal_m, t_s, p_m (T,N,2), heading_rad, v_mps, omega_radps, threat, status, plan_time_us, "
      "active (T,N), arrived_s (N), event_* (E), pred_err (K,6), pred_err_horizon (K2,5), "
      "intent_log (T,N,10) with pred_err_horizons_s (the intents flown from each t), "
      "wall_time_s, t_end_s, all_arrived; with record_predictions_every > 0 also "
      "predictions: a dict (every_steps, offset_s (S), t_s, observer, target (R), "
      "mean_m (R,S,2), cov_m2 (R,S,2,2), truncated_at_s).");

  py::class_<SpatialGrid>(m, "SpatialGrid",
                          "Uniform-grid spatial hash for fixed-radius neighbour queries.")
      .def(py::init<double>(), py::arg("cell_m"))
      .def(
          "build",
          [](SpatialGrid& g,
             const py::array_t<double, py::array::c_style | py::array::forcecast>& p) {
            if (p.ndim() != 2 || p.shape(1) != 2)
              throw std::invalid_argument("points must have shape (N, 2)");
            std::vector<Vec2> pts(p.shape(0));
            for (py::ssize_t k = 0; k < p.shape(0); ++k) pts[k] = Vec2(p.at(k, 0), p.at(k, 1));
            g.build(pts);
          },
          py::arg("points_m"))
      .def(
          "query",
          [](const SpatialGrid& g, std::pair<double, double> q, double radius_m, int exclude) {
            std::vector<int> out;
            g.query(Vec2(q.first, q.second), radius_m, out, exclude);
            return out;
          },
          py::arg("q_m"), py::arg("radius_m"), py::arg("exclude") = -1,
          "Indices of points within radius_m (<= cell_m) of q_m, ascending.")
      .def_property_readonly("cell_m", &SpatialGrid::cell_m)
      .def("__len__", &SpatialGrid::size);
}
