// Intent prediction is exact for a sender that flies the primitive it announced (commands held
// per control period, the plant's arc step G_B); bad intents and predictor names are rejected.
#include <stdexcept>

#include "check_test.hpp"
#include "uvswarm/candidates.hpp"
#include "uvswarm/intent.hpp"
#include "uvswarm/kinematics.hpp"
#include "uvswarm/predictor.hpp"

using namespace uvswarm;

namespace {

/// The sender: turns at omega for n_turn control periods from t = 0, then straight, at v.
std::vector<DroneState> fly(DroneState s, double v, double w, int n_turn, int n, double dt) {
  std::vector<DroneState> out{s};
  for (int k = 0; k < n; ++k) {
    s = arc_step(s, v, k < n_turn ? w : 0.0, dt);
    out.push_back(s);
  }
  return out;
}

bool throws_invalid(const Intent& it) {
  try {
    it.validate();
  } catch (const std::invalid_argument&) {
    return true;
  }
  return false;
}

/// The sender with a speed plan: period j flies it.speed_at_period(j) (the plant's command),
/// turning at omega for n_turn periods from t = 0.
std::vector<DroneState> fly_plan(DroneState s, const Intent& it, int n_turn, int n, double dt) {
  std::vector<DroneState> out{s};
  for (int k = 0; k < n; ++k) {
    s = arc_step(s, it.speed_at_period(k, dt), k < n_turn ? it.omega_radps : 0.0, dt);
    out.push_back(s);
  }
  return out;
}

/// Worst |predicted - flown| of `truth` (one state per period) over messages at every step
/// m <= 8 and latencies of 0..3 periods.
double worst_error_over_messages(const std::vector<DroneState>& truth, const Intent& it,
                                 double dt) {
  double worst = 0.0;
  for (int m = 0; m <= 8; ++m)
    for (int lag = 0; lag <= 3; ++lag) {
      const auto tr = predict_along_intent(truth[std::size_t(m)].p_m,
                                           truth[std::size_t(m)].heading_rad, m * dt, it,
                                           IntentParams{}, (m + lag) * dt, 3.0, dt);
      for (std::size_t k = 0; k < tr.size(); ++k)
        worst = std::max(worst, (tr.mean_m[k] - truth[std::size_t(m + lag) + k].p_m).norm());
    }
  return worst;
}

/// worst_error_over_messages for a sender flying the step plan of fly_plan.
double worst_plan_error(const DroneState& s0, const Intent& it, int n_turn, double dt) {
  return worst_error_over_messages(fly_plan(s0, it, n_turn, 80, dt), it, dt);
}

/// The ramped sender (UAVF's smooth set, §5.13): its turn-rate profile is the planner's own
/// turn_rate_profile (candidates.hpp) from omega0, one value per control period, with the
/// speed plan's speed per period; predicted from every message m <= 8 with latency 0..3.
double worst_ramp_error(const DroneState& s0, const Intent& it, double dt) {
  const int n = 80, nt = int(std::lround(it.turn_s / dt));
  std::vector<double> w(n);
  turn_rate_profile(it.omega0_radps, it.omega_radps, it.turn_accel_radps2 * dt, n, nt, w.data());
  std::vector<DroneState> truth{s0};
  DroneState s = s0;
  for (int k = 0; k < n; ++k) {
    s = arc_step(s, it.speed_at_period(k, dt), w[std::size_t(k)], dt);
    truth.push_back(s);
  }
  return worst_error_over_messages(truth, it, dt);
}

}  // namespace

