/// @file module.cpp
/// @brief uvswarm._core: one bind_<area>.cpp per header area (OMPL-style bindings layout).
/// pybind11 maps std::invalid_argument and std::domain_error to ValueError.
#include <pybind11/pybind11.h>

namespace py = pybind11;

void bind_common(py::module_& m);
void bind_channel(py::module_& m);
void bind_fence(py::module_& m);
void bind_ukf(py::module_& m);
void bind_sweep(py::module_& m);
void bind_planner(py::module_& m);
void bind_sim(py::module_& m);
void bind_auth(py::module_& m);

PYBIND11_MODULE(_core, m) {
  m.doc() = "uvswarm C++ core: UV channel and ranging, virtual fence, UKF, planners, simulator";
#ifdef UVSWARM_VERSION
  m.attr("__version__") = UVSWARM_VERSION;
#endif
  bind_common(m);
  bind_channel(m);
  bind_fence(m);
  bind_ukf(m);
  bind_sweep(m);
  bind_planner(m);
  bind_sim(m);
  bind_auth(m);
}
