/// @file speed_plan.cpp
/// @brief UAVF's speed-plan candidates: keep the heading, change the speed over seconds,
/// jerk-limited (speed_plan.hpp, docs/algorithm.md §5.21).
#include "uvswarm/speed_plan.hpp"

#include <algorithm>
#include <cmath>

#include "uvswarm/check.hpp"
#include "uvswarm/jerk_profile.hpp"

namespace uvswarm {

void SpeedPlanParams::validate() const {
  UVSWARM_CHECK(enabled == 0 || enabled == 1,
                "speed_plan = " << enabled << " (allowed: 0 or 1)");
  check_range("speed_plan_accel_mps2", accel_mps2, 0.1, 100.0);
  UVSWARM_CHECK(n_levels >= 2 && n_levels <= 51,
                "speed_plan_levels = " << n_levels << " (allowed: [2, 51])");
  check_range("speed_plan_lookahead_s", lookahead_s, 0.0, 60.0);
  check_range("speed_plan_max_msg_age_s", max_msg_age_s, 0.0, 10.0);
  UVSWARM_CHECK(waive_prune == 0 || waive_prune == 1,
                "speed_plan_waive_prune = " << waive_prune << " (allowed: 0 or 1)");
}

namespace {

/// The plant's limits with the speed plan's acceleration bounds.
KinematicLimits plan_limits(double v_min_mps, double v_max_mps, double a_lo_mps2,
                            double a_hi_mps2) {
  KinematicLimits L;
  L.v_min_mps = v_min_mps;
  L.v_max_mps = v_max_mps;
  L.a_min_mps2 = a_lo_mps2;
  L.a_max_mps2 = a_hi_mps2;
  return L;
}

}  // namespace

void speed_plan_profile(const Candidate& c, double dt_s, int n_steps, double* v_out) {
  const double v_min_mps = c.plan_v_lo_mps, v_max_mps = c.plan_v_hi_mps;
  if (n_steps <= 0) return;
  v_out[0] = c.v_mps;
  if (std::isnan(c.v_plan_mps)) {
    std::fill(v_out, v_out + n_steps, c.v_mps);
    return;
  }
  const KinematicLimits L = plan_limits(v_min_mps, v_max_mps, c.plan_a_lo_mps2, c.plan_a_hi_mps2);
  double a = c.plan_a0_mps2;
  for (int k = 1; k < n_steps; ++k) {
    const double v = v_out[k - 1];
    a = jerk_tracking_accel(L, v, a, c.v_plan_mps, c.plan_jerk_mps3, dt_s);
    v_out[k] = std::clamp(v + a * dt_s, v_min_mps, v_max_mps);
  }
}

void rollout_speeds(const DroneState& s, const double* v_mps, const double* w_radps, double dt_s,
                    int n_steps, Vec2* p_out) {
  Vec2 p = s.p_m;
  double th = s.heading_rad;
  p_out[0] = p;
  for (int k = 0; k < n_steps; ++k) {
    const double arg = th + 0.5 * w_radps[k] * dt_s;
    p += (v_mps[k] * dt_s) * Vec2(std::cos(arg), std::sin(arg));
    th += w_radps[k] * dt_s;
    p_out[k + 1] = p;
  }
}

double speed_plan_mean_deviation(const Candidate& c, double v_pref_mps, double dt_s, int n_steps) {
  if (n_steps <= 0) return 0.0;
  thread_local std::vector<double> v;
  v.resize(std::size_t(n_steps));
  speed_plan_profile(c, dt_s, n_steps, v.data());
  double dev = 0.0;
  for (double x : v) dev += std::abs(x - v_pref_mps);
  return dev / double(n_steps);
}

bool speed_plan_wanted(const SpeedPlanParams& p, const PlanInput& in) {
  if (p.enabled == 0 || !in.neighbours) return false;
  bool coop = false;
  for (const NeighbourTrack& nb : *in.neighbours) {
    if (nb.threat == ThreatState::Safe) continue;
    if (!std::isfinite(nb.msg_age_s)) return false;  // a UV-only track: overtake, do not follow
    if (nb.msg_age_s > p.max_msg_age_s) return false;  // a stale link: its plan is not known
    coop = true;
  }
  return coop;
}

bool speed_plan_may_slow(const PlanInput& in) {
  if (!in.neighbours) return false;
  const double sin_min = std::sin(15.0 * kPi / 180.0);
  const Vec2 u(std::cos(in.self.heading_rad), std::sin(in.self.heading_rad));
  bool behind = false;
  for (const NeighbourTrack& nb : *in.neighbours) {
    if (nb.threat == ThreatState::Safe) continue;
    const double vn = nb.v_mps.norm();
    if (!(vn > 0.3)) return false;  // a neighbour at rest: nothing to let pass
    const Vec2 un = nb.v_mps / vn;
    const double cr = u.x() * un.y() - u.y() * un.x();
    if (std::abs(cr) < sin_min) return false;  // head-on, overtaking: slowing resolves nothing
    // crossing point of the two heading lines: p + u·s = q + un·sn
    const Vec2 d = nb.p_m - in.self.p_m;
    const double s = (d.x() * un.y() - d.y() * un.x()) / cr;
    const double sn = (d.x() * u.y() - d.y() * u.x()) / cr;
    if (s < 0.0 || sn < 0.0) continue;  // the lines cross behind one of us: no crossing ahead
    if (s / std::max(in.self.v_mps, 0.5) < sn / vn) return false;  // I reach it first: go on
    behind = true;
  }
  return behind;
}

std::size_t add_speed_plans(const SpeedPlanParams& p, const DroneState& s,
                            const KinematicLimits& lim, double dt_s, const CandidateParams& cp,
                            double a_prev_mps2, double jerk_mps3, double turn_accel_radps2,
                            double lateral_jerk_mps3, double v_pref_mps, bool may_slow,
                            std::vector<Candidate>& cands) {
  if (!(jerk_mps3 > 0.0)) return 0;
  const double v = std::clamp(s.v_mps, lim.v_min_mps, lim.v_max_mps);
  std::vector<double> targets;
  for (int i = 0; i < p.n_levels; ++i) {
    const double vs = lim.v_min_mps +
                      (lim.v_max_mps - lim.v_min_mps) * double(i) / double(p.n_levels - 1);
    if (may_slow || vs >= v) targets.push_back(vs);  // ahead: hold or speed up only
  }
  targets.push_back(std::clamp(v_pref_mps, lim.v_min_mps, lim.v_max_mps));
  targets.push_back(v);
  std::sort(targets.begin(), targets.end());
  targets.erase(std::unique(targets.begin(), targets.end(),
                            [](double x, double y) { return std::abs(x - y) <= 1e-6; }),
                targets.end());
  // acceleration bounds: speeding up as the plant allows (the smooth set's tracking level),
  // slowing down at most accel_mps2; the current acceleration stays reachable (it is ramped
  // back within the bounds at the jerk limit)
  const double a_prev = std::clamp(a_prev_mps2, lim.a_min_mps2, lim.a_max_mps2);
  const double a_lo = std::max(lim.a_min_mps2, std::min(-p.accel_mps2, a_prev));
  const double a_hi = std::max(lim.a_max_mps2, a_prev);
  const KinematicLimits L = plan_limits(lim.v_min_mps, lim.v_max_mps, a_lo, a_hi);
  const double w0 = std::clamp(s.omega_radps, -lim.omega_max_radps, lim.omega_max_radps);
  const int K = cp.n_steps(), nt = cp.n_turn_steps();
  std::vector<double> prof(static_cast<std::size_t>(K));
  const std::size_t first = cands.size();
  for (double vs : targets) {
    const double a0 = jerk_tracking_accel(L, v, a_prev, vs, jerk_mps3, dt_s);
    const double v1 = std::clamp(v + a0 * dt_s, lim.v_min_mps, lim.v_max_mps);
    const double j_lat = lateral_jerk_mps3 > 0.0 ? lateral_jerk_mps3 : jerk_mps3;
    const double d_omega = std::min(turn_accel_radps2, j_lat / std::max(v1, 1e-6)) * cp.rollout_dt_s;
    for (int t = 0; t < (std::abs(w0) > 1e-12 ? 2 : 1); ++t) {  // straight, and w0 held
      const double wt = t == 0 ? 0.0 : w0;
      Candidate c;
      c.v_mps = v1;
      c.omega_radps = wt;
      c.omega0_radps = w0;
      c.d_omega_step = d_omega;
      c.v_ref_mps = v_pref_mps;
      c.v_plan_mps = vs;
      c.plan_a0_mps2 = a0;
      c.plan_jerk_mps3 = jerk_mps3;
      c.plan_a_lo_mps2 = a_lo;
      c.plan_a_hi_mps2 = a_hi;
      c.plan_v_lo_mps = lim.v_min_mps;
      c.plan_v_hi_mps = lim.v_max_mps;
      turn_rate_profile(w0, wt, d_omega, K, nt, prof.data());
      set_profile_command(c, prof, s.heading_rad, cp.rollout_dt_s);
      cands.push_back(c);
    }
  }
  return cands.size() - first;
}

bool speed_plan_prune_waivable(const SpeedPlanParams& p, const JerkProfileParams& prof,
                               const PlanInput& in, const Candidate& c) {
  if (p.waive_prune == 0 || std::isnan(c.v_plan_mps)) return false;
  return !in.obstacles || in.obstacles->empty() ||
         in.obstacles->signed_distance(in.self.p_m) >= prof.calm_obstacle_range_m;
}

void copy_speed_plan(const Candidate& from, Candidate& to) {
  to.v_plan_mps = from.v_plan_mps;
  to.plan_a0_mps2 = from.plan_a0_mps2;
  to.plan_jerk_mps3 = from.plan_jerk_mps3;
  to.plan_a_lo_mps2 = from.plan_a_lo_mps2;
  to.plan_a_hi_mps2 = from.plan_a_hi_mps2;
  to.plan_v_lo_mps = from.plan_v_lo_mps;
  to.plan_v_hi_mps = from.plan_v_hi_mps;
}

void announce_plan_profile(const Candidate& c, PlanDiagnostics& d) {
  if (std::isnan(c.v_plan_mps)) return;
  d.plan_v_target_mps = c.v_plan_mps;
  d.plan_accel_mps2 = c.v_plan_mps >= c.v_mps ? std::max(0.0, c.plan_a_hi_mps2)
                                              : std::abs(c.plan_a_lo_mps2);
}

}  // namespace uvswarm
