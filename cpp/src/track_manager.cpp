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
#include <Eigen/Cholesky>
#include <cmath>
#include <limits>

#include "uvswarm/ca_linear.hpp"
#include "uvswarm/ca_model.hpp"
#include "uvswarm/check.hpp"
#include "uvswarm/imm_tracker.hpp"

namespace uvswarm {

void TrackManagerParams::validate() const {
  check_positive("q_jerk", q_jerk);
  check_range("timeout_s", timeout_s, 0.0, 60.0, true, false);
  check_positive("init_vel_sigma_mps", init_vel_sigma_mps);
  check_positive("init_acc_sigma_mps2", init_acc_sigma_mps2);
  check_positive("msg_pos_sigma_m", msg_pos_sigma_m);
  check_positive("msg_vel_sigma_mps", msg_vel_sigma_mps);
  UVSWARM_CHECK(model == TrackModel::CA || model == TrackModel::CT || model == TrackModel::IMM,
                "model = " << int(model) << " (allowed: CA, CT, IMM)");
  check_positive("ct_q_jerk", ct_q_jerk);
  check_positive("q_omega", q_omega);
  check_positive("init_omega_sigma_radps", init_omega_sigma_radps);
  check_positive("sojourn_ca_s", sojourn_ca_s);
  check_positive("sojourn_ct_s", sojourn_ct_s);
  check_range("horizon_tau_acc_s", horizon_tau_acc_s, 0.0, 1e3);
  check_range("horizon_tau_omega_s", horizon_tau_omega_s, 0.0, 1e3);
  check_range("horizon_tau_uv_s", horizon_tau_uv_s, -1.0, 1e3);
  check_range("max_msg_age_s", max_msg_age_s, 0.0, 60.0);
  check_range("max_future_s", max_future_s, 0.0, 10.0);
  UVSWARM_CHECK(max_buffered >= 1 && max_buffered <= 10000,
                "max_buffered = " << max_buffered << " (allowed: [1, 10000])");
  check_range("gate_prob", gate_prob, 0.0, 1.0, true, false);
  check_range("uv_restart_prob", uv_restart_prob, 0.0, 1.0, true, false);
  UVSWARM_CHECK(flag_after_failures >= 1 && flag_after_failures <= 1000,
                "flag_after_failures = " << flag_after_failures << " (allowed: [1, 1000])");
  UVSWARM_CHECK(unflag_after_passes >= 1 && unflag_after_passes <= 1000,
                "unflag_after_passes = " << unflag_after_passes << " (allowed: [1, 1000])");
}

namespace {
/// Largest accepted |range|, |sigma|, |coordinate|: beyond these the squared terms of the
/// covariance overflow or lose every significant digit of a 1 m measurement.
constexpr double kMaxRange_m = 1e6;
constexpr double kMaxCoord_m = 1e9;
constexpr double kMaxMsgValue = 1e4;  // |v| [m/s] and |a| [m/s²] of a message

/// Finite, positive diagonal and positive semi-definite (LDLT pivots >= -1e-9 max |P|).
bool covariance_ok(const Mat6& P) {
  if (!P.allFinite() || (P.diagonal().array() <= 0.0).any()) return false;
  Eigen::LDLT<Mat6> ldlt(P);
  const double scale = P.cwiseAbs().maxCoeff();
  return ldlt.info() == Eigen::Success && (ldlt.vectorD().array() >= -1e-9 * scale).all();
}

void check_magnitude(const char* field, double v, double limit) {
  check_range(field, v, -limit, limit);
}
}  // namespace

struct TrackManager::Impl {
  enum Kind { kRangeBearing = 0, kRange = 1, kState = 2 };

