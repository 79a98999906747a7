/// @file simulator.cpp
/// @brief Two-phase swarm simulator (see simulator.hpp and docs/algorithm.md section 7).
#include "uvswarm/simulator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <random>
#include <unordered_map>
#include <utility>

#include "uvswarm/check.hpp"
#include "uvswarm/close_range.hpp"
#include "uvswarm/degraded_mode.hpp"
#include "uvswarm/faults.hpp"
#include "uvswarm/fence.hpp"
#include "uvswarm/message_auth.hpp"
#include "uvswarm/planner.hpp"
#include "uvswarm/imm_reach.hpp"
#include "uvswarm/intent.hpp"
#include "uvswarm/prediction.hpp"
#include "uvswarm/prediction_log.hpp"
#include "uvswarm/predictor.hpp"
#include "uvswarm/reachability.hpp"
#include "uvswarm/sensing.hpp"
#include "uvswarm/spatial_index.hpp"
#include "uvswarm/thread_clock.hpp"
#include "uvswarm/track_manager.hpp"
#include "broadcast.hpp"
#include "contact_monitor.hpp"
#include "phase_profile.hpp"
#include "worker_pool.hpp"

namespace uvswarm {

const char* to_string(EventKind k) {
  switch (k) {
    case EventKind::ThreatChange: return "threat";
    case EventKind::Replan: return "replan";
    case EventKind::NearMiss: return "near_miss";
    case EventKind::Collision: return "collision";
    case EventKind::ObstacleCollision: return "obstacle_collision";
    case EventKind::Arrived: return "arrived";
  }
  return "unknown";
}

namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct PendingMessage {
  double deliver_s = 0.0;
  SignedStateMessage msg;
};

/// A horizon prediction waiting for the truth at step `due_step`.
struct PendingPrediction {
  int due_step = 0;
  int target = -1;
  double horizon_s = 0.0;
  Vec2 p_m{0.0, 0.0};
};

/// Everything one drone owns. Phase 1 of drone i writes only its own Agent.
struct Agent {
  Agent(const TrackManagerParams& tp, MessageVerifier v) : tracks(tp), verifier(std::move(v)) {}
  TrackManager tracks;
  MessageVerifier verifier;                  ///< HMAC tag + anti-replay window per sender
  std::size_t malformed = 0;                 ///< authentic messages with out-of-range values
  std::map<int, LinkStateMachine> links;     ///< per neighbour id
  std::map<int, ThreatState> threats;        ///< hysteresis memory per neighbour id
  std::map<int, double> last_msg_s;          ///< timestamp of the newest message applied per id
  PlannerMemory memory;
  std::deque<PendingMessage> inbox;          ///< ordered by delivery time (FIFO: fixed latency)
  /// Per recorded horizon: predictions awaiting their truth, ordered by due step.
  std::vector<std::deque<PendingPrediction>> pending;
  // Phase-1 outputs.
  double v_cmd_mps = 0.0, omega_cmd_radps = 0.0;
  double chosen_direction_rad = 0.0;  ///< the planner's direction (intent turn duration)
  double plan_v_target_mps = kNaN, plan_accel_mps2 = 0.0;  ///< its speed plan (intent.hpp)
  double v_cap_mps = HUGE_VAL;        ///< degraded-mode speed cap of the decision
  std::int8_t status = -1;
  std::int8_t max_threat = 0;
  double plan_time_us = kNaN;
  std::vector<SimEvent> events;
  std::vector<PredErrorRow> pred_err;
  std::vector<PredHorizonRow> pred_err_horizon;
  PredictionLog pred_log;  ///< this step's predictions (SimConfig::record_predictions)
  // Scratch reused between steps (no heap churn in the hot loop).
  std::vector<int> neighbours;
  std::vector<NeighbourTrack> tracks_out;
  std::vector<PredictedTrajectory> spare_predictions;  ///< last step's buffers, reused
  std::vector<int> seen;
  std::vector<RangeBearingMeasurement> uv_now;  ///< this step's own UV fixes, ids ascending
  PredictionEnvelope envelope;          ///< scratch of skip_far_horizon
  std::uint64_t horizons_skipped = 0;   ///< predictions left empty (skip_far_horizon)
  detail::PhaseTimes prof;  ///< per-phase time (SimConfig::profile_phases)
};

/// Distance from point g to the segment [a, b].
double segment_distance(const Vec2& a, const Vec2& b, const Vec2& g) {
  const Vec2 ab = b - a;
  const double L2 = ab.squaredNorm();
  const double s = L2 > 0.0 ? std::clamp((g - a).dot(ab) / L2, 0.0, 1.0) : 0.0;
  return (a + s * ab - g).norm();
}

}  // namespace

std::uint64_t stream_seed(std::uint64_t seed, std::uint64_t a, std::uint64_t b) {
  return splitmix64(splitmix64(splitmix64(seed) ^ a) ^ (b * 0xD1B54A32D192ED03ULL));
}

namespace {
/// Validates before any member is built from the config (messages then name the field).
const SimConfig& validated(const SimConfig& c) {
  c.validate();
  return c;
}
}  // namespace

struct Simulator::Impl {
  explicit Impl(const SimConfig& c)
      : cfg(validated(c)), sensor(cfg), grid(cfg.zones.R3_m), contacts(cfg), pool(cfg.threads),
        broadcast(cfg) {}

