/// @file intent.cpp
/// @brief Prediction along an announced motion primitive (intent.hpp).
#include "uvswarm/intent.hpp"

#include <algorithm>
#include <cmath>

#include "uvswarm/check.hpp"

namespace uvswarm {

void Intent::validate() const {
  check_finite("intent.t_s", t_s);
  check_finite("intent.v_mps", v_mps);
  check_nonnegative("intent.v_mps", v_mps);
  check_finite("intent.omega_radps", omega_radps);
  check_finite("intent.turn_s", turn_s);
  check_nonnegative("intent.turn_s", turn_s);
  check_finite("intent.t_v_s", t_v_s);
  check_finite("intent.v_target_mps", v_target_mps);
  check_nonnegative("intent.v_target_mps", v_target_mps);
  check_range("intent.accel_mps2", accel_mps2, 0.0, 1e3);
  check_finite("intent.omega0_radps", omega0_radps);
  check_range("intent.turn_accel_radps2", turn_accel_radps2, 0.0, 1e6);
}

long Intent::turn_periods(double dt_s) const {
  return long(std::ceil(turn_s / dt_s - 1e-9));
}

double Intent::omega_at_period(long k, double dt_s) const {
  if (!ramped()) return k >= 0 && double(k) * dt_s < turn_s - 1e-9 * dt_s ? omega_radps : 0.0;
  if (k < 0) return omega0_radps;
  const auto move = [](double from, double to, double by) {
    return from + std::clamp(to - from, -by, by);
  };
  const double d = turn_accel_radps2 * dt_s;
  const long nt = turn_periods(dt_s);
  if (k < nt) return move(omega0_radps, omega_radps, double(k + 1) * d);
  const double w_end = nt > 0 ? move(omega0_radps, omega_radps, double(nt) * d) : omega0_radps;
  return move(w_end, 0.0, double(k - nt + 1) * d);
}

double Intent::speed_at_period(long j, double dt_s) const {
  if (j <= 0 || accel_mps2 == 0.0) return v_mps;
  const double dv = accel_mps2 * dt_s * double(j);
  return v_target_mps >= v_mps ? std::min(v_target_mps, v_mps + dv)
                               : std::max(v_target_mps, v_mps - dv);
}

void IntentParams::validate() const {
  check_nonnegative("intent_max_age_s", max_age_s);
  check_positive("intent_pos_sigma_m", pos_sigma_m);
  check_nonnegative("intent_q_dev_m2ps3", q_dev_m2ps3);
}

double turn_duration_s(double direction_rad, double heading_rad, double omega_radps,
                       double max_s) {
  if (omega_radps == 0.0 || !std::isfinite(omega_radps)) return 0.0;
  const double t = wrap_angle(direction_rad - heading_rad) / omega_radps;
  if (!(t > 0.0)) return 0.0;
  return std::min(t, max_s);
}

Intent sender_intent(const CommittedPrimitive& c, double t_now_s, double v_mps,
                     double omega_radps, double fresh_turn_s, double plan_v_target_mps,
                     double plan_accel_mps2, double v_cap_mps, const KinematicLimits& lim,
                     double dt_s) {
  const bool committed = c.valid && std::abs(v_mps - c.v_mps) <= 1e-9 * std::max(1.0, v_mps);
  Intent it = committed ? Intent{c.t_s, v_mps, c.omega_radps, c.turn_s}
                        : Intent{t_now_s, v_mps, omega_radps, fresh_turn_s};
  if (committed && c.d_omega_step > 0.0 && dt_s > 0.0) {  // the ramp it flies (§5.13)
    it.omega0_radps = c.omega0_radps;
    it.turn_accel_radps2 = std::min(c.d_omega_step / dt_s, 1e6);
  }
  it.t_v_s = t_now_s;
  it.v_target_mps = v_mps;
  if (std::isfinite(plan_v_target_mps) && plan_accel_mps2 > 0.0) {
    it.v_target_mps = std::max(0.0, std::min(plan_v_target_mps, v_cap_mps));
    const double a_lim = it.v_target_mps >= v_mps ? lim.a_max_mps2 : -lim.a_min_mps2;
    it.accel_mps2 = std::clamp(std::min(plan_accel_mps2, a_lim), 0.0, 1e3);
  }
  return it;
}

namespace {
/// Advances s over [ta, ta + h] (within one control period of dt) along the primitive (turn
/// while t < t_turn_end, or the ramp's turn rate of the period containing ta) at the speed
/// plan's speed of the period containing ta.
DroneState advance(DroneState s, double ta, double h, const Intent& it, double t_turn_end,
                   double dt) {
  if (h <= 0.0) return s;
  const double v = it.speed_at_period(long(std::floor((ta - it.t_v_s) / dt + 1e-6)), dt);
  if (it.ramped())
    return arc_step(s, v, it.omega_at_period(long(std::floor((ta - it.t_s) / dt + 1e-6)), dt), h);
  const double turn = std::clamp(t_turn_end - ta, 0.0, h);
  // a split within 1e-9 of a step end is rounding of the step grid, not a real split
  if (turn >= h - 1e-9 * std::max(1.0, h)) return arc_step(s, v, it.omega_radps, h);
  if (turn <= 1e-9 * std::max(1.0, h)) return arc_step(s, v, 0.0, h);
  s = arc_step(s, v, it.omega_radps, turn);
  return arc_step(s, v, 0.0, h - turn);
}
}  // namespace

PredictedTrajectory predict_along_intent(const Vec2& p_m, double heading_rad, double t_msg_s,
                                         const Intent& intent, const IntentParams& ip,
                                         double t0_s, double horizon_s, double dt_s) {
  intent.validate();
  check_finite("heading_rad", heading_rad);
  UVSWARM_CHECK(p_m.allFinite(), "p_m must be finite");
  check_finite("t_msg_s", t_msg_s);
  check_positive("dt_s", dt_s);
  check_nonnegative("horizon_s", horizon_s);
  UVSWARM_CHECK(t0_s >= t_msg_s - 1e-9, "t0_s = " << t0_s << " is before the message time "
                                                  << t_msg_s);
  const double n_d = std::floor(horizon_s / dt_s + 1e-9) + 1.0;
  UVSWARM_CHECK(n_d <= 1e7, "horizon_s / dt_s gives " << n_d << " samples (allowed: <= 1e7)");
  const std::size_t n = std::size_t(n_d);
  const double t_turn_end = intent.t_s + intent.turn_s;
  DroneState s;
  s.p_m = p_m;
  s.heading_rad = heading_rad;
  // from the message time to t0 in whole steps of dt, then the remainder
  double t = t_msg_s;
  const double lag = std::max(0.0, t0_s - t_msg_s);
  const long whole = long(std::floor(lag / dt_s + 1e-9));
  for (long k = 0; k < whole; ++k, t += dt_s) s = advance(s, t, dt_s, intent, t_turn_end, dt_s);
  s = advance(s, t, t0_s - t, intent, t_turn_end, dt_s);
  t = t0_s;
  PredictedTrajectory tr;
  tr.t0_s = t0_s;
  tr.dt_s = dt_s;
  tr.mean_m.reserve(n);
  tr.cov_m2.reserve(n);
  const double var0 = ip.pos_sigma_m * ip.pos_sigma_m;
  for (std::size_t k = 0; k < n; ++k) {
    if (k > 0) {
      s = advance(s, t, dt_s, intent, t_turn_end, dt_s);
      t += dt_s;
    }
    const double age = t - t_msg_s;
    tr.mean_m.push_back(s.p_m);
    tr.cov_m2.push_back((var0 + ip.q_dev_m2ps3 * age * age * age / 3.0) * Mat2::Identity());
  }
  return tr;
}

}  // namespace uvswarm
