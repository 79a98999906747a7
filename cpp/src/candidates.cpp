/// @file candidates.cpp
/// @brief UAVF candidate set (v, omega) and G_B roll-outs.
#include "uvswarm/candidates.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "uvswarm/check.hpp"
#include "uvswarm/speed_plan.hpp"

namespace uvswarm {

void CandidateParams::validate() const {
  UVSWARM_CHECK(n_speeds >= 1 && n_speeds <= 51, "n_speeds = " << n_speeds << " (allowed: [1, 51])");
  UVSWARM_CHECK(n_turn_rates >= 1 && n_turn_rates <= 101,
                "n_turn_rates = " << n_turn_rates << " (allowed: [1, 101])");
  check_range("horizon_s", horizon_s, 0.0, 30.0, true, false);
  check_range("rollout_dt_s", rollout_dt_s, 0.01, 1.0);
  check_range("direction_time_s", direction_time_s, 0.0, 10.0);
  check_range("omega_accel_max_radps2", omega_accel_max_radps2, 0.1, 1e4);
}

int CandidateParams::n_steps() const {
  return std::max(1, int(std::lround(horizon_s / rollout_dt_s)));
}

int CandidateParams::n_turn_steps() const {
  return std::min(n_steps(), int(std::lround(direction_time_s / rollout_dt_s)));
}

void reachable_speeds(const KinematicLimits& lim, double v0_mps, double dt_s, double& v_lo_mps,
                      double& v_hi_mps) {
  const double v0 = std::clamp(v0_mps, lim.v_min_mps, lim.v_max_mps);
  v_lo_mps = std::max(lim.v_min_mps, v0 + lim.a_min_mps2 * dt_s);
  v_hi_mps = std::min(lim.v_max_mps, v0 + lim.a_max_mps2 * dt_s);
  if (v_lo_mps > v_hi_mps) v_lo_mps = v_hi_mps = v0;
}

void set_profile_command(Candidate& c, const std::vector<double>& w, double heading_rad,
                         double dt_s) {
  double turned = 0.0;
  for (double wk : w) turned += wk * dt_s;
  c.omega_cmd_radps = w[0];
  c.direction_rad = wrap_angle(heading_rad + turned);
}

void generate_candidates(const DroneState& s, const KinematicLimits& lim, double dt_s,
                         const CandidateParams& p, std::vector<Candidate>& out) {
  double v_lo = 0.0, v_hi = 0.0;
  reachable_speeds(lim, s.v_mps, dt_s, v_lo, v_hi);
  const int nv = (v_hi - v_lo > 1e-9) ? p.n_speeds : 1;
  const int nw = p.n_turn_rates;
  const int K = p.n_steps(), nt = p.n_turn_steps();
  const double w0 = std::clamp(s.omega_radps, -lim.omega_max_radps, lim.omega_max_radps);
  std::vector<double> prof(static_cast<std::size_t>(K));
  out.clear();
  out.reserve(std::size_t(nv * nw));
  for (int i = 0; i < nv; ++i) {
    const double v = nv == 1 ? v_hi : v_lo + (v_hi - v_lo) * double(i) / double(nv - 1);
    for (int j = 0; j < nw; ++j) {
      // x in [-1, 1] evenly; omega = omega_max·sign(x)·x² (finer near straight flight)
      const double x = nw == 1 ? 0.0 : -1.0 + 2.0 * double(j) / double(nw - 1);
      const double w = lim.omega_max_radps * x * std::abs(x);
      Candidate c;
      c.v_mps = v;
      c.omega_radps = std::abs(w) < 1e-12 ? 0.0 : w;
      c.omega0_radps = w0;
      turn_rate_profile(w0, c.omega_radps, p.d_omega_step(), K, nt, prof.data());
      set_profile_command(c, prof, s.heading_rad, p.rollout_dt_s);
      out.push_back(c);
    }
  }
}

namespace {
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }
}  // namespace

void turn_rate_profile(double omega0_radps, double omega_target_radps, double d_omega_radps,
                       int n_steps, int n_turn_steps, double* w_out) {
  double w = omega0_radps;
  // Two runs with a fixed target (the turn, then straight): once a step leaves w unchanged
  // bit for bit, w is a fixed point of the step and the rest of the run is w (issue 10: the
  // same values without iterating; the profile is recomputed for every candidate).
  for (int k = 0; k < n_steps;) {
    const double target = k < n_turn_steps ? omega_target_radps : 0.0;
    const int end = k < n_turn_steps ? std::min(n_turn_steps, n_steps) : n_steps;
    for (; k < end; ++k) {
      const double next = w + std::clamp(target - w, -d_omega_radps, d_omega_radps);
      w_out[k] = next;
      const bool fixed = same_bits(next, w);
      w = next;
      if (fixed) {
        std::fill(w_out + k + 1, w_out + end, w);
        k = end;
        break;
      }
    }
  }
}

