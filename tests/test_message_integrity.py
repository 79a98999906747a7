"""Hostile links through TrackManager and the message verifier: forged positions (chi-square
gates against the track and against the own UV range/bearing), future stamps, replays and
duplicates, flagging a lying neighbour, HMAC-SHA256 authentication (oracle: Python's hmac and
struct), long gaps, the bounded out-of-sequence window and range/sigma/horizon bounds."""

from __future__ import annotations

import hashlib
import hmac
import math
import struct

import numpy as np
import pytest
import uvswarm

DT = 0.1


def rb(id_, t, target, observer, rng, sig_r=0.3, sig_b=0.01):
    d = np.asarray(target, float) - np.asarray(observer, float)
    return uvswarm.RangeBearingMeasurement(
        id=id_, t_s=t, range_m=float(np.hypot(*d) + sig_r * rng.standard_normal()),
        range_sigma_m=sig_r, bearing_rad=float(math.atan2(d[1], d[0]) + sig_b * rng.standard_normal()),
        bearing_sigma_rad=sig_b, observer_p_m=np.asarray(observer, float))


def msg(id_, t, p, v=(0.0, 0.0)):
    m = uvswarm.StateMessage()
    m.sender_id, m.timestamp_s = id_, t
    m.p_m, m.v_mps = np.asarray(p, float), np.asarray(v, float)
    return m


def truth(t):
    """Neighbour 30 m east of the (fixed) observer, moving north at 1 m/s."""
    return np.array([30.0, t]), np.array([0.0, 1.0])


@pytest.mark.parametrize("lie_m", [20.0, 2000.0])
def test_forged_positions_rejected_by_the_gates(lie_m) -> None:
    rng = np.random.default_rng(1)
    tm = uvswarm.TrackManager()
    for k in range(60):
        t = k * DT
        p, v = truth(t)
        tm.update_range_bearing(rb(1, t, p, [0, 0], rng))
        tm.update_state_message(msg(1, t, p + [0.0, lie_m], v), receiver_t_s=t)
    e = tm.estimate(1, 59 * DT)
    p, _ = truth(59 * DT)
    assert np.hypot(*(e.p_m - p)) < 1.0  # main: pulled ~1,471 m away for the 2,000 m lie
    r = tm.rejections
    assert r.gate_track + r.gate_uv + r.flagged == 60  # every lie rejected
    assert tm.is_flagged(1) and tm.flagged_ids() == [1]
    assert tm.track_events.flags_raised == 1
    assert tm.last_message_s(1) == -math.inf  # tracked by UV only


def test_slow_drag_caught_by_uv_crosscheck() -> None:
    """A liar drifting 5 cm per message passes the track gate (messages dominate the track)
    but not the cross-check against the receiver's own UV range/bearing."""
    rng = np.random.default_rng(2)
    tm = uvswarm.TrackManager()
    errs = []
    for k in range(200):
        t = k * DT
        p, v = truth(t)
        tm.update_range_bearing(rb(1, t, p, [0, 0], rng))
        tm.update_state_message(msg(1, t, p + [0.05 * k, 0.0], v), receiver_t_s=t)
        errs.append(np.hypot(*(tm.estimate(1, t).p_m - p)))
    assert tm.rejections.gate_uv > 0 and tm.is_flagged(1)
    assert max(errs) < 2.0  # the claim ends 10 m off


def test_flag_clears_when_consistent_again() -> None:
    rng = np.random.default_rng(3)
    tm = uvswarm.TrackManager()
    for k in range(100):
        t = k * DT
        p, v = truth(t)
        tm.update_range_bearing(rb(1, t, p, [0, 0], rng))
        lie = [50.0, 0.0] if k < 20 else [0.0, 0.0]
        tm.update_state_message(msg(1, t, p + lie + 0.1 * rng.standard_normal(2), v),
                                receiver_t_s=t)
    assert not tm.is_flagged(1)
    ev = tm.track_events
    assert ev.flags_raised == 1 and ev.flags_cleared == 1
    assert tm.last_message_s(1) == pytest.approx(99 * DT)