  SimConfig cfg;
  std::unique_ptr<Planner> planner;
  UvSensor sensor;
  SpatialGrid grid;
  detail::ContactMonitor contacts;
  detail::WorkerPool pool;
  detail::Broadcaster broadcast;
  TrackManagerParams track_params;  ///< cfg.tracking with the window widened for the latency
  BlindPolicy blind_policy = BlindPolicy::Hold;  ///< cfg.faults.blind_policy, parsed once
  int k = 0;              ///< current step index, t = k·dt
  int k_max = 0;          ///< last step index (t_max)
  std::size_t n = 0;
  std::vector<DroneState> state;
  std::vector<Vec2> accel_mps2;   ///< true acceleration: backward difference of velocity
  std::vector<Vec2> positions;    ///< snapshot positions for the grid
  std::vector<std::uint8_t> active;
  std::vector<std::uint8_t> just_arrived;  ///< arrived in this step's phase 2 (departure notice)
  std::vector<Agent> agents;
  std::unordered_map<int, std::size_t> index_of;  ///< drone id -> config index
  std::vector<std::size_t> by_id;                 ///< config indices sorted by drone id
  std::vector<int> horizon_steps;
  Predictor predictor = Predictor::CA;
  /// cfg.thin_far_horizons where it can apply: CT / IMM tracks, no prediction-error records.
  bool thin_horizons = false;
  /// Per drone: the primitive it flies since its last decision (written in phase 2, read by
  /// the next step's phase 1 when its state message is sent); has_intent false until then.
  std::vector<Intent> intent_now;
  std::vector<std::uint8_t> has_intent;
  SimResult rec;
  bool finalised = false;  ///< run() has appended the final sample
  detail::PhaseTimes serial_prof;  ///< the serial parts of the step (profile_phases)
  std::chrono::steady_clock::time_point wall_start;

  double t() const { return k * cfg.dt_s; }
  void init();
  void setup_planners();
  void phase1(std::size_t i);
  void sense(std::size_t i, Agent& a, std::mt19937_64& rng);
  void deliver(Agent& a, double t_s);
  void assess_and_plan(std::size_t i, Agent& a);
  bool degraded_neighbour(std::size_t i, const Agent& a, int id, std::size_t j,
                          double dist_m) const;
  bool blind_hold(std::size_t i) const;
  void hold_command(std::size_t i, Agent& a);
  void add_counters();
  void add_phase_times();
  void noncooperative_command(std::size_t i, Agent& a);
  void check_horizon_predictions(std::size_t i, Agent& a);
  const AnnouncedIntent* fresh_intent(const Agent& a, int id, double t_s) const;
  void predict_neighbour(const Agent& a, int id, const TrackEstimate& est, double t_s,
                         PredictedTrajectory& out) const;
  bool skip_far_horizon(Agent& a, const PlanInput& in, const TrackEstimate& est,
                        const PredictedTrajectory& self_pred, NeighbourTrack& nt) const;
  void phase2(std::size_t i);
  void record_sample(bool with_decisions);
  void merge_events();
  void merge_predictions();
  /// Step k records the planners' predictions (opt-in, every k-th step, until the cap).
  bool records_predictions() const {
    return cfg.record_predictions.on() && k % cfg.record_predictions.every_steps == 0 &&
           std::isnan(rec.predictions.truncated_at_s);
  }
  void announce_departures();
  /// Appends the intents flown from this step (SimResult::intent_log); set: phase2 ran for i.
  void record_intents(const std::vector<std::uint8_t>* set);
  bool finished() const {
    return k >= k_max || std::none_of(active.begin(), active.end(), [](auto f) { return f; });
  }
};

void Simulator::Impl::init() {
  planner = make_planner(cfg.planner);
  for (const auto& kv : cfg.planner_params) planner->set_param(kv.first, kv.second);
  n = cfg.drones.size();
  k_max = static_cast<int>(std::ceil(cfg.t_max_s / cfg.dt_s - 1e-9));
  state.resize(n);
  accel_mps2.assign(n, Vec2::Zero());
  positions.resize(n);
  active.assign(n, 1);
  just_arrived.assign(n, 0);
  agents.reserve(n);
  predictor = parse_predictor(cfg.predictor);
  blind_policy = parse_blind_policy(cfg.faults.blind_policy, "faults.blind_policy");
  // A message is at most latency old on arrival: the window and timeout must cover it.
  track_params = cfg.tracking;
  track_params.model = track_model_for(predictor);
  const double age = cfg.comms.latency_s + 2.0 * cfg.dt_s;
  track_params.max_msg_age_s = std::min(60.0, std::max(track_params.max_msg_age_s, age));
  track_params.timeout_s = std::min(60.0, std::max(track_params.timeout_s, age));
  thin_horizons = cfg.thin_far_horizons && track_params.model != TrackModel::CA &&
                  !cfg.record_prediction_errors;
  intent_now.assign(n, Intent{});
  has_intent.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const DroneConfig& d = cfg.drones[i];
    state[i].p_m = d.start_m;
    state[i].heading_rad = d.heading0_rad;
    state[i].v_mps = d.v0_mps;
    state[i].omega_radps = 0.0;
    agents.emplace_back(track_params, broadcast.make_verifier());
    index_of[d.id] = i;
    by_id.push_back(i);
  }
  std::sort(by_id.begin(), by_id.end(),
            [&](std::size_t a, std::size_t b) { return cfg.drones[a].id < cfg.drones[b].id; });
  std::vector<double> hs = cfg.pred_err_horizons_s;
  if (hs.empty()) hs.push_back(cfg.horizon_s);
  for (double h : hs) horizon_steps.push_back(cfg.steps_for(h));
  rec.n_drones = static_cast<int>(n);
  for (const auto& d : cfg.drones) {
    rec.ids.push_back(d.id);
    rec.radius_m.push_back(d.radius_m);
    rec.goal_m.push_back(d.goal_m.x());
    rec.goal_m.push_back(d.goal_m.y());
  }
  rec.arrived_s.assign(n, kNaN);
  if (cfg.record_predictions.on()) {
    const std::size_t n_pred = prediction_sample_count(cfg.horizon_s, cfg.dt_s);
    rec.predictions.configure(cfg.record_predictions, n_pred, cfg.dt_s);
    for (Agent& a : agents) a.pred_log.configure(cfg.record_predictions, n_pred, cfg.dt_s);
  }
  setup_planners();
}

