#pragma once
/// @file ukf.hpp
/// @brief A generic unscented Kalman filter on fixed-size Eigen types, with Van der Merwe
/// scaled sigma points and user hooks for the process model, the measurement model and the
/// residual / mean of angle-valued components.
///
/// Seed (Sec. "UKF"): S(k) = Phi S(k-1) + W(k), Z(k) = h(S(k)) + V(k), W ~ N(0, Q),
/// V ~ N(0, R); "the UKF generates sigma points to approximate the state distribution".
///
/// Algorithm (Wan & van der Merwe 2000, the same sequence as filterpy's UnscentedKalmanFilter
/// so that filterpy is an exact oracle):
///   predict:  X = sigma(x, P);  X_f = fx(X);  x = mean_x(X_f, Wm);
///             P = sum_i Wc_i r_i r_i^T + Q,  r_i = residual_x(X_f_i, x)
///   update:   X = sigma(x, P)  (sigma points re-drawn from the predicted x, P, so Q is felt)
///             Z_i = hx(X_i);  z_hat = mean_z(Z, Wm);  S = sum_i Wc_i dz_i dz_i^T + R
///             Pxz = sum_i Wc_i dx_i dz_i^T;  K = Pxz S^-1 (solved with the Cholesky factor of
///             S, never inverted);  x += K residual_z(z, z_hat);  P -= K S K^T; symmetrised.
///
/// Numerics: every Cholesky factorisation checks Eigen::LLT::info(). When (n+lambda)P is not
/// positive definite the filter symmetrises P and retries with a diagonal jitter
/// eps * max(mean diag P, 1e-300) * I, eps = 1e-12, 1e-10, ..., 1e-6 (counted in
/// jitter_count()); if that still fails it throws std::domain_error and leaves the state
/// untouched. A non-PD innovation covariance S throws std::domain_error; a non-finite or
/// asymmetric / non-PD R, or a non-finite measurement, throws std::invalid_argument. All results
/// are computed into temporaries and committed only on success, so a bad input never poisons
/// the filter.
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "uvswarm/check.hpp"

namespace uvswarm {

/// Van der Merwe scaled sigma-point parameters.
///
/// Defaults alpha = 1, beta = 2, kappa = 0 give lambda = alpha^2 (n + kappa) - n = 0: the
/// central mean weight Wm0 = 0 and every covariance weight is >= 0 (Wc0 = 2), so the unscented
/// covariance is a sum of positive semi-definite terms plus Q and cannot lose definiteness
/// through negative weights; the 2n points sit at +-sqrt(n) sigma (2.45 sigma for n = 6,
/// 3 sigma for n = 9), the weighted circular mean of bearings is well conditioned. The
/// popular alpha = 1e-3 gives Wm0 ~ -1e6, which makes the circular mean and the covariance
/// sums cancel catastrophically. beta = 2 is optimal for Gaussian priors.
struct SigmaPointParams {
  double alpha = 1.0;  ///< spread, (0, 1]
  double beta = 2.0;   ///< prior-distribution knowledge, >= 0 (2 for Gaussians)
  double kappa = 0.0;  ///< secondary scaling; n + kappa must be > 0
  void validate(int n) const {
    check_range("alpha", alpha, 0.0, 1.0, true, false);
    check_nonnegative("beta", beta);
    check_finite("kappa", kappa);
    UVSWARM_CHECK(alpha * alpha * (n + kappa) > 0.0,
                  "n + lambda = alpha^2 (n + kappa) = " << alpha * alpha * (n + kappa)
                                                        << " must be > 0 (n = " << n << ")");
  }
};

/// Plain vector-space residual and weighted mean (no angle components).
struct LinearHooks {
  template <class V>
  static V residual(const V& a, const V& b) {
    return a - b;
  }
  template <class Sig, class W>
  static auto mean(const Sig& sigmas, const W& wm) -> Eigen::Matrix<double, Sig::RowsAtCompileTime, 1> {
    return sigmas * wm;
  }
};

/// Throws std::invalid_argument unless every entry of m is finite.
template <class Derived>
void check_all_finite(const char* field, const Eigen::MatrixBase<Derived>& m) {
  UVSWARM_CHECK(m.allFinite(), field << " has a non-finite entry (allowed: finite numbers)");
}

/// Throws std::invalid_argument unless m is finite, symmetric (to 1e-9 relative) and
/// positive definite (Cholesky succeeds).
template <class Derived>
void check_spd(const char* field, const Eigen::MatrixBase<Derived>& m) {
  check_all_finite(field, m);
  const double scale = m.cwiseAbs().maxCoeff();
  UVSWARM_CHECK((m - m.transpose()).cwiseAbs().maxCoeff() <= 1e-9 * scale,
                field << " must be symmetric");
  Eigen::LLT<typename Derived::PlainObject> llt(m);
  UVSWARM_CHECK(llt.info() == Eigen::Success && scale > 0.0,
                field << " must be positive definite (Cholesky failed)");
}

/// Throws std::invalid_argument unless m is finite, symmetric (1e-9 relative) and positive
/// semi-definite (LDLT pivots >= -1e-12 * max |m|).
template <class Derived>
void check_psd(const char* field, const Eigen::MatrixBase<Derived>& m) {
  check_all_finite(field, m);
  const double scale = m.cwiseAbs().maxCoeff();
  UVSWARM_CHECK((m - m.transpose()).cwiseAbs().maxCoeff() <= 1e-9 * scale,
                field << " must be symmetric");
  Eigen::LDLT<typename Derived::PlainObject> ldlt(m);
  UVSWARM_CHECK(ldlt.info() == Eigen::Success &&
                    (ldlt.vectorD().array() >= -1e-12 * scale).all(),
                field << " must be positive semi-definite");
}

/// (M + M^T) / 2 into a new matrix (never in place: `P = 0.5 * (P + P.transpose())` aliases).
template <class Derived>
typename Derived::PlainObject symmetrised(const Eigen::MatrixBase<Derived>& m) {
  typename Derived::PlainObject out = 0.5 * (m + m.transpose());
  return out;
}

/// Unscented Kalman filter with N states. Measurement size is a template parameter of update().
/// Copyable value type: a filter is its (x, P, sigma parameters) and holds no pointers.
template <int N>
class UnscentedKalmanFilter {
 public:
  static constexpr int kN = N;
  static constexpr int kS = 2 * N + 1;  ///< number of sigma points
  using VecN = Eigen::Matrix<double, N, 1>;
  using MatN = Eigen::Matrix<double, N, N>;
  using SigmaN = Eigen::Matrix<double, N, kS>;
  using Weights = Eigen::Matrix<double, kS, 1>;

