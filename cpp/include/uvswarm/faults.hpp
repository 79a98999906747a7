#pragma once
/// @file faults.hpp
/// @brief Fault and attack injection for the simulator (docs/threat-model.md, docs/algorithm.md
/// section 7b): per-drone failed transceiver and adversarial broadcasts, seeded link drop-outs,
/// ranging bias, message authentication switch, and the planner's degraded mode.
#include <cstdint>
#include <string>

namespace uvswarm {

/// A drone's failed transceiver (DroneConfig::transceiver_fault).
enum class TransceiverFault {
  None = 0,
  NoBroadcast = 1,  ///< "no_broadcast": sends no state messages (others track it by UV only)
  NoRanging = 2,    ///< "no_ranging": cannot UV-range others (tracks them by messages only)
  Unrangeable = 3,  ///< "unrangeable": its UV beacon is dead (others track it by messages only)
};

/// A drone's adversarial broadcasts (DroneConfig::adversary). The drone flies like the others;
/// only what it sends lies. "forge", "replay" and "future" hold the swarm key (an insider);
/// "outsider" does not.
enum class Adversary {
  None = 0,
  Forge = 1,     ///< "forge": claims a position forge_offset_m to the side of the truth
  Replay = 2,    ///< "replay": re-sends its own signed message of replay_lag_s ago, bit for bit
  Future = 3,    ///< "future": stamps true states future_offset_s ahead of the clock
  Outsider = 4,  ///< "outsider": forged position signed with a wrong key
};

/// Throws std::invalid_argument naming `field` and the allowed names.
TransceiverFault parse_transceiver_fault(const std::string& name, const std::string& field);
Adversary parse_adversary(const std::string& name, const std::string& field);

/// Section [faults] of the simulation config.
struct FaultConfig {
  bool authenticate = true;          ///< HMAC-SHA256 + sequence numbers on state messages
  double dropout_prob = 0.0;         ///< per link and slot: the link is down the whole slot, [0, 1]
  double dropout_duration_s = 1.0;   ///< slot length of a drop-out, (0, 60] s
  double range_bias_m = 0.0;         ///< additive bias of every UV range, [-100, 100] m
  double range_bias_sigma_m = 0.0;   ///< per-observer bias drawn once N(0, sigma^2), [0, 100] m
  double uv_only_margin_m = 0.5;     ///< radius added to a neighbour tracked by one source, [0, 10]
  double degraded_speed_factor = 0.7;  ///< v_cmd <= factor v_max when degraded, (0, 1]
  /// A drone whose own ranging failed (degraded_mode.hpp): "hold" (brake to rest, default) or
  /// "messages" (fly on state messages alone: only for a closed airspace, docs section 7b).
  std::string blind_policy = "hold";
  double forge_offset_m = 15.0;      ///< "forge"/"outsider" lateral lie, [0, 1e4] m
  double replay_lag_s = 2.0;         ///< "replay" age of the re-sent message, (0, 60] s
  double future_offset_s = 1e3;      ///< "future" stamp offset, (0, 1e9] s
  void validate() const;
};

/// Seeded drop-out: true when the link rx <- tx is down in the slot containing t.
bool link_dropped(std::uint64_t seed, int rx_id, int tx_id, double t_s, const FaultConfig& f);

}  // namespace uvswarm
