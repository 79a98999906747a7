#pragma once
/// @file keyed_mac.hpp
/// @brief HMAC-SHA256 of state messages with the key schedule computed once (issue 10).
///
/// compute_mac (message_auth.hpp) is the reference: it sets up OpenSSL's HMAC from the key on
/// every call (algorithm fetch, context allocation, the ipad/opad blocks), which was ~6 % of a
/// 1,000-drone step (each message is verified by its ~28 receivers). KeyedMac keeps one keyed
/// context and re-initialises it without a key (OpenSSL then restarts from the stored inner /
/// outer hash states), and builds the payload on the stack: the tag is the same bytes.
/// Not thread-safe per object (it mutates its context); the simulator gives every receiver
/// its own (MessageVerifier) and signs serially.
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "uvswarm/fence.hpp"

namespace uvswarm {

// The same aliases as message_auth.hpp (which includes this header for MessageVerifier).
using Mac = std::array<std::uint8_t, 32>;
using SwarmKey = std::vector<std::uint8_t>;

class KeyedMac {
 public:
  explicit KeyedMac(const SwarmKey& key);
  KeyedMac(const KeyedMac& other);
  KeyedMac& operator=(const KeyedMac& other);
  KeyedMac(KeyedMac&&) noexcept;
  KeyedMac& operator=(KeyedMac&&) noexcept;
  ~KeyedMac();
  /// Equal to compute_mac(key, msg, seq).
  Mac tag(const StateMessage& msg, std::uint64_t seq);

 private:
  struct Ctx;
  static std::unique_ptr<Ctx> new_ctx(const SwarmKey& key);
  SwarmKey key_;               ///< kept for the fallback and for copies
  std::unique_ptr<Ctx> ctx_;   ///< null: fall back to compute_mac
};

}  // namespace uvswarm