void Simulator::Impl::setup_planners() {
  pool.parallel_for(n, [&](std::size_t i) {
    const DroneConfig& d = cfg.drones[i];
    if (!d.cooperative) return;
    SetupInput in;
    in.start_m = d.start_m;
    in.goal_m = d.goal_m;
    in.radius_m = d.radius_m;
    in.obstacles = &cfg.obstacles;
    in.bounds_min_m = cfg.bounds_min_m;
    in.bounds_max_m = cfg.bounds_max_m;
    in.seed = stream_seed(cfg.seed, static_cast<std::uint64_t>(d.id), ~0ULL);
    planner->setup(in, agents[i].memory);
  });
}

/// UV sensing of every neighbour within R3 (ids ascending), link state machines, state
/// messages over connected lambda2 links, UKF range+bearing updates.
void Simulator::Impl::sense(std::size_t i, Agent& a, std::mt19937_64& rng) {
  const double t_s = t();
  grid.query(state[i].p_m, cfg.zones.R3_m, a.neighbours, static_cast<int>(i));
  std::sort(a.neighbours.begin(), a.neighbours.end(),
            [&](int x, int y) { return cfg.drones[x].id < cfg.drones[y].id; });
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  a.seen.clear();
  a.uv_now.clear();
  const bool i_ranges = broadcast.fault(i) != TransceiverFault::NoRanging;
  for (int j : a.neighbours) {
    const DroneConfig& dj = cfg.drones[j];
    // A failed ranging receiver (i) or UV beacon (j) gives no range; the lambda2 link then
    // follows the true distance (faults.hpp).
    const bool ranged = i_ranges && broadcast.fault(j) != TransceiverFault::Unrangeable;
    auto z = ranged ? sensor.measure(dj.id, state[i].p_m, state[j].p_m, t_s, rng)
                    : std::optional<RangeBearingMeasurement>{};
    if (ranged && !z) continue;
    if (z) z->range_m = std::max(1e-3, z->range_m + broadcast.range_bias_m(i));
    const Zone zone =
        classify_zone(z ? z->range_m : (state[j].p_m - state[i].p_m).norm(), cfg.zones);
    LinkStateMachine& link = a.links[dj.id];
    link.update(zone, t_s, cfg.link);
    a.seen.push_back(dj.id);
    if (z) {
      detail::PhaseTimer tt(cfg.profile_phases, a.prof, detail::kTracking);
      a.tracks.update_range_bearing(*z);
      a.uv_now.push_back(*z);
    }
    // Non-cooperative drones carry a UV beacon (they can be ranged) but never broadcast.
    const auto& out = broadcast.outgoing(static_cast<std::size_t>(j));
    if (!out || !link.can_exchange(zone)) continue;
    if (cfg.comms.loss_prob > 0.0 && u01(rng) < cfg.comms.loss_prob) continue;
    if (link_dropped(cfg.seed, cfg.drones[i].id, dj.id, t_s, cfg.faults)) continue;
    a.inbox.push_back(PendingMessage{t_s + cfg.comms.latency_s, *out});
  }
  // Links of neighbours not sensed this step see them out of range (and time out).
  for (auto it = a.links.begin(); it != a.links.end();) {
    if (!std::binary_search(a.seen.begin(), a.seen.end(), it->first)) {
      it->second.update(Zone::OutOfRange, t_s, cfg.link);
      if (it->second.state == LinkState::None) {
        it = a.links.erase(it);
        continue;
      }
    }
    ++it;
  }
}

/// Applies every state message due by t_s (sent at most latency ago).
void Simulator::Impl::deliver(Agent& a, double t_s) {
  const double eps = 1e-9 * cfg.dt_s;
  while (!a.inbox.empty() && a.inbox.front().deliver_s <= t_s + eps) {
    const SignedStateMessage& m = a.inbox.front().msg;
    if (!cfg.faults.authenticate || a.verifier.verify(m) == AuthResult::Ok) {
      if (m.msg.leaving) {  // departure notice (docs §5.14): the sender has left the airspace
        a.tracks.forget(m.msg.sender_id);
        a.inbox.pop_front();
        continue;
      }
      try {
        const std::size_t rejected_before = a.tracks.rejected_count();
        a.tracks.update_state_message(m.msg, t_s);
        if (a.tracks.rejected_count() == rejected_before) {  // applied: a fresh message
          double& last = a.last_msg_s.try_emplace(m.msg.sender_id, -HUGE_VAL).first->second;
          last = std::max(last, m.msg.timestamp_s);
        }
      } catch (const std::invalid_argument&) {
        ++a.malformed;  // an authentic sender with absurd values: never trusted, never fatal
      }
    }
    a.inbox.pop_front();
  }
}

