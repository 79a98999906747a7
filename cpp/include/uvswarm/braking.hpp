#pragma once
/// @file braking.hpp
/// @brief Braking safety (inevitable-collision-state check) for UAVF, docs/algorithm.md §5.7.
///
/// The braking manoeuvre of a drone: from its state, the speed falls by |a_min|·dt per control
/// period (v_{j+1} = max(v_min, v_j + a_min·dt), the plant's saturation) at omega = 0 until it
/// stops. A candidate (v, omega) is *braking-safe* when, after flying it for one period and then
/// braking, the own disc never touches
///   - a cooperative neighbour's braking tube: the union, over every command the neighbour can
///     apply in the same period (its reachable speed window, |omega| <= omega_max), of its
///     braking manoeuvre from there, inflated by its track's k-sigma position uncertainty;
///   - a static obstacle.
/// Two drones that both pick braking-safe candidates (or brake) keep the pair invariant "both
/// braking manoeuvres are contact-free", so they never touch (argument and assumptions in
/// docs/algorithm.md §5.7; tested in cpp/tests/test_braking.cpp and tests/test_braking.py).
///
/// Functions here are pure, allocation only in the output vectors, thread-safe.
#include <vector>

#include "uvswarm/kinematics.hpp"
#include "uvswarm/types.hpp"

namespace uvswarm {

struct BrakingParams {
  int enabled = 1;               ///< 1: candidates must be braking-safe (hard), [0, 1]
  double coop_msg_age_s = 1.5;   ///< a neighbour whose last state message is at most this old is
                                 ///< cooperative (braking tube); older/never: non-cooperative,
                                 ///< checked on its predicted path over the horizon [s], [0, 10]
  double margin_m = 0.1;         ///< extra contact radius of the braking check [m], [0, 10]
  double noncoop_range_m = 30.0; ///< a non-cooperative track within this range (default R2:
                                 ///< inside it cooperative drones broadcast) must be avoided
                                 ///< over the whole horizon (hard); farther ones only enter the
                                 ///< time-to-contact cost [m], [0, 1e4]
  double noncoop_grace_s = 0.5;  ///< a UV-only track that entered noncoop_range_m less than this
                                 ///< ago (back-extrapolated along the relative velocity) is not
                                 ///< hard yet: a cooperative drone's first state message needs
                                 ///< the link and one period after it crosses R2 (docs §5.16;
                                 ///< 0 = none) [s], [0, 10]
  double noncoop_horizon_s = 8.0; ///< the hard check of such a track looks this far ahead, the
                                 ///< own roll-out continued straight past the horizon: resting
                                 ///< in an intruder's path is not "free" because contact comes
                                 ///< after horizon_s (docs §5.12) [s], [0, 60]
  int tube_reach_cap = 1;        ///< 1: a neighbour's braking tube is capped by the reach of any
                                 ///< braking drone within the limits from its k-sigma position
                                 ///< disc (docs §5.18; 0 = uncapped velocity error), [0, 1]
  int noncoop_estimate_sigma = 1; ///< 1: the hard check of a close UV-only track inflates its
                                 ///< predicted path by at most k·(sigma_p + sigma_v·t), the
                                 ///< track estimate's own error carried at constant velocity (a
                                 ///< straight-flying intruder, the case §5.7 guarantees), not by
                                 ///< the predictor's process-noise growth (docs §5.22; 0 = the
                                 ///< prediction covariance alone), [0, 1]
  double noncoop_defer_s = 2.5;  ///< a close UV-only track first met at t >= this on a
                                 ///< candidate's roll-out is no hard conflict yet while an
                                 ///< escape turn after the candidate's first period stays free
                                 ///< of it (the conflict is soft until then; docs §5.22; 0 =
                                 ///< always hard) [s], [0, 60]
  void validate() const;
};

/// Number of control periods a drone at speed v needs to stop by braking
/// (ceil((v - v_min)/(|a_min|·dt)), 0 when v <= v_min).
int braking_steps(double v_mps, const KinematicLimits& lim, double dt_s);

/// Speed after the j-th braking period from v0: max(v_min, v0 + j·a_min·dt).
inline double braked_speed(double v0_mps, int j, const KinematicLimits& lim, double dt_s) {
  const double v = v0_mps + double(j) * lim.a_min_mps2 * dt_s;
  return v > lim.v_min_mps ? v : lim.v_min_mps;
}

/// Own path: sample 0 = s.p_m, sample 1 = after (v_mps, omega_radps) for one period (arc_step,
/// the plant's motion), then the braking manoeuvre at the heading reached (straight,
/// omega_brake_radps = 0) or turning at omega_brake_radps while braking. Writes n_samples
/// positions (the path stays at its stop point once stopped).
void own_braking_path(const DroneState& s, double v_mps, double omega_radps,
                      double omega_brake_radps, double dt_s, const KinematicLimits& lim,
                      int n_samples, Vec2* out);

/// A cooperative neighbour's braking tube at t0 + k·dt, k = 0..n_samples-1: centre c_k and
/// radius e_k such that every position the neighbour can occupy at that time, when it applies
/// any admissible command for one period and then brakes, lies within e_k of c_k.
/// From the estimated position p and velocity v (speed |v|, heading atan2(v); heading unknown
/// below `v_heading_min_mps`): the distance travelled after k periods D(v1, k) is monotone in the
/// first-period speed v1 in [v_lo, v_hi] (reachable window), so with D_lo, D_hi its extremes and
/// delta = omega_max·dt the largest heading change of that period,
///   c_k = p + ½(D_lo + D_hi)·u(alpha),  e_k = ½(D_hi − D_lo) + 2·D_hi·sin(delta/2)
/// (triangle inequality: each chord's direction differs from u(alpha) by at most delta).
/// Unknown heading: c_k = p, e_k = D_hi.
void neighbour_braking_tube(const Vec2& p_m, const Vec2& v_mps, const KinematicLimits& lim,
                            double dt_s, int n_samples, Vec2* c_out, double* e_out,
                            double v_heading_min_mps = 0.3);

/// Smallest k·dt + tau (tau in [0, 1) periods) at which |a(t) − b(t)| <= R(t), the paths linear
/// between samples and R linear between R_k; +inf when never. When already within R at sample 0,
/// only a deepening counts: R is lowered by (R_0 − |a_0 − b_0|) + 1e-9 at every sample (the
/// pair may separate or keep its depth, never close further).
double braking_contact_time(const Vec2* a, const Vec2* b, const double* R, int n_samples,
                            double dt_s);

}  // namespace uvswarm
