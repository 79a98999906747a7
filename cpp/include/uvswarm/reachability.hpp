#pragma once
/// @file reachability.hpp
/// @brief A conservative reachability bound for the threat check (issue 10): a lower bound on
/// the closest approach closest_approach(self, other, sigma_scale).d_min_m of fence.hpp that
/// costs one pass of squared norms over the samples, no square root per sample.
///
/// Bound. With rel_k = other_k - self_k and D = max_k |other_k - other_0| + max_k |self_k - self_0|,
/// every interpolated relative position on a segment, (1-s) rel_k + s rel_{k+1}, is within D of
/// rel_0 (triangle inequality and convexity of the norm), so its distance is >= |rel_0| - D. The
/// shrink sigma_scale * sigma_k (1-sigma radius = sqrt of the largest eigenvalue of cov_k) is at
/// most sigma_scale * sqrt(G), G = max_k (max(c00, c11) + |c01|) (Gershgorin: any symmetric
/// 2x2), and so are the interpolated shrinks. Hence
///   d_min >= max(0, |rel_0| - D - sigma_scale sqrt(G) - round-off margin).
/// Used by the simulator to skip the closest-approach sweep of a neighbour whose threat state is
/// Safe and stays Safe (bound > R2): the result is then identical to the full check.
#include "uvswarm/prediction.hpp"

namespace uvswarm {

/// Lower bound on closest_approach(self, other, sigma_scale).d_min_m (same preconditions:
/// non-empty trajectories sampled at the same times; only min(size) samples are used).
double closest_approach_lower_bound(const PredictedTrajectory& self,
                                    const PredictedTrajectory& other, double sigma_scale);

}  // namespace uvswarm