/// Compares horizon predictions made h seconds ago with the truth now.
void Simulator::Impl::check_horizon_predictions(std::size_t i, Agent& a) {
  a.pending.resize(horizon_steps.size());
  for (auto& queue : a.pending) {
    while (!queue.empty() && queue.front().due_step <= k) {
      const PendingPrediction& pp = queue.front();
      const std::size_t j = index_of.at(pp.target);
      if (pp.due_step == k && active[j]) {
        a.pred_err_horizon.push_back(PredHorizonRow{t(), cfg.drones[i].id, pp.target,
                                                    pp.horizon_s, (pp.p_m - state[j].p_m).norm()});
      }
      queue.pop_front();
    }
  }
}

/// Neighbour id's announced intent when the predictor flies it (predictor "intent", fresh).
const AnnouncedIntent* Simulator::Impl::fresh_intent(const Agent& a, int id, double t_s) const {
  if (predictor != Predictor::Intent) return nullptr;
  const AnnouncedIntent* ai = a.tracks.intent(id);
  if (ai && t_s - ai->t_msg_s <= cfg.intent.max_age_s + 1e-9 * cfg.dt_s && t_s >= ai->t_msg_s)
    return ai;
  return nullptr;
}

/// Neighbour id's trajectory over the horizon: along its announced primitive while the intent
/// is fresh (predictor "intent"), else from its track's model.
void Simulator::Impl::predict_neighbour(const Agent& a, int id, const TrackEstimate& est,
                                        double t_s, PredictedTrajectory& out) const {
  if (const AnnouncedIntent* ai = fresh_intent(a, id, t_s)) {
    out = predict_along_intent(ai->p_m, ai->heading_rad, ai->t_msg_s, ai->intent, cfg.intent,
                               t_s, cfg.horizon_s, cfg.dt_s);
    return;
  }
  // est = a.tracks.estimate(id, t_s), computed once (reuses out's buffers)
  a.tracks.predict_trajectory_into(id, est, t_s, cfg.horizon_s, cfg.dt_s, out);
}

/// Issue 10 (docs/algorithm.md "Performance, fourth pass"): a CT / IMM track's horizon is not
/// computed (nt.prediction left empty) when its envelope (imm_reach.hpp) proves that the
/// closest approach stays beyond R2, so that assess_threat would return Safe for a neighbour
/// that was Safe, and the planner says it reads nothing of it (Planner::needs_prediction).
/// est is the track's estimate at in.t_s (the one predict_trajectory_into would compute).
bool Simulator::Impl::skip_far_horizon(Agent& a, const PlanInput& in, const TrackEstimate& est,
                                       const PredictedTrajectory& self_pred,
                                       NeighbourTrack& nt) const {
  if (est.turn.empty() || fresh_intent(a, nt.id, in.t_s)) return false;
  const EnvelopeProbe probe{&self_pred, cfg.threat_sigma_scale, cfg.zones.R2_m};
  if (!imm_prediction_envelope(est.turn, a.tracks.horizon_params(nt.id, in.t_s), in.t_s,
                               cfg.dt_s, self_pred.size(), a.envelope, &probe))
    return false;
  if (!(envelope_closest_approach_lower_bound(self_pred, a.envelope, cfg.threat_sigma_scale) >
        cfg.zones.R2_m))
    return false;
  nt.threat = ThreatState::Safe;
  if (planner->needs_prediction(in, nt, a.envelope)) return false;
  nt.prediction.t0_s = in.t_s;
  nt.prediction.dt_s = cfg.dt_s;
  nt.prediction.mean_m.clear();
  nt.prediction.cov_m2.clear();
  ++a.horizons_skipped;
  return true;
}