  UnscentedKalmanFilter(const VecN& x0, const MatN& P0, const SigmaPointParams& sp = {})
      : x_(x0), P_(P0), sp_(sp) {
    sp_.validate(N);
    check_all_finite("x0", x0);
    check_spd("P0", P0);
    P_ = symmetrised(P0);
    const double n = N;
    lambda_ = sp_.alpha * sp_.alpha * (n + sp_.kappa) - n;
    const double c = 0.5 / (n + lambda_);
    Wm_.setConstant(c);
    Wc_.setConstant(c);
    Wm_(0) = lambda_ / (n + lambda_);
    Wc_(0) = lambda_ / (n + lambda_) + (1.0 - sp_.alpha * sp_.alpha + sp_.beta);
  }

  const VecN& x() const { return x_; }
  const MatN& P() const { return P_; }
  const Weights& Wm() const { return Wm_; }
  const Weights& Wc() const { return Wc_; }
  double lambda() const { return lambda_; }
  const SigmaPointParams& sigma_params() const { return sp_; }
  /// Number of times a sigma-point Cholesky needed jitter to succeed.
  long jitter_count() const { return jitter_count_; }
  /// log det S of the last successful update's innovation covariance (for the measurement
  /// likelihood N(nu; 0, S) of an IMM: log L = -(nu^T S^-1 nu + log det S + M log 2pi) / 2).
  double last_log_det_S() const { return log_det_S_; }

  /// Replace the state (checked: finite x, symmetric positive-definite P).
  void set_state(const VecN& x, const MatN& P) {
    check_all_finite("x", x);
    check_spd("P", P);
    x_ = x;
    P_ = symmetrised(P);
  }

  /// Sigma points of (x, P): column 0 = x, columns 1..N = x + L_i, N+1..2N = x - L_i, with
  /// L the lower Cholesky factor of (N + lambda) P (filterpy uses the rows of the upper factor,
  /// the same vectors).
  /// `jittered` (optional) is set when the factorisation needed jitter.
  SigmaN sigma_points(const VecN& x, const MatN& P, bool* jittered = nullptr) const {
    MatN A = (double(N) + lambda_) * (0.5 * (P + P.transpose()));
    Eigen::LLT<MatN> llt(A);
    const bool bad = llt.info() != Eigen::Success;
    if (bad) llt = jittered_cholesky(A);
    if (jittered) *jittered = bad;
    const MatN L = llt.matrixL();
    SigmaN X;
    X.col(0) = x;
    for (int i = 0; i < N; ++i) {
      X.col(1 + i) = x + L.col(i);
      X.col(1 + N + i) = x - L.col(i);
    }
    return X;
  }

