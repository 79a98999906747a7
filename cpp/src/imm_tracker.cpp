/// @file imm_tracker.cpp
/// @brief Turn-aware track filters (imm_tracker.hpp) on the IMM of imm.hpp.
#include "uvswarm/imm_tracker.hpp"

#include <cmath>

#include "uvswarm/check.hpp"
#include "uvswarm/ct_horizon.hpp"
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
Eigen::Matrix<double, 2, 7> ca_position_rows(double t, double g) {
  Eigen::Matrix<double, 2, 7> H = Eigen::Matrix<double, 2, 7>::Zero();
  H.leftCols<2>().setIdentity();
  H.block<2, 2>(0, 2) = t * Mat2::Identity();
  H.block<2, 2>(0, 4) = g * Mat2::Identity();
  return H;
}

/// exp(-dt / tau), 1 for tau = 0 (no decay).
double decay(double dt_s, double tau_s) { return tau_s > 0.0 ? std::exp(-dt_s / tau_s) : 1.0; }

/// The track model's modes without a heap allocation (at most two: CA + CT).
constexpr std::size_t kMaxModes = 2;
struct ModeSet {
  ModeModel mode[kMaxModes];
  std::size_t size = 0;
};
ModeSet mode_set_of(const TrackManagerParams& p) {
  const std::vector<ModeModel> v = modes_of(p);  // (cold path only: callers memoise)
  ModeSet out;
  out.size = v.size();
  for (std::size_t j = 0; j < v.size(); ++j) out.mode[j] = v[j];
  return out;
}

/// Per-thread memo of the model's modes and Pi(dt) (mode_transition), rebuilt only when the
/// parameters or dt change: the same values as computing them afresh (issue 10: the vectors,
/// the dynamic matrix and the exponentials were rebuilt for every track and step).
struct ModeMemo {
  TrackModel model = TrackModel::CA;
  double q_jerk = NAN, ct_q_jerk = NAN, q_omega = NAN, sojourn_ca = NAN, sojourn_ct = NAN,
         dt = NAN;
  std::vector<ModeModel> modes;
  ModeSet set;
  Eigen::MatrixXd Pi;
  Mat2 Pi2 = Mat2::Identity();  ///< Pi padded with the identity to 2 x 2
};
bool memo_matches(const ModeMemo& m, const TrackManagerParams& p, double dt_s) {
  return m.model == p.model && m.q_jerk == p.q_jerk && m.ct_q_jerk == p.ct_q_jerk &&
         m.q_omega == p.q_omega && m.sojourn_ca == p.sojourn_ca_s &&
         m.sojourn_ct == p.sojourn_ct_s && m.dt == dt_s;
}
/// A few entries: the filter predicts over several intervals per step (UV period, message
/// delays, the estimate at the step time), the horizon over the sample spacing.
const ModeMemo& mode_memo(const TrackManagerParams& p, double dt_s) {
  constexpr std::size_t kEntries = 4;
  thread_local ModeMemo memo[kEntries];
  thread_local std::size_t next = 0;
  for (const ModeMemo& m : memo)
    if (memo_matches(m, p, dt_s)) return m;
  ModeMemo& m = memo[next];
  m.dt = NAN;  // invalid until complete (mode_transition may throw)
  m.Pi = mode_transition(sojourns_of(p), dt_s);  // validates dt
  next = (next + 1) % kEntries;
  m.modes = modes_of(p);
  m.set = mode_set_of(p);
  m.Pi2.setIdentity();
  m.Pi2.topLeftCorner(m.Pi.rows(), m.Pi.cols()) = m.Pi;
  m.model = p.model;
  m.q_jerk = p.q_jerk;
  m.ct_q_jerk = p.ct_q_jerk;
  m.q_omega = p.q_omega;
  m.sojourn_ca = p.sojourn_ca_s;
  m.sojourn_ct = p.sojourn_ct_s;
  m.dt = dt_s;
  return m;
}

/// Per-thread memo of the horizon's time functions at t_k = k dt, k < n: g(t_k) of
/// ca_position_rows, T^5/20 as ModeModel::Q builds it (T2 = T T, ..., T5 = T4 T) and
/// pow(t, 5)/20 of the CT noise term; each entry the value the per-sample code computed.
struct TimeMemo {
  double dt = NAN, tau_a = NAN;
  std::vector<double> g, q5, pow5;
};
const TimeMemo& time_memo(double dt_s, double tau_a, std::size_t n) {
  thread_local TimeMemo m;
  if (m.dt == dt_s && m.tau_a == tau_a && m.g.size() >= n) return m;
  m.g.resize(n);
  m.q5.resize(n);
  m.pow5.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = dt_s * double(k);
    m.g[k] = std::isfinite(tau_a) && tau_a > 0.0
                 ? tau_a * tau_a * (t / tau_a - 1.0 + std::exp(-t / tau_a))
                 : 0.5 * t * t;
    const double T2 = t * t, T3 = T2 * t, T4 = T3 * t, T5 = T4 * t;
    m.q5[k] = T5 / 20.0;
    m.pow5[k] = std::pow(t, 5) / 20.0;
  }
  m.dt = dt_s;
  m.tau_a = tau_a;
  return m;
}