/// Tracks -> NeighbourTrack list with predictions and threat states -> one planner decision.
void Simulator::Impl::assess_and_plan(std::size_t i, Agent& a) {
  const double t_s = t();
  const DroneState& s = state[i];
  const std::uint64_t nested0 = a.prof.ns[detail::kTracking] + a.prof.ns[detail::kPrediction];
  detail::PhaseTimer threat_timer(cfg.profile_phases, a.prof, detail::kThreat);
  const PredictedTrajectory self_pred =
      extrapolate_arc(s.p_m, s.heading_rad, s.v_mps, cfg.threat_self_turning ? s.omega_radps : 0.0,
                      t_s, cfg.horizon_s, cfg.dt_s);
  for (NeighbourTrack& old : a.tracks_out) a.spare_predictions.push_back(std::move(old.prediction));
  a.tracks_out.clear();
  int max_threat = 0;
  bool slow = broadcast.fault(i) == TransceiverFault::NoRanging;
  PlanInput in;  // all but the neighbours (Planner::needs_prediction reads it in the loop)
  in.t_s = t_s;
  in.dt_s = cfg.dt_s;
  in.self = s;
  in.radius_m = cfg.drones[i].radius_m;
  in.goal_m = cfg.drones[i].goal_m;
  in.obstacles = &cfg.obstacles;
  in.limits = cfg.limits;
  in.self_id = cfg.drones[i].id;
  const bool thin = thin_horizons && !records_predictions();
  for (int id : a.tracks.ids()) {
    const std::size_t j = index_of.at(id);
    detail::PhaseTimer te(cfg.profile_phases, a.prof, detail::kTracking);
    const TrackEstimate est = a.tracks.estimate(id, t_s);
    te.stop();
    NeighbourTrack nt;
    if (!a.spare_predictions.empty()) {  // last step's buffers: no allocation in the loop
      nt.prediction = std::move(a.spare_predictions.back());
      a.spare_predictions.pop_back();
    }
    nt.id = id;
    nt.p_m = est.p_m();
    nt.v_mps = est.v_mps();
    nt.a_mps2 = est.a_mps2();
    nt.pos_cov_m2 = est.P.block<2, 2>(0, 0);
    nt.vel_cov_m2ps2 = est.P.block<2, 2>(2, 2);
    nt.radius_m = cfg.drones[j].radius_m;
    const double dist_m = (nt.p_m - s.p_m).norm();
    const bool degraded = degraded_neighbour(i, a, id, j, dist_m);
    if (degraded) nt.radius_m += cfg.faults.uv_only_margin_m;  // one source only: wider margin
    if (degraded && dist_m <= cfg.zones.R2_m) slow = true;
    const auto lm = a.last_msg_s.find(id);
    if (lm != a.last_msg_s.end()) nt.msg_age_s = std::max(0.0, t_s - lm->second);
    set_uv_fix(a.uv_now, t_s, nt);  // §5.26: the close-range rule reads the measurement
    auto prev = a.threats.find(id);
    const ThreatState before = prev == a.threats.end() ? ThreatState::Safe : prev->second;
    bool skipped = false;
    {
      detail::PhaseTimer tp(cfg.profile_phases, a.prof, detail::kPrediction);
      skipped = thin && before == ThreatState::Safe && skip_far_horizon(a, in, est, self_pred, nt);
      if (!skipped) predict_neighbour(a, id, est, t_s, nt.prediction);
    }
    // Safe and provably staying Safe (closest approach > R2, reachability.hpp): the sweep is
    // skipped, the state is what assess_threat would return.
    if (skipped) {
      nt.threat = ThreatState::Safe;
    } else if (before == ThreatState::Safe &&
               closest_approach_lower_bound(self_pred, nt.prediction, cfg.threat_sigma_scale) >
                   cfg.zones.R2_m) {
      nt.threat = ThreatState::Safe;
    } else {
      const ClosestApproach ca =
          closest_approach(self_pred, nt.prediction, cfg.threat_sigma_scale);
      nt.threat = assess_threat(ca, cfg.zones, cfg.threat, before);
    }
    if (nt.threat != before) {
      a.events.push_back(SimEvent{t_s, cfg.drones[i].id, id, EventKind::ThreatChange,
                                  static_cast<double>(nt.threat)});
    }
    a.threats[id] = nt.threat;
    max_threat = std::max(max_threat, static_cast<int>(nt.threat));
    if (cfg.record_prediction_errors && active[j]) {
      a.pred_err.push_back(PredErrorRow{t_s, cfg.drones[i].id, id, (nt.p_m - state[j].p_m).norm(),
                                        (nt.v_mps - state[j].velocity()).norm(),
                                        (nt.a_mps2 - accel_mps2[j]).norm()});
      a.pending.resize(horizon_steps.size());
      for (std::size_t h = 0; h < horizon_steps.size(); ++h) {
        const int kh = horizon_steps[h];
        if (kh < 1 || kh >= static_cast<int>(nt.prediction.size())) continue;
        a.pending[h].push_back(
            PendingPrediction{k + kh, id, kh * cfg.dt_s, nt.prediction.mean_m[kh]});
      }
    }
    a.tracks_out.push_back(std::move(nt));
  }
  // Forget the threat memory of dropped tracks.
  for (auto it = a.threats.begin(); it != a.threats.end();) {
    it = a.tracks.has(it->first) ? std::next(it) : a.threats.erase(it);
  }
  for (auto it = a.last_msg_s.begin(); it != a.last_msg_s.end();) {
    it = a.tracks.has(it->first) ? std::next(it) : a.last_msg_s.erase(it);
  }
  a.max_threat = static_cast<std::int8_t>(max_threat);
  if (records_predictions()) {  // exactly the trajectories the planner receives below
    for (const NeighbourTrack& nt : a.tracks_out)
      a.pred_log.append(t_s, cfg.drones[i].id, nt.id, nt.prediction);
  }

  in.neighbours = &a.tracks_out;
  threat_timer.stop();  // minus the estimates and predictions timed inside the loop
  a.prof.ns[detail::kThreat] -=
      a.prof.ns[detail::kTracking] + a.prof.ns[detail::kPrediction] - nested0;
  detail::PhaseTimer plan_timer(cfg.profile_phases, a.prof, detail::kPlanning);
  const double t0_us = thread_cpu_time_us();  // CPU, not wall: preemption is not planning
  const PlanOutput out = planner->plan(in, a.memory);
  a.plan_time_us = thread_cpu_time_us() - t0_us;
  a.v_cmd_mps = out.v_cmd_mps;
  a.v_cap_mps = slow ? cfg.faults.degraded_speed_factor * cfg.limits.v_max_mps : HUGE_VAL;
  a.v_cmd_mps = std::min(a.v_cmd_mps, a.v_cap_mps);
  a.plan_v_target_mps = out.diag.plan_v_target_mps;
  a.plan_accel_mps2 = out.diag.plan_accel_mps2;
  a.omega_cmd_radps = out.omega_cmd_radps;
  a.chosen_direction_rad = out.diag.chosen_direction_rad;
  a.status = static_cast<std::int8_t>(out.status);
  if (out.diag.replanned) {
    a.events.push_back(SimEvent{t_s, cfg.drones[i].id, -1, EventKind::Replan, 1.0});
  }
}

