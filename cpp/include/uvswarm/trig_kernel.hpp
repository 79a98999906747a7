#pragma once
/// @file trig_kernel.hpp
/// @brief Sine and cosine of many small angles at once (issue 10: the IMM CT horizon takes
/// 450 per track and step, a quarter of a step's CPU went to the scalar libm calls).
///
/// For |x| <= pi/4 the minimax kernels of fdlibm (k_sin.c, k_cos.c of FreeBSD / musl; error
/// below 1 ulp on that interval, no argument reduction needed) in plain arithmetic, so a loop
/// over arrays vectorises; any other argument (larger, NaN, inf) is handed to std::sin /
/// std::cos. The results are within 1 ulp of libm's (cpp/tests/test_trig_kernel.cpp measures the
/// error against long-double sinl / cosl), not always bit for bit equal.
#include <cmath>
#include <cstddef>

namespace uvswarm {

/// fdlibm __kernel_sin(x, 0, 0): sin x for |x| <= pi/4.
inline double kernel_sin(double x) {
  constexpr double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03,
                   S3 = -1.98412698298579493134e-04, S4 = 2.75573137070700676789e-06,
                   S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
  const double z = x * x, w = z * z;
  const double r = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
  const double v = z * x;
  return x + v * (S1 + z * r);
}

/// fdlibm __kernel_cos(x, 0): cos x for |x| <= pi/4.
inline double kernel_cos(double x) {
  constexpr double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03,
                   C3 = 2.48015872894767294178e-05, C4 = -2.75573143513906633035e-07,
                   C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
  const double z = x * x, w = z * z;
  const double r = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
  const double hz = 0.5 * z, u = 1.0 - hz;
  return u + (((1.0 - u) - hz) + z * r);
}

/// s[i] = sin x[i], c[i] = cos x[i], i < n.
inline void sincos_many(const double* x, double* s, double* c, std::size_t n) {
  constexpr double kPiOver4 = 0.785398163397448309616;
  for (std::size_t i = 0; i < n; ++i) {
    s[i] = kernel_sin(x[i]);
    c[i] = kernel_cos(x[i]);
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!(std::abs(x[i]) <= kPiOver4)) {
      s[i] = std::sin(x[i]);
      c[i] = std::cos(x[i]);
    }
  }
}

}  // namespace uvswarm
