/// @file module.cpp
/// @brief uvswarm._core: one bind_<area>.cpp per header area (OMPL-style bindings layout).
/// pybind11 maps std::invalid_argument and std::domain_error to ValueError.
#include <pybind11/pybind11.h>

#include <string>

namespace py = pybind11;

void bind_common(py::module_& m);
void bind_channel(py::module_& m);
void bind_fence(py::module_& m);
void bind_ukf(py::module_& m);
void bind_sweep(py::module_& m);
void bind_planner(py::module_& m);
void bind_orca(py::module_& m);
void bind_sim(py::module_& m);
void bind_predict(py::module_& m);
void bind_auth(py::module_& m);
void bind_scale(py::module_& m);

PYBIND11_MODULE(_core, m) {
  m.doc() = "uvswarm C++ core: UV channel and ranging, virtual fence, UKF, planners, simulator";
#ifdef UVSWARM_VERSION
  m.attr("__version__") = UVSWARM_VERSION;
#endif
  // Any pybind11 cast failure left in a binding (a wrong-typed argument converted inside a
  // lambda) becomes a TypeError with pybind11's text, instead of its default RuntimeError.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const py::cast_error& e) {
      PyErr_SetString(PyExc_TypeError, (std::string("argument of the wrong type: ") + e.what() +
                                        " (see the function's signature in help())")
                                           .c_str());
    }
  });
  bind_common(m);
  bind_channel(m);
  bind_fence(m);
  bind_ukf(m);
  bind_sweep(m);
  bind_planner(m);
  bind_orca(m);
  bind_sim(m);
  bind_predict(m);
  bind_auth(m);
  bind_scale(m);
}