/// True when neighbour `id` (config index j) is tracked by one source only: by messages alone
/// (own ranging or its beacon failed), or by UV alone while the link is up (its messages are
/// lost, late or failing the gates: TrackManager flagged it).
bool Simulator::Impl::degraded_neighbour(std::size_t i, const Agent& a, int id,
                                         std::size_t j, double dist_m) const {
  if (broadcast.fault(i) == TransceiverFault::NoRanging ||
      broadcast.fault(j) == TransceiverFault::Unrangeable)
    return true;
  if (!cfg.drones[j].cooperative) return false;  // never broadcasts: the planner knows
  if (a.tracks.is_flagged(id)) return true;
  const auto l = a.links.find(id);
  const bool connected = l != a.links.end() && l->second.state == LinkState::Connected;
  // messages are expected only while connected and within R2 (LinkStateMachine::can_exchange)
  return connected && dist_m <= cfg.zones.R2_m &&
         t() - a.tracks.last_message_s(id) > track_params.max_msg_age_s + cfg.dt_s;
}

/// Sums every receiver's message counters into the record (SimResult::counters).
void Simulator::Impl::add_counters() {
  auto& c = rec.counters;
  for (const Agent& a : agents) {
    const AuthCounts& au = a.verifier.counts();
    const RejectionCounts& r = a.tracks.rejections();
    const TrackEventCounts& e = a.tracks.track_events();
    c["auth_accepted"] += au.accepted;
    c["auth_bad_mac"] += au.bad_mac;
    c["auth_unknown_sender"] += au.unknown_sender;
    c["auth_reused_seq"] += au.reused_seq;
    c["msg_malformed"] += a.malformed;
    c["rej_stale"] += r.stale;
    c["rej_future"] += r.future;
    c["rej_duplicate"] += r.duplicate;
    c["rej_gate_track"] += r.gate_track;
    c["rej_gate_uv"] += r.gate_uv;
    c["rej_flagged"] += r.flagged;
    c["rej_no_track"] += r.no_track;
    c["restart_gap"] += e.restart_gap;
    c["restart_uv"] += e.restart_uv;
    c["restart_numeric"] += e.restart_numeric;
    c["flags_raised"] += e.flags_raised;
    c["flags_cleared"] += e.flags_cleared;
    c["horizons_skipped"] += a.horizons_skipped;
  }
}

/// Per-phase times summed over drones (parallel phases) and the serial parts: "prof_ns_<phase>".
void Simulator::Impl::add_phase_times() {
  for (int p = 0; p < detail::kPhaseCount; ++p) {
    std::uint64_t total = serial_prof.ns[p];
    for (const Agent& a : agents) total += a.prof.ns[p];
    rec.counters[std::string("prof_ns_") + detail::phase_name(p)] = total;
  }
}

/// A non-cooperative drone turns (at most omega_max) towards its goal and flies at v0.
void Simulator::Impl::noncooperative_command(std::size_t i, Agent& a) {
  const DroneState& s = state[i];
  const Vec2 to_goal = cfg.drones[i].goal_m - s.p_m;
  const double err = wrap_angle(std::atan2(to_goal.y(), to_goal.x()) - s.heading_rad);
  a.v_cmd_mps = cfg.drones[i].v0_mps;
  a.omega_cmd_radps =
      std::clamp(err / cfg.dt_s, -cfg.limits.omega_max_radps, cfg.limits.omega_max_radps);
  a.status = -1;
  a.max_threat = 0;
  a.plan_time_us = kNaN;
}

void Simulator::Impl::phase1(std::size_t i) {
  Agent& a = agents[i];
  a.status = -1;
  a.max_threat = 0;
  a.plan_time_us = kNaN;
  if (!active[i]) return;
  if (!cfg.drones[i].cooperative) {
    noncooperative_command(i, a);
    return;
  }
  std::mt19937_64 rng(stream_seed(cfg.seed, static_cast<std::uint64_t>(cfg.drones[i].id),
                                  static_cast<std::uint64_t>(k)));
  const double t_s = t();
  const bool prof = cfg.profile_phases;
  {
    detail::PhaseTimer tt(prof, a.prof, detail::kTracking);
    deliver(a, t_s);  // messages sent in earlier steps, due now
  }
  {
    const std::uint64_t tracking_before = a.prof.ns[detail::kTracking];
    detail::PhaseTimer ts(prof, a.prof, detail::kSensing);
    sense(i, a, rng);
    ts.stop();  // the range+bearing updates inside sense() count as tracking
    a.prof.ns[detail::kSensing] -= a.prof.ns[detail::kTracking] - tracking_before;
  }
  {
    detail::PhaseTimer tt(prof, a.prof, detail::kTracking);
    deliver(a, t_s);  // zero-latency messages sent this step
    a.tracks.drop_stale(t_s);
  }
  if (cfg.record_prediction_errors) check_horizon_predictions(i, a);
  if (blind_hold(i)) {
    hold_command(i, a);  // own ranging failed: brake to rest and stay (docs section 7b)
    return;
  }
  assess_and_plan(i, a);
}