def test_honest_messages_pass_the_gate() -> None:
    rng = np.random.default_rng(4)
    tm = uvswarm.TrackManager()
    for k in range(300):
        t = k * DT
        p, v = truth(t)
        tm.update_range_bearing(rb(1, t, p, [0, 0], rng))
        tm.update_state_message(msg(1, t - 0.05, p - 0.05 * v + 0.3 * rng.standard_normal(2),
                                    v + 0.1 * rng.standard_normal(2)), receiver_t_s=t)
    r = tm.rejections
    assert r.gate_track + r.gate_uv <= 3 and r.flagged == 0 and not tm.is_flagged(1)


def test_future_stamp_rejected_and_track_keeps_working() -> None:
    rng = np.random.default_rng(5)
    tm = uvswarm.TrackManager()
    p, v = truth(0.0)
    tm.update_range_bearing(rb(3, 0.0, p, [0, 0], rng))
    tm.update_state_message(msg(3, 1e9, p, v))  # clock = 0 from the own UV measurement
    assert tm.rejections.future == 1
    for k in range(1, 30):
        t = k * DT
        p, v = truth(t)
        tm.update_range_bearing(rb(3, t, p, [0, 0], rng))
    assert tm.rejected_count == 1  # main: 29 of 29 real measurements rejected
    e = tm.estimate(3, 29 * DT)
    assert np.hypot(*(e.p_m - truth(29 * DT)[0])) < 1.0
    tm.drop_stale(29 * DT + 2.5)
    assert not tm.has(3)


def test_future_stamp_before_any_clock_is_undone_by_uv() -> None:
    rng = np.random.default_rng(6)
    tm = uvswarm.TrackManager()
    tm.update_state_message(msg(3, 1e9, [500.0, 0.0]))  # no clock yet: starts a track
    p, _ = truth(0.1)
    tm.update_range_bearing(rb(3, 0.1, p, [0, 0], rng))
    assert tm.track_events.restart_uv == 1
    assert np.hypot(*(tm.estimate(3, 0.1).p_m - p)) < 1.0
    tm.update_state_message(msg(3, 1e9, [500.0, 0.0]))
    assert tm.rejections.future == 1


def test_replay_and_duplicate_not_applied_twice() -> None:
    a, b = uvswarm.TrackManager(), uvswarm.TrackManager()
    for k in range(10):
        m = msg(2, k * DT, [k * DT, 0.0], [1.0, 0.0])
        a.update_state_message(m)
        b.update_state_message(m)
        b.update_state_message(m)  # duplicate delivery
    b.update_state_message(msg(2, 5 * DT, [5 * DT, 0.0], [1.0, 0.0]))  # replay, in the window
    b.update_state_message(msg(2, 0.0, [0.0, 0.0], [1.0, 0.0]))  # replay of the first
    ea, eb = a.estimate(2, 0.9), b.estimate(2, 0.9)
    np.testing.assert_array_equal(ea.x, eb.x)
    np.testing.assert_array_equal(ea.P, eb.P)
    assert b.rejections.duplicate + b.rejections.stale == 12


# --- authentication: oracle = Python's struct + hmac + hashlib ---------------------------------

def py_payload(m, seq):
    return struct.pack("<BiQ7d", 1, m.sender_id, seq, m.timestamp_s, *m.p_m, *m.v_mps, *m.a_mps2)


