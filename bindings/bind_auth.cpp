/// @file bind_auth.cpp
/// @brief Python bindings of message_auth.hpp: canonical payload, HMAC-SHA256 signing and the
/// receiver-side MessageVerifier (bytes in and out).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>

#include "uvswarm/message_auth.hpp"

namespace py = pybind11;
using namespace uvswarm;

namespace {

py::bytes to_bytes(const std::uint8_t* p, std::size_t n) {
  return py::bytes(reinterpret_cast<const char*>(p), n);
}

SwarmKey to_key(const py::bytes& b) {
  const std::string s = b;
  return SwarmKey(s.begin(), s.end());
}

Mac to_mac(const py::bytes& b) {
  const std::string s = b;
  if (s.size() != kMacBytes)
    throw std::invalid_argument("mac has " + std::to_string(s.size()) + " bytes (allowed: 32)");
  Mac m{};
  std::copy(s.begin(), s.end(), m.begin());
  return m;
}

}  // namespace

void bind_auth(py::module_& m) {
  m.attr("PAYLOAD_BYTES") = kPayloadBytes;
  m.attr("WIRE_BYTES") = kWireBytes;
  m.def("canonical_payload",
        [](const StateMessage& msg, std::uint64_t seq) {
          const auto b = canonical_payload(msg, seq);
          return to_bytes(b.data(), b.size());
        },
        py::arg("msg"), py::arg("seq"), "The 69 bytes the HMAC-SHA256 tag covers.");
  m.def("compute_mac",
        [](const py::bytes& key, const StateMessage& msg, std::uint64_t seq) {
          const Mac mac = compute_mac(to_key(key), msg, seq);
          return to_bytes(mac.data(), mac.size());
        },
        py::arg("key"), py::arg("msg"), py::arg("seq"), "HMAC-SHA256(key, canonical payload).");
  m.def("derive_swarm_key",
        [](std::uint64_t seed) {
          const SwarmKey k = derive_swarm_key(seed);
          return to_bytes(k.data(), k.size());
        },
        py::arg("seed"), "The simulator's deterministic per-swarm key for a run seed.");

  py::class_<SignedStateMessage>(m, "SignedStateMessage", "A state message + seq + HMAC tag.")
      .def(py::init([](const StateMessage& msg, std::uint64_t seq, const py::bytes& mac) {
             return SignedStateMessage{msg, seq, to_mac(mac)};
           }),
           py::arg("msg"), py::arg("seq"), py::arg("mac"))
      .def_readwrite("msg", &SignedStateMessage::msg)
      .def_readwrite("seq", &SignedStateMessage::seq)
      .def_property("mac", [](const SignedStateMessage& s) { return to_bytes(s.mac.data(), kMacBytes); },
                    [](SignedStateMessage& s, const py::bytes& b) { s.mac = to_mac(b); });
  m.def("sign_message",
        [](const py::bytes& key, const StateMessage& msg, std::uint64_t seq) {
          return sign_message(to_key(key), msg, seq);
        },
        py::arg("key"), py::arg("msg"), py::arg("seq"));

  py::class_<AuthCounts>(m, "AuthCounts", "Verifier outcomes by reason.")
      .def_readonly("accepted", &AuthCounts::accepted)
      .def_readonly("unknown_sender", &AuthCounts::unknown_sender)
      .def_readonly("bad_mac", &AuthCounts::bad_mac)
      .def_readonly("reused_seq", &AuthCounts::reused_seq)
      .def("rejected", &AuthCounts::rejected);
  py::class_<MessageVerifier>(m, "MessageVerifier",
                              "Receiver-side check: roster, HMAC tag, anti-replay window.")
      .def(py::init([](const py::bytes& key, const std::vector<int>& roster) {
             return MessageVerifier(to_key(key), roster);
           }),
           py::arg("key"), py::arg("roster"))
      .def("verify",
           [](MessageVerifier& v, const SignedStateMessage& s) {
             return std::string(
                 [](AuthResult r) {
                   switch (r) {
                     case AuthResult::Ok: return "ok";
                     case AuthResult::UnknownSender: return "unknown_sender";
                     case AuthResult::BadMac: return "bad_mac";
                     case AuthResult::ReusedSeq: return "reused_seq";
                   }
                   return "unknown";
                 }(v.verify(s)));
           },
           py::arg("m"), "'ok', 'unknown_sender', 'bad_mac' or 'reused_seq' (counted).")
      .def_property_readonly("counts", &MessageVerifier::counts);
}