/// Drone i knows (self-test) that its own ranging failed and the policy is "hold".
bool Simulator::Impl::blind_hold(std::size_t i) const {
  return broadcast.fault(i) == TransceiverFault::NoRanging && blind_policy == BlindPolicy::Hold;
}

/// The blind drone's hold (degraded_mode.hpp): the braking manoeuvre of section 5.7, announced
/// as a speed plan to rest, so that the others' braking tubes and predictions cover it.
void Simulator::Impl::hold_command(std::size_t i, Agent& a) {
  const HoldCommand h = blind_hold_command(state[i].v_mps, cfg.dt_s, cfg.limits);
  a.memory.commit.valid = false;  // the hold, not a committed primitive, is what it flies
  a.v_cmd_mps = h.v_cmd_mps;
  a.omega_cmd_radps = h.omega_cmd_radps;
  a.v_cap_mps = h.v_target_mps;
  a.plan_v_target_mps = h.v_target_mps;
  a.plan_accel_mps2 = h.accel_mps2;
  a.chosen_direction_rad = state[i].heading_rad;
  a.status = static_cast<std::int8_t>(PlanStatus::EmergencyStop);
  a.max_threat = 0;
}

/// Saturates and applies drone i's command with the seed's arc motion G_B; arrival when the
/// step's chord passes within goal_radius of the goal.
void Simulator::Impl::phase2(std::size_t i) {
  if (!active[i]) return;
  Agent& a = agents[i];
  double v = a.v_cmd_mps, w = a.omega_cmd_radps;
  saturate_command(cfg.limits, state[i].v_mps, cfg.dt_s, v, w);
  const Vec2 vel0 = state[i].velocity();
  const Vec2 p0 = state[i].p_m;
  DroneState next = arc_step(state[i], v, w, cfg.dt_s);
  next.v_mps = v;
  next.omega_radps = w;
  if (cfg.drones[i].cooperative) {  // the primitive it now flies, announced from the next step
    intent_now[i] = sender_intent(  // UAVF's committed primitive (§5.9) and speed plan (§4.7)
        a.memory.commit, t(), v, w,
        turn_duration_s(a.chosen_direction_rad, state[i].heading_rad, w, cfg.horizon_s),
        a.plan_v_target_mps, a.plan_accel_mps2, a.v_cap_mps, cfg.limits, cfg.dt_s);
    has_intent[i] = 1;
  }
  accel_mps2[i] = (next.velocity() - vel0) / cfg.dt_s;
  state[i] = next;
  const double t_next = (k + 1) * cfg.dt_s;
  if (segment_distance(p0, next.p_m, cfg.drones[i].goal_m) <= cfg.goal_radius_m) {
    active[i] = 0;
    just_arrived[i] = 1;
    rec.arrived_s[i] = t_next;
    a.events.push_back(SimEvent{t_next, cfg.drones[i].id, -1, EventKind::Arrived, t_next});
  }
}

void Simulator::Impl::record_intents(const std::vector<std::uint8_t>* set) {
  if (cfg.pred_err_horizons_s.empty()) return;
  for (std::size_t i = 0; i < n; ++i) {
    const bool on = set && (*set)[i] && cfg.drones[i].cooperative;
    const Intent& it = intent_now[i];
    const double row[10] = {it.t_s, it.v_mps, it.omega_radps, it.turn_s, it.t_v_s,
                            it.v_target_mps, it.accel_mps2, it.omega0_radps,
                            it.turn_accel_radps2, 1.0};
    for (double x : row) rec.intent_log.push_back(on ? x : kNaN);
  }
}

void Simulator::Impl::record_sample(bool with_decisions) {
  rec.t_s.push_back(t());
  for (std::size_t i = 0; i < n; ++i) {
    const Agent& a = agents[i];
    rec.p_m.push_back(state[i].p_m.x());
    rec.p_m.push_back(state[i].p_m.y());
    rec.heading_rad.push_back(state[i].heading_rad);
    rec.v_mps.push_back(state[i].v_mps);
    rec.omega_radps.push_back(state[i].omega_radps);
    rec.active.push_back(active[i]);
    rec.threat.push_back(with_decisions ? a.max_threat : 0);
    rec.status.push_back(with_decisions ? a.status : -1);
    rec.plan_time_us.push_back(with_decisions ? a.plan_time_us : kNaN);
  }
  ++rec.n_samples;
}