def test_payload_and_hmac_match_python_oracle() -> None:
    key = bytes(range(32))
    m = msg(7, 12.3, [1.5, -2.25], [0.5, 3.0])
    m.a_mps2 = np.array([0.1, -0.2])
    assert uvswarm.canonical_payload(m, 42) == py_payload(m, 42)
    assert uvswarm.PAYLOAD_BYTES == 69 and uvswarm.WIRE_BYTES == 101
    assert uvswarm.compute_mac(key, m, 42) == hmac.new(key, py_payload(m, 42), hashlib.sha256).digest()
    seed = 123
    assert uvswarm.derive_swarm_key(seed) == hashlib.sha256(
        b"uvswarm swarm key v1" + struct.pack("<Q", seed)).digest()
    with pytest.raises(ValueError, match="swarm key"):
        uvswarm.compute_mac(b"short", m, 1)


def test_intent_extension_with_speed_plan_and_ramp_matches_python_oracle() -> None:
    """Version 4: the 69-byte payload + 10 float64 intent fields (heading, t_s, v, omega,
    turn_s, t_v_s, v_target, accel, omega0, turn_accel) under the tag; every field is covered
    by it, and a message tagged over the retired version-3 layout (no ramp) is rejected as a
    bad tag, never read as version 4."""
    key = bytes(range(32))
    m = msg(7, 12.3, [1.5, -2.25], [0.5, 3.0])
    m.has_intent, m.heading_rad = True, 0.25
    m.intent = uvswarm.Intent(t_s=12.0, v_mps=4.0, omega_radps=-0.5, turn_s=0.3, t_v_s=12.2,
                              v_target_mps=8.0, accel_mps2=6.0, omega0_radps=0.1,
                              turn_accel_radps2=3.75)
    base = struct.pack("<BiQ7d", 4, m.sender_id, 42, m.timestamp_s, *m.p_m, *m.v_mps, *m.a_mps2)
    ext = struct.pack("<10d", 0.25, 12.0, 4.0, -0.5, 0.3, 12.2, 8.0, 6.0, 0.1, 3.75)
    assert uvswarm.canonical_payload(m, 42) == base
    tag = uvswarm.compute_mac(key, m, 42)
    assert tag == hmac.new(key, base + ext, hashlib.sha256).digest()
    for field, value in (("accel_mps2", 5.0), ("turn_accel_radps2", 3.0), ("omega0_radps", 0.0)):
        changed = uvswarm.StateMessage(sender_id=7, timestamp_s=12.3, p_m=m.p_m, v_mps=m.v_mps,
                                       a_mps2=m.a_mps2, has_intent=True, heading_rad=0.25,
                                       intent=m.intent)
        it = changed.intent
        setattr(it, field, value)
        changed.intent = it
        assert uvswarm.compute_mac(key, changed, 42) != tag, field  # authenticated
    v3 = struct.pack("<BiQ7d", 3, m.sender_id, 42, m.timestamp_s, *m.p_m, *m.v_mps, *m.a_mps2)
    old = hmac.new(key, v3 + ext[:64], hashlib.sha256).digest()
    ver = uvswarm.MessageVerifier(key, [7])
    assert ver.verify(uvswarm.SignedStateMessage(m, 42, old)) == "bad_mac"
    assert ver.verify(uvswarm.SignedStateMessage(m, 42, tag)) == "ok"


def test_verifier_rejects_bad_mac_unknown_sender_reused_seq() -> None:
    key = uvswarm.derive_swarm_key(1)
    v = uvswarm.MessageVerifier(key, [1, 2])
    m = msg(1, 0.0, [0.0, 0.0])
    good = uvswarm.sign_message(key, m, 5)
    assert v.verify(good) == "ok"
    assert v.verify(good) == "reused_seq"  # replay
    tampered = uvswarm.sign_message(key, m, 6)
    tampered.msg = msg(1, 0.0, [9.0, 0.0])
    assert v.verify(tampered) == "bad_mac"
    assert v.verify(uvswarm.sign_message(b"k" * 32, m, 7)) == "bad_mac"  # outsider key
    assert v.verify(uvswarm.sign_message(key, msg(9, 0.0, [0, 0]), 1)) == "unknown_sender"
    # the window was not advanced by the forgeries: 6 is still fresh; out of order is fine
    assert v.verify(uvswarm.sign_message(key, m, 8)) == "ok"
    assert v.verify(uvswarm.sign_message(key, m, 6)) == "ok"
    assert v.verify(uvswarm.sign_message(key, m, 200)) == "ok"
    assert v.verify(uvswarm.sign_message(key, m, 100)) == "reused_seq"  # behind the window
    c = v.counts
    assert (c.accepted, c.bad_mac, c.unknown_sender, c.reused_seq) == (4, 2, 1, 2)


