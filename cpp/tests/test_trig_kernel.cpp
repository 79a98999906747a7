/// @file test_trig_kernel.cpp
/// @brief sincos_many (trig_kernel.hpp): within 1 ulp of the long-double sinl / cosl on
/// [-pi/4, pi/4] (random, tiny, zero and end-point arguments), libm's values for every other
/// argument (large, NaN, inf), and the share of results bitwise equal to libm's (printed).
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "check_test.hpp"
#include "uvswarm/trig_kernel.hpp"

using namespace uvswarm;

namespace {

/// |got - exact| in units of the last place of the double nearest to exact.
double ulp_error(double got, long double exact) {
  const double e = double(exact);
  const double ulp = std::nextafter(std::abs(e), HUGE_VAL) - std::abs(e);
  return double(std::abs((long double)got - exact) / (long double)ulp);
}

bool same_bits(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

}  // namespace

int main() {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-0.785398163397448309616, 0.785398163397448309616);
  std::vector<double> x;
  for (int i = 0; i < 400000; ++i) x.push_back(u(rng));
  for (int i = 0; i < 2000; ++i) x.push_back(std::ldexp(u(rng), -(i % 60)));  // tiny angles
  for (double v : {0.0, -0.0, 1e-300, -1e-300, 0.785398163397448309616, -0.785398163397448309616})
    x.push_back(v);
  std::vector<double> s(x.size()), c(x.size());
  sincos_many(x.data(), s.data(), c.data(), x.size());
  double worst_s = 0.0, worst_c = 0.0;
  std::size_t equal = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    worst_s = std::max(worst_s, ulp_error(s[i], sinl((long double)x[i])));
    worst_c = std::max(worst_c, ulp_error(c[i], cosl((long double)x[i])));
    equal += (s[i] == std::sin(x[i])) && (c[i] == std::cos(x[i]));
  }
  std::printf("sincos_many on [-pi/4, pi/4]: worst %.3f ulp (sin), %.3f ulp (cos); %.4f%% of "
              "%zu pairs bitwise libm's\n", worst_s, worst_c, 100.0 * double(equal) / double(x.size()),
              x.size());
  EXPECT_TRUE(worst_s < 1.0);
  EXPECT_TRUE(worst_c < 1.0);
  EXPECT_TRUE(s[x.size() - 6] == 0.0 && c[x.size() - 6] == 1.0);  // sin 0, cos 0 exact
  EXPECT_TRUE(double(equal) >= 0.9 * double(x.size()));
  // outside [-pi/4, pi/4], NaN and inf: libm's values exactly, mixed with small arguments
  const double big[] = {0.8, -2.0, 3.5, 1e6, -1e300, NAN, HUGE_VAL, -HUGE_VAL, 0.1, -0.3};
  double bs[10], bc[10];
  sincos_many(big, bs, bc, 10);
  for (int i = 0; i < 8; ++i) {
    EXPECT_TRUE(same_bits(bs[i], std::sin(big[i])));
    EXPECT_TRUE(same_bits(bc[i], std::cos(big[i])));
  }
  EXPECT_TRUE(bs[8] == kernel_sin(0.1) && bc[9] == kernel_cos(-0.3));
  return uvswarm_test::report("test_trig_kernel");
}