/// Moves every agent's step-local events and error rows into the record, in drone-id order.
/// Departure notices (docs §5.14): a drone that arrived in this step lands and leaves the
/// airspace; its last state message, flagged leaving, goes out over its links like any state
/// message (same loss, drop-outs and latency), and a receiver forgets its track on delivery, so
/// no phantom of it coasts for the track timeout in front of the drones arriving next to it.
void Simulator::Impl::announce_departures() {
  const double t_s = t();
  for (std::size_t j = 0; j < n; ++j) {
    if (!just_arrived[j]) continue;
    just_arrived[j] = 0;
    const auto msg = broadcast.departure(j, k, t_s, state[j]);
    if (!msg) continue;
    const int id_j = cfg.drones[j].id;
    for (std::size_t i = 0; i < n; ++i) {
      if (i == j || !active[i]) continue;
      Agent& a = agents[i];
      const auto l = a.links.find(id_j);
      const Zone zone = classify_zone((state[j].p_m - state[i].p_m).norm(), cfg.zones);
      if (l == a.links.end() || !l->second.can_exchange(zone)) continue;
      std::mt19937_64 g(stream_seed(cfg.seed, static_cast<std::uint64_t>(cfg.drones[i].id),
                                    static_cast<std::uint64_t>(k) ^ 0xDE9A47ULL));
      if (cfg.comms.loss_prob > 0.0 &&
          std::uniform_real_distribution<double>(0.0, 1.0)(g) < cfg.comms.loss_prob)
        continue;
      if (link_dropped(cfg.seed, cfg.drones[i].id, id_j, t_s, cfg.faults)) continue;
      a.inbox.push_back(PendingMessage{t_s + cfg.comms.latency_s, *msg});
    }
  }
}

void Simulator::Impl::merge_events() {
  for (std::size_t i : by_id) {
    Agent& a = agents[i];
    rec.events.insert(rec.events.end(), a.events.begin(), a.events.end());
    rec.pred_err.insert(rec.pred_err.end(), a.pred_err.begin(), a.pred_err.end());
    rec.pred_err_horizon.insert(rec.pred_err_horizon.end(), a.pred_err_horizon.begin(),
                                a.pred_err_horizon.end());
    a.events.clear();
    a.pred_err.clear();
    a.pred_err_horizon.clear();
  }
  if (cfg.record_predictions.on()) merge_predictions();
}

/// This step's prediction rows into the record in drone-id order, or none of them once the
/// cap would be exceeded (then recording stops and truncated_at_s is set).
void Simulator::Impl::merge_predictions() {
  std::size_t rows = 0;
  for (const Agent& a : agents) rows += a.pred_log.size();
  if (rows == 0) return;
  if (rec.predictions.size() + rows > cfg.record_predictions.max_records()) {
    rec.predictions.truncated_at_s = t();
    for (Agent& a : agents) a.pred_log.clear_rows();
    return;
  }
  for (std::size_t i : by_id) rec.predictions.take(agents[i].pred_log);
}

Simulator::Simulator(const SimConfig& cfg) : impl_(std::make_unique<Impl>(cfg)) {
  impl_->wall_start = std::chrono::steady_clock::now();
  impl_->init();
}

Simulator::~Simulator() = default;

bool Simulator::done() const { return impl_->finished(); }
double Simulator::time_s() const { return impl_->t(); }
const std::vector<DroneState>& Simulator::states() const { return impl_->state; }
const std::vector<std::uint8_t>& Simulator::active() const { return impl_->active; }

void Simulator::step() {
  Impl& m = *impl_;
  if (m.finished()) return;
  const bool prof = m.cfg.profile_phases;
  detail::PhaseTimes& sp = m.serial_prof;
  {
    detail::PhaseTimer tb(prof, sp, detail::kBroadcast);
    for (std::size_t i = 0; i < m.n; ++i) m.positions[i] = m.state[i].p_m;
    m.grid.build(m.positions, m.active);
    m.broadcast.build(m.k, m.t(), m.state, m.accel_mps2, m.active, m.intent_now, m.has_intent);
  }
  m.pool.parallel_for(m.n, [&](std::size_t i) { m.phase1(i); });
  {
    detail::PhaseTimer tr(prof, sp, detail::kRecording);
    m.record_sample(true);
    m.merge_events();
  }
  {
    detail::PhaseTimer tm(prof, sp, detail::kMotion);
    const std::vector<std::uint8_t> was_active =
        m.cfg.pred_err_horizons_s.empty() ? std::vector<std::uint8_t>{} : m.active;
    m.pool.parallel_for(m.n, [&](std::size_t i) { m.phase2(i); });
    m.record_intents(&was_active);
  }
  ++m.k;
  detail::PhaseTimer tr(prof, sp, detail::kRecording);
  m.merge_events();  // arrivals of this step
  m.announce_departures();
  tr.stop();
  detail::PhaseTimer tc(prof, sp, detail::kContacts);
  m.contacts.check(m.t(), m.state, m.active, m.by_id, m.rec.events);
}

SimResult Simulator::run() {
  Impl& m = *impl_;
  if (m.finalised) return m.rec;
  while (!m.finished()) step();
  m.finalised = true;
  m.record_sample(false);
  m.record_intents(nullptr);
  m.rec.t_end_s = m.t();
  m.add_counters();
  if (m.cfg.profile_phases) m.add_phase_times();
  m.rec.all_arrived = std::none_of(m.active.begin(), m.active.end(), [](auto f) { return f; });
  std::stable_sort(m.rec.events.begin(), m.rec.events.end(),
                   [](const SimEvent& a, const SimEvent& b) {
                     if (a.t_s != b.t_s) return a.t_s < b.t_s;
                     if (a.drone != b.drone) return a.drone < b.drone;
                     if (a.other != b.other) return a.other < b.other;
                     return a.kind < b.kind;
                   });
  m.rec.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - m.wall_start).count();
  return m.rec;
}

SimResult run_simulation(const SimConfig& cfg) { return Simulator(cfg).run(); }

}  // namespace uvswarm
