/// @file uavf_speed_plan.cpp
/// @brief Internal to the UAVF planner: the look-ahead of a speed plan past the horizon
/// (speed_plan.hpp, docs/algorithm.md §5.21).
#include <algorithm>
#include <cmath>

#include "uavf_scene.hpp"
#include "uvswarm/braking.hpp"
#include "uvswarm/speed_plan.hpp"

namespace uvswarm::uavf_detail {
namespace {

/// Distances D[j] covered after j plant periods by a drone that flies the first period at v1
/// and then brakes at a_min (the braking manoeuvre of §5.7), j < n.
void brake_distances(double v1_mps, const KinematicLimits& lim, double dt_s, int n, double* D) {
  double v = std::max(v1_mps, lim.v_min_mps);
  D[0] = 0.0;
  for (int j = 1; j < n; ++j) {
    D[j] = D[j - 1] + v * dt_s;
    v = std::max(lim.v_min_mps, v + lim.a_min_mps2 * dt_s);
  }
}

constexpr int kMaxPlanBrake = 60;  ///< braking samples checked per plan state (6 s at 0.1 s)

/// §5.21: true when, at roll-out sample k, the own braking manoeuvre from the plan's state
/// (position p, chord direction u, speed v) touches partner j's braking tube built from its
/// predicted state at k (position q, velocity w) — the braking check of §5.7 applied to the
/// predicted states along the plan.
bool plan_brake_conflict(const UavfParams& P, const PlanInput& in, const Scene& sc, std::size_t j,
                         std::size_t k, const Vec2& p, const Vec2& u, double v, const Vec2& q,
                         const Vec2& w) {
  const KinematicLimits& lim = in.limits;
  const double dt = in.dt_s, vn = w.norm();
  const Vec2 un = vn > 1e-6 ? Vec2(w / vn) : Vec2(0.0, 0.0);
  double Do[kMaxPlanBrake], Dl[kMaxPlanBrake], Dh[kMaxPlanBrake];
  const int n = std::min(kMaxPlanBrake,
                         2 + std::max(braking_steps(v, lim, dt),
                                      braking_steps(vn + lim.a_max_mps2 * dt, lim, dt)));
  brake_distances(v, lim, dt, n, Do);
  brake_distances(std::min(lim.v_max_mps, vn + lim.a_max_mps2 * dt), lim, dt, n, Dh);
  brake_distances(std::max(lim.v_min_mps, vn + lim.a_min_mps2 * dt), lim, dt, n, Dl);
  const double R0 = in.radius_m + sc.nb_radius[j] + P.brake.margin_m + sc.nb_extra[j][k];
  const double spread = 2.0 * std::sin(0.5 * lim.omega_max_radps * dt);
  for (int i = 0; i < n; ++i) {
    const Vec2 c = q + un * (0.5 * (Dl[i] + Dh[i]));
    const double r = R0 + 0.5 * (Dh[i] - Dl[i]) + spread * Dh[i] + (vn > 1e-6 ? 0.0 : Dh[i]);
    if ((p + u * Do[i] - c).squaredNorm() <= r * r) return true;
  }
  return false;
}

}  // namespace

double speed_plan_contact(const UavfParams& P, const PlanInput& in, const Scene& sc,
                          const SampledPath& path, double t_all_s) {
  const double T = P.cand.horizon_s, L = std::max(P.speed_plan.lookahead_s, T);
  const double dt = path.dt_s;
  const std::size_t K = path.p_m.size() - 1;
  if (K < 1 || !(dt > 0.0)) return t_all_s;
  double t = t_all_s;
  // along the plan: the braking check from the plan's states against the partners' tubes from
  // their predicted states, every second sample (the first is the decision's own check)
  for (std::size_t k = 2; k < K && k * dt < t; k += 2) {
    const Vec2 d = path.p_m[k + 1] - path.p_m[k];
    const double v = d.norm() / dt;
    const Vec2 u = v > 1e-9 ? Vec2(d / (v * dt)) : Vec2(0.0, 0.0);
    bool hit = false;
    for (std::size_t j = 0; j < sc.nb_paths.size() && !hit; ++j) {
      const std::vector<Vec2>& q = sc.nb_paths[j].p_m;
      if (!sc.nb_coop[j] || q.size() < k + 2) continue;
      hit = plan_brake_conflict(P, in, sc, j, k, path.p_m[k], u, v, q[k], (q[k + 1] - q[k]) / dt);
    }
    if (hit) t = std::min(t, double(k) * dt);
  }
  if (std::isinf(t) && L > T) {
    // past the horizon: own end state and every soft cooperative partner continued straight at
    // their last chord's velocity, radii as at the horizon's end plus the deviation growth
    const Vec2 p = path.p_m[K], u = (path.p_m[K] - path.p_m[K - 1]) / dt;
    const double ra = in.radius_m + P.hist.safety_margin_m;
    const int n_ext = int(std::ceil((L - T) / dt - 1e-9));
    for (std::size_t j = 0; j < sc.nb_paths.size(); ++j) {
      if (!sc.nb_coop[j] || !sc.nb_soft[j]) continue;  // UV-only ones: their own 8 s check
      const std::vector<Vec2>& q = sc.nb_paths[j].p_m;
      if (q.size() < K + 1) continue;
      const Vec2 d0 = q[K] - p, w = (q[K] - q[K - 1]) / dt - u;
      const double r0 = ra + sc.nb_radius[j] + sc.nb_extra[j][K];
      for (int m = 1; m <= n_ext; ++m) {
        const double tau = double(m) * dt;
        const double r = r0 + P.deviation_growth_mps * tau;
        if ((d0 + w * tau).squaredNorm() <= r * r) {
          t = std::min(t, T + tau);
          break;
        }
      }
    }
  }
  // the speed plan lives on the longer look-ahead: its contact times are scaled into the
  // horizon, so a plan that only moves a conflict past T is not free
  return std::isinf(t) ? t : t * T / L;
}

}  // namespace uvswarm::uavf_detail
