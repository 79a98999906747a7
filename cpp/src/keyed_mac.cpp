/// @file keyed_mac.cpp
/// @brief KeyedMac: HMAC-SHA256 with a reusable keyed OpenSSL context (keyed_mac.hpp).
#include "uvswarm/keyed_mac.hpp"

#include <openssl/evp.h>
#include <openssl/opensslv.h>

#include "uvswarm/check.hpp"
#include "uvswarm/message_auth.hpp"

#if OPENSSL_VERSION_NUMBER >= 0x30000000L
#include <openssl/core_names.h>
#include <openssl/params.h>
#define UVSWARM_KEYED_MAC_EVP 1
#endif

namespace uvswarm {

#ifdef UVSWARM_KEYED_MAC_EVP
struct KeyedMac::Ctx {
  EVP_MAC_CTX* mac = nullptr;
  ~Ctx() { EVP_MAC_CTX_free(mac); }
};

std::unique_ptr<KeyedMac::Ctx> KeyedMac::new_ctx(const SwarmKey& key) {
  EVP_MAC* hmac = EVP_MAC_fetch(nullptr, "HMAC", nullptr);
  if (!hmac) return nullptr;
  auto c = std::make_unique<KeyedMac::Ctx>();
  c->mac = EVP_MAC_CTX_new(hmac);
  EVP_MAC_free(hmac);  // the context holds its own reference
  if (!c->mac) return nullptr;
  char digest[] = "SHA256";
  const OSSL_PARAM params[] = {
      OSSL_PARAM_construct_utf8_string(OSSL_MAC_PARAM_DIGEST, digest, 0), OSSL_PARAM_END};
  if (EVP_MAC_init(c->mac, key.data(), key.size(), params) != 1) return nullptr;
  return c;
}
#else
struct KeyedMac::Ctx {};
std::unique_ptr<KeyedMac::Ctx> KeyedMac::new_ctx(const SwarmKey&) { return nullptr; }
#endif

KeyedMac::KeyedMac(const SwarmKey& key) : key_(key) {
  check_swarm_key(key_);
  ctx_ = new_ctx(key_);
}

KeyedMac::KeyedMac(const KeyedMac& other) : key_(other.key_), ctx_(new_ctx(other.key_)) {}

KeyedMac& KeyedMac::operator=(const KeyedMac& other) {
  if (this != &other) {
    key_ = other.key_;
    ctx_ = new_ctx(key_);
  }
  return *this;
}

KeyedMac::KeyedMac(KeyedMac&&) noexcept = default;
KeyedMac& KeyedMac::operator=(KeyedMac&&) noexcept = default;
KeyedMac::~KeyedMac() = default;

Mac KeyedMac::tag(const StateMessage& msg, std::uint64_t seq) {
#ifdef UVSWARM_KEYED_MAC_EVP
  if (ctx_) {
    std::uint8_t buf[kSignedBytesMax];
    const std::size_t n = signed_bytes(msg, seq, buf);  // the bytes of compute_mac
    Mac mac{};
    std::size_t len = 0;
    // no key: OpenSSL restarts from the stored keyed states (HMAC_Init_ex with a null key)
    const bool ok = EVP_MAC_init(ctx_->mac, nullptr, 0, nullptr) == 1 &&
                    EVP_MAC_update(ctx_->mac, buf, n) == 1 &&
                    EVP_MAC_final(ctx_->mac, mac.data(), &len, mac.size()) == 1;
    UVSWARM_CHECK_DOMAIN(ok && len == kMacBytes, "HMAC-SHA256 failed (OpenSSL)");
    return mac;
  }
#endif
  return compute_mac(key_, msg, seq);
}

}  // namespace uvswarm
