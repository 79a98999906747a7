/// @file imm_tracker.cpp
/// @brief Turn-aware track filters (imm_tracker.hpp) on the IMM of imm.hpp.
#include "uvswarm/imm_tracker.hpp"

#include <cmath>

#include "uvswarm/check.hpp"
#include "uvswarm/horizon.hpp"
#include "uvswarm/imm.hpp"
#include "uvswarm/measurement_models.hpp"
#include "uvswarm/prediction.hpp"

namespace uvswarm {
namespace {

std::vector<ModeModel> modes_of(const TrackManagerParams& p) {
  const ModeModel ct{ModeKind::CT, p.ct_q_jerk, p.q_omega};
  if (p.model == TrackModel::CT) return {ct};
  return {ModeModel{ModeKind::CA, p.q_jerk, p.q_omega}, ct};
}

std::vector<double> sojourns_of(const TrackManagerParams& p) {
  if (p.model == TrackModel::CT) return {1.0};
  return {p.sojourn_ca_s, p.sojourn_ct_s};
}

/// Position rows of the CA transition over t: p + t v + g(t) a, g = t^2/2, or with the
/// acceleration decaying at time constant tau_a (Singer): g = tau^2 (t/tau - 1 + e^{-t/tau}).
Eigen::Matrix<double, 2, 7> ca_position_rows(double t, double tau_a = HUGE_VAL) {
  Eigen::Matrix<double, 2, 7> H = Eigen::Matrix<double, 2, 7>::Zero();
  H.leftCols<2>().setIdentity();
  H.block<2, 2>(0, 2) = t * Mat2::Identity();
  const double g = std::isfinite(tau_a) && tau_a > 0.0
                       ? tau_a * tau_a * (t / tau_a - 1.0 + std::exp(-t / tau_a))
                       : 0.5 * t * t;
  H.block<2, 2>(0, 4) = g * Mat2::Identity();
  return H;
}

/// exp(-dt / tau), 1 for tau = 0 (no decay).
double decay(double dt_s, double tau_s) { return tau_s > 0.0 ? std::exp(-dt_s / tau_s) : 1.0; }

}  // namespace

ImmState turn_track_initialise(const Vec6& x, const Mat6& P, const TrackManagerParams& p) {
  Vec7 x7 = Vec7::Zero();
  x7.head<6>() = x;
  Mat7 P7 = Mat7::Zero();
  P7.topLeftCorner<6, 6>() = P;
  P7(6, 6) = p.init_omega_sigma_radps * p.init_omega_sigma_radps;
  const std::vector<double> tau = sojourns_of(p);
  double sum = 0.0;
  for (double t : tau) sum += t;
  std::vector<double> mu;
  for (double t : tau) mu.push_back(t / sum);  // stationary distribution of Pi
  return make_imm_state(x7, P7, mu);
}

void turn_track_predict(ImmState& s, double dt_s, const TrackManagerParams& p) {
  imm_predict(s, modes_of(p), mode_transition(sojourns_of(p), dt_s), dt_s);
}

void turn_track_update_range_bearing(ImmState& s, const Vec2& z, const Vec2& sigma,
                                     const Vec2& observer_m) {
  const Mat2 R = sigma.cwiseProduct(sigma).asDiagonal();
  imm_update(s, z, R, RangeBearingModel<2>{observer_m});
}

void turn_track_update_range(ImmState& s, double range_m, double sigma_m, const Vec2& observer_m) {
  imm_update(s, Eigen::Matrix<double, 1, 1>(range_m), Eigen::Matrix<double, 1, 1>(sigma_m * sigma_m),
             RangeModel<2>{{}, observer_m});
}

void turn_track_update_state(ImmState& s, const Eigen::Vector4d& z, const Eigen::Vector4d& sigma) {
  const Eigen::Matrix4d R = sigma.cwiseProduct(sigma).asDiagonal();
  imm_update(s, z, R, StateModel<2>{});
}

PredictedTrajectory turn_track_trajectory(const ImmState& s, const TrackManagerParams& p,
                                          double t0_s, double horizon_s, double dt_s) {
  PredictedTrajectory tr;
  turn_track_trajectory_into(s, p, t0_s, horizon_s, dt_s, tr);
  return tr;
}

void turn_track_trajectory_into(const ImmState& s, const TrackManagerParams& p, double t0_s,
                                double horizon_s, double dt_s, PredictedTrajectory& tr) {
  const std::size_t n = prediction_sample_count(horizon_s, dt_s);  // validated, capped
  const std::vector<ModeModel> modes = modes_of(p);
  const std::size_t M = modes.size();
  const double tau_a = p.horizon_tau_acc_s > 0.0 ? p.horizon_tau_acc_s : HUGE_VAL;
  const double f_a = decay(dt_s, p.horizon_tau_acc_s), f_w = decay(dt_s, p.horizon_tau_omega_s);
  // per-mode samples: per-thread scratch, every entry rewritten below (issue 10)
  thread_local std::vector<std::vector<Vec2>> mean, vel;
  thread_local std::vector<std::vector<Mat2>> cov;
  if (mean.size() < M) {
    mean.resize(M);
    cov.resize(M);
    vel.resize(M);
  }
  for (std::size_t j = 0; j < M; ++j) {
    const ModeModel& m = modes[j];
    if (m.kind == ModeKind::CA) {  // linear: closed form, no sigma points
      mean[j].resize(n);
      cov[j].resize(n);
      for (std::size_t k = 0; k < n; ++k) {
        const double t = dt_s * double(k);
        const auto H = ca_position_rows(t, tau_a);
        mean[j][k] = H * s.x[j];
        const Mat2 c = H * s.P[j] * H.transpose();
        cov[j][k] = 0.5 * (c + c.transpose()) + m.Q(t).topLeftCorner<2, 2>();
      }
      continue;
    }
    unscented_position_horizon<7>(
        s.x[j], s.P[j],
        [&](const Vec7& x, double dt) {
          Vec7 y = m.fx(x, dt);  // the mode's flow over one sample, then the decay
          y.segment<2>(4) *= f_a;
          y(6) *= f_w;
          return y;
        },
        dt_s, n,
        SigmaPointParams{}, mean[j], cov[j], &vel[j]);
    for (std::size_t k = 1; k < n; ++k) {  // white jerk + turn-rate noise, closed form
      const double t = dt_s * double(k), t5 = std::pow(t, 5) / 20.0;
      const Vec2 v = vel[j][k];
      cov[j][k] += m.q_jerk * t5 * Mat2::Identity() + m.q_omega * t5 * Vec2(-v.y(), v.x()) *
                                                          Vec2(-v.y(), v.x()).transpose();
    }
  }
  tr.t0_s = t0_s;
  tr.dt_s = dt_s;
  tr.mean_m.resize(n);
  tr.cov_m2.resize(n);
  const Eigen::MatrixXd Pi = mode_transition(sojourns_of(p), dt_s);
  Eigen::RowVectorXd mu = Eigen::RowVectorXd::Zero(long(M));
  for (std::size_t j = 0; j < M; ++j) mu(long(j)) = s.mu[j];
  for (std::size_t k = 0; k < n; ++k) {
    if (k > 0) mu = mu * Pi;
    Vec2 mk = Vec2::Zero();
    for (std::size_t j = 0; j < M; ++j) mk += mu(long(j)) * mean[j][k];
    Mat2 ck = Mat2::Zero();
    for (std::size_t j = 0; j < M; ++j) {
      const Vec2 d = mean[j][k] - mk;
      ck += mu(long(j)) * (cov[j][k] + d * d.transpose());
    }
    tr.mean_m[k] = mk;
    tr.cov_m2[k] = ck;
  }
}

}  // namespace uvswarm
