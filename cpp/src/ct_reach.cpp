/// @file ct_reach.cpp
/// @brief The CT mode's horizon bound by pairs of sigma points about the centre's flow
/// (ct_reach.hpp; docs/algorithm.md "Performance, fifth pass").
#include "uvswarm/ct_reach.hpp"

#include <algorithm>
#include <cmath>

#include "uvswarm/ukf.hpp"

namespace uvswarm {
namespace {

constexpr int kN = 7;           // CT state: px, py, vx, vy, ax, ay, omega
constexpr int kPairs = kN;      // sigma points x0 +- d_j
constexpr int kSeriesTerms = 8;

/// A complex number x + i y standing for the rotation-scaling matrix [[x, -y], [y, x]] (the
/// 2x2 matrices of a coordinated turn commute and compose as complex numbers).
struct Cx {
  double x = 0.0, y = 0.0;
};
inline Cx operator+(Cx a, Cx b) { return {a.x + b.x, a.y + b.y}; }
inline Cx operator-(Cx a, Cx b) { return {a.x - b.x, a.y - b.y}; }
inline Cx operator*(Cx a, Cx b) { return {a.x * b.x - a.y * b.y, a.x * b.y + a.y * b.x}; }
inline Cx operator*(double s, Cx a) { return {s * a.x, s * a.y}; }
inline Cx times_i(Cx a) { return {-a.y, a.x}; }
inline double abs2(Cx a) { return a.x * a.x + a.y * a.y; }
inline double absc(Cx a) { return std::sqrt(abs2(a)); }

/// S_n = int_0^T s^n e^{i r s} ds for n = 0, 1 (and 2 when `second`), E = e^{i r T}: the
/// Taylor series where |r T| < 0.05 (8 terms: remainder below 1e-14 relative), else
/// integration by parts S0 = (E - 1) / (i r), S1 = (T E - S0) / (i r), S2 = (T^2 E - 2 S1) /
/// (i r) (cancellation below 1e-12 relative at |r T| >= 0.05). Both far inside the bound's
/// 1e-8 round-off margin (docs, fifth pass).
struct TurnMoments {
  Cx S0, S1, S2, E;
};
/// c_n[m] = 1 / (m! (m + n + 1)): S_n / T^(n+1) = sum_m c_n[m] (i th)^m.
struct SeriesCoef {
  double c[3][kSeriesTerms];
  SeriesCoef() {
    double f = 1.0;  // m!
    for (int m = 0; m < kSeriesTerms; ++m) {
      if (m > 0) f *= m;
      for (int q = 0; q < 3; ++q) c[q][m] = 1.0 / (f * (m + q + 1));
    }
  }
};
const SeriesCoef kCoef;

/// sum_m c[m] (i th)^m by Horner in th^2 (even m: real part, odd m: imaginary part).
inline Cx series(const double* c, double th, double t2) {
  const double re = c[0] - t2 * (c[2] - t2 * (c[4] - t2 * c[6]));
  const double im = th * (c[1] - t2 * (c[3] - t2 * (c[5] - t2 * c[7])));
  return {re, im};
}

/// e^{i th}: libm's, or its Taylor series where |th| < 0.05 (remainder below 3e-20).
inline Cx rotation(double th) {
  if (std::abs(th) >= 0.05) return {std::cos(th), std::sin(th)};
  const double t2 = th * th;
  return {1.0 - t2 * (0.5 - t2 * (1.0 / 24 - t2 * (1.0 / 720 - t2 / 40320))),
          th * (1.0 - t2 * (1.0 / 6 - t2 * (1.0 / 120 - t2 * (1.0 / 5040 - t2 / 362880))))};
}

/// E_given: e^{i r T} when the caller has it (a pair's from the centre's, by angle addition).
TurnMoments turn_moments(double r, double T, bool second, const Cx* E_given = nullptr) {
  TurnMoments m;
  const double th = r * T;
  if (std::abs(th) < 0.05) {  // no libm call: e^{i th} and the moments by their series
    const double t2 = th * th;
    m.E = E_given ? *E_given : rotation(th);
    m.S0 = T * series(kCoef.c[0], th, t2);
    m.S1 = (T * T) * series(kCoef.c[1], th, t2);
    if (second) m.S2 = (T * T * T) * series(kCoef.c[2], th, t2);
    return m;
  }
  m.E = E_given ? *E_given : rotation(th);
  const Cx inv_ir{0.0, -1.0 / r};  // 1 / (i r)
  m.S0 = (m.E - Cx{1.0, 0.0}) * inv_ir;
  m.S1 = (T * m.E - m.S0) * inv_ir;
  if (second) m.S2 = ((T * T) * m.E - 2.0 * m.S1) * inv_ir;
  return m;
}

/// Per-sample time functions at t_k = k dt: A_k, B_k, f_w^k, f_a^k, I_n = int_0^t A^n and
/// I_nB = int_0^t A^n B (n = 1..3; 3-point Gauss-Legendre per step, exact for these
/// polynomials of degree <= 4), t5 = pow(t, 5) / 20 (as imm_tracker.cpp). A per-thread memo.
struct CtTime {
  double dt = NAN, f_a = NAN, f_w = NAN;
  std::vector<double> A, B, phi, beta, I1, I2, I3, I1B, I2B, I3B, t5;
};
const CtTime& ct_time(double dt, double f_a, double f_w, std::size_t n) {
  thread_local CtTime m;
  if (m.dt == dt && m.f_a == f_a && m.f_w == f_w && m.A.size() >= n) return m;
  for (auto* v : {&m.A, &m.B, &m.phi, &m.beta, &m.I1, &m.I2, &m.I3, &m.I1B, &m.I2B, &m.I3B,
                  &m.t5})
    v->resize(n);
  const double gx[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)}, gw[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
  double A = 0.0, B = 0.0, phi = 1.0, beta = 1.0, I[6] = {0, 0, 0, 0, 0, 0};
  for (std::size_t k = 0; k < n; ++k) {
    const double t = dt * double(k);
    m.A[k] = A, m.B[k] = B, m.phi[k] = phi, m.beta[k] = beta;
    m.I1[k] = I[0], m.I2[k] = I[1], m.I3[k] = I[2], m.I1B[k] = I[3], m.I2B[k] = I[4];
    m.I3B[k] = I[5];
    m.t5[k] = std::pow(t, 5) / 20.0;
    for (int q = 0; q < 3; ++q) {
      const double s = 0.5 * dt * (1.0 + gx[q]), w = 0.5 * dt * gw[q];
      const double a = A + phi * s, b = B + beta * s;
      I[0] += w * a, I[1] += w * a * a, I[2] += w * a * a * a;
      I[3] += w * a * b, I[4] += w * a * a * b, I[5] += w * a * a * a * b;
    }
    A += phi * dt, B += beta * dt, phi *= f_w, beta *= f_a;
  }
  m.dt = dt, m.f_a = f_a, m.f_w = f_w;
  return m;
}

/// A pair's half-difference d_j split into the complex parts of p, v, a and the turn-rate
/// offset Delta_j, with the norms the remainders need.
struct Pair {
  Cx dp, dv, da;
  double dw = 0.0, sv = 0.0, sa = 0.0;
};

/// M, N of one turn rate along the samples (and their omega-derivatives for the centre):
/// per step k, with E_k = e^{i omega A_k}, r = omega f_w^k,
///   M += E_k S0, N += E_k (B_k S0 + f_a^k S1),
///   M' += i E_k (A_k S0 + f_w^k S1), N' += i E_k (A_k B_k S0 + (A_k f_a^k + f_w^k B_k) S1 +
///   f_w^k f_a^k S2).
struct TurnFlow {
  double omega = 0.0;
  Cx E{1.0, 0.0}, M, N, Mw, Nw;
  /// Step k -> k + 1; returns its rotation e^{i omega f_w^k dt}.
  Cx step(const CtTime& tm, std::size_t k, double dt, bool derivatives,
          const Cx* E_step = nullptr) {
    const TurnMoments s = turn_moments(omega * tm.phi[k], dt, derivatives, E_step);
    const double Ak = tm.A[k], Bk = tm.B[k], ph = tm.phi[k], be = tm.beta[k];
    M = M + E * s.S0;
    N = N + E * (Bk * s.S0 + be * s.S1);
    if (derivatives) {
      Mw = Mw + times_i(E * (Ak * s.S0 + ph * s.S1));
      Nw = Nw + times_i(E * ((Ak * Bk) * s.S0 + (Ak * be + ph * Bk) * s.S1 + (ph * be) * s.S2));
    }
    E = E * s.E;
    return s.E;
  }
};

double lambda_max2(double c00, double c01, double c11) {
  const double h = 0.5 * (c00 - c11);
  return 0.5 * (c00 + c11) + std::sqrt(h * h + c01 * c01);
}

/// The standard unscented weights (Wm_i = Wc_i = w for i > 0, Wm0 >= 0, sum Wm = 1).
bool standard_weights(const UnscentedKalmanFilter<kN>& ukf, double& w, double& c_h) {
  const auto& Wm = ukf.Wm();
  const auto& Wc = ukf.Wc();
  w = Wm(1);
  for (int i = 1; i < 2 * kN + 1; ++i)
    if (Wm(i) != w || Wc(i) != w) return false;
  if (!(w > 0.0) || !(Wm(0) >= 0.0) || !(std::abs(Wm(0) + 2 * kN * w - 1.0) <= 1e-12))
    return false;
  c_h = std::max(0.0, Wc(0) - Wm(0) - 1.0);  // the coefficient of h h^T (ct_reach.hpp)
  return std::isfinite(Wc(0));
}

/// The Taylor pairs' remainders as forms in the sample's time functions (precomputed per
/// track, so a sample costs O(1) whatever the number of pairs): with w2 = 2w,
///   sum w2 t_j^2 = x^T Qt x, x = (I3, I3B, I2, I2B)   (t_j = Dw^3 (I3 V + I3B Aa) / 6 +
///                                                      Dw^2 (I2 sv + I2B sa) / 2)
///   sum w2 e_j = h . y, sum w2 e_j^2 = y^T Qe y, y = (I2, I2B, I1, I1B)
///                                                   (e_j = Dw^2 (I2 V + I2B Aa) / 2 +
///                                                      Dw (I1 sv + I1B sa))
///   sum w2 ev_j = A^2 (k1 |u0| + k2 + B k3) + A (k4 + B k5)   (the velocity's even parts)
/// and PT = sum w2 d_j d_j^T for the linear part J PT J^T.
struct TaylorForms {
  Eigen::Matrix4d Qt = Eigen::Matrix4d::Zero(), Qe = Eigen::Matrix4d::Zero();
  Eigen::Vector4d h = Eigen::Vector4d::Zero();
  double k[5] = {0, 0, 0, 0, 0};
  Mat7 PT = Mat7::Zero();
};

void add_taylor_pair(const Vec7& d, const Pair& q, double w2, double v0n, double a0n,
                     TaylorForms& f) {
  const double Dw = std::abs(q.dw), V = v0n + q.sv, Aa = a0n + q.sa, D2 = Dw * Dw;
  const Eigen::Vector4d gt(D2 * Dw * V / 6.0, D2 * Dw * Aa / 6.0, 0.5 * D2 * q.sv, 0.5 * D2 * q.sa);
  const Eigen::Vector4d ge(0.5 * D2 * V, 0.5 * D2 * Aa, Dw * q.sv, Dw * q.sa);
  f.Qt += w2 * gt * gt.transpose();
  f.Qe += w2 * ge * ge.transpose();
  f.h += w2 * ge;
  f.k[0] += w2 * 0.5 * D2, f.k[1] += w2 * 0.5 * D2 * q.sv, f.k[2] += w2 * 0.5 * D2 * q.sa;
  f.k[3] += w2 * Dw * q.sv, f.k[4] += w2 * Dw * q.sa;
  f.PT += w2 * d * d.transpose();
}

/// The exactly flown pairs at one sample: sum (o o^T + e e^T) (entries X00, X01, X11), sum e_j
/// and the velocities' even parts sum ((v_j+ + v_j-)/2 - v_c) (ct_reach.hpp; times 2w by the
/// caller).
struct ExactSums {
  double X00 = 0.0, X01 = 0.0, X11 = 0.0;
  Cx eX, evX;
};
ExactSums exact_pair_sums(const Pair* ex, const TurnFlow* plus, const TurnFlow* minus, int n_ex,
                          const TurnFlow& centre, Cx v0, Cx a0, double Bk, Cx vc) {
  ExactSums r;
  for (int j = 0; j < n_ex; ++j) {
    const Pair& q = ex[j];
    const Cx Ms = 0.5 * (plus[j].M + minus[j].M), Md = 0.5 * (plus[j].M - minus[j].M);
    const Cx Ns = 0.5 * (plus[j].N + minus[j].N), Nd = 0.5 * (plus[j].N - minus[j].N);
    const Cx o = q.dp + Md * v0 + Ms * q.dv + Nd * a0 + Ns * q.da;
    const Cx e = (Ms - centre.M) * v0 + Md * q.dv + (Ns - centre.N) * a0 + Nd * q.da;
    r.X00 += o.x * o.x + e.x * e.x, r.X01 += o.x * o.y + e.x * e.y, r.X11 += o.y * o.y + e.y * e.y;
    r.eX = r.eX + e;
    const Cx vp = plus[j].E * (v0 + q.dv + Bk * (a0 + q.da));  // v_i(t) = E_i (v_i + B a_i)
    const Cx vm = minus[j].E * (v0 - q.dv + Bk * (a0 - q.da));
    r.evX = r.evX + (0.5 * (vp + vm) - vc);
  }
  return r;
}

/// Per-track constants of ct_mode_bounds' samples: the centre's p, v, a, the pair weight 2w,
/// the h h^T coefficient, the sigma points' velocity moments and the noise intensities.
struct TrackConsts {
  Cx p0, v0, a0;
  double w2 = 0.0, c_h = 0.0, Svv = 0.0, Sva = 0.0, Saa = 0.0, q_jerk = 0.0, q_omega = 0.0;
};

/// Sample k's process noise (k > 0): q_jerk t5 I + q_omega t5 (J vbar)(J vbar)^T, vbar the mean
/// velocity, added to the bound's matrix and slack.
void add_sample_noise(const TrackConsts& tc, const CtTime& tm, std::size_t k, Cx vc, Cx evX,
                      double ev, CtSampleBound& b) {
  const double Bk = tm.B[k];
  const double q = tc.q_omega * tm.t5[k];
  const double v_rms = std::sqrt(std::max(0.0, tc.Svv + 2.0 * Bk * tc.Sva + Bk * Bk * tc.Saa));
  const Cx vk = vc + tc.w2 * evX;  // |vbar - vk| <= dv (the Taylor pairs' even parts)
  const double dv = ev, vkn = absc(vk);
  b.c00 += tc.q_jerk * tm.t5[k], b.c11 += tc.q_jerk * tm.t5[k];
  if (vkn + dv < v_rms) {  // (u . J vbar)^2 <= (u . J vk)^2 + 2 dv |vk| + dv^2
    b.c00 += q * vk.y * vk.y, b.c01 -= q * vk.x * vk.y, b.c11 += q * vk.x * vk.x;
    b.slack_m2 += q * (2.0 * dv * vkn + dv * dv);
  } else {  // |vbar| <= sum Wm |v_i| <= v_rms
    b.slack_m2 += q * v_rms * v_rms;
  }
}

/// Sample k's bound from the centre's flow (with its omega-derivatives), the Taylor pairs'
/// forms and the exactly flown pairs' sums; J is the caller's dF/dx buffer (fixed entries set).
/// False when a value is not finite (no claim).
bool sample_bound(const TrackConsts& tc, const CtTime& tm, std::size_t k, const TurnFlow& centre,
                  const TaylorForms& tf, const ExactSums& xs, Eigen::Matrix<double, 2, kN>& J,
                  CtSampleBound& b) {
  const Cx v0 = tc.v0, a0 = tc.a0;
  const double w2 = tc.w2;
  const Cx D = centre.Mw * v0 + centre.Nw * a0;  // dF/domega at x0
  J(0, 2) = J(1, 3) = centre.M.x, J(0, 3) = -centre.M.y, J(1, 2) = centre.M.y;
  J(0, 4) = J(1, 5) = centre.N.x, J(0, 5) = -centre.N.y, J(1, 4) = centre.N.y;
  J(0, 6) = D.x, J(1, 6) = D.y;
  const Mat2 CL = J * tf.PT * J.transpose();  // the Taylor pairs' linear part
  const Eigen::Vector4d xt(tm.I3[k], tm.I3B[k], tm.I2[k], tm.I2B[k]);
  const Eigen::Vector4d ye(tm.I2[k], tm.I2B[k], tm.I1[k], tm.I1B[k]);
  const double sT = std::sqrt(std::max(0.0, xt.dot(tf.Qt * xt)));
  const double eT = tf.h.dot(ye), eT2 = std::max(0.0, ye.dot(tf.Qe * ye));
  const double Ak = tm.A[k], Bk = tm.B[k];
  const double u0n = absc(v0 + Bk * a0);
  const Cx vc = centre.E * (v0 + Bk * a0);  // the centre's velocity
  const double ev = Ak * Ak * (tf.k[0] * u0n + tf.k[1] + Bk * tf.k[2]) + Ak * (tf.k[3] + Bk * tf.k[4]);
  const Cx ref = tc.p0 + centre.M * v0 + centre.N * a0 + w2 * xs.eX;  // the centre's flow + ...
  const double H = w2 * absc(xs.eX) + eT;
  const double lamL = std::max(0.0, lambda_max2(CL(0, 0), 0.5 * (CL(0, 1) + CL(1, 0)), CL(1, 1)));
  b.c00 = CL(0, 0) + w2 * xs.X00, b.c01 = 0.5 * (CL(0, 1) + CL(1, 0)) + w2 * xs.X01;
  b.c11 = CL(1, 1) + w2 * xs.X11;
  b.slack_m2 = 2.0 * sT * std::sqrt(lamL) + sT * sT + eT2 + tc.c_h * H * H;
  if (k > 0) add_sample_noise(tc, tm, k, vc, xs.evX, ev, b);
  b.ref_m = Vec2(ref.x, ref.y);
  b.e_m = eT;
  return std::isfinite(b.c00 + b.c01 + b.c11 + b.slack_m2) && std::isfinite(eT) &&
         b.ref_m.allFinite();
}

}  // namespace

bool ct_mode_bounds(const Vec7& x, const Mat7& P, double q_jerk, double q_omega, double f_a,
                    double f_w, double dt_s, std::size_t n, double exact_rotation_rad,
                    std::vector<CtSampleBound>& out, CtReachScale& scale) {
  const UnscentedKalmanFilter<kN> ukf(x, P, SigmaPointParams{});  // as ct_mode_position_horizon
  const auto S = ukf.sigma_points(x, P);
  double w = 0.0, c_h = 0.0;
  if (!standard_weights(ukf, w, c_h) || !S.allFinite()) return false;
  const double w2 = 2.0 * w;
  const CtTime& tm = ct_time(dt_s, f_a, f_w, n);
  const double A_end = tm.A[n - 1] + tm.phi[n - 1] * dt_s;
  TrackConsts tc;
  tc.p0 = {x(0), x(1)}, tc.v0 = {x(2), x(3)}, tc.a0 = {x(4), x(5)};
  tc.w2 = w2, tc.c_h = c_h, tc.q_jerk = q_jerk, tc.q_omega = q_omega;
  const double v0n = absc(tc.v0), a0n = absc(tc.a0);
  scale = CtReachScale{};
  for (int i = 0; i < 2 * kN + 1; ++i) {  // sum Wm |v_i|^2, v_i . a_i, |a_i|^2
    const double wm = ukf.Wm()(i);
    const Vec2 v(S(2, i), S(3, i)), a(S(4, i), S(5, i));
    tc.Svv += wm * v.squaredNorm(), tc.Sva += wm * v.dot(a), tc.Saa += wm * a.squaredNorm();
    scale.v_max = std::max(scale.v_max, v.norm());
    scale.a_max = std::max(scale.a_max, a.norm());
    scale.w_max = std::max(scale.w_max, std::abs(S(6, i)));
  }
  Pair ex[kPairs];  // the exactly flown pairs
  TurnFlow centre, plus[kPairs], minus[kPairs];
  centre.omega = x(6);
  int n_ex = 0;
  TaylorForms tf;
  for (int j = 0; j < kPairs; ++j) {
    const Vec7 d = 0.5 * (S.col(1 + j) - S.col(1 + kN + j));
    Pair q;
    q.dp = {d(0), d(1)}, q.dv = {d(2), d(3)}, q.da = {d(4), d(5)}, q.dw = d(6);
    q.sv = absc(q.dv), q.sa = absc(q.da);
    if (!(std::abs(q.dw) * A_end > exact_rotation_rad)) {
      add_taylor_pair(d, q, w2, v0n, a0n, tf);
      continue;
    }
    plus[n_ex].omega = x(6) + q.dw;
    minus[n_ex].omega = x(6) - q.dw;
    ex[n_ex++] = q;
  }
  out.resize(n);
  Eigen::Matrix<double, 2, kN> J = Eigen::Matrix<double, 2, kN>::Zero();  // dF/dx at x0
  J(0, 0) = J(1, 1) = 1.0;
  for (std::size_t k = 0; k < n; ++k) {
    if (k > 0) {
      const Cx Ec = centre.step(tm, k - 1, dt_s, true);
      for (int j = 0; j < n_ex; ++j) {  // e^{i (w0 +- D) r} = e^{i w0 r} e^{+- i D r}
        const Cx Ed = rotation(ex[j].dw * tm.phi[k - 1] * dt_s);
        const Cx Ep = Ec * Ed, Em = Ec * Cx{Ed.x, -Ed.y};
        plus[j].step(tm, k - 1, dt_s, false, &Ep);
        minus[j].step(tm, k - 1, dt_s, false, &Em);
      }
    }
    const ExactSums xs = exact_pair_sums(ex, plus, minus, n_ex, centre, tc.v0, tc.a0, tm.B[k],
                                         centre.E * (tc.v0 + tm.B[k] * tc.a0));
    if (!sample_bound(tc, tm, k, centre, tf, xs, J, out[k])) return false;
  }
  return true;
}

}  // namespace uvswarm
