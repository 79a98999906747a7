#pragma once
/// @file ct_reach.hpp
/// @brief Where the IMM's CT-mode horizon (ct_horizon.hpp) can be, bounded without carrying its
/// 15 sigma points through the 30 flows (issue 10, docs/algorithm.md "Performance, fifth pass").
///
/// The CT flow with the horizon decays is, for a state x = (p, v, a, omega),
///   F_tau(x) = p + M(omega) v + N(omega) a,  M = int_0^tau R(omega A(t)) dt,
///   N = int_0^tau R(omega A(t)) B(t) dt
/// (A, B the integrals of f_w^floor(t/dt), f_a^floor(t/dt)): linear in (p, v, a), nonlinear
/// only in omega. The sigma points come in pairs x0 +- d_j; with the pair's odd part
/// o_j = (F(x0 + d_j) - F(x0 - d_j)) / 2 and even part e_j = (F(x0 + d_j) + F(x0 - d_j)) / 2 -
/// F(x0), the unscented moments are exactly
///   mean = F(x0) + 2w sum e_j,  cov = 2w sum (o_j o_j^T + e_j e_j^T) + (Wc0 - Wm0 - 1) h h^T,
///   h = -2w sum e_j (w = Wm_i = Wc_i, i > 0; Wm0 + 14 w = 1).
/// Pairs whose turn-rate offset rotates little ("Taylor pairs") are bounded by the Jacobian J of
/// F at x0 (M, N, dM/domega, dN/domega of the centre, in closed form per sample) with the
/// remainders |o_j - J d_j| <= sup|g'''| / 6 and |e_j| <= sup|g''| / 2 of g(s) = F(x0 + s d_j);
/// the others are flown exactly (M, N at omega0 +- Delta_j). See the docs for the proof.
#include <cstddef>
#include <vector>

#include "uvswarm/imm_state.hpp"
#include "uvswarm/types.hpp"

namespace uvswarm {

/// One sample of the CT mode's bound: |mean - ref_m| <= e_m and, for every unit vector u,
/// u^T cov u <= u^T C u + slack_m2 with C = [[c00, c01], [c01, c11]] positive semi-definite
/// (process noise included; round-off margins are the caller's). So lambda_max(cov + X) <=
/// lambda_max(C + X) + slack_m2 for any symmetric X (the IMM mixture adds its other terms).
struct CtSampleBound {
  Vec2 ref_m;
  double e_m = 0.0;
  double c00 = 0.0, c01 = 0.0, c11 = 0.0, slack_m2 = 0.0;
};

/// Bounds for samples k = 0..n-1 of ct_mode_position_horizon(x, P, f_a, f_w, dt_s, n) plus the
/// closed-form noise of turn_track_trajectory_into (q_jerk t5 I + q_omega t5 (J v)(J v)^T,
/// t5 = pow(t, 5) / 20) into out (resized). Pairs whose turn-rate offset rotates by more than
/// exact_rotation_rad over the horizon (|Delta_j| A(tau_end)) are flown exactly, the others
/// bounded by the Taylor remainders (HUGE_VAL: every pair by Taylor, the cheapest). Also the largest sigma-point speed, acceleration
/// and |turn rate| (for the caller's round-off scale). Returns false (no claim) when the
/// weights are not the standard unscented ones or a value is not finite; throws
/// std::invalid_argument where the horizon itself throws (P not positive definite).
struct CtReachScale {
  double v_max = 0.0, a_max = 0.0, w_max = 0.0;
};
bool ct_mode_bounds(const Vec7& x, const Mat7& P, double q_jerk, double q_omega, double f_a,
                    double f_w, double dt_s, std::size_t n, double exact_rotation_rad,
                    std::vector<CtSampleBound>& out, CtReachScale& scale);

/// The rotation above which the envelope's second stage flies a pair exactly (the first stage
/// bounds every pair by Taylor): 0.3 rad keeps about 2.4 of the 7 pairs exact on the far
/// UV-only tracks of bench_step and loses 1 % of the skips against exact pairs (docs).
constexpr double kCtExactPairRotation = 0.3;

}  // namespace uvswarm
