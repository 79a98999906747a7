/// @file test_message_integrity.cpp
/// @brief Chi-square gate thresholds (closed forms), the anti-replay window, HMAC tag changes
/// with every payload field, and TrackManager attacks: forged positions, future stamps,
/// replays, long gaps.
#include <cmath>
#include <limits>

#include "check_test.hpp"
#include "uvswarm/keyed_mac.hpp"
#include "uvswarm/message_auth.hpp"
#include "uvswarm/message_gate.hpp"
#include "uvswarm/track_manager.hpp"

using namespace uvswarm;

namespace {

void test_chi2_closed_forms() {
  // 2 dof: quantile = -2 ln(1 - p); 4 dof at 0.999: 18.4668 (tables)
  for (double p : {0.9, 0.99, 0.999, 0.99999})
    EXPECT_NEAR(chi2_gate(2, p), -2.0 * std::log(1.0 - p), 1e-9);
  EXPECT_NEAR(chi2_gate(4, 0.999), 18.4668, 1e-4);
  EXPECT_TRUE(std::isinf(chi2_gate(2, 1.0)));
  EXPECT_THROWS(chi2_gate(2, 0.0), std::invalid_argument);
}

void test_mac_covers_every_field() {
  const SwarmKey key = derive_swarm_key(7);
  StateMessage m;
  m.sender_id = 3;
  m.timestamp_s = 1.5;
  m.p_m = Vec2(1, 2);
  m.v_mps = Vec2(3, 4);
  m.a_mps2 = Vec2(5, 6);
  const Mac base = compute_mac(key, m, 9);
  EXPECT_TRUE(compute_mac(key, m, 10) != base);
  for (int f = 0; f < 8; ++f) {
    StateMessage x = m;
    if (f == 0) x.sender_id = 4;
    if (f == 1) x.timestamp_s = std::nextafter(1.5, 2.0);
    if (f == 2) x.p_m.x() += 1e-12;
    if (f == 3) x.p_m.y() += 1e-12;
    if (f == 4) x.v_mps.x() += 1e-12;
    if (f == 5) x.v_mps.y() += 1e-12;
    if (f == 6) x.a_mps2.x() += 1e-12;
    if (f == 7) x.a_mps2.y() += 1e-12;
    EXPECT_TRUE(compute_mac(key, x, 9) != base);
  }
  EXPECT_THROWS(MessageVerifier(SwarmKey(8, 0), {1}), std::invalid_argument);
}

/// KeyedMac (the key schedule computed once, issue 10) gives compute_mac's bytes: with and
/// without the intent extension, after other tags, in copies and moved-from-and-assigned ones,
/// for several key lengths; the chi-square memo returns the quantile of every (dof, prob).
void test_keyed_mac_equals_compute_mac() {
  for (std::size_t key_len : {16u, 32u, 100u, 1024u}) {
    SwarmKey key(key_len);
    for (std::size_t i = 0; i < key_len; ++i) key[i] = std::uint8_t(7 * i + key_len);
    KeyedMac km(key);
    for (int r = 0; r < 20; ++r) {
      StateMessage m;
      m.sender_id = r;
      m.timestamp_s = 0.1 * r;
      m.p_m = Vec2(r, -r * 1.5);
      m.v_mps = Vec2(0.5 * r, 2.0);
      m.a_mps2 = Vec2(-0.25 * r, 1e-3);
      m.has_intent = r % 2 == 1;
      m.heading_rad = 0.01 * r;
      m.intent.v_mps = 3.0 + r;
      m.intent.turn_s = 0.5;
      m.leaving = r == 7;
      const Mac ref = compute_mac(key, m, std::uint64_t(r) * 977 + 1);
      EXPECT_TRUE(km.tag(m, std::uint64_t(r) * 977 + 1) == ref);
      KeyedMac copy(km);
      EXPECT_TRUE(copy.tag(m, std::uint64_t(r) * 977 + 1) == ref);
      KeyedMac moved(std::move(copy));
      EXPECT_TRUE(moved.tag(m, std::uint64_t(r) * 977 + 1) == ref);
      copy = km;
      EXPECT_TRUE(copy.tag(m, std::uint64_t(r) * 977 + 1) == ref);
    }
  }
  EXPECT_THROWS(KeyedMac(SwarmKey(15)), std::invalid_argument);
  // quantiles at 0.9 and 0.999 for 1..6 dof (scipy.stats.chi2.ppf), asked more times and in
  // more pairs than the memo holds
  const double q[6][2] = {{2.705543, 10.827566}, {4.605170, 13.815511}, {6.251389, 16.266236},
                          {7.779440, 18.466827}, {9.236357, 20.515006}, {10.644641, 22.457744}};
  for (int rep = 0; rep < 3; ++rep)
    for (int dof = 1; dof <= 6; ++dof)
      for (int i = 0; i < 2; ++i)
        EXPECT_NEAR(chi2_gate(dof, i ? 0.999 : 0.9), q[dof - 1][i], 1e-5);
}

void test_replay_window() {
  const SwarmKey key = derive_swarm_key(1);
  MessageVerifier v(key, {1});
  StateMessage m;
  m.sender_id = 1;
  for (std::uint64_t s = 1; s <= 100; ++s) EXPECT_TRUE(v.verify(sign_message(key, m, s)) == AuthResult::Ok);
  for (std::uint64_t s = 1; s <= 100; ++s)
    EXPECT_TRUE(v.verify(sign_message(key, m, s)) == AuthResult::ReusedSeq);
  EXPECT_TRUE(v.verify(sign_message(key, m, 1000)) == AuthResult::Ok);
  EXPECT_TRUE(v.verify(sign_message(key, m, 990)) == AuthResult::Ok);   // late, in the window
  EXPECT_TRUE(v.verify(sign_message(key, m, 990)) == AuthResult::ReusedSeq);
  EXPECT_TRUE(v.verify(sign_message(key, m, 936)) == AuthResult::ReusedSeq);  // behind it
  EXPECT_TRUE(v.counts().accepted == 102 && v.counts().reused_seq == 102);
}

StateMessage msg(int id, double t, Vec2 p, Vec2 v) {
  StateMessage m;
  m.sender_id = id;
  m.timestamp_s = t;
  m.p_m = p;
  m.v_mps = v;
  return m;
}

RangeBearingMeasurement uv(int id, double t, const Vec2& p) {
  RangeBearingMeasurement z;
  z.id = id;
  z.t_s = t;
  z.range_m = p.norm();
  z.range_sigma_m = 0.3;
  z.bearing_rad = std::atan2(p.y(), p.x());
  z.bearing_sigma_rad = 0.01;
  return z;
}

void test_track_manager_attacks() {
  TrackManager tm;
  for (int k = 0; k < 30; ++k) {
    const double t = 0.1 * k;
    const Vec2 p(30.0, t);
    tm.update_range_bearing(uv(1, t, p));
    tm.update_state_message(msg(1, t, p + Vec2(0.0, 2000.0), Vec2(0, 1)), t);  // forged
  }
  EXPECT_TRUE((tm.estimate(1, 2.9).p_m() - Vec2(30.0, 2.9)).norm() < 0.5);
  EXPECT_TRUE(tm.is_flagged(1) && tm.rejected_count() == 30);
  tm.update_state_message(msg(1, 1e9, Vec2(30, 3), Vec2(0, 1)));
  EXPECT_TRUE(tm.rejections().future == 1);
  TrackManager g;
  g.update_state_message(msg(2, 0.0, Vec2::Zero(), Vec2::Zero()));
  g.update_state_message(msg(2, 0.1, Vec2::Zero(), Vec2::Zero()));
  g.update_state_message(msg(2, 0.1, Vec2::Zero(), Vec2::Zero()));  // duplicate
  EXPECT_TRUE(g.rejections().duplicate == 1);
  g.update_state_message(msg(2, 1e4, Vec2::Zero(), Vec2::Zero()));  // long gap
  const Mat6 P = g.estimate(2, 1e4).P;
  EXPECT_NEAR(P(0, 0), 0.09, 1e-9);
  EXPECT_TRUE(g.track_events().restart_gap == 1);
}

}  // namespace

int main() {
  test_chi2_closed_forms();
  test_mac_covers_every_field();
  test_keyed_mac_equals_compute_mac();
  test_replay_window();
  test_track_manager_attacks();
  return uvswarm_test::report("test_message_integrity");
}
