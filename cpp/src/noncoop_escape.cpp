/// @file noncoop_escape.cpp
/// @brief Deferred hard check of a close UV-only track while an escape stays open
/// (docs/algorithm.md §5.22).
#include "noncoop_escape.hpp"

#include <cmath>

#include "uvswarm/kinematics.hpp"

namespace uvswarm::uavf_detail {
namespace {

/// Escape turns: ±omega_max for these times (at 4 rad/s: 46° and 92°), then straight.
constexpr double kEscapeTurn_s[] = {0.2, 0.4};

}  // namespace

bool noncoop_escape_exists(const UavfParams& P, const PlanInput& in, const Scene& sc,
                           const Candidate& c) {
  const int K = P.cand.n_steps();
  const double dtr = P.cand.rollout_dt_s;
  // per-thread scratch: every sample 0..K is written below (no heap allocation per call)
  thread_local SampledPath path;
  path.t0_s = 0.0;
  path.dt_s = dtr;
  path.p_m.resize(std::size_t(K + 1));
  // the candidate's first step (the command that is flown), then the escape
  const DroneState s1 = arc_step(in.self, c.v_mps, c.omega_cmd_radps, dtr);
  for (double turn_s : kEscapeTurn_s) {
    for (double sign : {-1.0, 1.0}) {
      const double w = sign * in.limits.omega_max_radps;
      path.p_m[0] = in.self.p_m;
      path.p_m[1] = s1.p_m;
      DroneState s = s1;
      for (int k = 2; k <= K; ++k) {
        const bool turning = double(k - 1) * dtr < turn_s + 1e-9;
        s = arc_step(s, c.v_mps, turning ? w : 0.0, dtr);
        path.p_m[std::size_t(k)] = s.p_m;
      }
      double t_all = HUGE_VAL, t_nc = HUGE_VAL;
      horizon_contact(P, in, sc, path, t_all, t_nc);
      if (std::isinf(t_nc)) return true;
    }
  }
  return false;
}

bool noncoop_deferrable(const UavfParams& P, const PlanInput& in, const Scene& sc,
                        const Candidate& c, double t_nc_s) {
  const double t_defer = P.brake.noncoop_defer_s;
  if (!(t_defer > 0.0) || !P.brake.enabled || !(t_nc_s >= t_defer)) return false;
  return noncoop_escape_exists(P, in, sc, c);
}

}  // namespace uvswarm::uavf_detail
