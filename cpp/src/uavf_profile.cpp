/// @file uavf_profile.cpp
/// @brief UAVF's smooth candidate set: jerk-limited speed levels and ramped turn rates
/// (jerk_profile.hpp, docs/algorithm.md §5.13).
#include <algorithm>
#include <cmath>

#include "uvswarm/check.hpp"
#include "uvswarm/jerk_profile.hpp"

namespace uvswarm {

void JerkProfileParams::validate() const {
  check_range("jerk_max_mps3", jerk_max_mps3, 0.0, 1e4);
  check_range("turn_accel_max_radps2", turn_accel_max_radps2, 0.1, 1e4);
  check_range("lateral_jerk_max_mps3", lateral_jerk_max_mps3, 0.0, 1e4);
  check_range("smooth_omega_max_radps", omega_max_radps, 0.0, 100.0);
  check_range("w_sharp", w_sharp, 0.0, 1e3);
  UVSWARM_CHECK(n_speeds >= 1 && n_speeds <= 51,
                "smooth_n_speeds = " << n_speeds << " (allowed: [1, 51])");
  check_range("w_rough", w_rough, 0.0, 1e3);
  check_range("calm_omega_max_radps", calm_omega_max_radps, 0.0, 100.0);
  check_range("calm_obstacle_range_m", calm_obstacle_range_m, 0.0, 1e4);
  check_range("calm_range_m", calm_range_m, 0.0, 1e4);
  check_range("calm_turn_time_s", calm_turn_time_s, 0.1, 1e3);
  check_range("w_turn2", w_turn2, 0.0, 1e3);
}

double turn2_cost(const JerkProfileParams& p, const double* w_radps, int K,
                  double omega_max_radps) {
  if (!(p.w_turn2 > 0.0) || K <= 0 || !(omega_max_radps > 0.0)) return 0.0;
  double sq = 0.0;
  for (int k = 0; k < K; ++k) sq += w_radps[k] * w_radps[k];
  return p.w_turn2 * sq / (double(K) * omega_max_radps * omega_max_radps);
}

JerkProfileParams decision_profile(const JerkProfileParams& p, const PlanInput& in) {
  JerkProfileParams q = p;
  if (!(p.calm_omega_max_radps > 0.0)) return q;
  if (in.neighbours)
    for (const NeighbourTrack& nb : *in.neighbours)
      if (nb.threat != ThreatState::Safe || (nb.p_m - in.self.p_m).norm() < p.calm_range_m)
        return q;
  if (in.obstacles && !in.obstacles->empty() &&
      in.obstacles->signed_distance(in.self.p_m) < p.calm_obstacle_range_m)
    return q;
  const Vec2 to_goal = in.goal_m - in.self.p_m;
  const double err =
      std::abs(wrap_angle(std::atan2(to_goal.y(), to_goal.x()) - in.self.heading_rad));
  const double cap = std::max(p.calm_omega_max_radps, err / p.calm_turn_time_s);
  q.omega_max_radps = p.omega_max_radps > 0.0 ? std::min(p.omega_max_radps, cap) : cap;
  return q;
}

void jerk_accel_window(const KinematicLimits& lim, double v_mps, double a_prev_mps2,
                       double jerk_max_mps3, double dt_s, double& a_lo_mps2, double& a_hi_mps2) {
  // admissible accelerations of the period: acceleration limits and the speed band
  const double v = std::clamp(v_mps, lim.v_min_mps, lim.v_max_mps);
  const double adm_lo = std::max(lim.a_min_mps2, (lim.v_min_mps - v) / dt_s);
  const double adm_hi = std::min(lim.a_max_mps2, (lim.v_max_mps - v) / dt_s);
  const double dj = jerk_max_mps3 * dt_s;
  a_lo_mps2 = std::max(adm_lo, a_prev_mps2 - dj);
  a_hi_mps2 = std::min(adm_hi, a_prev_mps2 + dj);
  if (a_lo_mps2 > a_hi_mps2) {  // the jerk window lies outside: its nearest admissible point
    const double a = a_prev_mps2 - dj > adm_hi ? adm_hi : adm_lo;
    a_lo_mps2 = a_hi_mps2 = std::clamp(a, std::min(adm_lo, adm_hi), std::max(adm_lo, adm_hi));
  }
}

double jerk_tracking_accel(const KinematicLimits& lim, double v_mps, double a_prev_mps2,
                           double v_target_mps, double jerk_max_mps3, double dt_s) {
  double a_lo = 0.0, a_hi = 0.0;
  jerk_accel_window(lim, v_mps, a_prev_mps2, jerk_max_mps3, dt_s, a_lo, a_hi);
  const double e = v_target_mps - v_mps;
  const double j = jerk_max_mps3;
  // The discrete ramp-down from |a| gains S(a) = dt·sum_k max(0, |a| - k·j·dt), which exceeds
  // a²/(2j) + |a|·dt/2 by at most j·dt²/8: that allowance keeps S(a) <= |e| (no overshoot).
  const double e_eff = std::abs(e) - 0.125 * j * dt_s * dt_s;
  double mag = e_eff > 0.0 ? j * (-0.5 * dt_s + std::sqrt(0.25 * dt_s * dt_s + 2.0 * e_eff / j))
                           : 0.0;
  mag = std::max(mag, std::min(std::abs(e) / dt_s, j * dt_s));  // the last step lands on it
  mag = std::min(mag, std::abs(e) / dt_s);
  return std::clamp(e >= 0.0 ? mag : -mag, a_lo, a_hi);
}

namespace {

/// Appends, for speed v, one candidate per target turn rate in targets, ramped from w0.
void append_level(double v, double v_ref, const std::vector<double>& targets, double w0,
                  double d_omega, const DroneState& s, const CandidateParams& cp,
                  std::vector<double>& prof, std::vector<Candidate>& out) {
  const int K = cp.n_steps(), nt = cp.n_turn_steps();
  for (double wt : targets) {
    Candidate c;
    c.v_mps = v;
    c.omega_radps = wt;
    c.omega0_radps = w0;
    c.d_omega_step = d_omega;
    c.v_ref_mps = v_ref;
    turn_rate_profile(w0, wt, d_omega, K, nt, prof.data());
    set_profile_command(c, prof, s.heading_rad, cp.rollout_dt_s);
    out.push_back(c);
  }
}

}  // namespace

std::size_t add_smooth_set(const JerkProfileParams& p, const DroneState& s,
                           const KinematicLimits& lim, double dt_s, const CandidateParams& cp,
                           double a_prev_mps2, double v_pref_mps, std::vector<Candidate>& cands) {
  const std::size_t n_seed = cands.size();
  if (!p.enabled()) return n_seed;
  const double v = std::clamp(s.v_mps, lim.v_min_mps, lim.v_max_mps);
  double a_lo = 0.0, a_hi = 0.0;
  jerk_accel_window(lim, v, a_prev_mps2, p.jerk_max_mps3, dt_s, a_lo, a_hi);
  const double a_tr = jerk_tracking_accel(lim, v, a_prev_mps2, v_pref_mps, p.jerk_max_mps3, dt_s);
  std::vector<double> speeds;
  const int nv = a_hi - a_lo > 1e-9 ? p.n_speeds : 1;
  for (int i = 0; i < nv; ++i)
    speeds.push_back(v + dt_s * (nv == 1 ? a_hi : a_lo + (a_hi - a_lo) * double(i) / double(nv - 1)));
  const double v_tr = v + dt_s * a_tr;
  speeds.push_back(v_tr);
  for (double& x : speeds) x = std::clamp(x, lim.v_min_mps, lim.v_max_mps);
  std::sort(speeds.begin(), speeds.end());
  speeds.erase(std::unique(speeds.begin(), speeds.end(),
                           [](double x, double y) { return std::abs(x - y) <= 1e-9; }),
               speeds.end());
  // target turn rates: the seed's levels (generate_candidates) and the current turn rate
  const double w0 = std::clamp(s.omega_radps, -lim.omega_max_radps, lim.omega_max_radps);
  const double w_cap = p.omega_max_radps > 0.0 ? std::min(p.omega_max_radps, lim.omega_max_radps)
                                                : lim.omega_max_radps;
  std::vector<double> targets;
  const int nw = cp.n_turn_rates;
  bool has_w0 = false;
  for (int j = 0; j < nw; ++j) {
    const double x = nw == 1 ? 0.0 : -1.0 + 2.0 * double(j) / double(nw - 1);
    const double w = lim.omega_max_radps * x * std::abs(x);
    targets.push_back(std::abs(w) < 1e-12 ? 0.0 : w);
    has_w0 = has_w0 || std::abs(targets.back() - w0) <= 1e-9;
  }
  if (!has_w0) targets.push_back(w0);
  if (w_cap < lim.omega_max_radps) {  // the gentlest full turns
    targets.push_back(-w_cap);
    targets.push_back(w_cap);
  }
  // the seed's set pays w_rough, and w_sharp too when it turns sharper than the cap (§5.16)
  for (Candidate& c : cands)
    c.penalty = p.w_rough + (w_cap < lim.omega_max_radps &&
                                     std::abs(c.omega_radps) > std::max(w_cap, std::abs(w0)) + 1e-9
                                 ? p.w_sharp
                                 : 0.0);
  const std::size_t n_levels = targets.size();
  std::vector<double> prof(static_cast<std::size_t>(cp.n_steps()));
  cands.reserve(n_seed + speeds.size() * (n_levels + 4));
  for (double vs : speeds) {
    // lateral jerk v·dω/dt within the same limit: alpha_v = min(alpha_s, j_max / v)
    const double j_lat = p.lateral_jerk_max_mps3 > 0.0 ? p.lateral_jerk_max_mps3 : p.jerk_max_mps3;
    const double alpha = std::min(p.turn_accel_max_radps2, j_lat / std::max(vs, 1e-6));
    const double d_omega = alpha * cp.rollout_dt_s;
    targets.resize(n_levels);
    for (double f : {-1.0, -0.5, 0.5, 1.0})  // fine steps around the current turn rate
      targets.push_back(std::clamp(w0 + f * d_omega, -lim.omega_max_radps, lim.omega_max_radps));
    const std::size_t first = cands.size();
    append_level(vs, v_tr, targets, w0, d_omega, s, cp, prof, cands);
    for (std::size_t i = first; i < cands.size(); ++i)  // sharper than the cap (and than now)
      if (std::abs(cands[i].omega_radps) > std::max(w_cap, std::abs(w0)) + 1e-9)
        cands[i].penalty = p.w_sharp;
  }
  return n_seed;
}

}  // namespace uvswarm