/// The CA mode's horizon: mean H x and covariance sym(H P H^T) + Q(t)[0:2, 0:2] per sample
/// (the top-left block of ModeModel::Q is q_jerk T^5/20 I).
void ca_mode_horizon(const Vec7& x, const Mat7& P, double q_jerk, const TimeMemo& tm,
                     double dt_s, std::size_t n, std::vector<Vec2>& mean,
                     std::vector<Mat2>& cov) {
  mean.resize(n);
  cov.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto H = ca_position_rows(dt_s * double(k), tm.g[k]);
    mean[k] = H * x;
    const Mat2 c = H * P * H.transpose();
    Mat2 Q;
    Q << q_jerk * tm.q5[k], 0.0, 0.0, q_jerk * tm.q5[k];
    cov[k] = 0.5 * (c + c.transpose()) + Q;
  }
}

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
  const ModeMemo& m = mode_memo(p, dt_s);
  imm_predict(s, m.modes, m.Pi, dt_s);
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
  const ModeMemo& memo = mode_memo(p, dt_s);
  const ModeSet& modes = memo.set;
  const std::size_t M = modes.size;
  UVSWARM_CHECK(s.x.size() == M && s.P.size() == M && s.mu.size() == M,
                "IMM state has " << s.x.size() << " modes, the track model " << M);
  const double tau_a = p.horizon_tau_acc_s > 0.0 ? p.horizon_tau_acc_s : HUGE_VAL;
  const double f_a = decay(dt_s, p.horizon_tau_acc_s), f_w = decay(dt_s, p.horizon_tau_omega_s);
  const TimeMemo& tm = time_memo(dt_s, tau_a, n);
  // per-mode samples: per-thread scratch, every entry rewritten below (issue 10)
  thread_local std::vector<Vec2> mean[kMaxModes], vel[kMaxModes];
  thread_local std::vector<Mat2> cov[kMaxModes];
  for (std::size_t j = 0; j < M; ++j) {
    const ModeModel& m = modes.mode[j];
    if (m.kind == ModeKind::CA) {  // linear: closed form, no sigma points
      ca_mode_horizon(s.x[j], s.P[j], m.q_jerk, tm, dt_s, n, mean[j], cov[j]);
      continue;
    }
    // the CT flow with the decays, structure of arrays (ct_horizon.hpp: bitwise the generic
    // unscented horizon of horizon.hpp, issue 10)
    ct_mode_position_horizon(s.x[j], s.P[j], f_a, f_w, dt_s, n, mean[j], cov[j], vel[j]);
    const std::vector<double>& t5 = tm.pow5;
    for (std::size_t k = 1; k < n; ++k) {  // white jerk + turn-rate noise, closed form
      const Vec2 v = vel[j][k];
      cov[j][k] += m.q_jerk * t5[k] * Mat2::Identity() + m.q_omega * t5[k] * Vec2(-v.y(), v.x()) *
                                                             Vec2(-v.y(), v.x()).transpose();
    }
  }
  tr.t0_s = t0_s;
  tr.dt_s = dt_s;
  tr.mean_m.resize(n);
  tr.cov_m2.resize(n);
  const Mat2& Pi = memo.Pi2;  // M <= 2: mu Pi has two terms per entry, so the
  double mu[kMaxModes] = {0.0, 0.0};        // product is the dynamic gemv's bit for bit
  for (std::size_t j = 0; j < M; ++j) mu[j] = s.mu[j];
  for (std::size_t k = 0; k < n; ++k) {
    if (k > 0 && M == 2) {
      const double m0 = mu[0] * Pi(0, 0) + mu[1] * Pi(1, 0);
      const double m1 = mu[0] * Pi(0, 1) + mu[1] * Pi(1, 1);
      mu[0] = m0;
      mu[1] = m1;
    }
    Vec2 mk = Vec2::Zero();
    for (std::size_t j = 0; j < M; ++j) mk += mu[j] * mean[j][k];
    Mat2 ck = Mat2::Zero();
    for (std::size_t j = 0; j < M; ++j) {
      const Vec2 d = mean[j][k] - mk;
      ck += mu[j] * (cov[j][k] + d * d.transpose());
    }
    tr.mean_m[k] = mk;
    tr.cov_m2[k] = ck;
  }
}

}  // namespace uvswarm
