#pragma once
/// @file imm_reach.hpp
/// @brief A conservative lower bound on the closest approach of a CT / IMM track's horizon
/// prediction, computed without that prediction (issue 10, docs/algorithm.md "Performance,
/// fourth pass").
///
/// The horizon of turn_track_trajectory (imm_tracker.hpp) carries the CT mode's 15 sigma points
/// through 30 coordinated-turn flows with their sines, cosines and divisions per track and step.
/// This bound needs the sigma points once and O(1) arithmetic per sample. Per mode j and sample
/// k (tau = k dt) it has a reference point ref_jk, a radius e_jk with |mean_jk - ref_jk| <= e_jk,
/// and an upper bound lam_jk on the largest eigenvalue of the mode's 2x2 covariance:
///   - CA (linear): ref = p + tau v + g(tau) a exactly (e = 0); lam = Gershgorin of the closed
///     form H P H^T + q_jerk tau^5/20 I.
///   - CT: every sigma point i moves as p_i(tau) = p_i + tau v_i + eps_i(tau) with
///     |eps_i(tau)| <= |a_i| I_B(tau) + |omega_i| |v_i| I_A(tau): in the co-rotating frame its
///     velocity changes by at most the integral of |a| (|a| decays by f_a per sample), and the
///     rotation R(Phi) moves v_i by at most |Phi| |v_i|, |Phi(t)| <= |omega_i| A(t) (omega decays
///     by f_w); B, A are the integrals of f_a^floor(t/dt), f_w^floor(t/dt) and I_B, I_A theirs.
///     With non-negative weights Wm, the mean lies within e = sum Wm_i eps_i of
///     ref = sum Wm_i (p_i + tau v_i); its covariance sum Wc_i d_i d_i^T (Wc >= 0) has
///     lambda_max <= trace <= (sqrt(sum Wc |dl_i|^2) + sqrt(sum Wc (eps_i + e)^2))^2 (Minkowski),
///     dl_i = l_i - ref, plus the closed-form noise q_jerk t5 + q_omega t5 |mean v|^2.
/// The mixture mean (weights mu_k = mu Pi^k, the horizon's own recursion) lies within
/// e_k = sum mu_j e_jk of ref_k = sum mu_j ref_jk, and its covariance has
/// lambda_max <= G_k = sum mu_j (lam_jk + (|ref_jk - ref_k| + e_jk + e_k)^2). Each interpolated
/// relative position of closest_approach's segment k is then within max(e_k, e_k+1) of the
/// segment between ref_k - self_k and ref_k+1 - self_k+1, and its shrink is at most
/// sigma_scale sqrt(max(G_k, G_k+1)); the bound is the minimum over the segments, minus a
/// relative round-off margin of 1e-8.
#include <cmath>

#include "uvswarm/imm_state.hpp"
#include "uvswarm/prediction.hpp"
#include "uvswarm/prediction_envelope.hpp"
#include "uvswarm/track_manager.hpp"

namespace uvswarm {

/// The envelope (prediction_envelope.hpp) of turn_track_trajectory(s, p, t0_s, horizon, dt_s)
/// over its first n samples, for the track model p.model (CT: one mode; IMM: CA + CT) with p's
/// horizon decays. Returns false (env unspecified: no claim) for an empty or mismatched state,
/// negative weights or probabilities, non-finite numbers, values beyond 1e12, or anything that
/// throws (the prediction itself then throws or must be computed).
/// With a probe, it also returns false early when the closest-approach bound of the last
/// segment against probe->self (envelope_closest_approach_lower_bound's term) is not above
/// probe->beyond_m: a caller that only needs "the bound exceeds beyond_m" then saves the rest
/// (the last samples carry the largest uncertainty, so they fail first).
struct EnvelopeProbe {
  const PredictedTrajectory* self = nullptr;
  double sigma_scale = 0.0;
  double beyond_m = 0.0;
};
bool imm_prediction_envelope(const ImmState& s, const TrackManagerParams& p, double t0_s,
                             double dt_s, std::size_t n, PredictionEnvelope& env,
                             const EnvelopeProbe* probe = nullptr);

/// Lower bound on closest_approach(self, other, sigma_scale).d_min_m for every trajectory
/// `other` inside env (same t0_s and dt_s; 0 = no claim), over min(self.size(), env.size())
/// samples: each segment's distance minus the largest e and sigma_scale sqrt(lambda) of its ends.
double envelope_closest_approach_lower_bound(const PredictedTrajectory& self,
                                             const PredictionEnvelope& env, double sigma_scale);

}  // namespace uvswarm