# --- numerics -----------------------------------------------------------------------------------

@pytest.mark.parametrize("gap_s", [1e1, 1e3, 1e4, 1e6])
def test_long_gap_keeps_covariance_valid(gap_s) -> None:
    tm = uvswarm.TrackManager()
    for t in (0.0, 0.1, 0.1 + gap_s):
        tm.update_state_message(msg(1, t, [0.0, 0.0], [0.0, 0.0]))
    P = tm.estimate(1, 0.1 + gap_s).P
    assert np.all(np.linalg.eigvalsh(P) > 0)
    assert P[0, 0] == pytest.approx(0.09, rel=1e-6)  # main: -2048 at 1e4 s


def test_gap_at_the_longest_timeout_is_stable() -> None:
    tm = uvswarm.TrackManager(uvswarm.TrackManagerParams(timeout_s=60.0))
    for t in (0.0, 0.1, 59.0):
        tm.update_state_message(msg(1, t, [0.0, 0.0], [0.0, 0.0]))
    P = tm.estimate(1, 59.0).P
    assert np.all(np.linalg.eigvalsh(P) > 0) and P[0, 0] == pytest.approx(0.09, rel=1e-6)
    with pytest.raises(ValueError, match="timeout_s"):
        uvswarm.TrackManagerParams(timeout_s=1e4)


def test_out_of_sequence_window_is_bounded() -> None:
    p = uvswarm.TrackManagerParams(max_msg_age_s=60.0, timeout_s=60.0, max_buffered=16)
    tm = uvswarm.TrackManager(p)
    n = 2000
    tm.update_state_message(msg(1, 0.0, [0.0, 0.0], [1.0, 0.0]))
    for k in range(n, 0, -1):  # then newest first: each one older than all applied so far
        tm.update_state_message(msg(1, k * 0.01, [k * 0.01, 0.0], [1.0, 0.0]))
    # at most max_buffered re-filterings: the older ones fall behind the buffer
    assert tm.reprocessed_count == 16 and tm.rejections.stale == n - 17
    with pytest.raises(ValueError, match="max_msg_age_s"):
        uvswarm.TrackManagerParams(max_msg_age_s=1e9)
    with pytest.raises(ValueError, match="max_buffered"):
        uvswarm.TrackManagerParams(max_buffered=0)


@pytest.mark.parametrize("field", ["range_m", "range_sigma_m"])
def test_huge_range_or_sigma_rejected(field) -> None:
    tm = uvswarm.TrackManager()
    kw = dict(id=1, t_s=0.0, range_m=10.0, range_sigma_m=0.5, bearing_rad=0.0,
              bearing_sigma_rad=0.01, observer_p_m=[0.0, 0.0])
    kw[field] = 1e308
    with pytest.raises(ValueError, match=field):
        tm.update_range_bearing(uvswarm.RangeBearingMeasurement(**kw))
    assert not tm.has(1)


def test_huge_horizon_is_a_clear_error() -> None:
    tm = uvswarm.TrackManager()
    tm.update_state_message(msg(1, 0.0, [0.0, 0.0]))
    with pytest.raises(ValueError, match="samples"):
        tm.predict_trajectory(1, 0.0, 1e300, 0.1)
    with pytest.raises(ValueError, match="samples"):
        tm.predict_trajectory(1, 0.0, 1e7, 0.1)
