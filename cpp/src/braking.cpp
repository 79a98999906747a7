/// @file braking.cpp
/// @brief Braking manoeuvres, neighbours' braking tubes and their contact test (braking.hpp).
#include "uvswarm/braking.hpp"

#include <algorithm>
#include <cmath>

#include "uvswarm/check.hpp"
#include "uvswarm/sweep.hpp"

namespace uvswarm {

void BrakingParams::validate() const {
  UVSWARM_CHECK(enabled == 0 || enabled == 1, "braking_check = " << enabled << " (allowed: 0 or 1)");
  check_range("coop_msg_age_s", coop_msg_age_s, 0.0, 10.0);
  check_range("braking_margin_m", margin_m, 0.0, 10.0);
  check_range("noncoop_range_m", noncoop_range_m, 0.0, 1e4);
  check_range("noncoop_grace_s", noncoop_grace_s, 0.0, 10.0);
  check_range("noncoop_horizon_s", noncoop_horizon_s, 0.0, 60.0);
  UVSWARM_CHECK(tube_reach_cap == 0 || tube_reach_cap == 1,
                "tube_reach_cap = " << tube_reach_cap << " (allowed: 0 or 1)");
  UVSWARM_CHECK(noncoop_estimate_sigma == 0 || noncoop_estimate_sigma == 1,
                "noncoop_estimate_sigma = " << noncoop_estimate_sigma << " (allowed: 0 or 1)");
  check_range("noncoop_defer_s", noncoop_defer_s, 0.0, 60.0);
}

int braking_steps(double v_mps, const KinematicLimits& lim, double dt_s) {
  const double dv = v_mps - lim.v_min_mps;
  if (dv <= 0.0) return 0;
  return int(std::ceil(dv / (std::abs(lim.a_min_mps2) * dt_s) - 1e-9));
}

void own_braking_path(const DroneState& s, double v_mps, double omega_radps,
                      double omega_brake_radps, double dt_s, const KinematicLimits& lim,
                      int n_samples, Vec2* out) {
  if (n_samples <= 0) return;
  out[0] = s.p_m;
  if (n_samples == 1) return;
  DroneState x = arc_step(s, v_mps, omega_radps, dt_s);
  out[1] = x.p_m;
  double v = v_mps;
  for (int k = 2; k < n_samples; ++k) {
    v = braked_speed(v, 1, lim, dt_s);
    if (v > 0.0) x = arc_step(x, v, omega_brake_radps, dt_s);
    out[k] = x.p_m;
  }
}

void neighbour_braking_tube(const Vec2& p_m, const Vec2& v_mps, const KinematicLimits& lim,
                            double dt_s, int n_samples, Vec2* c_out, double* e_out,
                            double v_heading_min_mps) {
  if (n_samples <= 0) return;
  const double speed = v_mps.norm();
  const double v0 = std::clamp(speed, lim.v_min_mps, lim.v_max_mps);
  double v_lo = std::max(lim.v_min_mps, v0 + lim.a_min_mps2 * dt_s);
  double v_hi = std::min(lim.v_max_mps, v0 + lim.a_max_mps2 * dt_s);
  if (v_lo > v_hi) v_lo = v_hi = v0;
  // The estimate may exceed the limits (noise): cover the estimated speed too.
  v_hi = std::max(v_hi, speed);
  const bool heading_known = speed >= v_heading_min_mps;
  const Vec2 u = heading_known ? Vec2(v_mps / speed) : Vec2(1.0, 0.0);
  const double lateral = 2.0 * std::sin(0.5 * std::min(kPi, lim.omega_max_radps * dt_s));
  c_out[0] = p_m;
  e_out[0] = 0.0;
  double D_lo = 0.0, D_hi = 0.0, vl = v_lo, vh = v_hi;
  for (int k = 1; k < n_samples; ++k) {
    D_lo += vl * dt_s;
    D_hi += vh * dt_s;
    vl = braked_speed(vl, 1, lim, dt_s);
    vh = braked_speed(vh, 1, lim, dt_s);
    if (heading_known) {
      c_out[k] = p_m + 0.5 * (D_lo + D_hi) * u;
      e_out[k] = 0.5 * (D_hi - D_lo) + D_hi * lateral;
    } else {
      c_out[k] = p_m;
      e_out[k] = D_hi;
    }
  }
}

double braking_contact_time(const Vec2* a, const Vec2* b, const double* R, int n_samples,
                            double dt_s) {
  if (n_samples <= 0) return HUGE_VAL;
  const double d0 = (a[0] - b[0]).norm();
  const double shift = d0 <= R[0] ? (R[0] - d0) + 1e-9 : 0.0;
  if (n_samples == 1) return HUGE_VAL;
  for (int k = 0; k + 1 < n_samples; ++k) {
    const double R0s = R[k] - shift, R1s = R[k + 1] - shift;
    if (R0s < 0.0 && R1s < 0.0) continue;  // |d| >= 0 > R: no contact on this segment
    const double R0 = std::max(0.0, R0s), R1 = std::max(0.0, R1s);
    const Vec2 d = a[k] - b[k];
    const Vec2 dd = (a[k + 1] - a[k]) - (b[k + 1] - b[k]);
    const double tau = first_contact_fraction(d, dd, R0, R1 - R0);
    if (tau >= 0.0) return (double(k) + tau) * dt_s;
  }
  return HUGE_VAL;
}

}  // namespace uvswarm
