#pragma once
/// @file bind_util.hpp
/// @brief Small helpers shared by the bind_<area>.cpp files.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "bind_cast.hpp"
#include "uvswarm/types.hpp"

namespace uvswarm_py {
namespace py = pybind11;

/// Adds `T(**kwargs)`: starts from the defaults, sets each keyword as an attribute; an unknown
/// keyword raises ValueError naming it (never silently ignored).
template <class T, class... Extra>
void def_kwargs_init(py::class_<T, Extra...>& cls) {
  cls.def(py::init([](const py::kwargs& kw) {
            T value{};
            py::object obj = py::cast(&value, py::return_value_policy::reference);
            for (auto item : kw) {
              const std::string key = py::str(item.first);
              if (key.rfind("_", 0) == 0 || !py::hasattr(obj, key.c_str()))
                throw std::invalid_argument(
                    "unknown field '" + key + "' for " +
                    std::string(py::str(py::type::handle_of(obj).attr("__name__"))));
              py::setattr(obj, key.c_str(), item.second);
            }
            return value;
          }),
          "Construct from keyword arguments (unknown keywords raise ValueError).");
}

/// A C-contiguous float64 view of any array-like (forcecast).
using DArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// (n, 2) array -> vector<Vec2>; throws ValueError naming `field` for a wrong shape or NaN.
inline std::vector<uvswarm::Vec2> to_points(const DArray& a, const char* field) {
  if (a.ndim() != 2 || a.shape(1) != 2)
    throw std::invalid_argument(std::string(field) + " must have shape (n, 2)");
  std::vector<uvswarm::Vec2> out(static_cast<std::size_t>(a.shape(0)));
  auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) {
    out[std::size_t(i)] = uvswarm::Vec2(r(i, 0), r(i, 1));
    if (!out[std::size_t(i)].allFinite())
      throw std::invalid_argument(std::string(field) + " contains a non-finite value");
  }
  return out;
}

/// vector<Vec2> -> (n, 2) array.
inline py::array_t<double> from_points(const std::vector<uvswarm::Vec2>& v) {
  py::array_t<double> out({static_cast<py::ssize_t>(v.size()), py::ssize_t(2)});
  auto w = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < v.size(); ++i) {
    w(py::ssize_t(i), 0) = v[i].x();
    w(py::ssize_t(i), 1) = v[i].y();
  }
  return out;
}

}  // namespace uvswarm_py
