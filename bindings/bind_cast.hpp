#pragma once
/// @file bind_cast.hpp
/// @brief Conversions of Python arguments inside bindings with a clear TypeError naming the
/// argument (a bare pybind11 cast failure is an unclear RuntimeError "Unable to cast ...").
#include <pybind11/pybind11.h>

#include <limits>
#include <string>
#include <type_traits>

namespace uvswarm_py {
namespace py = pybind11;

/// What a C++ parameter type accepts, for messages ("drones[1].id = 2147483648: wrong type
/// (allowed: an integer in [-2147483648, 2147483647])").
template <class T>
std::string type_label() {
  if constexpr (std::is_same_v<T, bool>) return "true or false";
  else if constexpr (std::is_integral_v<T>)
    return "an integer in [" + std::to_string(std::numeric_limits<T>::min()) + ", " +
           std::to_string(std::numeric_limits<T>::max()) + "]";
  else if constexpr (std::is_floating_point_v<T>) return "a number";
  else if constexpr (std::is_same_v<T, std::string>) return "a string";
  else return "a sequence of numbers";
}

/// obj converted to T, or TypeError naming `field`, the value and the allowed type (a bare
/// pybind11 cast failure is an unclear RuntimeError: "Unable to cast Python instance...").
template <class T>
T cast_arg(const py::handle& obj, const char* field) {
  try {
    return obj.cast<T>();
  } catch (const py::cast_error&) {
    throw py::type_error(std::string(field) + " = " + std::string(py::repr(obj)) +
                         " (allowed: " + type_label<T>() + ")");
  }
}

}  // namespace uvswarm_py
