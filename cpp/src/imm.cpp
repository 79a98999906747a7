/// @file imm.cpp
/// @brief The IMM cycle of imm.hpp (predict with mixing, update with mode likelihoods): the
/// one place the 7-state unscented mode filters are instantiated (README "Install time").
#include "uvswarm/imm.hpp"

#include <algorithm>
#include <cmath>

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
    std::vector<double> w(M, 0.0);
    for (std::size_t i = 0; i < M; ++i) {
      w[i] = cbar > 0.0 ? Pi(long(i), long(j)) * s.mu[i] / cbar : (i == j ? 1.0 : 0.0);
      x0 += w[i] * s.x[i];
    }
    Mat7 P0 = Mat7::Zero();
    for (std::size_t i = 0; i < M; ++i) {
      const Vec7 d = s.x[i] - x0;
      P0 += w[i] * (d * d.transpose() + s.P[i]);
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

/// IMM measurement update with `model` (measurement_models.hpp: any model reading the first
/// entries of the common state). Returns the log-likelihood log sum_j mu_j L_j.
template <int M, class Meas>
double imm_update_impl(ImmState& s, const Eigen::Matrix<double, M, 1>& z,
                       const Eigen::Matrix<double, M, M>& R, const Meas& model,
                       const SigmaPointParams& sp) {
  const std::size_t K = s.x.size();
  ImmState out = s;
  std::vector<double> ll(K);
  double ll_max = -HUGE_VAL;
  for (std::size_t j = 0; j < K; ++j) {
    UnscentedKalmanFilter<7> f(s.x[j], s.P[j], sp);
    const double nis = f.update(z, R, model);
    ll[j] = -0.5 * (nis + f.last_log_det_S() + double(M) * std::log(kTwoPi));
    ll_max = std::max(ll_max, ll[j]);
    out.x[j] = f.x();
    out.P[j] = f.P();
  }
  double sum = 0.0;
  for (std::size_t j = 0; j < K; ++j) sum += s.mu[j] * std::exp(ll[j] - ll_max);
  UVSWARM_CHECK_DOMAIN(sum > 0.0 && std::isfinite(sum), "IMM: every mode has zero probability");
  for (std::size_t j = 0; j < K; ++j) out.mu[j] = s.mu[j] * std::exp(ll[j] - ll_max) / sum;
  s = out;
  return ll_max + std::log(sum);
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
  return imm_update_impl(s, z, R, model, sp);
}
double imm_update(ImmState& s, const Eigen::Matrix<double, 1, 1>& z,
                  const Eigen::Matrix<double, 1, 1>& R, const RangeModel<2>& model,
                  const SigmaPointParams& sp) {
  return imm_update_impl(s, z, R, model, sp);
}

}  // namespace uvswarm