  /// Predict e to m.t_s (>= e.t_s) and apply m. Pure: returns the new estimate.
  static TrackEstimate apply(const TrackEstimate& e, const Buffered& m,
                             const TrackManagerParams& p) {
    if (!e.turn.empty()) return apply_turn(e, m, p);
    // The CA prediction and the state message are linear: exact Kalman forms (ca_linear.hpp,
    // equal to the unscented ones to round-off); range(+bearing) keeps the unscented update.
    TrackEstimate out = e;
    out.t_s = m.t_s;
    ca_predict(out.x, out.P, std::max(0.0, m.t_s - e.t_s), p.q_jerk);
    if (m.kind == kState) {
      ca_update_state(out.x, out.P, m.z, m.sigma);
      return out;
    }
    CaUkf2 f(out.x, out.P, p.q_jerk, 0.1);
    if (m.kind == kRangeBearing) {
      const Mat2 R = Vec2(m.sigma(0) * m.sigma(0), m.sigma(1) * m.sigma(1)).asDiagonal();
      f.update_range_bearing(m.z.head<2>(), R, m.observer_p_m);
    } else {
      f.update_range(m.z(0), m.sigma(0) * m.sigma(0), m.observer_p_m);
    }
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

  /// Forget a track (its integrity record and newest UV measurement are kept).
  static void erase_track(TrackManager& tm, int id) {
    tm.tracks_.erase(id);
    tm.history_.erase(id);
    tm.last_update_s_.erase(id);
    tm.msg_times_.erase(id);
    tm.intents_.erase(id);
  }

  static void start_track(TrackManager& tm, int id, const Buffered& m) {
    const TrackEstimate e = initialise(id, m, tm.params_);
    tm.tracks_[id] = e;
    tm.history_[id] = History{e, {}, m.kind != kState};
    tm.last_update_s_[id] = m.t_s;
    if (m.kind == kState) note_message(tm, id, m.t_s);
  }

  static void note_message(TrackManager& tm, int id, double t_s) {
    tm.msg_times_[id].insert(t_s);
    SenderIntegrity& g = tm.integrity_[id];
    g.last_applied_s = std::max(g.last_applied_s, t_s);
  }

  /// The estimate just before time t in the buffered history, predicted to t.
  static TrackEstimate prior_at(const TrackManager& tm, int id, double t_s) {
    const TrackEstimate& cur = tm.tracks_.at(id);
    if (t_s >= cur.t_s) return predict(cur, t_s, tm.params_.q_jerk, tm.params_);
    const History& h = tm.history_.at(id);
    const auto pos = std::upper_bound(h.entries.begin(), h.entries.end(), t_s,
                                      [](double t, const Buffered& b) { return t < b.t_s; });
    const TrackEstimate& e = pos == h.entries.begin() ? h.anchor : std::prev(pos)->post;
    return predict(e, t_s, tm.params_.q_jerk, tm.params_);
  }

  /// The own range+bearing of `id` nearest in time to t (within timeout_s), or null.
  static const Buffered* nearest_uv(const TrackManager& tm, int id, double t_s) {
    const Buffered* best = nullptr;
    const auto hit = tm.history_.find(id);
    if (hit != tm.history_.end()) {
      for (const Buffered& b : hit->second.entries) {
        if (b.kind == kRangeBearing && (!best || std::abs(b.t_s - t_s) < std::abs(best->t_s - t_s)))
          best = &b;
      }
    }
    const auto lit = tm.last_uv_.find(id);
    if (lit != tm.last_uv_.end() &&
        (!best || std::abs(lit->second.t_s - t_s) < std::abs(best->t_s - t_s)))
      best = &lit->second;
    if (best && std::abs(best->t_s - t_s) > tm.params_.timeout_s) return nullptr;
    return best;
  }

  /// Integrity checks of a state message (message_gate.hpp); true = apply it.
  static bool admit_message(TrackManager& tm, int id, const Buffered& m) {
    const TrackManagerParams& p = tm.params_;
    RejectionCounts& rej = tm.rejections_;
    if (std::isfinite(tm.clock_s_) && m.t_s > tm.clock_s_ + p.max_future_s)
      return ++rej.future, false;
    const auto mt = tm.msg_times_.find(id);
    if (mt != tm.msg_times_.end() && mt->second.count(m.t_s)) return ++rej.duplicate, false;
    const auto it = tm.tracks_.find(id);
    const bool restart = it != tm.tracks_.end() && m.t_s - it->second.t_s > p.timeout_s;
    bool track_ok = true, uv_ok = true;
    if (it != tm.tracks_.end() && !restart) {
      const TrackEstimate& cur = it->second;
      if (m.t_s < cur.t_s &&
          (m.t_s < cur.t_s - p.max_msg_age_s || m.t_s < tm.history_.at(id).anchor.t_s))
        return ++rej.stale, false;
      const TrackEstimate e = prior_at(tm, id, m.t_s);
      track_ok = state_message_nis(e.x, e.P, m.z, m.sigma) <= chi2_gate(2, p.gate_prob);
    }
    if (const Buffered* uv = nearest_uv(tm, id, m.t_s)) {
      ClaimedState c;
      c.t_s = m.t_s;
      c.p_m = m.z.head<2>();
      c.v_mps = m.z.segment<2>(2);
      c.a_mps2 = m.msg_a_mps2;
      c.p_sigma_m = m.sigma(0);
      c.v_sigma_mps = m.sigma(2);
      c.a_sigma_mps2 = p.init_acc_sigma_mps2;
      uv_ok = uv_crosscheck_nis(c, uv->t_s, uv->z(0), uv->sigma(0), uv->z(1), uv->sigma(1),
                                uv->observer_p_m) <= chi2_gate(2, p.gate_prob);
    }
    SenderIntegrity& g = tm.integrity_[id];
    const bool was_flagged = g.flagged;
    const int change = g.record(track_ok && uv_ok, p.flag_after_failures, p.unflag_after_passes);
    if (change > 0) ++tm.events_.flags_raised;
    if (change < 0) ++tm.events_.flags_cleared;
    if (!track_ok) return ++rej.gate_track, false;
    if (!uv_ok) return ++rej.gate_uv, false;
    if (was_flagged && g.flagged) return ++rej.flagged, false;
    return true;
  }

  /// True when the own UV measurement m says the track is wrong: the track is stamped ahead of
  /// every trusted time (a future message started it), or it was started by messages alone (no
  /// UV yet: nothing could cross-check them) and m is outside the restart gate. Tracks with UV
  /// history are not restarted: UV ranging has heavy tails (photon counts near the detection
  /// limit), and the UKF update absorbs an outlier at lower cost than a restart.
  static bool uv_contradicts(const TrackManager& tm, int id, const TrackEstimate& cur,
                             const Buffered& m, double clock_before_s) {
    const TrackManagerParams& p = tm.params_;
    if (cur.t_s > std::max(clock_before_s, m.t_s) + p.max_future_s) return true;
    if (m.kind != kRangeBearing || m.t_s < cur.t_s || tm.history_.at(id).uv_seen)
      return false;
    const TrackEstimate e = predict(cur, m.t_s, p.q_jerk, p);
    return range_bearing_nis(e.p_m(), e.P.topLeftCorner<2, 2>(), m.z(0), m.sigma(0), m.z(1),
                             m.sigma(1), m.observer_p_m) > chi2_gate(2, p.uv_restart_prob);
  }

  static void add(TrackManager& tm, int id, const Buffered& m) {
    const double clock_before = tm.clock_s_;
    if (m.kind != kState) {
      tm.clock_s_ = std::max(tm.clock_s_, m.t_s);  // own sensor: the receiver's clock
      if (m.kind == kRangeBearing) tm.last_uv_[id] = m;
    } else if (!admit_message(tm, id, m)) {
      return;
    }
    auto it = tm.tracks_.find(id);
    if (it != tm.tracks_.end()) {
      if (m.t_s - it->second.t_s > tm.params_.timeout_s) {
        ++tm.events_.restart_gap;  // the filter would predict over the gap: start afresh
        erase_track(tm, id);
      } else if (m.kind != kState && uv_contradicts(tm, id, it->second, m, clock_before)) {
        ++tm.events_.restart_uv;
        erase_track(tm, id);
      }
      it = tm.tracks_.find(id);
    }
    if (it == tm.tracks_.end()) {
      if (m.kind == kRange) {
        ++tm.rejections_.no_track;
        return;
      }
      start_track(tm, id, m);
      return;
    }
    History& h = tm.history_[id];
    const TrackEstimate& cur = it->second;
    if (m.t_s >= cur.t_s) {
      TrackEstimate post = apply(cur, m, tm.params_);  // may throw: nothing committed yet
      h.entries.push_back(m);  // one copy of m, then its estimate (issue 10)
      h.entries.back().post = post;
      it->second = std::move(post);
    } else if (m.t_s >= cur.t_s - tm.params_.max_msg_age_s && m.t_s >= h.anchor.t_s) {
      reprocess(tm, h, it->second, m);
    } else {
      ++tm.rejections_.stale;
      return;
    }
    if (!covariance_ok(it->second.P) && m.kind != kRange) {
      ++tm.events_.restart_numeric;  // never keep a covariance that lost definiteness
      erase_track(tm, id);
      start_track(tm, id, m);
      return;
    }
    if (m.kind == kState) note_message(tm, id, m.t_s);
    if (m.kind != kState) h.uv_seen = true;
    tm.last_update_s_[id] = it->second.t_s;
    trim(tm, id, h, it->second.t_s);
  }

  /// Keep max_msg_age_s and at most max_buffered entries behind the track time.
  static void trim(TrackManager& tm, int id, History& h, double track_t_s) {
    const double keep_from = track_t_s - tm.params_.max_msg_age_s;
    std::size_t drop = 0;
    while (drop < h.entries.size() && h.entries[drop].t_s < keep_from) ++drop;
    const std::size_t cap = static_cast<std::size_t>(tm.params_.max_buffered);
    if (h.entries.size() - drop > cap) drop = h.entries.size() - cap;
    if (drop > 0) {
      h.anchor = h.entries[drop - 1].post;
      h.entries.erase(h.entries.begin(), h.entries.begin() + long(drop));
    }
    auto mt = tm.msg_times_.find(id);
    if (mt != tm.msg_times_.end()) {  // older stamps are rejected as stale anyway
      mt->second.erase(mt->second.begin(), mt->second.lower_bound(h.anchor.t_s));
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
    const double dt = t_s - e.t_s;
    TrackEstimate out = e;
    if (dt <= 0.0) return out;
    if (!e.turn.empty()) {
      turn_track_predict(out.turn, dt, p);
      out.t_s = t_s;
      sync(out);
      return out;
    }
    out.t_s = t_s;
    ca_predict(out.x, out.P, dt, q_jerk);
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
  check_range("range_m", z.range_m, 0.0, kMaxRange_m);
  check_range("range_sigma_m", z.range_sigma_m, 0.0, kMaxRange_m, true, false);
  check_finite("bearing_rad", z.bearing_rad);
  check_range("bearing_sigma_rad", z.bearing_sigma_rad, 0.0, kTwoPi, true, false);
  check_magnitude("observer_p_m.x", z.observer_p_m.x(), kMaxCoord_m);
  check_magnitude("observer_p_m.y", z.observer_p_m.y(), kMaxCoord_m);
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
  check_range("range_m", range_m, 0.0, kMaxRange_m);
  check_range("range_sigma_m", range_sigma_m, 0.0, kMaxRange_m, true, false);
  check_magnitude("observer_p_m.x", observer_p_m.x(), kMaxCoord_m);
  check_magnitude("observer_p_m.y", observer_p_m.y(), kMaxCoord_m);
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
  for (int k = 0; k < 2; ++k) {
    check_magnitude(k ? "p_m.y" : "p_m.x", msg.p_m(k), kMaxCoord_m);
    check_magnitude(k ? "v_mps.y" : "v_mps.x", msg.v_mps(k), kMaxMsgValue);
    check_magnitude(k ? "a_mps2.y" : "a_mps2.x", msg.a_mps2(k), kMaxMsgValue);
  }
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
  const std::size_t rejected_before = rejected_count();
  Impl::add(*this, msg.sender_id, m);
  if (!msg.has_intent || rejected_count() != rejected_before) return;
  auto it = intents_.find(msg.sender_id);
  if (it != intents_.end() && it->second.t_msg_s > msg.timestamp_s) return;  // keep the newest
  intents_[msg.sender_id] = AnnouncedIntent{msg.timestamp_s, msg.p_m, msg.heading_rad, msg.intent};
}

const AnnouncedIntent* TrackManager::intent(int id) const {
  const auto it = intents_.find(id);
  return it == intents_.end() || !has(id) ? nullptr : &it->second;
}

std::vector<double> TrackManager::mode_probabilities(int id) const {
  return Impl::get(*this, id).turn.mu.to_vector();
}

void TrackManager::update_state_message(const StateMessage& msg, double receiver_t_s) {
  check_finite("receiver_t_s", receiver_t_s);
  clock_s_ = std::max(clock_s_, receiver_t_s);
  update_state_message(msg);
}

void TrackManager::drop_stale(double t_s) {
  check_finite("t_s", t_s);
  clock_s_ = std::max(clock_s_, t_s);
  for (auto it = last_update_s_.begin(); it != last_update_s_.end();) {
    // not updated for timeout_s, or stamped ahead of the clock (never true for admitted data)
    if (t_s - it->second > params_.timeout_s || it->second > t_s + params_.max_future_s) {
      const int id = it->first;
      ++it;
      Impl::erase_track(*this, id);
    } else {
      ++it;
    }
  }
}

void TrackManager::forget(int id) { Impl::erase_track(*this, id); }

bool TrackManager::is_flagged(int id) const {
  const auto it = integrity_.find(id);
  return it != integrity_.end() && it->second.flagged;
}

std::vector<int> TrackManager::flagged_ids() const {
  std::vector<int> out;
  for (const auto& kv : integrity_)
    if (kv.second.flagged) out.push_back(kv.first);
  return out;
}

TrackManagerParams TrackManager::horizon_params(int id, double t_s) const {
  if (params_.horizon_tau_uv_s < 0.0 || t_s - last_message_s(id) <= params_.max_msg_age_s)
    return params_;
  TrackManagerParams p = params_;  // a UV-only track (§4.8)
  p.horizon_tau_acc_s = p.horizon_tau_omega_s = params_.horizon_tau_uv_s;
  return p;
}

double TrackManager::last_message_s(int id) const {
  const auto it = integrity_.find(id);
  return it == integrity_.end() ? -HUGE_VAL : it->second.last_applied_s;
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
  if (!e.turn.empty())
    return turn_track_trajectory(e.turn, horizon_params(id, t_s), t_s, horizon_s, dt_s);
  PredictedTrajectory tr;
  tr.t0_s = t_s;
  tr.dt_s = dt_s;
  ca_position_horizon(e.x, e.P, params_.q_jerk, dt_s, n, tr.mean_m, tr.cov_m2);
  return tr;
}

void TrackManager::predict_trajectory_into(int id, double t_s, double horizon_s,
                                           double dt_s, PredictedTrajectory& out) const {
  prediction_sample_count(horizon_s, dt_s);  // the horizon is checked first, as before
  predict_trajectory_into(id, estimate(id, t_s), t_s, horizon_s, dt_s, out);
}

void TrackManager::predict_trajectory_into(int id, const TrackEstimate& e, double t_s,
                                           double horizon_s, double dt_s,
                                           PredictedTrajectory& out) const {
  const std::size_t n = prediction_sample_count(horizon_s, dt_s);  // capped: no bad_alloc
  if (!e.turn.empty()) {
    turn_track_trajectory_into(e.turn, horizon_params(id, t_s), t_s, horizon_s, dt_s, out);
    return;
  }
  out.t0_s = t_s;
  out.dt_s = dt_s;
  ca_position_horizon(e.x, e.P, params_.q_jerk, dt_s, n, out.mean_m, out.cov_m2);
}

}  // namespace uvswarm
