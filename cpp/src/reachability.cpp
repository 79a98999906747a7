/// @file reachability.cpp
/// @brief Conservative lower bound on the closest approach (reachability.hpp).
#include "uvswarm/reachability.hpp"

#include <algorithm>
#include <cmath>

#include "uvswarm/check.hpp"

namespace uvswarm {

namespace {
/// Upper bound on the largest eigenvalue of the symmetric part of c (Gershgorin discs).
double gershgorin_max(const Mat2& c) {
  const double b = std::abs(0.5 * (c(0, 1) + c(1, 0)));
  return std::max(c(0, 0), c(1, 1)) + b;
}
}  // namespace

double closest_approach_lower_bound(const PredictedTrajectory& self,
                                    const PredictedTrajectory& other, double sigma_scale) {
  UVSWARM_CHECK(!self.mean_m.empty() && !other.mean_m.empty(),
                "closest_approach_lower_bound: empty trajectory");
  check_nonnegative("sigma_scale", sigma_scale);
  const std::size_t n = std::min(self.size(), other.size());
  const Vec2 s0 = self.mean_m[0], o0 = other.mean_m[0];
  double self_reach2 = 0.0, other_reach2 = 0.0, lambda_max = 0.0;
  for (std::size_t k = 1; k < n; ++k) {
    self_reach2 = std::max(self_reach2, (self.mean_m[k] - s0).squaredNorm());
    other_reach2 = std::max(other_reach2, (other.mean_m[k] - o0).squaredNorm());
  }
  if (sigma_scale > 0.0) {
    for (std::size_t k = 0; k < n && k < other.cov_m2.size(); ++k)
      lambda_max = std::max(lambda_max, gershgorin_max(other.cov_m2[k]));
  }
  const double d0 = (o0 - s0).norm();
  const double reach = std::sqrt(self_reach2) + std::sqrt(other_reach2) +
                       sigma_scale * std::sqrt(std::max(0.0, lambda_max));
  // Round-off margin: every term above carries a relative error of a few ulps.
  const double margin = 1e-9 * (d0 + reach) + 1e-12;
  const double bound = d0 - reach - margin;
  if (std::isnan(bound)) return 0.0;  // non-finite input: no claim
  return std::max(0.0, bound);
}

}  // namespace uvswarm
