#pragma once
/// @file broadcast.hpp
/// @brief (internal) What every drone puts on the air each step: its signed state message, or
/// an adversary's forged / replayed / future-stamped one (faults.hpp, docs/threat-model.md).
/// Built once per step, sequentially, before phase 1 reads it (two-phase: no data race).
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <set>
#include <vector>

#include "uvswarm/faults.hpp"
#include "uvswarm/intent.hpp"
#include "uvswarm/kinematics.hpp"
#include "uvswarm/message_auth.hpp"
#include "uvswarm/sim_config.hpp"

namespace uvswarm::detail {

class Broadcaster {
 public:
  explicit Broadcaster(const SimConfig& cfg);
  /// Builds every drone's broadcast of step k (time t_s) from the true states and, where
  /// has_intent[i], the primitive drone i announced (intent.hpp; signed with the state).
  void build(int k, double t_s, const std::vector<DroneState>& state,
             const std::vector<Vec2>& accel_mps2, const std::vector<std::uint8_t>& active,
             const std::vector<Intent>& intent_now, const std::vector<std::uint8_t>& has_intent);
  /// Drone i's departure notice at its arrival (step k, time t_s, final state s): its last
  /// state message with leaving = true, honestly signed; nullopt when it never broadcasts
  /// (non-cooperative, no_broadcast) or is an adversary (docs §5.14).
  std::optional<SignedStateMessage> departure(std::size_t i, int k, double t_s,
                                              const DroneState& s) const;
  /// Drone i's message this step (nullopt: it sends nothing).
  const std::optional<SignedStateMessage>& outgoing(std::size_t i) const { return out_[i]; }
  TransceiverFault fault(std::size_t i) const { return fault_[i]; }
  Adversary adversary(std::size_t i) const { return adversary_[i]; }
  /// Drone i's UV ranging bias [m] (range_bias_m + a per-observer seeded draw).
  double range_bias_m(std::size_t i) const { return bias_m_[i]; }
  /// A receiver's verifier (shares the roster of all drone ids).
  MessageVerifier make_verifier() const { return MessageVerifier(key_, roster_); }

 private:
  const SimConfig& cfg_;
  SwarmKey key_, wrong_key_;
  KeyedMac signer_{key_};  ///< key_'s HMAC schedule (honest messages; build() is serial)
  std::shared_ptr<const std::set<int>> roster_;
  std::vector<TransceiverFault> fault_;
  std::vector<Adversary> adversary_;
  std::vector<double> bias_m_;
  std::vector<std::optional<SignedStateMessage>> out_;
  std::vector<std::deque<SignedStateMessage>> sent_;  ///< a replayer's own past messages
  int replay_lag_steps_ = 1;
};

}  // namespace uvswarm::detail
