/// @file track_manager.cpp
/// @brief TrackManager: one 2D constant-acceleration UKF per neighbour id (ca_model.hpp).
///
/// Out-of-sequence policy (docs/algorithm.md section 4): every applied measurement is kept,
/// with the estimate after it, for max_msg_age_s behind the track time. A measurement at
/// t >= track time is applied directly. One older than the track but within max_msg_age_s
/// (e.g. a state message delayed by the link while UV ranging went on) is inserted in time order
/// and the buffered measurements after it are re-filtered from the snapshot before it: exactly
/// the estimate in-order processing would have given. Anything older is rejected and counted.
#include "uvswarm/track_manager.hpp"

#include <algorithm>
#include <cmath>

#include "uvswarm/ca_model.hpp"
#include "uvswarm/check.hpp"
#include "uvswarm/imm_tracker.hpp"

namespace uvswarm {

void TrackManagerParams::validate() const {
  check_positive("q_jerk", q_jerk);
  check_positive("timeout_s", timeout_s);
  check_positive("init_vel_sigma_mps", init_vel_sigma_mps);
  check_positive("init_acc_sigma_mps2", init_acc_sigma_mps2);
  check_positive("msg_pos_sigma_m", msg_pos_sigma_m);
  check_positive("msg_vel_sigma_mps", msg_vel_sigma_mps);
  check_nonnegative("max_msg_age_s", max_msg_age_s);
  UVSWARM_CHECK(model == TrackModel::CA || model == TrackModel::CT || model == TrackModel::IMM,
                "model = " << int(model) << " (allowed: CA, CT, IMM)");
  check_positive("ct_q_jerk", ct_q_jerk);
  check_positive("q_omega", q_omega);
  check_positive("init_omega_sigma_radps", init_omega_sigma_radps);
  check_positive("sojourn_ca_s", sojourn_ca_s);
  check_positive("sojourn_ct_s", sojourn_ct_s);
}

struct TrackManager::Impl {
  enum Kind { kRangeBearing = 0, kRange = 1, kState = 2 };

  /// Predict e to m.t_s (>= e.t_s) and apply m. Pure: returns the new estimate.
  static TrackEstimate apply(const TrackEstimate& e, const Buffered& m,
                             const TrackManagerParams& p) {
    if (!e.turn.empty()) return apply_turn(e, m, p);
    CaUkf2 f(e.x, e.P, p.q_jerk, 0.1);
    f.predict(std::max(0.0, m.t_s - e.t_s));
    if (m.kind == kRangeBearing) {
      const Mat2 R = Vec2(m.sigma(0) * m.sigma(0), m.sigma(1) * m.sigma(1)).asDiagonal();
      f.update_range_bearing(m.z.head<2>(), R, m.observer_p_m);
    } else if (m.kind == kRange) {
      f.update_range(m.z(0), m.sigma(0) * m.sigma(0), m.observer_p_m);
    } else {
      const Eigen::Matrix4d R = m.sigma.cwiseProduct(m.sigma).asDiagonal();
      f.update_state(m.z, R);
    }
    TrackEstimate out = e;
    out.t_s = m.t_s;
    out.x = f.x();
    out.P = f.P();
    return out;
  }

  /// The CT / IMM variant of apply (common state, imm_tracker.hpp).
  static TrackEstimate apply_turn(const TrackEstimate& e, const Buffered& m,
                                  const TrackManagerParams& p) {
    TrackEstimate out = e;
    turn_track_predict(out.turn, std::max(0.0, m.t_s - e.t_s), p);
    if (m.kind == kRangeBearing) {
      turn_track_update_range_bearing(out.turn, m.z.head<2>(), m.sigma.head<2>(), m.observer_p_m);
    } else if (m.kind == kRange) {
      turn_track_update_range(out.turn, m.z(0), m.sigma(0), m.observer_p_m);
    } else {
      turn_track_update_state(out.turn, m.z, m.sigma);
    }
    out.t_s = m.t_s;
    sync(out);
    return out;
  }

  /// x, P of a CT / IMM track from its combined common state.
  static void sync(TrackEstimate& e) {
    e.x = e.turn.mean().head<6>();
    e.P = symmetrised(Mat6(e.turn.cov().topLeftCorner<6, 6>()));
  }

