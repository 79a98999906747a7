/// @file ct_horizon.cpp
/// @brief The CT mode's unscented horizon in structure-of-arrays form (ct_horizon.hpp).
#include "uvswarm/ct_horizon.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "uvswarm/ct_model.hpp"
#include "uvswarm/ukf.hpp"

namespace uvswarm {
namespace {

constexpr int kS = UnscentedKalmanFilter<7>::kS;  // 15 sigma points

/// The sigma points, one array per component of [px, py, vx, vy, ax, ay, omega].
struct SigmaSoA {
  double px[kS], py[kS], vx[kS], vy[kS], ax[kS], ay[kS], w[kS];
};

/// One sample of the flow for every sigma point: ModeModel::fx (CT) then the decays, with
/// exactly its operations (imm.hpp): theta = omega T, S1, S2 of turn_integrals (its closed
/// form in a loop without branches, which vectorises, its series where it takes it), p += S1 v0 + S2 a0, v = R(theta)(v0 + T a0), a = R(theta) a0, then a *= f_a,
/// omega *= f_w. The sines and cosines from libm, so the result is the generic horizon's bit
/// for bit.
/// rep[i] <= i is the first sigma point whose turn rate has the bits of point i's (sixth pass):
/// its angle, sine and cosine are then the same numbers, computed once.
/// rep null: every turn rate differs (the common case keeps its plain loop).
void flow(SigmaSoA& X, const int* rep, double T, double f_a, double f_w) {
  double th[kS], c[kS], s[kS];
  for (int i = 0; i < kS; ++i) th[i] = X.w[i] * T;
  if (!rep) {
    for (int i = 0; i < kS; ++i) {
      c[i] = std::cos(th[i]);
      s[i] = std::sin(th[i]);
    }
  } else {
    std::fill(c, c + kS, 0.0);  // (rep[i] <= i: every entry is written below)
    std::fill(s, s + kS, 0.0);
    for (int i = 0; i < kS; ++i) {
      if (rep[i] == i) {
        c[i] = std::cos(th[i]);
        s[i] = std::sin(th[i]);
      } else {
        c[i] = c[rep[i]];
        s[i] = s[rep[i]];
      }
    }
  }
  // turn_integrals (ct_model.hpp): the closed form for every point (an unconditional loop
  // vectorises), then the Taylor series of turn_integrals itself where |theta| < 1e-3
  double ti[4][kS];
  for (int i = 0; i < kS; ++i) {
    const double w = X.w[i];
    ti[0][i] = s[i] / w;
    ti[1][i] = (1.0 - c[i]) / w;
    ti[2][i] = T * s[i] / w + (c[i] - 1.0) / (w * w);
    ti[3][i] = -T * c[i] / w + s[i] / (w * w);
  }
  for (int i = 0; i < kS; ++i) {
    if (std::abs(th[i]) < 1e-3) {
      const TurnIntegrals r = turn_integrals(X.w[i], T, s[i], c[i]);
      ti[0][i] = r.c1;
      ti[1][i] = r.s1;
      ti[2][i] = r.c2;
      ti[3][i] = r.s2;
    }
  }
  for (int i = 0; i < kS; ++i) {
    const double c1 = ti[0][i], s1 = ti[1][i], c2 = ti[2][i], s2 = ti[3][i];
    const double vx = X.vx[i], vy = X.vy[i], ax = X.ax[i], ay = X.ay[i];
    const double s1x = c1 * vx - s1 * vy, s1y = s1 * vx + c1 * vy;
    const double s2x = c2 * ax - s2 * ay, s2y = s2 * ax + c2 * ay;
    X.px[i] += s1x + s2x;
    X.py[i] += s1y + s2y;
    const double ux = vx + T * ax, uy = vy + T * ay;
    X.vx[i] = c[i] * ux - s[i] * uy;
    X.vy[i] = s[i] * ux + c[i] * uy;
    X.ax[i] = (c[i] * ax - s[i] * ay) * f_a;
    X.ay[i] = (s[i] * ax + c[i] * ay) * f_a;
    X.w[i] *= f_w;
  }
}

}  // namespace

void ct_mode_position_horizon(const Vec7& x, const Mat7& P, double f_a, double f_w,
                              double dt_s, std::size_t n, std::vector<Vec2>& mean_m,
                              std::vector<Mat2>& cov_m2, std::vector<Vec2>& mean_v) {
  const UnscentedKalmanFilter<7> ukf(x, P, SigmaPointParams{});  // validates P, the weights
  const auto S = ukf.sigma_points(x, P);
  const auto& Wm = ukf.Wm();
  const auto& Wc = ukf.Wc();
  SigmaSoA X;
  for (int i = 0; i < kS; ++i) {
    X.px[i] = S(0, i);
    X.py[i] = S(1, i);
    X.vx[i] = S(2, i);
    X.vy[i] = S(3, i);
    X.ax[i] = S(4, i);
    X.ay[i] = S(5, i);
    X.w[i] = S(6, i);
  }
  // Points with bitwise-equal turn rates stay equal (every flow multiplies by the same f_w):
  // their sines and cosines are shared (issue 10, sixth pass; ω uncorrelated with a column of
  // the Cholesky factor gives such pairs). Bits, not ==: +0 and -0 have different sines.
  int rep[kS];
  bool shared = false;
  for (int i = 0; i < kS; ++i) {
    rep[i] = i;
    for (int j = 0; j < i; ++j)
      if (std::memcmp(&X.w[j], &X.w[i], sizeof(double)) == 0) {
        rep[i] = j;
        shared = true;
        break;
      }
  }
  const int* rep_or_null = shared ? rep : nullptr;
  mean_m.resize(n);
  cov_m2.resize(n);
  mean_v.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    if (k > 0) flow(X, rep_or_null, dt_s, f_a, f_w);
    // the moments as horizon.hpp accumulates them with Eigen (m += Wm_i x_i from zero;
    // c += (Wc_i d) d^T, entry (r, s) = (Wc_i d_r) d_s; then (c + c^T) / 2), scalar
    double m0 = 0.0, m1 = 0.0, u0 = 0.0, u1 = 0.0;
    for (int i = 0; i < kS; ++i) {
      m0 += Wm(i) * X.px[i];
      m1 += Wm(i) * X.py[i];
      u0 += Wm(i) * X.vx[i];
      u1 += Wm(i) * X.vy[i];
    }
    double c00 = 0.0, c01 = 0.0, c10 = 0.0, c11 = 0.0;
    for (int i = 0; i < kS; ++i) {
      const double d0 = X.px[i] - m0, d1 = X.py[i] - m1;
      const double w0 = Wc(i) * d0, w1 = Wc(i) * d1;
      c00 += w0 * d0;
      c10 += w1 * d0;
      c01 += w0 * d1;
      c11 += w1 * d1;
    }
    mean_m[k] = Vec2(m0, m1);
    Mat2& ck = cov_m2[k];
    ck(0, 0) = 0.5 * (c00 + c00);
    ck(1, 0) = 0.5 * (c10 + c01);
    ck(0, 1) = 0.5 * (c01 + c10);
    ck(1, 1) = 0.5 * (c11 + c11);
    mean_v[k] = Vec2(u0, u1);
  }
}

}  // namespace uvswarm
