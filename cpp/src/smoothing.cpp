/// @file smoothing.cpp
/// @brief UAVF smoothness cost between decisions and hold-turn-rate candidates (§5.10).
#include "uvswarm/smoothing.hpp"

#include <algorithm>
#include <cmath>

#include "uvswarm/check.hpp"

namespace uvswarm {

void SmoothParams::validate() const {
  check_range("w_domega", w_domega, 0.0, 1e3);
  check_range("w_daccel", w_daccel, 0.0, 1e3);
  check_range("jerk_free_mps3", jerk_free_mps3, 0.0, 1e4);
  check_range("heading_gain_ps", heading_gain_ps, 0.0, 100.0);
  UVSWARM_CHECK(keep_step_primitives == 0 || keep_step_primitives == 1,
                "keep_step_primitives = " << keep_step_primitives << " (allowed: 0 or 1)");
  UVSWARM_CHECK(hold_turn_rate == 0 || hold_turn_rate == 1,
                "hold_turn_rate = " << hold_turn_rate << " (allowed: 0 or 1)");
}

SmoothRef smooth_ref(const SmoothMemory& m, const DroneState& self, double t_s, double dt_s) {
  SmoothRef r;
  r.omega0_radps = self.omega_radps;
  r.v0_mps = self.v_mps;
  r.dt_s = dt_s;
  const double gap = t_s - m.t_s;
  r.a_prev_mps2 = m.valid && gap > 0.0 && gap <= 1.5 * dt_s ? m.a_mps2 : 0.0;
  return r;
}

double smoothness_cost(const SmoothParams& p, const KinematicLimits& lim, const SmoothRef& r,
                       double v_cmd_mps, double omega_cmd_radps) {
  double cost = 0.0;
  if (r.off) return cost;
  if (p.w_domega > 0.0 && lim.omega_max_radps > 0.0) {
    const double x = std::min(1.0, std::abs(omega_cmd_radps - r.omega0_radps) /
                                       (2.0 * lim.omega_max_radps));
    cost += p.w_domega * x * x;
  }
  const double span = lim.a_max_mps2 - lim.a_min_mps2;
  if (p.w_daccel > 0.0 && span > 0.0) {
    const double a_cmd = (v_cmd_mps - r.v0_mps) / r.dt_s;
    const double excess = std::abs(a_cmd - r.a_prev_mps2) - p.jerk_free_mps3 * r.dt_s;
    const double x = std::min(1.0, std::max(0.0, excess) / span);
    cost += p.w_daccel * x * x;
  }
  return cost;
}

void update_smooth_memory(SmoothMemory& m, double t_s, double v0_mps, double v_cmd_mps,
                          double dt_s) {
  m.valid = true;
  m.t_s = t_s;
  m.a_mps2 = (v_cmd_mps - v0_mps) / dt_s;
}

void add_hold_candidates(const SmoothParams& p, const DroneState& s, const KinematicLimits& lim,
                         const CandidateParams& cp, std::vector<Candidate>& cands) {
  if (!p.hold_turn_rate || cands.empty()) return;
  const double w0 = std::clamp(s.omega_radps, -lim.omega_max_radps, lim.omega_max_radps);
  const int K = cp.n_steps(), nt = cp.n_turn_steps();
  std::vector<double> prof(static_cast<std::size_t>(K));
  std::vector<Candidate> out;
  out.reserve(cands.size() + cands.size() / 2 + 1);
  for (std::size_t i = 0; i < cands.size();) {
    std::size_t j = i;
    bool present = false;
    for (; j < cands.size() && cands[j].v_mps == cands[i].v_mps; ++j) {
      present = present || std::abs(cands[j].omega_radps - w0) <= 1e-9;
      out.push_back(cands[j]);
    }
    if (!present) {
      Candidate c = cands[i];
      c.omega_radps = w0;
      c.n_turn_steps = -1;
      turn_rate_profile(c.omega0_radps, w0, cp.d_omega_step(), K, nt, prof.data());
      set_profile_command(c, prof, s.heading_rad, cp.rollout_dt_s);
      out.push_back(c);
    }
    i = j;
  }
  cands.swap(out);
}

void to_heading_law(const SmoothParams& p, const DroneState& s, const KinematicLimits& lim,
                    const CandidateParams& cp, const std::vector<double>& extra_dirs_rad,
                    std::vector<Candidate>& cands) {
  if (!(p.heading_gain_ps > 0.0) || cands.empty()) return;
  std::vector<double> prof;
  auto make = [&](Candidate c, double offset) {
    c.heading_offset_rad = wrap_angle(offset);
    c.heading_gain_ps = p.heading_gain_ps;
    c.omega_radps = lim.omega_max_radps;
    c.n_turn_steps = -1;
    candidate_profile(c, cp, prof);
    c.omega_cmd_radps = prof[0];
    c.direction_rad = wrap_angle(s.heading_rad + c.heading_offset_rad);
    return c;
  };
  const double tau = double(cp.n_turn_steps()) * cp.rollout_dt_s;
  std::vector<Candidate> out;
  out.reserve(cands.size() + extra_dirs_rad.size() * 8);
  for (std::size_t i = 0; i < cands.size();) {
    std::size_t j = i;
    for (; j < cands.size() && cands[j].v_mps == cands[i].v_mps; ++j) {
      if (p.keep_step_primitives) out.push_back(cands[j]);
      out.push_back(make(cands[j], cands[j].omega_radps * tau));
    }
    for (double d : extra_dirs_rad) out.push_back(make(cands[i], d - s.heading_rad));
    i = j;
  }
  cands.swap(out);
}

}  // namespace uvswarm
