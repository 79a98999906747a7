/// @file bind_fence.cpp
/// @brief Bindings for fence.hpp (zones, threat states, link state machine, state messages).
#include "bind_util.hpp"
#include "uvswarm/fence.hpp"

namespace py = pybind11;
using namespace uvswarm;

void bind_fence(py::module_& m) {
  py::class_<ZoneRadii> zr(m, "ZoneRadii", "Fence radii R1 < R2 < R3 [m].");
  uvswarm_py::def_kwargs_init(zr);
  zr.def_readwrite("R1_m", &ZoneRadii::R1_m)
      .def_readwrite("R2_m", &ZoneRadii::R2_m)
      .def_readwrite("R3_m", &ZoneRadii::R3_m)
      .def("validate", &ZoneRadii::validate);
  py::enum_<Zone>(m, "Zone")
      .value("Critical", Zone::Critical)
      .value("Communication", Zone::Communication)
      .value("Warning", Zone::Warning)
      .value("OutOfRange", Zone::OutOfRange);
  m.def("classify_zone", &classify_zone, py::arg("range_m"), py::arg("radii"));
  py::enum_<ThreatState>(m, "ThreatState")
      .value("Safe", ThreatState::Safe)
      .value("PotentialDanger", ThreatState::PotentialDanger)
      .value("Emergency", ThreatState::Emergency);
  py::class_<ClosestApproach>(m, "ClosestApproach")
      .def(py::init<>())
      .def_readwrite("d_min_m", &ClosestApproach::d_min_m)
      .def_readwrite("t_min_s", &ClosestApproach::t_min_s)
      .def_readwrite("d_now_m", &ClosestApproach::d_now_m)
      .def_readwrite("range_rate_mps", &ClosestApproach::range_rate_mps)
      .def_readwrite("diverging", &ClosestApproach::diverging);
  m.def("closest_approach", &closest_approach, py::arg("self_traj"), py::arg("other_traj"),
        py::arg("sigma_scale") = 0.0);
  py::class_<ThreatParams> tp(m, "ThreatParams");
  uvswarm_py::def_kwargs_init(tp);
  tp.def_readwrite("hysteresis_m", &ThreatParams::hysteresis_m)
      .def_readwrite("min_opening_rate_mps", &ThreatParams::min_opening_rate_mps)
      .def("validate", &ThreatParams::validate);
  m.def("assess_threat", &assess_threat, py::arg("closest"), py::arg("radii"), py::arg("params"),
        py::arg("previous"));
  py::enum_<LinkState>(m, "LinkState")
      .value("None_", LinkState::None)
      .value("Detected", LinkState::Detected)
      .value("LinkSetup", LinkState::LinkSetup)
      .value("Connected", LinkState::Connected);
  py::class_<LinkParams> lp(m, "LinkParams");
  uvswarm_py::def_kwargs_init(lp);
  lp.def_readwrite("setup_time_s", &LinkParams::setup_time_s)
      .def_readwrite("timeout_s", &LinkParams::timeout_s)
      .def("validate", &LinkParams::validate);
  py::class_<LinkStateMachine>(m, "LinkStateMachine")
      .def(py::init<>())
      .def_readonly("state", &LinkStateMachine::state)
      .def_readonly("since_s", &LinkStateMachine::since_s)
      .def("update", &LinkStateMachine::update, py::arg("zone"), py::arg("t_s"), py::arg("params"))
      .def("can_exchange", &LinkStateMachine::can_exchange, py::arg("zone"));
  py::class_<Intent> in(m, "Intent",
                        "Announced plan: turn rate omega for turn_s from t_s, then straight; speed "
                        "v in the period from t_v_s, then towards v_target by accel*dt per period "
                        "(accel 0: v held); a ramped turn (turn_accel > 0) moves the turn rate "
                        "from omega0 towards omega and back to 0 by turn_accel*dt per period.");
  uvswarm_py::def_kwargs_init(in);
  in.def_readwrite("t_s", &Intent::t_s)
      .def_readwrite("v_mps", &Intent::v_mps)
      .def_readwrite("omega_radps", &Intent::omega_radps)
      .def_readwrite("turn_s", &Intent::turn_s)
      .def_readwrite("t_v_s", &Intent::t_v_s)
      .def_readwrite("v_target_mps", &Intent::v_target_mps)
      .def_readwrite("accel_mps2", &Intent::accel_mps2)
      .def_readwrite("omega0_radps", &Intent::omega0_radps)
      .def_readwrite("turn_accel_radps2", &Intent::turn_accel_radps2)
      .def("speed_at_period", &Intent::speed_at_period, py::arg("j"), py::arg("dt_s"))
      .def("omega_at_period", &Intent::omega_at_period, py::arg("k"), py::arg("dt_s"))
      .def("validate", &Intent::validate);
  py::class_<StateMessage> sm(m, "StateMessage", "Timestamped motion state broadcast over lambda2.");
  uvswarm_py::def_kwargs_init(sm);
  sm.def_readwrite("sender_id", &StateMessage::sender_id)
      .def_readwrite("timestamp_s", &StateMessage::timestamp_s)
      .def_readwrite("p_m", &StateMessage::p_m)
      .def_readwrite("v_mps", &StateMessage::v_mps)
      .def_readwrite("a_mps2", &StateMessage::a_mps2)
      .def_readwrite("has_intent", &StateMessage::has_intent)
      .def_readwrite("heading_rad", &StateMessage::heading_rad)
      .def_readwrite("intent", &StateMessage::intent)
      .def_readwrite("leaving", &StateMessage::leaving,
                     "last message: the sender arrived and leaves the airspace (docs 5.14)");
}