int main() {
  const double dt = 0.1, v = 7.0, w = -1.6;
  DroneState s0;
  s0.p_m = {3.0, -4.0};
  s0.heading_rad = 2.9;
  const int n_turn = 5;
  const auto truth = fly(s0, v, w, n_turn, 80, dt);
  const Intent it{0.0, v, w, n_turn * dt};
  const IntentParams ip;
  // Message at every step m (state at t_m), predicted from t0 = t_m + lag (latency) on.
  double worst = 0.0;
  for (int m = 0; m <= 8; ++m) {
    for (int lag = 0; lag <= 3; ++lag) {
      const auto tr = predict_along_intent(truth[std::size_t(m)].p_m,
                                           truth[std::size_t(m)].heading_rad, m * dt, it, ip,
                                           (m + lag) * dt, 3.0, dt);
      EXPECT_TRUE(tr.size() == 31);
      for (std::size_t k = 0; k < tr.size(); ++k)
        worst = std::max(worst, (tr.mean_m[k] - truth[std::size_t(m + lag) + k].p_m).norm());
      // covariance grows with the age of the message
      EXPECT_TRUE(tr.cov_m2.back()(0, 0) > tr.cov_m2.front()(0, 0));
    }
  }
  EXPECT_NEAR(worst, 0.0, 1e-9);
  // A turn that ends inside a control period (split step) is still the arc then the line.
  const Intent half{0.0, v, w, 0.05};
  const auto tr = predict_along_intent(s0.p_m, s0.heading_rad, 0.0, half, ip, 0.0, 0.2, dt);
  DroneState a = arc_step(s0, v, w, 0.05);
  a = arc_step(a, v, 0.0, 0.05);
  EXPECT_NEAR((tr.mean_m[1] - a.p_m).norm(), 0.0, 1e-12);
  // turn_duration_s: UAVF's direction alpha + omega tau gives tau back
  EXPECT_NEAR(turn_duration_s(wrap_angle(2.9 + w * 0.5), 2.9, w, 3.0), 0.5, 1e-12);
  EXPECT_NEAR(turn_duration_s(1.0, 1.0, 0.0, 3.0), 0.0, 0.0);
  EXPECT_NEAR(turn_duration_s(0.5, 0.0, -1.0, 3.0), 0.0, 0.0);  // direction behind the turn
  // Speed plan: accelerating towards v_target at accel, and braking to rest, while turning.
  Intent up{0.0, 3.0, 1.2, 0.7, 0.0, 8.0, 6.0};
  EXPECT_NEAR(up.speed_at_period(0, dt), 3.0, 1e-15);
  EXPECT_NEAR(up.speed_at_period(2, dt), 4.2, 1e-12);
  EXPECT_NEAR(up.speed_at_period(50, dt), 8.0, 0.0);  // clamped at the target
  EXPECT_NEAR(worst_plan_error(s0, up, 7, dt), 0.0, 1e-9);
  const Intent brake{0.0, 9.0, -0.8, 0.3, 0.0, 0.0, 6.0};
  EXPECT_NEAR(brake.speed_at_period(20, dt), 0.0, 0.0);
  EXPECT_NEAR(worst_plan_error(s0, brake, 3, dt), 0.0, 1e-9);
  // a held-speed prediction of an accelerating sender is off: the plan is what makes it exact
  Intent held = up;
  held.accel_mps2 = 0.0;
  {
    const auto truth = fly_plan(s0, up, 7, 40, dt);
    const auto tr = predict_along_intent(s0.p_m, s0.heading_rad, 0.0, held, ip, 0.0, 3.0, dt);
    EXPECT_TRUE((tr.mean_m.back() - truth[30].p_m).norm() > 5.0);
  }
  // Ramped turns (§4.8): from omega0 towards omega at alpha, back to 0 at alpha after the turn;
  // exact for a sender flying the planner's own profile, with and without a speed plan.
  for (double alpha : {3.75, 1.0, 40.0}) {
    Intent r{0.0, 8.0, 1.44, 0.5, 0.0, 8.0, 0.0, -0.3, alpha};
    EXPECT_NEAR(worst_ramp_error(s0, r, dt), 0.0, 1e-9);
    Intent ru{0.0, 3.0, -1.1, 0.7, 0.0, 8.0, 6.0, 0.4, alpha};
    EXPECT_NEAR(worst_ramp_error(s0, ru, dt), 0.0, 1e-9);
  }
  {
    const Intent r0{0.0, 8.0, 0.0, 0.0, 0.0, 8.0, 0.0, 0.9, 3.75};  // no turn: back to straight
    EXPECT_NEAR(worst_ramp_error(s0, r0, dt), 0.0, 1e-9);
    EXPECT_NEAR(r0.omega_at_period(0, dt), 0.525, 1e-12);
    EXPECT_NEAR(r0.omega_at_period(5, dt), 0.0, 0.0);
    // the same ramp announced as a step turn (the previous format) is off
    const Intent step{0.0, 8.0, 1.44, 0.5};
    Intent ramp = step;
    ramp.omega0_radps = -0.3;
    ramp.turn_accel_radps2 = 3.75;
    std::vector<double> w(40);
    turn_rate_profile(-0.3, 1.44, 0.375, 40, 5, w.data());
    DroneState s = s0;
    for (int k = 0; k < 30; ++k) s = arc_step(s, 8.0, w[std::size_t(k)], dt);
    const auto ts = predict_along_intent(s0.p_m, s0.heading_rad, 0.0, step, ip, 0.0, 3.0, dt);
    const auto tr = predict_along_intent(s0.p_m, s0.heading_rad, 0.0, ramp, ip, 0.0, 3.0, dt);
    EXPECT_TRUE((ts.mean_m.back() - s.p_m).norm() > 1.0);
    EXPECT_NEAR((tr.mean_m.back() - s.p_m).norm(), 0.0, 1e-9);
  }
  // sender_intent announces the committed ramp: alpha = d_omega_step / dt, omega0 at t_s
  {
    CommittedPrimitive cr;
    cr.valid = true;
    cr.t_s = 2.0;
    cr.v_mps = 8.0;
    cr.omega0_radps = 0.2;
    cr.omega_radps = -0.64;
    cr.turn_s = 0.5;
    cr.d_omega_step = 0.375;
    KinematicLimits lim;
    const Intent ir = sender_intent(cr, 2.2, 8.0, -0.55, 0.0, 8.0, 6.0, HUGE_VAL, lim, dt);
    EXPECT_NEAR(ir.turn_accel_radps2, 3.75, 1e-12);
    EXPECT_NEAR(ir.omega0_radps, 0.2, 0.0);
    EXPECT_TRUE(ir.ramped());
    const Intent fr = sender_intent(cr, 2.2, 6.0, -0.55, 0.3, 8.0, 6.0, HUGE_VAL, lim, dt);
    EXPECT_TRUE(!fr.ramped());  // a fresh (non-committed) primitive: step profile
  }
  // sender_intent: the committed primitive keeps its start time; the speed plan starts now and
  // its acceleration is limited by the plant
  CommittedPrimitive cm;
  cm.valid = true;
  cm.t_s = 1.0;
  cm.v_mps = 5.0;
  cm.omega_radps = 0.5;
  cm.turn_s = 0.5;
  KinematicLimits lim;
  const Intent si = sender_intent(cm, 1.3, 5.0, 0.5, 0.0, 8.0, 100.0, HUGE_VAL, lim, dt);
  EXPECT_NEAR(si.t_s, 1.0, 0.0);
  EXPECT_NEAR(si.t_v_s, 1.3, 0.0);
  EXPECT_NEAR(si.accel_mps2, lim.a_max_mps2, 0.0);
  EXPECT_NEAR(si.v_target_mps, 8.0, 0.0);
  const Intent sh = sender_intent(cm, 1.3, 6.0, 0.2, 0.4, std::nan(""), 0.0, HUGE_VAL, lim, dt);
  EXPECT_NEAR(sh.t_s, 1.3, 0.0);  // another speed than the commitment's: a fresh primitive
  EXPECT_NEAR(sh.accel_mps2, 0.0, 0.0);
  EXPECT_NEAR(sh.v_target_mps, 6.0, 0.0);
  EXPECT_NEAR(sender_intent(cm, 1.3, 5.0, 0.5, 0.0, 9.0, 3.0, 7.0, lim, dt).v_target_mps, 7.0, 0.0);
  // bad input
  EXPECT_TRUE(throws_invalid(Intent{0.0, 1.0, 0.0, 0.0, 0.0, std::nan(""), 1.0}));
  EXPECT_TRUE(throws_invalid(Intent{0.0, 1.0, 0.0, 0.0, 0.0, -1.0, 1.0}));
  EXPECT_TRUE(throws_invalid(Intent{0.0, 1.0, 0.0, 0.0, 0.0, 2.0, -1.0}));
  EXPECT_TRUE(throws_invalid(Intent{0.0, 1.0, 0.0, 0.0, HUGE_VAL, 2.0, 1.0}));
  EXPECT_TRUE(throws_invalid(Intent{0.0, std::nan(""), 0.0, 0.0}));
  EXPECT_TRUE(throws_invalid(Intent{0.0, 1.0, 0.0, -0.1}));
  EXPECT_TRUE(throws_invalid(Intent{0.0, 1.0, HUGE_VAL, 0.1}));
  EXPECT_TRUE(throws_invalid(Intent{0.0, 1.0, 0.5, 0.1, 0.0, 1.0, 0.0, 0.0, -1.0}));
  EXPECT_TRUE(throws_invalid(Intent{0.0, 1.0, 0.5, 0.1, 0.0, 1.0, 0.0, 0.0, std::nan("")}));
  EXPECT_TRUE(throws_invalid(Intent{0.0, 1.0, 0.5, 0.1, 0.0, 1.0, 0.0, std::nan(""), 1.0}));
  bool threw = false;
  try {
    (void)parse_predictor("kalman");
  } catch (const std::invalid_argument& e) {
    threw = std::string(e.what()).find("predictor") != std::string::npos;
  }
  EXPECT_TRUE(threw);
  EXPECT_TRUE(parse_predictor("intent") == Predictor::Intent);
  EXPECT_TRUE(track_model_for(Predictor::Intent) == TrackModel::IMM);
  return uvswarm_test::report("test_intent");
}
