/// @file uavf_params.cpp
/// @brief UAVF's named parameters (ranges, documentation) and their validation
/// (docs/algorithm.md section 5).
#include "uvswarm/check.hpp"
#include "uvswarm/uavf.hpp"

namespace uvswarm {
namespace {

using Spec = ParamSpec<UavfParams>;

#define UAVF_PARAM(NAME, FIELD, LO, HI, INT, DOC)                                   \
  Spec {                                                                            \
    NAME, LO, HI, INT, DOC, [](const UavfParams& p) { return double(p.FIELD); },    \
        [](UavfParams& p, double v) { p.FIELD = decltype(p.FIELD)(v); }             \
  }

const std::vector<Spec>& uavf_specs() {
  static const std::vector<Spec> s = {
      UAVF_PARAM("n_sectors", hist.n_sectors, 8, 720, true, "polar histogram sectors n"),
      UAVF_PARAM("C", hist.C, 1e-9, 1e6, false, "certainty constant C in m = C·zeta²"),
      UAVF_PARAM("a_influence", hist.a_influence, 1, 100, false, "seed's influence constant a"),
      UAVF_PARAM("rho_n_m", hist.rho_n_m, 1e-3, 1e4, false, "influence threshold rho_n [m]"),
      UAVF_PARAM("safety_margin_m", hist.safety_margin_m, 0, 100, false, "s in r_{r+s} [m]"),
      UAVF_PARAM("tau_low", hist.tau_low, 0, 1e6, false, "binary histogram low threshold"),
      UAVF_PARAM("tau_high", hist.tau_high, 0, 1e6, false, "binary histogram high threshold"),
      UAVF_PARAM("s_max", hist.s_max, 1, 720, true, "wide-valley width [sectors]"),
      UAVF_PARAM("n_speeds", cand.n_speeds, 1, 51, true, "speed levels per decision"),
      UAVF_PARAM("n_turn_rates", cand.n_turn_rates, 1, 101, true, "turn-rate levels"),
      UAVF_PARAM("horizon_s", cand.horizon_s, 0.01, 30, false, "roll-out horizon [s]"),
      UAVF_PARAM("rollout_dt_s", cand.rollout_dt_s, 0.01, 1, false, "roll-out spacing [s]"),
      UAVF_PARAM("direction_time_s", cand.direction_time_s, 0, 10, false,
                 "tau of a candidate's direction alpha + omega·tau/2 [s]"),
      UAVF_PARAM("omega_accel_max_radps2", cand.omega_accel_max_radps2, 0.1, 1e4, false,
                 "turn-acceleration limit of the primitives' turn-rate profiles [rad/s²]"),
      UAVF_PARAM("mu1", mu.mu1, 0, 1e3, false, "weight of sigma_t (goal), > mu2+mu3+mu4"),
      UAVF_PARAM("mu2", mu.mu2, 0, 1e3, false, "weight of sigma_v (speed, turn rate)"),
      UAVF_PARAM("mu3", mu.mu3, 0, 1e3, false, "weight of sigma_h (heading change)"),
      UAVF_PARAM("mu4", mu.mu4, 0, 1e3, false, "weight of sigma_d (direction change)"),
      UAVF_PARAM("v_cruise_mps", v_cruise_mps, 0, 100, false, "preferred speed [m/s]"),
      UAVF_PARAM("goal_tolerance_m", goal_tolerance_m, 1e-3, 100, false, "goal radius [m]"),
      UAVF_PARAM("arrival_omega_radps", arrival_omega_radps, 0, 100, false,
                 "speed near the goal <= this x radius of the arc onto it; 0 = off (docs 5.17)"),
      UAVF_PARAM("emergency_onset", emergency_onset, 0, 1, true,
                 "1: Emergency replanning only when a neighbour becomes Emergency (docs 5.18)"),
      UAVF_PARAM("w_clearance", w_clearance, 0, 1e3, false,
                 "weight of the soft clearance term (docs 5.22)"),
      UAVF_PARAM("clearance_m", clearance_m, 1e-3, 100, false,
                 "clearance scale D of that term [m] (docs 5.22)"),
      UAVF_PARAM("w_pass_side", pass.w_pass, 0, 1e3, false,
                 "weight of the held pass side and clearance; 0 = off (docs 5.25)"),
      UAVF_PARAM("pass_offset_m", pass.offset_m, 1e-3, 100, false,
                 "held clearance target beyond the contact radius [m] (docs 5.25)"),
      UAVF_PARAM("pass_engage_s", pass.engage_s, 1e-3, 60, false,
                 "a closest approach within this time engages the held pass [s] (docs 5.25)"),
      UAVF_PARAM("pass_cos_max", pass.cos_max, -1, 1, false,
                 "only pairs with velocity cosine <= this engage (docs 5.25)"),
      UAVF_PARAM("sigma_scale", sigma_scale, 0, 10, false, "k in k-sigma inflation"),
      UAVF_PARAM("emergency_ttc_s", emergency_ttc_s, 0, 30, false,
                 "EmergencyStop below this time to contact [s]"),
      UAVF_PARAM("deviation_growth_mps", deviation_growth_mps, 0, 10, false,
                 "neighbours inflated by this x look-ahead time (prediction error) [m/s]"),
      UAVF_PARAM("hist_stride", hist_stride, 1, 1000, true, "prediction samples stride"),
      UAVF_PARAM("sweep_all_neighbours", sweep_all_neighbours, 0, 1, true,
                 "1: sweep-check reachable Safe neighbours too"),
      UAVF_PARAM("sweep_backend", sweep_backend, 0, 1, true, "0 analytic, 1 FCL"),
      UAVF_PARAM("obstacle_sample_m", obstacle_sample_m, 0.05, 100, false,
                 "polygon boundary sampling [m]"),
      UAVF_PARAM("obstacle_reach", obstacle_reach, 0, 1, true,
                 "1: soft obstacle conflicts over v_pref x horizon at any speed (docs 5.14)"),
      UAVF_PARAM("braking_check", brake.enabled, 0, 1, true,
                 "1: candidates must be braking-safe (docs 5.7)"),
      UAVF_PARAM("coop_msg_age_s", brake.coop_msg_age_s, 0, 10, false,
                 "cooperative = state message at most this old [s]"),
      UAVF_PARAM("braking_margin_m", brake.margin_m, 0, 10, false,
                 "extra contact radius of the braking check [m]"),
      UAVF_PARAM("noncoop_range_m", brake.noncoop_range_m, 0, 1e4, false,
                 "UV-only tracks within this range are hard-checked over the horizon [m]"),
      UAVF_PARAM("noncoop_grace_s", brake.noncoop_grace_s, 0, 10, false,
                 "a UV-only track inside that range for less than this is not hard yet [s]"),
      UAVF_PARAM("tube_reach_cap", brake.tube_reach_cap, 0, 1, true,
                 "1: braking tubes capped by a braking drone's reach from its sigma disc (docs 5.18)"),
      UAVF_PARAM("noncoop_estimate_sigma", brake.noncoop_estimate_sigma, 0, 1, true,
                 "1: close UV-only tracks hard-checked at the estimate's k(sigma_p + sigma_v t), "
                 "at most the prediction's (docs 5.22)"),
      UAVF_PARAM("noncoop_defer_s", brake.noncoop_defer_s, 0, 60, false,
                 "a close UV-only track met this late or later is soft while an escape stays "
                 "free [s], 0 = always hard (docs 5.22)"),
      UAVF_PARAM("noncoop_horizon_s", brake.noncoop_horizon_s, 0, 60, false,
                 "look-ahead of that hard check, own roll-out continued straight [s]"),
      UAVF_PARAM("close_range", close.enabled, 0, 1, true,
                 "1: at rest never close the measured distance to a close neighbour (docs 5.26)"),
      UAVF_PARAM("close_band_min_m", close.band_min_m, 0, 10, false,
                 "close-range rule: smallest band of the measured gap [m]"),
      UAVF_PARAM("close_band_max_m", close.band_max_m, 0, 10, false,
                 "close-range rule: largest band (caps the track's part) [m]"),
      UAVF_PARAM("close_k_sigma", close.k_sigma, 0, 10, false,
                 "close-range rule: k of the track's sigma in the band"),
      UAVF_PARAM("close_k_bearing", close.k_bearing, 0, 10, false,
                 "close-range rule: k of the measurement's bearing and range sigma"),
      UAVF_PARAM("w_ttc", live.w_ttc, 0, 1e3, false, "weight of the time-to-contact term"),
      UAVF_PARAM("w_side", live.w_side, 0, 1e3, false, "weight of passing on the wrong side"),
      UAVF_PARAM("side_conflict_m", live.side_conflict_m, 0, 100, false,
                 "closest approach within this of contact = conflict [m]"),
      UAVF_PARAM("side_cos_max", live.side_cos_max, -1, 1, false,
                 "side rule only for conflicts whose directions' cosine is at most this"),
      UAVF_PARAM("w_prune", live.w_prune, 0, 1e3, false, "weight of a histogram-blocked direction"),
      UAVF_PARAM("stuck_time_s", live.stuck_time_s, 1e-3, 1e4, false,
                 "no progress for this long = stuck [s]"),
      UAVF_PARAM("stuck_progress_m", live.stuck_progress_m, 1e-3, 1e3, false,
                 "progress that resets the stuck timer [m]"),
      UAVF_PARAM("recovery_time_s", live.recovery_time_s, 0, 1e3, false, "recovery length [s]"),
      UAVF_PARAM("recovery_turn_rad", live.recovery_turn_rad, 0, kPi, false,
                 "goal bearing rotated right during recovery [rad]"),
      UAVF_PARAM("right_of_way", live.right_of_way, 0, 2, true,
                 "in recovery skip larger-id neighbours in the soft terms: 0 off, 1 TTC and "
                 "side, 2 also the histogram pruning (docs 5.19)"),
      UAVF_PARAM("flow_rule", flow.enabled, 0, 1, true,
                 "1: roundabout offset of the goal bearing from crossing traffic (docs 5.20)"),
      UAVF_PARAM("flow_lookahead_s", flow.lookahead_s, 1e-3, 60, false,
                 "flow rule: straight-line conflicts up to this far ahead [s]"),
      UAVF_PARAM("flow_clearance_m", flow.clearance_m, 0, 100, false,
                 "flow rule: conflict when the miss is below the radii + this [m]"),
      UAVF_PARAM("flow_radius_m", flow.radius_m, 0, 1e3, false,
                 "flow rule: smallest roundabout radius [m]"),
      UAVF_PARAM("flow_spacing_m", flow.spacing_m, 0, 100, false,
                 "flow rule: roundabout room per conflicting drone [m]"),
      UAVF_PARAM("flow_radius_max_m", flow.radius_max_m, 0, 1e4, false,
                 "flow rule: largest roundabout radius [m]"),
      UAVF_PARAM("flow_cos_max", flow.cos_max, -1, 1, false,
                 "flow rule: only traffic at more than acos(this) to the own goal line"),
      UAVF_PARAM("flow_max_rad", flow.max_rad, 0, kPi, false,
                 "flow rule: largest right rotation of the goal bearing [rad]"),
      UAVF_PARAM("flow_free_cruise_mps", flow.free_cruise_mps, 0, 100, false,
                 "flow rule: cruise speed while no track conflicts with the goal line; 0 = off"),
      UAVF_PARAM("flow_centre_min", flow.centre_min, 0, 1000, false,
                 "flow rule: rotate only when this many conflicts share one centre; 0 = off "
                 "(docs 5.23)"),
      UAVF_PARAM("flow_centre_window_m", flow.centre_window_m, 1e-3, 1e4, false,
                 "flow rule: length of the common-centre window along the goal line [m]"),
      UAVF_PARAM("flow_hold_max_s", flow.hold_max_s, 1e-3, 1e3, false,
                 "flow rule: longest stay in a roundabout, pause before the next [s]"),
      UAVF_PARAM("commit", commit.mode, 0, 2, true,
                 "plan commitment: 0 off, 1 while a neighbour threatens, 2 always (docs 5.9)"),
      UAVF_PARAM("commit_margin", commit.margin, 0, 100, false,
                 "a fresh candidate must beat the continuation's J by more than this"),
      UAVF_PARAM("w_domega", smooth.w_domega, 0, 1e3, false,
                 "weight of the squared turn-rate change between decisions (docs 5.10)"),
      UAVF_PARAM("w_daccel", smooth.w_daccel, 0, 1e3, false,
                 "weight of the squared acceleration change between decisions (docs 5.10)"),
      UAVF_PARAM("jerk_free_mps3", smooth.jerk_free_mps3, 0, 1e4, false,
                 "jerk allowance of the acceleration-change cost [m/s³] (docs 5.10)"),
      UAVF_PARAM("heading_gain_ps", smooth.heading_gain_ps, 0, 100, false,
                 "k_h of the heading-law candidates [1/s], 0 = turn-then-straight (docs 5.10)"),
      UAVF_PARAM("keep_step_primitives", smooth.keep_step_primitives, 0, 1, true,
                 "1: heading-law candidates beside the turn-then-straight ones (docs 5.10)"),
      UAVF_PARAM("hold_turn_rate", smooth.hold_turn_rate, 0, 1, true,
                 "1: a candidate holding the current turn rate per speed level (docs 5.10)"),
      UAVF_PARAM("jerk_max_mps3", profile.jerk_max_mps3, 0, 1e4, false,
                 "jerk limit of the smooth candidate set [m/s³], 0 = no smooth set (docs 5.13)"),
      UAVF_PARAM("turn_accel_max_radps2", profile.turn_accel_max_radps2, 0.1, 1e4, false,
                 "turn-acceleration limit of the smooth set [rad/s²] (docs 5.13)"),
      UAVF_PARAM("lateral_jerk_max_mps3", profile.lateral_jerk_max_mps3, 0, 1e4, false,
                 "lateral jerk limit v·dω/dt of the smooth set [m/s³], 0 = jerk_max (docs 5.13)"),
      UAVF_PARAM("smooth_omega_max_radps", profile.omega_max_radps, 0, 100, false,
                 "largest |turn rate| of the smooth set [rad/s], 0 = omega_max (docs 5.13)"),
      UAVF_PARAM("w_sharp", profile.w_sharp, 0, 1e3, false,
                 "penalty of a smooth candidate turning faster than smooth_omega_max (docs 5.13)"),
      UAVF_PARAM("smooth_n_speeds", profile.n_speeds, 1, 51, true,
                 "speed levels of the smooth set, plus its tracking level (docs 5.13)"),
      UAVF_PARAM("w_rough", profile.w_rough, 0, 1e3, false,
                 "selection penalty of the seed's non-smooth candidates (docs 5.13)"),
      UAVF_PARAM("calm_omega_max_radps", profile.calm_omega_max_radps, 0, 100, false,
                 "smooth-set turn-rate cap while no neighbour is above Safe (docs 5.15)"),
      UAVF_PARAM("calm_obstacle_range_m", profile.calm_obstacle_range_m, 0, 1e4, false,
                 "an obstacle nearer than this ends the calm (docs 5.15)"),
      UAVF_PARAM("calm_range_m", profile.calm_range_m, 0, 1e4, false,
                 "a neighbour nearer than this ends the calm (docs 5.15)"),
      UAVF_PARAM("calm_turn_time_s", profile.calm_turn_time_s, 0.1, 1e3, false,
                 "in calm the cap is at least the heading error over this time (docs 5.15)"),
      UAVF_PARAM("w_turn2", profile.w_turn2, 0, 1e3, false,
                 "weight of the mean squared turn rate over the horizon (docs 5.15)"),
      UAVF_PARAM("speed_plan", speed_plan.enabled, 0, 1, true,
                 "1: speed-plan candidates (keep heading, jerk-limited speed change; docs 5.21)"),
      UAVF_PARAM("speed_plan_accel_mps2", speed_plan.accel_mps2, 0.1, 100, false,
                 "largest deceleration of a speed plan [m/s²] (docs 5.21)"),
      UAVF_PARAM("speed_plan_levels", speed_plan.n_levels, 2, 51, true,
                 "target speeds of the speed plans over [v_min, v_max] (docs 5.21)"),
      UAVF_PARAM("speed_plan_lookahead_s", speed_plan.lookahead_s, 0, 60, false,
                 "conflict look-ahead of a speed plan [s] (docs 5.21)"),
      UAVF_PARAM("speed_plan_waive_prune", speed_plan.waive_prune, 0, 1, true,
                 "1: a conflict-free speed plan pays no w_prune (docs 5.21)"),
      UAVF_PARAM("speed_plan_max_msg_age_s", speed_plan.max_msg_age_s, 0, 10, false,
                 "speed plans only while every threat's last message is this fresh [s] (docs 5.21)"),
  };
  return s;
}
#undef UAVF_PARAM

}  // namespace

void UavfParams::validate() const {
  hist.validate();
  cand.validate();
  mu.validate();
  check_range("v_cruise_mps", v_cruise_mps, 0.0, 100.0);
  check_range("goal_tolerance_m", goal_tolerance_m, 0.0, 100.0, true, false);
  check_range("arrival_omega_radps", arrival_omega_radps, 0.0, 100.0);
  UVSWARM_CHECK(emergency_onset == 0 || emergency_onset == 1,
                "emergency_onset = " << emergency_onset << " (allowed: 0 or 1)");
  check_range("w_clearance", w_clearance, 0.0, 1e3);
  check_range("clearance_m", clearance_m, 1e-3, 100.0);
  check_range("sigma_scale", sigma_scale, 0.0, 10.0);
  check_range("emergency_ttc_s", emergency_ttc_s, 0.0, 30.0);
  check_range("deviation_growth_mps", deviation_growth_mps, 0.0, 10.0);
  UVSWARM_CHECK(hist_stride >= 1 && hist_stride <= 1000,
                "hist_stride = " << hist_stride << " (allowed: [1, 1000])");
  UVSWARM_CHECK(sweep_all_neighbours == 0 || sweep_all_neighbours == 1,
                "sweep_all_neighbours = " << sweep_all_neighbours << " (allowed: 0 or 1)");
  UVSWARM_CHECK(sweep_backend == 0 || sweep_backend == 1,
                "sweep_backend = " << sweep_backend << " (allowed: 0 analytic, 1 FCL)");
  check_range("obstacle_sample_m", obstacle_sample_m, 0.05, 100.0);
  UVSWARM_CHECK(obstacle_reach == 0 || obstacle_reach == 1,
                "obstacle_reach = " << obstacle_reach << " (allowed: 0 or 1)");
  brake.validate();
  live.validate();
  commit.validate();
  smooth.validate();
  profile.validate();
  flow.validate();
  speed_plan.validate();
  pass.validate();
  close.validate();
}

UavfPlanner::UavfPlanner(const UavfParams& p) : p_(p) { p_.validate(); }

std::vector<ParamInfo> UavfPlanner::params() const { return describe_params(p_, uavf_specs()); }

void UavfPlanner::set_param(const std::string& name, double value) {
  assign_param(p_, uavf_specs(), this->name(), name, value);
}

}  // namespace uvswarm