  /// A new track from its first measurement (range-only cannot start one).
  static TrackEstimate initialise(int id, const Buffered& m, const TrackManagerParams& p) {
    TrackEstimate e;
    e.id = id;
    e.t_s = m.t_s;
    e.x.setZero();
    e.P.setZero();
    if (m.kind == kRangeBearing) {
      const double r = m.z(0), b = m.z(1);
      const Vec2 u(std::cos(b), std::sin(b)), n(-std::sin(b), std::cos(b));
      e.x.head<2>() = m.observer_p_m + r * u;
      const double cross_sigma = std::max(r * m.sigma(1), 1e-3);
      e.P.topLeftCorner<2, 2>() = m.sigma(0) * m.sigma(0) * u * u.transpose() +
                                  cross_sigma * cross_sigma * n * n.transpose();
      e.P.block<2, 2>(2, 2) = Mat2::Identity() * p.init_vel_sigma_mps * p.init_vel_sigma_mps;
    } else {
      e.x.head<4>() = m.z;
      e.P.topLeftCorner<4, 4>() = m.sigma.cwiseProduct(m.sigma).asDiagonal();
      e.x.segment<2>(4) = m.msg_a_mps2;
    }
    e.P.block<2, 2>(4, 4) = Mat2::Identity() * p.init_acc_sigma_mps2 * p.init_acc_sigma_mps2;
    if (p.model != TrackModel::CA) e.turn = turn_track_initialise(e.x, e.P, p);
    return e;
  }

  static void add(TrackManager& tm, int id, const Buffered& m) {
    auto it = tm.tracks_.find(id);
    if (it == tm.tracks_.end()) {
      if (m.kind == kRange) {
        ++tm.rejected_;
        return;
      }
      const TrackEstimate e = initialise(id, m, tm.params_);
      tm.tracks_[id] = e;
      tm.history_[id] = History{e, {}};
      tm.last_update_s_[id] = m.t_s;
      return;
    }
    History& h = tm.history_[id];
    const TrackEstimate& cur = it->second;
    if (m.t_s >= cur.t_s) {
      Buffered b = m;
      b.post = apply(cur, m, tm.params_);  // may throw: nothing committed yet
      h.entries.push_back(b);
      it->second = b.post;
    } else if (m.t_s >= cur.t_s - tm.params_.max_msg_age_s && m.t_s >= h.anchor.t_s) {
      reprocess(tm, h, it->second, m);
    } else {
      ++tm.rejected_;
      return;
    }
    tm.last_update_s_[id] = it->second.t_s;
    const double keep_from = it->second.t_s - tm.params_.max_msg_age_s;
    std::size_t drop = 0;
    while (drop < h.entries.size() && h.entries[drop].t_s < keep_from) ++drop;
    if (drop > 0) {
      h.anchor = h.entries[drop - 1].post;
      h.entries.erase(h.entries.begin(), h.entries.begin() + long(drop));
    }
  }

  /// Insert m in time order and re-filter the buffered measurements after it.
  static void reprocess(TrackManager& tm, History& h, TrackEstimate& track, const Buffered& m) {
    const auto pos = std::upper_bound(h.entries.begin(), h.entries.end(), m.t_s,
                                      [](double t, const Buffered& b) { return t < b.t_s; });
    const std::size_t k = std::size_t(pos - h.entries.begin());
    std::vector<Buffered> redo;
    redo.reserve(h.entries.size() - k + 1);
    TrackEstimate e = (k == 0) ? h.anchor : h.entries[k - 1].post;
    Buffered b = m;
    b.post = e = apply(e, b, tm.params_);
    redo.push_back(b);
    for (std::size_t i = k; i < h.entries.size(); ++i) {
      Buffered r = h.entries[i];
      r.post = e = apply(e, r, tm.params_);
      redo.push_back(r);
    }
    h.entries.resize(k);  // commit only after every step succeeded
    h.entries.insert(h.entries.end(), redo.begin(), redo.end());
    track = e;
    ++tm.reprocessed_;
  }

  /// Exact CA prediction of e to t (the UT is exact for this linear model).
  static TrackEstimate predict(const TrackEstimate& e, double t_s, double q_jerk,
                               const TrackManagerParams& p) {
    using M = ConstantAccelerationModel<2>;
    const double dt = t_s - e.t_s;
    TrackEstimate out = e;
    if (dt <= 0.0) return out;
    if (!e.turn.empty()) {
      turn_track_predict(out.turn, dt, p);
      out.t_s = t_s;
      sync(out);
      return out;
    }
    const Mat6 F = M::Phi(dt);
    out.t_s = t_s;
    out.x = F * e.x;
    out.P = symmetrised(Mat6(F * e.P * F.transpose() + M::Q(dt, q_jerk)));
    return out;
  }

