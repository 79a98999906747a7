/// @file broadcast.cpp
/// @brief Broadcaster: honest and adversarial state messages, signed (broadcast.hpp).
#include "broadcast.hpp"

#include <cmath>
#include <random>

#include "uvswarm/simulator.hpp"

namespace uvswarm::detail {

Broadcaster::Broadcaster(const SimConfig& cfg)
    : cfg_(cfg), key_(derive_swarm_key(cfg.seed)), wrong_key_(derive_swarm_key(~cfg.seed)) {
  auto roster = std::make_shared<std::set<int>>();
  const std::size_t n = cfg.drones.size();
  for (std::size_t i = 0; i < n; ++i) {
    const DroneConfig& d = cfg.drones[i];
    roster->insert(d.id);
    fault_.push_back(parse_transceiver_fault(d.transceiver_fault, "transceiver_fault"));
    adversary_.push_back(parse_adversary(d.adversary, "adversary"));
    double b = cfg.faults.range_bias_m;
    if (cfg.faults.range_bias_sigma_m > 0.0) {
      std::mt19937_64 g(stream_seed(cfg.seed, static_cast<std::uint64_t>(d.id), 0xB1A5ULL));
      b += cfg.faults.range_bias_sigma_m * std::normal_distribution<double>(0.0, 1.0)(g);
    }
    bias_m_.push_back(b);
  }
  roster_ = std::move(roster);
  out_.assign(n, std::nullopt);
  sent_.resize(n);
  replay_lag_steps_ = std::max(1, static_cast<int>(std::lround(cfg.faults.replay_lag_s / cfg.dt_s)));
}

void Broadcaster::build(int k, double t_s, const std::vector<DroneState>& state,
                        const std::vector<Vec2>& accel_mps2,
                        const std::vector<std::uint8_t>& active,
                        const std::vector<Intent>& intent_now,
                        const std::vector<std::uint8_t>& has_intent) {
  const FaultConfig& f = cfg_.faults;
  for (std::size_t i = 0; i < out_.size(); ++i) {
    out_[i].reset();
    const DroneConfig& d = cfg_.drones[i];
    if (!active[i] || !d.cooperative || fault_[i] == TransceiverFault::NoBroadcast) continue;
    StateMessage m;
    m.sender_id = d.id;
    m.timestamp_s = t_s;
    m.p_m = state[i].p_m;
    m.v_mps = state[i].velocity();
    m.a_mps2 = accel_mps2[i];
    m.has_intent = has_intent[i] != 0;
    m.heading_rad = state[i].heading_rad;
    m.intent = intent_now[i];
    const auto seq = static_cast<std::uint64_t>(k) + 1;
    const Vec2 side(-std::sin(state[i].heading_rad), std::cos(state[i].heading_rad));
    switch (adversary_[i]) {
      case Adversary::None:
        out_[i] = SignedStateMessage{m, seq, signer_.tag(m, seq)};
        break;
      case Adversary::Forge:
        m.p_m += f.forge_offset_m * side;
        out_[i] = SignedStateMessage{m, seq, signer_.tag(m, seq)};
        break;
      case Adversary::Future:
        m.timestamp_s += f.future_offset_s;
        out_[i] = SignedStateMessage{m, seq, signer_.tag(m, seq)};
        break;
      case Adversary::Outsider:
        m.p_m += f.forge_offset_m * side;
        out_[i] = sign_message(wrong_key_, m, seq);
        break;
      case Adversary::Replay: {
        std::deque<SignedStateMessage>& h = sent_[i];
        h.push_back(SignedStateMessage{m, seq, signer_.tag(m, seq)});  // what it would have sent; kept, re-sent later
        if (static_cast<int>(h.size()) > replay_lag_steps_) {
          out_[i] = h.front();
          h.pop_front();
        }
        break;
      }
    }
  }
}

std::optional<SignedStateMessage> Broadcaster::departure(std::size_t i, int k, double t_s,
                                                         const DroneState& s) const {
  const DroneConfig& d = cfg_.drones[i];
  if (!d.cooperative || fault_[i] == TransceiverFault::NoBroadcast ||
      adversary_[i] != Adversary::None)
    return std::nullopt;
  StateMessage m;
  m.sender_id = d.id;
  m.timestamp_s = t_s;
  m.p_m = s.p_m;
  m.v_mps = s.velocity();
  m.leaving = true;
  return sign_message(key_, m, static_cast<std::uint64_t>(k) + 1);
}

}  // namespace uvswarm::detail
