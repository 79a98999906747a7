/// @file clearance_cost.cpp
/// @brief Soft clearance term of UAVF's selection score (docs/algorithm.md §5.22).
#include "clearance_cost.hpp"

#include <algorithm>

#include "uvswarm/liveness.hpp"

namespace uvswarm::uavf_detail {

double clearance_shortfall(const UavfParams& P, const PlanInput& in, const Scene& sc,
                           const SampledPath& path, int n_samples, double clearance_m) {
  if (!(clearance_m > 0.0)) return 0.0;
  const double ra = in.radius_m + P.hist.safety_margin_m;
  const BoundingCircle bc = bounding_circle(path, ra + clearance_m);
  const int n = std::min(n_samples, int(path.p_m.size()));
  if (n < 2) return 0.0;
  double worst = 0.0;
  for (std::size_t j = 0; j < sc.nb_paths.size(); ++j) {
    if (!sc.nb_soft[j] || !may_overlap(bc, sc.nb_bound[j])) continue;
    const int m = std::min(n, int(sc.nb_paths[j].p_m.size()));
    int side = 0;
    const double d = closest_approach_side(path.p_m.data(), sc.nb_paths[j].p_m.data(), m, side);
    const double r = ra + sc.nb_radius[j] + sc.nb_extra[j][std::size_t(m / 2)];
    worst = std::max(worst, 1.0 - (d - r) / clearance_m);
  }
  return std::clamp(worst, 0.0, 1.0);
}

}  // namespace uvswarm::uavf_detail
