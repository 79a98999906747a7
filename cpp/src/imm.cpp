/// @file imm.cpp
/// @brief The IMM cycle of imm.hpp (predict with mixing, update with mode likelihoods): the
/// one place the 7-state unscented mode filters are instantiated (README "Install time").
#include "uvswarm/imm.hpp"

#include <algorithm>
#include <cmath>

#include "uvswarm/range_bearing_memo.hpp"

namespace uvswarm {

/// IMM time update by dt with transition matrix Pi (M x M, rows sum to 1). Transactional.
void imm_predict(ImmState& s, const std::vector<ModeModel>& modes, const Eigen::MatrixXd& Pi,
                 double dt_s, const SigmaPointParams& sp) {
  const std::size_t M = s.x.size();
  UVSWARM_CHECK(modes.size() == M && std::size_t(Pi.rows()) == M && std::size_t(Pi.cols()) == M,
                "IMM: " << M << " modes, " << modes.size() << " models, Pi " << Pi.rows() << "x"
                        << Pi.cols());
  check_nonnegative("dt_s", dt_s);
  ImmState out = s;
  for (std::size_t j = 0; j < M; ++j) {
    double cbar = 0.0;
    for (std::size_t i = 0; i < M; ++i) cbar += Pi(long(i), long(j)) * s.mu[i];
    Vec7 x0 = Vec7::Zero();
    double w[kMaxImmModes] = {};
    for (std::size_t i = 0; i < M; ++i) {
      w[i] = cbar > 0.0 ? Pi(long(i), long(j)) * s.mu[i] / cbar : (i == j ? 1.0 : 0.0);
      x0 += w[i] * s.x[i];
    }
    Mat7 P0 = Mat7::Zero();
    for (std::size_t i = 0; i < M; ++i) {
      const Vec7 d = s.x[i] - x0;
      P0 += w[i] * (d * d.transpose() + Mat7(s.P[i]));
    }
    out.mu[j] = cbar;
    if (dt_s == 0.0) {
      out.x[j] = x0;
      out.P[j] = symmetrised(P0);
      continue;
    }
    UnscentedKalmanFilter<7> f(x0, P0, sp);
    const ModeModel& m = modes[j];
    f.predict([&m, dt_s](const Vec7& x) { return m.fx(x, dt_s); }, m.Q(dt_s), LinearHooks{}, true);
    out.x[j] = f.x();
    out.P[j] = f.P();
  }
  s = out;
}

namespace {

/// Posterior mode probabilities mu_j ∝ mu_j L_j computed from log mu_j + log L_j (the fallback
/// of imm_update_impl when the direct products underflow); writes them into `out`, stores it in
/// `s` and returns log sum_j mu_j L_j. Throws only when no mode has a finite weight (NaN
/// likelihoods or all mu_j = 0), which is a failed filter, not an underflow.
double log_domain_mode_update(ImmState& s, ImmState& out, const double* ll) {
  const std::size_t K = s.x.size();
  double lw[kMaxImmModes] = {};
  double m = -HUGE_VAL;
  for (std::size_t j = 0; j < K; ++j) {
    lw[j] = s.mu[j] > 0.0 ? std::log(s.mu[j]) + ll[j] : -HUGE_VAL;
    if (lw[j] > m) m = lw[j];
  }
  UVSWARM_CHECK_DOMAIN(std::isfinite(m), "IMM: every mode has zero probability");
  double sum = 0.0;
  for (std::size_t j = 0; j < K; ++j) sum += std::exp(lw[j] - m);
  for (std::size_t j = 0; j < K; ++j) out.mu[j] = std::exp(lw[j] - m) / sum;
  s = out;
  return m + std::log(sum);
}

/// IMM measurement update with `model` (measurement_models.hpp: any model reading the first
/// entries of the common state). Returns the log-likelihood log sum_j mu_j L_j.
template <int M, class Meas>
double imm_update_impl(ImmState& s, const Eigen::Matrix<double, M, 1>& z,
                       const Eigen::Matrix<double, M, M>& R, const Meas& model,
                       const SigmaPointParams& sp) {
  const std::size_t K = s.x.size();
  ImmState out = s;
  double ll[kMaxImmModes] = {};
  double ll_max = -HUGE_VAL;
  for (std::size_t j = 0; j < K; ++j) {
    UnscentedKalmanFilter<7> f(s.x[j], s.P[j], sp);
    const Meas mode_model = model;  // a fresh copy per mode (RangeBearingMemo2's memo)
    const double nis = f.update(z, R, mode_model);
    ll[j] = -0.5 * (nis + f.last_log_det_S() + double(M) * std::log(kTwoPi));
    ll_max = std::max(ll_max, ll[j]);
    out.x[j] = f.x();
    out.P[j] = f.P();
  }
  double sum = 0.0;
  for (std::size_t j = 0; j < K; ++j) sum += s.mu[j] * std::exp(ll[j] - ll_max);
  if (sum > 0.0 && std::isfinite(sum)) {
    for (std::size_t j = 0; j < K; ++j) out.mu[j] = s.mu[j] * std::exp(ll[j] - ll_max) / sum;
    s = out;
    return ll_max + std::log(sum);
  }
  // Every product mu_j L_j / L_max underflowed: the most likely mode had (almost) zero prior
  // weight and the others are e^-709 less likely. Same posterior, in the log domain.
  return log_domain_mode_update(s, out, ll);
}

}  // namespace

double imm_update(ImmState& s, const Vec2& z, const Mat2& R, const PositionModel<2>& model,
                  const SigmaPointParams& sp) {
  return imm_update_impl(s, z, R, model, sp);
}
double imm_update(ImmState& s, const Eigen::Vector4d& z, const Eigen::Matrix4d& R,
                  const StateModel<2>& model, const SigmaPointParams& sp) {
  return imm_update_impl(s, z, R, model, sp);
}
double imm_update(ImmState& s, const Vec2& z, const Mat2& R, const RangeBearingModel<2>& model,
                  const SigmaPointParams& sp) {
  // bitwise model's update; the centre's repeated trig computed once (range_bearing_memo.hpp)
  return imm_update_impl(s, z, R, RangeBearingMemo2(model.observer_m), sp);
}
double imm_update(ImmState& s, const Eigen::Matrix<double, 1, 1>& z,
                  const Eigen::Matrix<double, 1, 1>& R, const RangeModel<2>& model,
                  const SigmaPointParams& sp) {
  return imm_update_impl(s, z, R, model, sp);
}

}  // namespace uvswarm
