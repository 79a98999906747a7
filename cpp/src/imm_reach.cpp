/// @file imm_reach.cpp
/// @brief Lower bound on the closest approach of a CT / IMM horizon without computing it
/// (imm_reach.hpp; docs/algorithm.md "Performance, fourth pass").
#include "uvswarm/imm_reach.hpp"

#include <algorithm>
#include <exception>
#include <vector>

#include "uvswarm/ct_reach.hpp"
#include "uvswarm/ukf.hpp"

namespace uvswarm {
namespace {

constexpr int kS = UnscentedKalmanFilter<7>::kS;  // 15 sigma points
constexpr double kMaxMagnitude = 1e12;            // beyond: no claim (round-off, overflow)
constexpr double kRelMargin = 1e-8;               // relative round-off margin of the bound
constexpr double kPairsGate = 0.6;  // try the pairs' bound when the linear one clears at 0.6 sigma

/// Per-sample time functions of the horizon at tau_k = k dt (k < n): g of the CA rows (Singer
/// or tau^2/2, as imm_tracker.cpp), the two noise factors, the decay integrals B, A (of
/// f_a^floor(t/dt), f_w^floor(t/dt)) and I_B, I_A, I_AB (of B, A, A B). A per-thread memo.
struct TimeFns {
  double dt = NAN, tau_a = NAN, f_a = NAN, f_w = NAN;
  std::vector<double> g, q5, t5, A, B, IB, IA, IAB;
};

const TimeFns& time_fns(double dt, double tau_a, double f_a, double f_w, std::size_t n) {
  thread_local TimeFns m;
  if (m.dt == dt && m.tau_a == tau_a && m.f_a == f_a && m.f_w == f_w && m.g.size() >= n) return m;
  for (auto* v : {&m.g, &m.q5, &m.t5, &m.A, &m.B, &m.IB, &m.IA, &m.IAB}) v->resize(n);
  double B = 0.0, A = 0.0, IB = 0.0, IA = 0.0, IAB = 0.0, pa = 1.0, pw = 1.0;  // f_a^k, f_w^k
  for (std::size_t k = 0; k < n; ++k) {
    const double t = dt * double(k);
    m.g[k] = std::isfinite(tau_a) && tau_a > 0.0 ? tau_a * tau_a * (t / tau_a - 1.0 + std::exp(-t / tau_a))
                                                 : 0.5 * t * t;
    m.q5[k] = t * t * t * t * t / 20.0;
    m.t5[k] = std::pow(t, 5) / 20.0;
    m.A[k] = A;
    m.B[k] = B;
    m.IB[k] = IB;
    m.IA[k] = IA;
    m.IAB[k] = IAB;
    IB += B * dt + 0.5 * pa * dt * dt;  // B(t) = B_k + f_a^k (t - k dt) on [k dt, (k+1) dt]
    IA += A * dt + 0.5 * pw * dt * dt;
    IAB += A * B * dt + 0.5 * (A * pa + B * pw) * dt * dt + pa * pw * dt * dt * dt / 3.0;
    B += pa * dt;
    A += pw * dt;
    pa *= f_a;
    pw *= f_w;
  }
  m.dt = dt;
  m.tau_a = tau_a;
  m.f_a = f_a;
  m.f_w = f_w;
  return m;
}

/// The CA mode: mean rows and the 2x2 blocks of H P H^T (H = [I, tau I, g I]).
struct CaTerms {
  Vec2 p, v, a;
  Mat2 P00, P01, P02, P11, P12, P22;  ///< P01 = P_pv + P_vp etc. (symmetrised cross blocks)
  double q_jerk = 0.0;
};

CaTerms ca_terms(const Vec7& x, const Mat7& P, double q_jerk) {
  CaTerms c;
  c.p = x.segment<2>(0);
  c.v = x.segment<2>(2);
  c.a = x.segment<2>(4);
  c.P00 = P.block<2, 2>(0, 0);
  c.P11 = P.block<2, 2>(2, 2);
  c.P22 = P.block<2, 2>(4, 4);
  c.P01 = P.block<2, 2>(0, 2) + P.block<2, 2>(2, 0);
  c.P02 = P.block<2, 2>(0, 4) + P.block<2, 2>(4, 0);
  c.P12 = P.block<2, 2>(2, 4) + P.block<2, 2>(4, 2);
  c.q_jerk = q_jerk;
  return c;
}

/// The CT mode's sigma-point summaries (imm_reach.hpp). With Dx_i = x_i - sum Wm x: the 2x2
/// moments M_xy = sum Wm Dx_i Dy_i^T of p, v, a; the rotation terms c_v = |omega_i| |v_i|,
/// c_a = |omega_i| |a_i| (|eps_i| <= c_v I_A + c_a I_AB) and their Wm-means g_v, g_a; the form
/// sum Wm eps_i^2 <= E_vv I_A^2 + 2 E_va I_A I_AB + E_aa I_AB^2; the centre point's extra weight
/// w0 = Wc_0 - Wm_0 and its coefficients. False when the weights are not those of the
/// unscented transform (Wm >= 0, Wc_i = Wm_i for i > 0, Wc_0 >= Wm_0) or a value not finite.
struct CtTerms {
  Vec2 P_bar, V_bar, A_bar;
  Mat2 Mpp, Mpv, Mpa, Mvv, Mva, Maa;  ///< Mpv etc.: M + M^T (symmetrised cross moments)
  double g_v = 0.0, g_a = 0.0, E_vv = 0.0, E_va = 0.0, E_aa = 0.0;
  double w0 = 0.0, c_v0 = 0.0, c_a0 = 0.0;
  double q_jerk = 0.0, q_omega = 0.0;
};

bool ct_terms(const Vec7& x, const Mat7& P, double q_jerk, double q_omega, CtTerms& c) {
  const UnscentedKalmanFilter<7> ukf(x, P, SigmaPointParams{});  // as ct_mode_position_horizon
  const auto S = ukf.sigma_points(x, P);                         // the same sigma points
  const auto& Wm = ukf.Wm();
  const auto& Wc = ukf.Wc();
  c.P_bar = c.V_bar = c.A_bar = Vec2::Zero();
  for (int i = 0; i < kS; ++i) {
    if (!(Wm(i) >= 0.0) || (i > 0 && Wc(i) != Wm(i)) || !(Wc(0) >= Wm(0))) return false;
    c.P_bar += Wm(i) * Vec2(S(0, i), S(1, i));
    c.V_bar += Wm(i) * Vec2(S(2, i), S(3, i));
    c.A_bar += Wm(i) * Vec2(S(4, i), S(5, i));
  }
  c.Mpp = c.Mpv = c.Mpa = c.Mvv = c.Mva = c.Maa = Mat2::Zero();
  for (int i = 0; i < kS; ++i) {
    const Vec2 v(S(2, i), S(3, i)), a(S(4, i), S(5, i));
    const Vec2 dp = Vec2(S(0, i), S(1, i)) - c.P_bar, dv = v - c.V_bar, da = a - c.A_bar;
    const double w = Wm(i);
    c.Mpp += w * dp * dp.transpose();
    c.Mpv += w * (dp * dv.transpose() + dv * dp.transpose());
    c.Mpa += w * (dp * da.transpose() + da * dp.transpose());
    c.Mvv += w * dv * dv.transpose();
    c.Mva += w * (dv * da.transpose() + da * dv.transpose());
    c.Maa += w * da * da.transpose();
    const double cv = std::abs(S(6, i)) * v.norm(), ca = std::abs(S(6, i)) * a.norm();
    c.g_v += w * cv;
    c.g_a += w * ca;
    c.E_vv += w * cv * cv;
    c.E_va += w * cv * ca;
    c.E_aa += w * ca * ca;
    if (i == 0) c.c_v0 = cv, c.c_a0 = ca;
  }
  c.w0 = Wc(0) - Wm(0);
  c.q_jerk = q_jerk;
  c.q_omega = q_omega;
  return std::isfinite(c.Mpp.sum() + c.Mpv.sum() + c.Mpa.sum() + c.Mvv.sum() + c.Mva.sum() +
                       c.Maa.sum() + c.g_v + c.g_a + c.E_vv + c.E_va + c.E_aa + c.w0) &&
         c.P_bar.allFinite() && c.V_bar.allFinite() && c.A_bar.allFinite();
}

/// Largest eigenvalue of a symmetric 2x2 (of its symmetric part).
double lambda_max(const Mat2& C) {
  const double b = 0.5 * (C(0, 1) + C(1, 0)), h = 0.5 * (C(0, 0) - C(1, 1));
  return 0.5 * (C(0, 0) + C(1, 1)) + std::sqrt(h * h + b * b);
}

/// One mode at one sample: reference point, radius of the mean around it, eigenvalue bound.
struct ModeSample {
  Vec2 ref;
  double e = 0.0, lam = 0.0;
};

/// The CT mode at tau (imm_reach.hpp): every sigma point is p_i + tau v_i + I_B a_i (its flow
/// without rotation: in the co-rotating frame its velocity is v_i + B a_i) plus eps_i, the
/// rotation's share, |eps_i| <= |omega_i| (|v_i| I_A + |a_i| I_AB). The covariance
/// sum Wm d d^T + w0 d_0 d_0^T + noise has, along any unit u, at most
/// (sqrt(lambda_max(L)) + sqrt(sum Wm eps_i^2))^2 + w0 (|eps_0| + e)^2 + noise, L the linear
/// part's 2x2 (the Wm-covariance about ref is >= the one about its mean).
ModeSample ct_sample(const CtTerms& c, const TimeFns& tf, double tau, std::size_t k) {
  const double IB = tf.IB[k], IA = tf.IA[k], IAB = tf.IAB[k];
  ModeSample s;
  s.ref = c.P_bar + tau * c.V_bar + IB * c.A_bar;
  s.e = c.g_v * IA + c.g_a * IAB;
  const Mat2 L = c.Mpp + tau * c.Mpv + IB * c.Mpa + (tau * tau) * c.Mvv + (tau * IB) * c.Mva +
                 (IB * IB) * c.Maa;
  const double eps2 = std::max(0.0, IA * IA * c.E_vv + 2.0 * IA * IAB * c.E_va + IAB * IAB * c.E_aa);
  const double r = std::sqrt(std::max(0.0, lambda_max(L))) + std::sqrt(eps2);
  const double d0 = c.c_v0 * IA + c.c_a0 * IAB + s.e;
  s.lam = r * r + c.w0 * d0 * d0;
  if (k > 0) {  // white jerk + turn-rate noise: q_jerk t5 + q_omega t5 |mean v|^2
    const double B = tf.B[k], A = tf.A[k];
    // |sum Wm R(Phi_i) u_i|, u_i = v_i + B a_i: at most |u_bar| + sum Wm |Phi_i| |u_i|, and at
    // most sum Wm |u_i| <= sqrt(|u_bar|^2 + trace(cov u)) (Cauchy-Schwarz, sum Wm = 1)
    const Vec2 u_bar = c.V_bar + B * c.A_bar;
    const double tr_u = std::max(0.0, c.Mvv.trace() + B * c.Mva.trace() + B * B * c.Maa.trace());
    const double vmax = std::min(u_bar.norm() + A * (c.g_v + B * c.g_a),
                                 std::sqrt(u_bar.squaredNorm() + tr_u));
    s.lam += c.q_jerk * tf.t5[k] + c.q_omega * tf.t5[k] * vmax * vmax;
  }
  return s;
}

/// Largest eigenvalue of the symmetric 2x2 [[c00, c01], [c01, c11]].
double lambda_max2(double c00, double c01, double c11) {
  const double h = 0.5 * (c00 - c11);
  return 0.5 * (c00 + c11) + std::sqrt(h * h + c01 * c01);
}

/// The CA mode at sample k: reference point (its exact mean) and the exact 2x2 covariance
/// H P H^T + q_jerk tau^5/20 I (entries c00, c01, c11).
struct CaSample {
  Vec2 ref;
  double c00 = 0.0, c01 = 0.0, c11 = 0.0;
};

CaSample ca_exact(const CaTerms& c, const TimeFns& tf, double tau, std::size_t k) {
  const double g = tf.g[k];
  CaSample s;
  s.ref = c.p + tau * c.v + g * c.a;
  const Mat2 C = c.P00 + tau * c.P01 + g * c.P02 + (tau * tau) * c.P11 + (tau * g) * c.P12 +
                 (g * g) * c.P22;
  const double q = c.q_jerk * tf.q5[k];
  s.c00 = C(0, 0) + q;
  s.c11 = C(1, 1) + q;
  s.c01 = 0.5 * (C(0, 1) + C(1, 0));
  return s;
}

/// The CA mode as a ModeSample: its exact mean, no radius, and the Gershgorin bound
/// max(c00, c11) + |c01| on lambda_max (cheap; the pairs' envelope uses ca_exact itself).
ModeSample ca_sample(const CaTerms& c, const TimeFns& tf, double tau, std::size_t k) {
  const CaSample x = ca_exact(c, tf, tau, k);
  ModeSample s;
  s.ref = x.ref;
  s.lam = std::max(x.c00, x.c11) + std::abs(x.c01);
  return s;
}

/// Minimum over s in [0, 1] of |d0 + s (d1 - d0)| (fence.cpp's segment_min).
double segment_min(const Vec2& d0, const Vec2& d1) {
  const Vec2 dd = d1 - d0;
  const double a = dd.squaredNorm();
  const double s = a > 0.0 ? std::clamp(-d0.dot(dd) / a, 0.0, 1.0) : 0.0;
  return (d0 + s * dd).norm();
}

double decay(double dt_s, double tau_s) { return tau_s > 0.0 ? std::exp(-dt_s / tau_s) : 1.0; }

/// closest_approach's segment k-1..k against env (k >= 1), minus this bound's round-off.
double segment_bound(const PredictedTrajectory& self, const PredictionEnvelope& env,
                     std::size_t k, double sigma_scale) {
  const Vec2 r0 = env.ref_m[k - 1] - self.mean_m[k - 1], r1 = env.ref_m[k] - self.mean_m[k];
  const double d = segment_min(r0, r1) - std::max(env.e_m[k], env.e_m[k - 1]) -
                   sigma_scale * std::sqrt(std::max(env.lambda_m2[k], env.lambda_m2[k - 1]));
  const double scale = 1.0 + env.ref_m[k].norm() + self.mean_m[k].norm() +
                       env.ref_m[k - 1].norm() + self.mean_m[k - 1].norm();
  return d - kRelMargin * scale;
}

/// Sets the envelope's time base and sizes, and the horizon's mode weights mu_k = mu_k-1 Pi(dt)
/// (k = 0..n-1, mode_transition of imm.hpp for two modes; as turn_track_trajectory_into) into
/// mu0 / mu1 (one mode: mu0 = mu[0], mu1 = 0 throughout).
void start_envelope(const double mu_in[2], std::size_t M, const TrackManagerParams& p,
                    double t0_s, double dt, std::size_t n, PredictionEnvelope& env,
                    std::vector<double>& mu0, std::vector<double>& mu1) {
  double Pi[2][2] = {{1.0, 0.0}, {0.0, 1.0}};
  if (M == 2) {
    const double s0 = std::exp(-dt / p.sojourn_ca_s), s1 = std::exp(-dt / p.sojourn_ct_s);
    Pi[0][0] = s0, Pi[0][1] = 1.0 - s0, Pi[1][0] = 1.0 - s1, Pi[1][1] = s1;
  }
  env.t0_s = t0_s;
  env.dt_s = dt;
  env.ref_m.resize(n);
  env.e_m.resize(n);
  env.lambda_m2.resize(n);
  mu0.resize(n);
  mu1.resize(n);
  double mu[2] = {mu_in[0], mu_in[1]};
  for (std::size_t k = 0; k < n; ++k) {
    if (k > 0 && M == 2) {
      const double m0 = mu[0] * Pi[0][0] + mu[1] * Pi[1][0];
      const double m1 = mu[0] * Pi[0][1] + mu[1] * Pi[1][1];
      mu[0] = m0, mu[1] = m1;
    }
    mu0[k] = mu[0];
    mu1[k] = mu[1];
  }
}

/// The envelopes' inputs: a horizon (n > 0, finite t0, dt > 0) of an IMM (M = 2: CA + CT) or CT
/// (M = 1) track with M modes and finite non-negative weights mu (mu[1] = 0 for one mode).
/// False (no claim) otherwise.
bool envelope_inputs(const ImmState& st, const TrackManagerParams& p, double t0_s, double dt,
                     std::size_t n, std::size_t& M, double mu[2]) {
  if (n == 0 || p.model == TrackModel::CA || !(dt > 0.0) || !std::isfinite(dt) ||
      !std::isfinite(t0_s))
    return false;
  M = p.model == TrackModel::CT ? 1 : 2;  // modes CA + CT, or CT alone
  if (st.x.size() != M || st.P.size() != M || st.mu.size() != M) return false;
  mu[0] = st.mu[0], mu[1] = M == 2 ? st.mu[1] : 0.0;
  return mu[0] >= 0.0 && mu[1] >= 0.0 && std::isfinite(mu[0] + mu[1]);
}

bool linear_envelope(const ImmState& st, const TrackManagerParams& p, double t0_s, double dt,
                     std::size_t n, PredictionEnvelope& env, const EnvelopeProbe* probe,
                     bool* promising) {
  std::size_t M = 0;
  double mu[2];
  if (!envelope_inputs(st, p, t0_s, dt, n, M, mu)) return false;
  CaTerms ca;
  CtTerms ct;
  if (M == 2) ca = ca_terms(st.x[0], st.P[0], p.q_jerk);
  if (!ct_terms(st.x[M - 1], st.P[M - 1], p.ct_q_jerk, p.q_omega, ct)) return false;
  if (M == 2 && !(ca.p.allFinite() && ca.v.allFinite() && ca.a.allFinite())) return false;
  const double tau_a = p.horizon_tau_acc_s > 0.0 ? p.horizon_tau_acc_s : HUGE_VAL;
  const TimeFns& tf = time_fns(dt, tau_a, decay(dt, p.horizon_tau_acc_s),
                               decay(dt, p.horizon_tau_omega_s), n);
  const double v_max = std::max(ct.V_bar.norm() + ct.g_v, M == 2 ? ca.v.norm() : 0.0) +
                       std::sqrt(ct.Mvv.trace());
  const double a_max = std::max(ct.A_bar.norm() + ct.g_a, M == 2 ? ca.a.norm() : 0.0) +
                       std::sqrt(ct.Maa.trace());
  thread_local std::vector<double> mu0, mu1;
  start_envelope(mu, M, p, t0_s, dt, n, env, mu0, mu1);
  auto sample = [&](std::size_t k) {
    const double tau = dt * double(k);
    const double w[2] = {mu0[k], mu1[k]};
    ModeSample ms[2];
    if (M == 2) ms[0] = ca_sample(ca, tf, tau, k);
    ms[M - 1] = ct_sample(ct, tf, tau, k);
    Vec2 ref = Vec2::Zero();
    double e = 0.0, G = 0.0;
    for (std::size_t j = 0; j < M; ++j) {
      ref += w[j] * ms[j].ref;
      e += w[j] * ms[j].e;
    }
    if (M == 1) {
      G = w[0] * ms[0].lam;  // one mode: the mixture's spread term is exactly 0
    } else {
      for (std::size_t j = 0; j < M; ++j) {
        const double d = (ms[j].ref - ref).norm() + ms[j].e + e;
        G += w[j] * (ms[j].lam + d * d);
      }
    }
    // round-off of the horizon's and these sums: a relative margin on every term
    const double scale = 1.0 + ref.norm() + e + std::sqrt(G) + tau * v_max + tau * tau * a_max;
    if (!(scale <= kMaxMagnitude) || !ref.allFinite()) return false;
    env.ref_m[k] = ref;
    env.e_m[k] = e + kRelMargin * scale;
    env.lambda_m2[k] = G * (1.0 + kRelMargin) + kRelMargin;
    return true;
  };
  if (probe && n >= 2 && probe->self && probe->self->size() >= n) {  // the last segment first
    if (!sample(n - 2) || !sample(n - 1)) return false;
    if (!(segment_bound(*probe->self, env, n - 1, probe->sigma_scale) > probe->beyond_m)) {
      // worth the pairs' bound (about 1.4x tighter in sigma, docs fifth pass)?
      if (promising)
        *promising = segment_bound(*probe->self, env, n - 1, kPairsGate * probe->sigma_scale) >
                     probe->beyond_m;
      return false;
    }
  }
  for (std::size_t k = 0; k < n; ++k)
    if (!sample(k)) return false;
  return true;
}

/// The pairs' envelope (docs, fifth pass): the CT mode by ct_reach.hpp, the CA mode's exact
/// 2x2 covariance, the mixture's spread as a matrix.
bool pairs_envelope(const ImmState& st, const TrackManagerParams& p, double t0_s, double dt,
                    std::size_t n, PredictionEnvelope& env, const EnvelopeProbe* probe) {
  std::size_t M = 0;
  double mu[2];
  if (!envelope_inputs(st, p, t0_s, dt, n, M, mu)) return false;
  CaTerms ca;
  if (M == 2) ca = ca_terms(st.x[0], st.P[0], p.q_jerk);
  if (M == 2 && !(ca.p.allFinite() && ca.v.allFinite() && ca.a.allFinite())) return false;
  // the CT mode: ct_reach.hpp (pairs of sigma points about the centre's flow)
  thread_local std::vector<CtSampleBound> ct;
  CtReachScale cs;
  const bool probing = probe && n >= 2 && probe->self && probe->self->size() >= n;
  if (!ct_mode_bounds(st.x[M - 1], Mat7(st.P[M - 1]), p.ct_q_jerk, p.q_omega,
                      decay(dt, p.horizon_tau_acc_s), decay(dt, p.horizon_tau_omega_s), dt, n,
                      kCtExactPairRotation, ct, cs))
    return false;
  const double tau_a = p.horizon_tau_acc_s > 0.0 ? p.horizon_tau_acc_s : HUGE_VAL;
  const TimeFns& tf = time_fns(dt, tau_a, decay(dt, p.horizon_tau_acc_s),
                               decay(dt, p.horizon_tau_omega_s), n);
  const double v_max = std::max(cs.v_max, M == 2 ? ca.v.norm() : 0.0);
  const double a_max = std::max(cs.a_max, M == 2 ? ca.a.norm() : 0.0);
  thread_local std::vector<double> mu0, mu1;
  start_envelope(mu, M, p, t0_s, dt, n, env, mu0, mu1);
  auto sample = [&](std::size_t k) {
    const double tau = dt * double(k);
    const CtSampleBound& b = ct[k];
    Vec2 ref = b.ref_m;
    double e = b.e_m;
    double G = std::max(0.0, lambda_max2(b.c00, b.c01, b.c11)) + b.slack_m2;  // one mode
    if (M == 2) {  // mixture (docs, fifth pass): D_j = ref_j - ref, s_e^2 = sum mu_j (e_j + e)^2
      const CaSample c = ca_exact(ca, tf, tau, k);
      const double w0 = mu0[k], w1 = mu1[k];
      ref = w0 * c.ref + w1 * b.ref_m;
      e = w1 * b.e_m;
      const Vec2 D0 = c.ref - ref, D1 = b.ref_m - ref;
      const double d00 = w0 * D0.x() * D0.x() + w1 * D1.x() * D1.x();
      const double d01 = w0 * D0.x() * D0.y() + w1 * D1.x() * D1.y();
      const double d11 = w0 * D0.y() * D0.y() + w1 * D1.y() * D1.y();
      const double se = std::sqrt(w0 * e * e + w1 * (b.e_m + e) * (b.e_m + e));
      const double lamD = std::max(0.0, lambda_max2(d00, d01, d11));
      G = std::max(0.0, lambda_max2(w0 * c.c00 + w1 * b.c00 + d00, w0 * c.c01 + w1 * b.c01 + d01,
                                    w0 * c.c11 + w1 * b.c11 + d11)) +
          w1 * b.slack_m2 + 2.0 * se * std::sqrt(lamD) + se * se;
    }
    // round-off of the horizon's and these sums (docs, fifth pass): on the mean radius and on
    // the standard deviation, relative to the magnitudes involved
    const double scale = 1.0 + ref.norm() + e + std::sqrt(G) + tau * v_max + tau * tau * a_max +
                         tau * tau * v_max * cs.w_max;
    if (!(scale <= kMaxMagnitude) || !ref.allFinite()) return false;
    const double sigma = std::sqrt(G) + kRelMargin * scale;
    env.ref_m[k] = ref;
    env.e_m[k] = e + kRelMargin * scale;
    env.lambda_m2[k] = sigma * sigma * (1.0 + kRelMargin) + kRelMargin;
    return true;
  };
  if (probing) {  // the last segment first (the largest uncertainty fails first)
    if (!sample(n - 2) || !sample(n - 1)) return false;
    if (!(segment_bound(*probe->self, env, n - 1, probe->sigma_scale) > probe->beyond_m))
      return false;
  }
  for (std::size_t k = 0; k < n; ++k)
    if (!sample(k)) return false;
  return true;
}

}  // namespace

bool imm_prediction_envelope(const ImmState& s, const TrackManagerParams& p, double t0_s,
                             double dt_s, std::size_t n, PredictionEnvelope& env,
                             const EnvelopeProbe* probe, EnvelopeMethod method) {
  try {
    bool promising = false;  // the linear envelope first (cheap); the pairs' when it may pay
    if (probe) {
      return linear_envelope(s, p, t0_s, dt_s, n, env, probe, &promising) ||
             (promising && pairs_envelope(s, p, t0_s, dt_s, n, env, probe));
    }
    return method == EnvelopeMethod::Linear
               ? linear_envelope(s, p, t0_s, dt_s, n, env, nullptr, nullptr)
               : pairs_envelope(s, p, t0_s, dt_s, n, env, nullptr);
  } catch (const std::exception&) {
    return false;  // e.g. P not positive definite: the prediction itself throws, no claim here
  }
}

double envelope_closest_approach_lower_bound(const PredictedTrajectory& self,
                                             const PredictionEnvelope& env, double sigma_scale) {
  const std::size_t n = std::min(self.size(), env.size());
  if (n == 0 || !(sigma_scale >= 0.0) || !std::isfinite(sigma_scale) ||
      std::abs(self.t0_s - env.t0_s) > 1e-9 || std::abs(self.dt_s - env.dt_s) > 1e-12)
    return 0.0;
  double bound = HUGE_VAL, scale = 1.0;
  Vec2 rel_prev = Vec2::Zero();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 rel = env.ref_m[k] - self.mean_m[k];
    const double d =
        k == 0 ? rel.norm() - env.e_m[0] - sigma_scale * std::sqrt(env.lambda_m2[0])
               : segment_min(rel_prev, rel) - std::max(env.e_m[k], env.e_m[k - 1]) -
                     sigma_scale * std::sqrt(std::max(env.lambda_m2[k], env.lambda_m2[k - 1]));
    bound = std::min(bound, d);
    scale = std::max(scale, env.ref_m[k].norm() + self.mean_m[k].norm());
    rel_prev = rel;
  }
  bound -= kRelMargin * scale;  // this function's own round-off
  return std::isfinite(bound) ? std::max(0.0, bound) : 0.0;
}

}  // namespace uvswarm
