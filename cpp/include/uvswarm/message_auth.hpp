#pragma once
/// @file message_auth.hpp
/// @brief Authenticated state messages: a per-sender sequence number and an HMAC-SHA256 tag
/// over a canonical byte encoding, keyed by a per-swarm pre-shared key (OpenSSL libcrypto; no
/// home-made cryptography). See docs/threat-model.md for the key model and message size.
///
/// Canonical payload (kPayloadBytes = 69 bytes, little-endian, IEEE-754 binary64):
///   u8 version (= 1) | i32 sender_id | u64 seq | f64 timestamp_s |
///   f64 p_x | f64 p_y | f64 v_x | f64 v_y | f64 a_x | f64 a_y
/// Wire message = payload + 32-byte tag (kWireBytes = 101 bytes).
/// A message that carries an intent (StateMessage::has_intent, intent.hpp) has version = 4 and
/// the intent extension (kIntentBytes = 80) appended to the payload before the tag:
///   f64 heading_rad | f64 intent.t_s | f64 intent.v_mps | f64 intent.omega_radps |
///   f64 intent.turn_s | f64 intent.t_v_s | f64 intent.v_target_mps | f64 intent.accel_mps2 |
///   f64 intent.omega0_radps | f64 intent.turn_accel_radps2
///                                            (wire: 69 + 80 + 32 = 181 bytes)
/// so the announced plan (turn, its ramp and the speed plan) is authenticated like the state.
/// (Version 2 was the 40-byte extension without the speed plan, version 3 the 64-byte one
/// without the ramp; a version byte never changes meaning, so a tag over one layout never
/// verifies as another: an old-layout message is rejected as BadMac, never reinterpreted.)
/// A receiver (MessageVerifier) rejects, in this order: an id not on the swarm roster, a tag
/// that does not verify (constant-time compare), a sequence number already seen or older than
/// the anti-replay window (64 numbers behind the newest, the IPsec/DTLS sliding window). The
/// window is advanced only by messages whose tag verified, so forgeries cannot poison it.
#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <set>
#include <vector>

#include "uvswarm/fence.hpp"
#include "uvswarm/keyed_mac.hpp"

namespace uvswarm {

constexpr std::size_t kPayloadBytes = 69;
constexpr std::size_t kMacBytes = 32;
constexpr std::size_t kWireBytes = kPayloadBytes + kMacBytes;
constexpr std::size_t kIntentBytes = 80;
constexpr int kReplayWindow = 64;

using Mac = std::array<std::uint8_t, kMacBytes>;
using SwarmKey = std::vector<std::uint8_t>;  ///< 16..1024 bytes (32 recommended)

/// A StateMessage as sent on the air: payload fields + sequence number + tag.
struct SignedStateMessage {
  StateMessage msg;
  std::uint64_t seq = 0;  ///< per-sender, strictly increasing (one per broadcast)
  Mac mac{};
};

/// The canonical byte encoding the tag covers (see the file comment).
std::array<std::uint8_t, kPayloadBytes> canonical_payload(const StateMessage& msg,
                                                         std::uint64_t seq);
/// The intent extension (empty without an intent; see the file comment).
std::vector<std::uint8_t> intent_extension(const StateMessage& msg);
/// HMAC-SHA256(key, canonical_payload(msg, seq) || intent_extension(msg)). Throws std::invalid_argument for a key
/// shorter than 16 or longer than 1024 bytes.
Mac compute_mac(const SwarmKey& key, const StateMessage& msg, std::uint64_t seq);
/// Largest number of bytes a tag covers (payload + intent extension).
constexpr std::size_t kSignedBytesMax = kPayloadBytes + kIntentBytes;
/// The bytes the tag covers (canonical payload, then the intent extension if any) into out
/// (kSignedBytesMax bytes); returns their number.
std::size_t signed_bytes(const StateMessage& msg, std::uint64_t seq, std::uint8_t* out);
/// Throws std::invalid_argument unless the key has [16, 1024] bytes.
void check_swarm_key(const SwarmKey& key);
SignedStateMessage sign_message(const SwarmKey& key, const StateMessage& msg, std::uint64_t seq);
/// The simulator's per-swarm key: SHA-256("uvswarm swarm key v1" || seed, little-endian).
/// Deterministic for reproducible runs; a deployment provisions a random key out of band.
SwarmKey derive_swarm_key(std::uint64_t seed);

enum class AuthResult { Ok = 0, UnknownSender = 1, BadMac = 2, ReusedSeq = 3 };

struct AuthCounts {
  std::size_t accepted = 0;
  std::size_t unknown_sender = 0;
  std::size_t bad_mac = 0;
  std::size_t reused_seq = 0;  ///< already seen, or older than the anti-replay window
  std::size_t rejected() const { return unknown_sender + bad_mac + reused_seq; }
};

/// One receiver's verifier: the swarm key, the roster of sender ids and a sliding anti-replay
/// window per sender. Value type; not shared between threads.
class MessageVerifier {
 public:
  MessageVerifier(SwarmKey key, const std::vector<int>& roster);
  /// Shares one roster between many receivers (the simulator: one verifier per drone).
  MessageVerifier(SwarmKey key, std::shared_ptr<const std::set<int>> roster);
  /// Checks m; on Ok the sender's window records m.seq. Counts every outcome.
  AuthResult verify(const SignedStateMessage& m);
  const AuthCounts& counts() const { return counts_; }

 private:
  struct Window {
    std::uint64_t newest = 0;
    std::uint64_t seen = 0;  ///< bit i: newest - i already accepted
    bool any = false;
  };
  KeyedMac mac_;  ///< the key's HMAC schedule, computed once (issue 10)
  std::shared_ptr<const std::set<int>> roster_;
  std::map<int, Window> windows_;
  AuthCounts counts_;
};

}  // namespace uvswarm
