#pragma once
/// @file imm_reach.hpp
/// @brief A conservative lower bound on the closest approach of a CT / IMM track's horizon
/// prediction, computed without that prediction (issue 10, docs/algorithm.md "Performance,
/// fourth pass").
///
/// Two envelopes: the fourth pass's "linear" one described here, and the fifth pass's "pairs"
/// one (ct_reach.hpp for its CT mode; the CA mode's exact 2x2 covariance and the mixture's
/// spread kept as matrices), about 1.4x tighter in sigma; see EnvelopeMethod below.
///
/// The horizon of turn_track_trajectory (imm_tracker.hpp) carries the CT mode's 15 sigma points
/// through 30 coordinated-turn flows with their sines, cosines and divisions per track and step.
/// This bound needs the sigma points once and O(1) arithmetic per sample. Per mode j and sample
/// k (tau = k dt) it has a reference point ref_jk, a radius e_jk with |mean_jk - ref_jk| <= e_jk,
/// and an upper bound lam_jk on the largest eigenvalue of the mode's 2x2 covariance:
///   - CA (linear): ref = p + tau v + g(tau) a exactly (e = 0); lam = Gershgorin of the closed
///     form H P H^T + q_jerk tau^5/20 I.
///   - CT: in the co-rotating frame a sigma point's velocity is exactly v_i + B(t) a_i (its
///     acceleration turns with it and decays by f_a per sample), so p_i(tau) = p_i + tau v_i +
///     I_B a_i + eps_i with |eps_i| <= |omega_i| (|v_i| I_A + |a_i| I_AB) (|R(Phi) - I| <= |Phi|,
///     |Phi(t)| <= |omega_i| A(t), omega decaying by f_w; B, A the integrals of f_a^floor(t/dt),
///     f_w^floor(t/dt), and I_B, I_A, I_AB those of B, A, A B). The mean lies within
///     e = sum Wm_i |omega_i| (...) of ref = sum Wm_i (p_i + tau v_i + I_B a_i); with the
///     standard weights (Wm >= 0, Wc_i = Wm_i for i > 0, Wc_0 >= Wm_0) the covariance along any
///     unit vector is at most (sqrt(lambda_max(L)) + sqrt(sum Wm eps_i^2))^2 + w0 (|eps_0| + e)^2
///     (Minkowski; L the 2x2 of the linear parts about ref, w0 = Wc_0 - Wm_0), plus the
///     closed-form noise q_jerk t5 + q_omega t5 |mean v|^2 with |mean v| bounded.
/// The mixture mean (weights mu_k = mu Pi^k, the horizon's own recursion) lies within
/// e_k = sum mu_j e_jk of ref_k = sum mu_j ref_jk, and its covariance has
/// lambda_max <= G_k = sum mu_j (lam_jk + (|ref_jk - ref_k| + e_jk + e_k)^2). Each interpolated
/// relative position of closest_approach's segment k is then within max(e_k, e_k+1) of the
/// segment between ref_k - self_k and ref_k+1 - self_k+1, and its shrink is at most
/// sigma_scale sqrt(max(G_k, G_k+1)); the bound is the minimum over the segments. Every e_k and
/// lambda_k carries a relative round-off margin of 1e-8.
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
/// Two envelopes (issue 10): Linear, the fourth pass's (the sigma points' linear parts and a
/// rotation term; O(1) per sample) and Pairs, the fifth pass's (ct_reach.hpp: the sigma-point
/// pairs about the centre's flow, the strongly turning pairs flown exactly; about 1.4x tighter
/// in sigma, dearer). With a probe the linear one is tried first and the pairs' one only when
/// the linear one fails but would clear at kPairsGate (0.6) of the sigma scale; without a
/// probe, `method` picks one.
enum class EnvelopeMethod { Linear, Pairs };
bool imm_prediction_envelope(const ImmState& s, const TrackManagerParams& p, double t0_s,
                             double dt_s, std::size_t n, PredictionEnvelope& env,
                             const EnvelopeProbe* probe = nullptr,
                             EnvelopeMethod method = EnvelopeMethod::Pairs);

/// Lower bound on closest_approach(self, other, sigma_scale).d_min_m for every trajectory
/// `other` inside env (same t0_s and dt_s; 0 = no claim), over min(self.size(), env.size())
/// samples: each segment's distance minus the largest e and sigma_scale sqrt(lambda) of its ends.
double envelope_closest_approach_lower_bound(const PredictedTrajectory& self,
                                             const PredictionEnvelope& env, double sigma_scale);

}  // namespace uvswarm
