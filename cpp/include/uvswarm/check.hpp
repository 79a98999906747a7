#pragma once
/// @file check.hpp
/// @brief Argument checks that throw instead of aborting (Sophus-style CHECK).
///
/// UVSWARM_CHECK(cond, msg) throws std::invalid_argument (bad argument: pybind11 maps it to
/// ValueError); UVSWARM_CHECK_DOMAIN(cond, msg) throws std::domain_error (an input outside the
/// model's domain, e.g. a received power beyond the invertible range; also ValueError in Python).
/// `msg` is a stream expression: UVSWARM_CHECK(r > 0, "radius_m = " << r << " must be > 0").
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#define UVSWARM_CHECK(cond, msg)                                    \
  do {                                                              \
    if (!(cond)) {                                                  \
      std::ostringstream uvswarm_check_os_;                         \
      uvswarm_check_os_ << msg;                                     \
      throw std::invalid_argument(uvswarm_check_os_.str());         \
    }                                                               \
  } while (false)

#define UVSWARM_CHECK_DOMAIN(cond, msg)                             \
  do {                                                              \
    if (!(cond)) {                                                  \
      std::ostringstream uvswarm_check_os_;                         \
      uvswarm_check_os_ << msg;                                     \
      throw std::domain_error(uvswarm_check_os_.str());             \
    }                                                               \
  } while (false)

namespace uvswarm {

/// Throws std::invalid_argument unless lo <= value <= hi and value is finite.
/// The message names the field and the allowed range, e.g. "Pt_W = -1 (allowed: (0, inf))".
inline void check_range(const char* field, double value, double lo, double hi,
                        bool lo_open = false, bool hi_open = false) {
  const bool ok = std::isfinite(value) && (lo_open ? value > lo : value >= lo) &&
                  (hi_open ? value < hi : value <= hi);
  if (!ok) {
    std::ostringstream os;
    os << field << " = " << value << " (allowed: " << (lo_open ? '(' : '[') << lo << ", " << hi
       << (hi_open ? ')' : ']') << ")";
    throw std::invalid_argument(os.str());
  }
}

/// value must be finite and > 0.
inline void check_positive(const char* field, double value) {
  check_range(field, value, 0.0, HUGE_VAL, true, true);
}

/// value must be finite and >= 0.
inline void check_nonnegative(const char* field, double value) {
  check_range(field, value, 0.0, HUGE_VAL, false, true);
}

/// value must be finite (any sign).
inline void check_finite(const char* field, double value) {
  if (!std::isfinite(value)) {
    std::ostringstream os;
    os << field << " = " << value << " (allowed: a finite number)";
    throw std::invalid_argument(os.str());
  }
}

/// Every entry of a vector or matrix (anything with allFinite(), e.g. an Eigen object) must be
/// finite: "x contains a non-finite value (allowed: finite numbers)".
template <class Matrix>
void check_all_finite(const char* field, const Matrix& m) {
  if (!m.allFinite()) {
    std::ostringstream os;
    os << field << " contains a non-finite value (allowed: finite numbers)";
    throw std::invalid_argument(os.str());
  }
}

}  // namespace uvswarm