  static const TrackEstimate& get(const TrackManager& tm, int id) {
    const auto it = tm.tracks_.find(id);
    UVSWARM_CHECK(it != tm.tracks_.end(), "no track for neighbour id " << id);
    return it->second;
  }
};

TrackManager::TrackManager(const TrackManagerParams& params) : params_(params) {
  params_.validate();
}

void TrackManager::update_range_bearing(const RangeBearingMeasurement& z) {
  UVSWARM_CHECK(z.id >= 0, "id = " << z.id << " (allowed: >= 0)");
  check_finite("t_s", z.t_s);
  check_nonnegative("range_m", z.range_m);
  check_positive("range_sigma_m", z.range_sigma_m);
  check_finite("bearing_rad", z.bearing_rad);
  check_positive("bearing_sigma_rad", z.bearing_sigma_rad);
  check_all_finite("observer_p_m", z.observer_p_m);
  Buffered m;
  m.kind = Impl::kRangeBearing;
  m.t_s = z.t_s;
  m.z << z.range_m, wrap_angle(z.bearing_rad), 0.0, 0.0;
  m.sigma << z.range_sigma_m, z.bearing_sigma_rad, 1.0, 1.0;
  m.observer_p_m = z.observer_p_m;
  Impl::add(*this, z.id, m);
}

void TrackManager::update_range_only(int id, double t_s, double range_m, double range_sigma_m,
                                     const Vec2& observer_p_m) {
  UVSWARM_CHECK(id >= 0, "id = " << id << " (allowed: >= 0)");
  check_finite("t_s", t_s);
  check_nonnegative("range_m", range_m);
  check_positive("range_sigma_m", range_sigma_m);
  check_all_finite("observer_p_m", observer_p_m);
  Buffered m;
  m.kind = Impl::kRange;
  m.t_s = t_s;
  m.z << range_m, 0.0, 0.0, 0.0;
  m.sigma << range_sigma_m, 1.0, 1.0, 1.0;
  m.observer_p_m = observer_p_m;
  Impl::add(*this, id, m);
}

void TrackManager::update_state_message(const StateMessage& msg) {
  UVSWARM_CHECK(msg.sender_id >= 0, "sender_id = " << msg.sender_id << " (allowed: >= 0)");
  check_finite("timestamp_s", msg.timestamp_s);
  check_all_finite("p_m", msg.p_m);
  check_all_finite("v_mps", msg.v_mps);
  check_all_finite("a_mps2", msg.a_mps2);
  Buffered m;
  m.kind = Impl::kState;
  m.t_s = msg.timestamp_s;
  m.z << msg.p_m, msg.v_mps;
  m.sigma << params_.msg_pos_sigma_m, params_.msg_pos_sigma_m, params_.msg_vel_sigma_mps,
      params_.msg_vel_sigma_mps;
  m.msg_a_mps2 = msg.a_mps2;  // only read when the message starts a track
  if (msg.has_intent) {
    check_finite("heading_rad", msg.heading_rad);
    msg.intent.validate();
  }
  const std::size_t rejected_before = rejected_;
  Impl::add(*this, msg.sender_id, m);
  if (!msg.has_intent || rejected_ != rejected_before) return;
  auto it = intents_.find(msg.sender_id);
  if (it != intents_.end() && it->second.t_msg_s > msg.timestamp_s) return;  // keep the newest
  intents_[msg.sender_id] = AnnouncedIntent{msg.timestamp_s, msg.p_m, msg.heading_rad, msg.intent};
}

const AnnouncedIntent* TrackManager::intent(int id) const {
  const auto it = intents_.find(id);
  return it == intents_.end() || !has(id) ? nullptr : &it->second;
}

std::vector<double> TrackManager::mode_probabilities(int id) const {
  return Impl::get(*this, id).turn.mu;
}

void TrackManager::drop_stale(double t_s) {
  check_finite("t_s", t_s);
  for (auto it = last_update_s_.begin(); it != last_update_s_.end();) {
    if (t_s - it->second > params_.timeout_s) {
      tracks_.erase(it->first);
      history_.erase(it->first);
      intents_.erase(it->first);
      it = last_update_s_.erase(it);
    } else {
      ++it;
    }
  }
}

bool TrackManager::has(int id) const { return tracks_.count(id) != 0; }

std::vector<int> TrackManager::ids() const {
  std::vector<int> out;
  out.reserve(tracks_.size());
  for (const auto& kv : tracks_) out.push_back(kv.first);
  return out;
}

std::size_t TrackManager::size() const { return tracks_.size(); }

TrackEstimate TrackManager::estimate(int id, double t_s) const {
  check_finite("t_s", t_s);
  const TrackEstimate& e = Impl::get(*this, id);
  UVSWARM_CHECK(t_s >= e.t_s - 1e-9, "t_s = " << t_s << " is before the track time " << e.t_s
                                              << " of id " << id
                                              << " (estimates are not retrodicted)");
  return Impl::predict(e, t_s, params_.q_jerk, params_);
}

PredictedTrajectory TrackManager::predict_trajectory(int id, double t_s, double horizon_s,
                                                     double dt_s) const {
  const std::size_t n = prediction_sample_count(horizon_s, dt_s);  // capped: no bad_alloc
  TrackEstimate e = estimate(id, t_s);
  if (!e.turn.empty()) return turn_track_trajectory(e.turn, params_, t_s, horizon_s, dt_s);
  PredictedTrajectory tr;
  tr.t0_s = t_s;
  tr.dt_s = dt_s;
  tr.mean_m.reserve(n);
  tr.cov_m2.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    if (k > 0) e = Impl::predict(e, t_s + double(k) * dt_s, params_.q_jerk, params_);
    tr.mean_m.push_back(e.p_m());
    tr.cov_m2.push_back(e.P.topLeftCorner<2, 2>());
  }
  return tr;
}

}  // namespace uvswarm
