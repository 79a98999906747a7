/// @file faults.cpp
/// @brief Fault names, FaultConfig::validate and the seeded link drop-out draw (faults.hpp).
#include "uvswarm/faults.hpp"

#include <cmath>
#include <random>

#include "uvswarm/check.hpp"
#include "uvswarm/degraded_mode.hpp"
#include "uvswarm/simulator.hpp"

namespace uvswarm {

TransceiverFault parse_transceiver_fault(const std::string& name, const std::string& field) {
  if (name == "none") return TransceiverFault::None;
  if (name == "no_broadcast") return TransceiverFault::NoBroadcast;
  if (name == "no_ranging") return TransceiverFault::NoRanging;
  if (name == "unrangeable") return TransceiverFault::Unrangeable;
  UVSWARM_CHECK(false, field << " = '" << name
                             << "' (known: none, no_broadcast, no_ranging, unrangeable)");
  return TransceiverFault::None;
}

Adversary parse_adversary(const std::string& name, const std::string& field) {
  if (name == "none") return Adversary::None;
  if (name == "forge") return Adversary::Forge;
  if (name == "replay") return Adversary::Replay;
  if (name == "future") return Adversary::Future;
  if (name == "outsider") return Adversary::Outsider;
  UVSWARM_CHECK(false, field << " = '" << name
                             << "' (known: none, forge, replay, future, outsider)");
  return Adversary::None;
}

void FaultConfig::validate() const {
  check_range("dropout_prob", dropout_prob, 0.0, 1.0);
  check_range("dropout_duration_s", dropout_duration_s, 0.0, 60.0, true, false);
  check_range("range_bias_m", range_bias_m, -100.0, 100.0);
  check_range("range_bias_sigma_m", range_bias_sigma_m, 0.0, 100.0);
  check_range("uv_only_margin_m", uv_only_margin_m, 0.0, 10.0);
  check_range("degraded_speed_factor", degraded_speed_factor, 0.0, 1.0, true, false);
  (void)parse_blind_policy(blind_policy, "blind_policy");
  check_range("forge_offset_m", forge_offset_m, 0.0, 1e4);
  check_range("replay_lag_s", replay_lag_s, 0.0, 60.0, true, false);
  check_range("future_offset_s", future_offset_s, 0.0, 1e9, true, false);
}

bool link_dropped(std::uint64_t seed, int rx_id, int tx_id, double t_s, const FaultConfig& f) {
  if (!(f.dropout_prob > 0.0)) return false;
  const auto slot = static_cast<std::uint64_t>(std::floor(t_s / f.dropout_duration_s));
  const std::uint64_t pair = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(rx_id)) << 32) |
                             static_cast<std::uint32_t>(tx_id);
  std::mt19937_64 g(stream_seed(seed ^ 0xD20F0E7ULL, pair, slot));
  return std::uniform_real_distribution<double>(0.0, 1.0)(g) < f.dropout_prob;
}

}  // namespace uvswarm