void heading_law_profile(double omega0_radps, double offset_rad, double gain_ps,
                         double omega_lim_radps, double d_omega_radps, double dt_s, int n_steps,
                         double* w_out) {
  double w = omega0_radps, e = offset_rad;
  const double lim = std::abs(omega_lim_radps);
  for (int k = 0; k < n_steps; ++k) {
    const double want = std::clamp(gain_ps * e, -lim, lim);
    w += std::clamp(want - w, -d_omega_radps, d_omega_radps);
    w_out[k] = w;
    e -= w * dt_s;
  }
}

void candidate_profile(const Candidate& c, const CandidateParams& p, std::vector<double>& w_out) {
  w_out.resize(std::size_t(p.n_steps()));
  const double d_omega = c.d_omega_step >= 0.0 ? c.d_omega_step : p.d_omega_step();
  if (std::isfinite(c.heading_offset_rad)) {
    heading_law_profile(c.omega0_radps, c.heading_offset_rad, c.heading_gain_ps, c.omega_radps,
                        d_omega, p.rollout_dt_s, p.n_steps(), w_out.data());
    return;
  }
  const int nt = c.n_turn_steps < 0 ? p.n_turn_steps() : std::min(c.n_turn_steps, p.n_steps());
  turn_rate_profile(c.omega0_radps, c.omega_radps, d_omega, p.n_steps(), nt, w_out.data());
}

void rollout_profile(const DroneState& s, double v_mps, const double* w, double dt_s, int n_steps,
                     Vec2* p_out, Vec2* u_out) {
  Vec2 p = s.p_m;
  double th = s.heading_rad;
  if (p_out) p_out[0] = p;
  // the straight tail repeats the same angle bit for bit: its unit vector is reused (issue 10)
  double arg_prev = 0.0;
  Vec2 u(0.0, 0.0);
  for (int k = 0; k < n_steps; ++k) {
    const double arg = th + 0.5 * w[k] * dt_s;
    if (k == 0 || !same_bits(arg, arg_prev)) u = Vec2(std::cos(arg), std::sin(arg));
    arg_prev = arg;
    p += (v_mps * dt_s) * u;
    th += w[k] * dt_s;
    if (p_out) p_out[k + 1] = p;
    if (u_out) u_out[k] = u;
  }
}

void rollout_candidate(const DroneState& s, const Candidate& c, const CandidateParams& p,
                       Vec2* p_out) {
  thread_local std::vector<double> w;  // scratch: no allocation per roll-out (issue 10)
  candidate_profile(c, p, w);
  if (!std::isnan(c.v_plan_mps)) {  // a speed plan (speed_plan.hpp, §5.21)
    thread_local std::vector<double> v;
    v.resize(w.size());
    speed_plan_profile(c, p.rollout_dt_s, p.n_steps(), v.data());
    rollout_speeds(s, v.data(), w.data(), p.rollout_dt_s, p.n_steps(), p_out);
    return;
  }
  rollout_profile(s, c.v_mps, w.data(), p.rollout_dt_s, p.n_steps(), p_out, nullptr);
}

void rollout_arc(const DroneState& s, double v_mps, double omega_radps, double dt_s, int n_steps,
                 int n_turn_steps, Vec2* p_out, Vec2* u_out) {
  const double dth = omega_radps * dt_s;
  const double a0 = n_turn_steps > 0 ? s.heading_rad + dth / 2.0 : s.heading_rad;
  Vec2 u(std::cos(a0), std::sin(a0));
  const double cr = std::cos(dth), sr = std::sin(dth);
  Vec2 p = s.p_m;
  if (p_out) p_out[0] = p;
  for (int k = 0; k < n_steps; ++k) {
    p += (v_mps * dt_s) * u;
    if (p_out) p_out[k + 1] = p;
    if (u_out) u_out[k] = u;
    if (k + 1 < n_turn_steps) {
      u = Vec2(cr * u.x() - sr * u.y(), sr * u.x() + cr * u.y());
      if ((k & 15) == 15) u.normalize();  // keep the recurrence on the unit circle
    } else if (k + 1 == n_turn_steps) {  // straight on at the heading reached: alpha + omega·T
      const double a_end = s.heading_rad + omega_radps * dt_s * double(n_turn_steps);
      u = Vec2(std::cos(a_end), std::sin(a_end));
    }
  }
}

}  // namespace uvswarm
