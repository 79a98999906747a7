/// @file message_auth.cpp
/// @brief HMAC-SHA256 state-message authentication (message_auth.hpp) on OpenSSL libcrypto.
#include "uvswarm/message_auth.hpp"

#include <openssl/crypto.h>
#include <openssl/evp.h>
#include <openssl/hmac.h>
#include <openssl/sha.h>

#include <cstring>

#include "uvswarm/check.hpp"

namespace uvswarm {
namespace {

void put_u64(std::uint8_t* out, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) out[i] = static_cast<std::uint8_t>(v >> (8 * i));
}

void put_f64(std::uint8_t* out, double d) {
  std::uint64_t bits = 0;
  static_assert(sizeof(bits) == sizeof(d), "binary64 expected");
  std::memcpy(&bits, &d, sizeof(d));
  put_u64(out, bits);
}

void check_key(const SwarmKey& key) {
  UVSWARM_CHECK(key.size() >= 16 && key.size() <= 1024,
                "swarm key has " << key.size() << " bytes (allowed: [16, 1024])");
}

}  // namespace

std::array<std::uint8_t, kPayloadBytes> canonical_payload(const StateMessage& msg,
                                                         std::uint64_t seq) {
  std::array<std::uint8_t, kPayloadBytes> b{};
  b[0] = msg.has_intent ? 4 : 1;  // version (4: the intent extension with speed plan and ramp)
  if (msg.leaving) b[0] |= 0x80;   // departure notice (docs §5.14), authenticated like the rest
  const auto id = static_cast<std::uint32_t>(msg.sender_id);
  for (int i = 0; i < 4; ++i) b[1 + i] = static_cast<std::uint8_t>(id >> (8 * i));
  put_u64(&b[5], seq);
  const double f[7] = {msg.timestamp_s, msg.p_m.x(),    msg.p_m.y(),   msg.v_mps.x(),
                       msg.v_mps.y(),   msg.a_mps2.x(), msg.a_mps2.y()};
  for (int k = 0; k < 7; ++k) put_f64(&b[13 + 8 * k], f[k]);
  return b;
}

std::vector<std::uint8_t> intent_extension(const StateMessage& msg) {
  if (!msg.has_intent) return {};
  std::vector<std::uint8_t> b(kIntentBytes);
  const Intent& it = msg.intent;
  const double f[10] = {msg.heading_rad, it.t_s,   it.v_mps,        it.omega_radps,
                        it.turn_s,       it.t_v_s, it.v_target_mps, it.accel_mps2,
                        it.omega0_radps, it.turn_accel_radps2};
  static_assert(sizeof(f) == kIntentBytes, "intent extension layout");
  for (int k = 0; k < 10; ++k) put_f64(&b[std::size_t(8 * k)], f[k]);
  return b;
}

std::size_t signed_bytes(const StateMessage& msg, std::uint64_t seq, std::uint8_t* out) {
  const auto base = canonical_payload(msg, seq);
  std::memcpy(out, base.data(), kPayloadBytes);
  if (!msg.has_intent) return kPayloadBytes;
  const std::vector<std::uint8_t> ext = intent_extension(msg);
  std::memcpy(out + kPayloadBytes, ext.data(), kIntentBytes);
  return kPayloadBytes + kIntentBytes;
}

void check_swarm_key(const SwarmKey& key) { check_key(key); }

Mac compute_mac(const SwarmKey& key, const StateMessage& msg, std::uint64_t seq) {
  check_key(key);
  std::uint8_t payload[kSignedBytesMax];
  const std::size_t n = signed_bytes(msg, seq, payload);
  Mac mac{};
  unsigned int len = 0;
  const unsigned char* ok = HMAC(EVP_sha256(), key.data(), static_cast<int>(key.size()),
                                 payload, n, mac.data(), &len);
  UVSWARM_CHECK_DOMAIN(ok != nullptr && len == kMacBytes, "HMAC-SHA256 failed (OpenSSL)");
  return mac;
}

SignedStateMessage sign_message(const SwarmKey& key, const StateMessage& msg,
                                std::uint64_t seq) {
  return SignedStateMessage{msg, seq, compute_mac(key, msg, seq)};
}

SwarmKey derive_swarm_key(std::uint64_t seed) {
  static const char tag[] = "uvswarm swarm key v1";
  std::uint8_t buf[sizeof(tag) - 1 + 8];
  std::memcpy(buf, tag, sizeof(tag) - 1);
  put_u64(buf + sizeof(tag) - 1, seed);
  SwarmKey key(SHA256_DIGEST_LENGTH);
  SHA256(buf, sizeof(buf), key.data());
  return key;
}

MessageVerifier::MessageVerifier(SwarmKey key, const std::vector<int>& roster)
    : MessageVerifier(std::move(key),
                      std::make_shared<const std::set<int>>(roster.begin(), roster.end())) {}

MessageVerifier::MessageVerifier(SwarmKey key, std::shared_ptr<const std::set<int>> roster)
    : mac_(key), roster_(std::move(roster)) {
  UVSWARM_CHECK(roster_ != nullptr, "roster must not be null");
}

AuthResult MessageVerifier::verify(const SignedStateMessage& m) {
  if (!roster_->count(m.msg.sender_id)) {
    ++counts_.unknown_sender;
    return AuthResult::UnknownSender;
  }
  const Mac expect = mac_.tag(m.msg, m.seq);
  if (CRYPTO_memcmp(expect.data(), m.mac.data(), kMacBytes) != 0) {
    ++counts_.bad_mac;
    return AuthResult::BadMac;
  }
  Window& w = windows_[m.msg.sender_id];
  if (w.any && m.seq <= w.newest) {
    const std::uint64_t back = w.newest - m.seq;
    if (back >= std::uint64_t(kReplayWindow) || ((w.seen >> back) & 1ULL)) {
      ++counts_.reused_seq;
      return AuthResult::ReusedSeq;
    }
    w.seen |= 1ULL << back;
  } else {
    const std::uint64_t shift = w.any ? m.seq - w.newest : 0;
    w.seen = shift >= 64 ? 0 : (w.seen << shift);
    w.seen |= 1ULL;
    w.newest = m.seq;
    w.any = true;
  }
  ++counts_.accepted;
  return AuthResult::Ok;
}

}  // namespace uvswarm