  /// Time update with process model fx: VecN -> VecN (already bound to dt) and noise Q.
  /// Q must be finite, symmetric and positive semi-definite (checked with an LDLT unless
  /// `Q_known_psd`, e.g. the closed-form white-jerk Q; std::invalid_argument otherwise).
  template <class Fx, class XHooks = LinearHooks>
  void predict(Fx&& fx, const MatN& Q, const XHooks& xh = {}, bool Q_known_psd = false) {
    if (!Q_known_psd) check_psd("Q", Q);
    bool jittered = false;
    const SigmaN X = sigma_points(x_, P_, &jittered);
    SigmaN Xf;
    for (int i = 0; i < kS; ++i) Xf.col(i) = fx(VecN(X.col(i)));
    check_all_finite("predicted sigma points", Xf);
    const VecN xm = xh.mean(Xf, Wm_);
    MatN Pm = Q;
    for (int i = 0; i < kS; ++i) {
      const VecN r = xh.residual(VecN(Xf.col(i)), xm);
      Pm.noalias() += Wc_(i) * r * r.transpose();
    }
    x_ = xm;
    P_ = symmetrised(Pm);
    jitter_count_ += jittered;
  }

  /// Measurement update. `model` provides h(x) -> VecM, residual(a, b) -> VecM and
  /// mean(Z, Wm) -> VecM (see measurement_models.hpp). Returns the normalised innovation
  /// squared nu^T S^-1 nu (for gating / consistency tests).
  template <int M, class Model>
  double update(const Eigen::Matrix<double, M, 1>& z, const Eigen::Matrix<double, M, M>& R,
                const Model& model) {
    using VecM = Eigen::Matrix<double, M, 1>;
    using MatM = Eigen::Matrix<double, M, M>;
    check_all_finite("z", z);
    check_spd("R", R);
    bool jittered = false;
    const SigmaN X = sigma_points(x_, P_, &jittered);
    Eigen::Matrix<double, M, kS> Z;
    for (int i = 0; i < kS; ++i) Z.col(i) = model.h(VecN(X.col(i)));
    check_all_finite("predicted measurements", Z);
    const VecM zm = model.mean(Z, Wm_);
    MatM S = R;
    Eigen::Matrix<double, N, M> Pxz = Eigen::Matrix<double, N, M>::Zero();
    for (int i = 0; i < kS; ++i) {
      const VecM dz = model.residual(VecM(Z.col(i)), zm);
      const VecN dx = VecN(X.col(i)) - x_;
      S.noalias() += Wc_(i) * dz * dz.transpose();
      Pxz.noalias() += Wc_(i) * dx * dz.transpose();
    }
    const MatM Ss = symmetrised(S);
    Eigen::LLT<MatM> llt(Ss);
    UVSWARM_CHECK_DOMAIN(llt.info() == Eigen::Success,
                         "UKF innovation covariance S is not positive definite");
    // K = Pxz S^-1  <=>  S K^T = Pxz^T (S symmetric): solve with the factor.
    const Eigen::Matrix<double, N, M> K = llt.solve(Pxz.transpose()).transpose();
    const VecM nu = model.residual(z, zm);
    const VecN xn = x_ + K * nu;
    const MatN Pn = symmetrised(MatN(P_ - K * Ss * K.transpose()));
    check_all_finite("updated state", xn);
    check_all_finite("updated covariance", Pn);
    x_ = xn;
    P_ = Pn;
    jitter_count_ += jittered;
    log_det_S_ = 2.0 * llt.matrixLLT().diagonal().array().log().sum();
    return nu.dot(llt.solve(nu));
  }

 private:
  Eigen::LLT<MatN> jittered_cholesky(const MatN& A) const {
    const double scale = std::max(A.diagonal().cwiseAbs().mean(), 1e-300);
    for (double eps = 1e-12; eps <= 1.0001e-6; eps *= 100.0) {
      Eigen::LLT<MatN> llt(A + eps * scale * MatN::Identity());
      if (llt.info() == Eigen::Success) return llt;
    }
    UVSWARM_CHECK_DOMAIN(false, "UKF covariance P is not positive definite (Cholesky failed "
                                "after jitter up to 1e-6 * mean diag)");
    return Eigen::LLT<MatN>();
  }

  VecN x_;
  MatN P_;
  SigmaPointParams sp_;
  double lambda_ = 0.0;
  Weights Wm_, Wc_;
  long jitter_count_ = 0;
  double log_det_S_ = 0.0;
};

}  // namespace uvswarm
