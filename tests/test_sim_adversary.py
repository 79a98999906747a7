"""Simulations with an adversarial drone (forged positions, replays, future stamps, an outsider
without the key) and with faults (failed transceivers, drop-outs, ranging bias, latency above
the tracking window): the honest drones keep zero collisions, the attack is rejected for the
expected reason (counters), and the honest estimate of the liar stays near its true position."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from uvswarm import _core, builtins
from uvswarm.scenario_check import ScenarioError
from uvswarm.scenario_io import loads_scenario
from uvswarm.simulate import scenario_config

COLLISION = 3


def run(sc, seed=1, **kw):
    return _core.run_simulation(scenario_config(sc, "uavf", seed, **kw))


def with_drone(sc, k, **fields):
    drones = list(sc.drones)
    drones[k] = dataclasses.replace(drones[k], **fields)
    return dataclasses.replace(sc, drones=tuple(drones))


def liar_error_m(raw, liar_id):
    pe = raw["pred_err"]
    return pe[pe[:, 2] == liar_id][:, 3]


@pytest.mark.parametrize("adversary,counter", [
    ("forge", ("rej_gate_track", "rej_gate_uv", "rej_flagged")),
    # replayed messages the receivers never saw pass the seq window but are 2 s old: stale
    ("replay", ("auth_reused_seq", "rej_stale", "rej_duplicate")),
    ("future", ("rej_future",)),
    ("outsider", ("auth_bad_mac",)),
])
def test_adversary_rejected_and_no_collision(adversary, counter) -> None:
    sc = builtins.get("circle_swap_8")
    liar = sc.drones[0].id
    raw = run(with_drone(sc, 0, adversary=adversary), faults__forge_offset_m=15.0)
    c = raw["counters"]
    assert int(np.sum(raw["event_kind"] == COLLISION)) == 0
    assert raw["all_arrived"]
    assert sum(c[k] for k in counter) > 50
    # the liar's true position is still known to the honest drones: a forged 15 m offset
    # believed would give a median error near 15 m
    assert np.median(liar_error_m(raw, liar)) < 3.0


def test_forge_believed_without_gates() -> None:
    """The gates are what stop the forger: switched off, its lie is believed (the test above
    can fail)."""
    sc = with_drone(builtins.get("circle_swap_8"), 0, adversary="forge")
    gated = np.mean(liar_error_m(run(sc), sc.drones[0].id))
    raw = run(sc, tracking__gate_prob=1.0, tracking__uv_restart_prob=1.0)
    believed = np.mean(liar_error_m(raw, sc.drones[0].id))
    assert believed > 1.8 * gated  # measured mean 3.21 m vs 1.45 m (seed 1)


def test_replay_without_authentication_not_applied_twice() -> None:
    sc = with_drone(builtins.get("circle_swap_8"), 0, adversary="replay")
    raw = run(sc, faults__authenticate=False)
    c = raw["counters"]
    assert c["auth_accepted"] == 0 and c["rej_stale"] + c["rej_duplicate"] > 50
    assert int(np.sum(raw["event_kind"] == COLLISION)) == 0


@pytest.mark.parametrize("fault", ["no_broadcast", "no_ranging", "unrangeable"])
def test_failed_transceiver_no_collision(fault) -> None:
    """no_ranging flies on messages here ("messages" policy: circle_swap_8 is a closed airspace,
    every drone broadcasts); the default hold is tested in test_blind_drone.py and below."""
    sc = with_drone(builtins.get("circle_swap_8"), 0, transceiver_fault=fault)
    raw = run(sc, faults__blind_policy="messages")
    assert int(np.sum(raw["event_kind"] == COLLISION)) == 0
    assert raw["all_arrived"]


def test_blind_drone_holds_in_circle_swap() -> None:
    """Default "hold": drone 0 stays at its start (the goal of the drone opposite, which then
    cannot arrive); the others pass it without contact and arrive."""
    sc = with_drone(builtins.get("circle_swap_8"), 0, transceiver_fault="no_ranging")
    raw = run(sc)
    assert int(np.sum(raw["event_kind"] == COLLISION)) == 0
    goals = raw["goal_m"]
    blocked = np.linalg.norm(goals - raw["p_m"][-1, 0], axis=1) < 1.0 + 2 * 0.5
    assert blocked.sum() == 1 and not blocked[0]
    assert np.all(np.isfinite(raw["arrived_s"][1:][~blocked[1:]]))
    assert np.isnan(raw["arrived_s"][0])


def test_failed_transceiver_changes_what_is_sensed() -> None:
    sc = builtins.get("circle_swap_8")
    # the same 5 s window for both (whole runs differ in length and in how long the drones stay
    # within R2 of each other, which a per-step rate does not remove)
    short = dataclasses.replace(sc, t_max_s=5.0)
    base = run(short)["counters"]["auth_accepted"]
    silent = run(with_drone(short, 0, transceiver_fault="no_broadcast"))["counters"]["auth_accepted"]
    assert silent < base  # nobody hears drone 0
    raw = run(with_drone(sc, 0, transceiver_fault="unrangeable"))
    pe = raw["pred_err"]
    assert len(pe[pe[:, 2] == sc.drones[0].id]) > 0  # tracked from its messages alone


def test_dropouts_and_bias_are_seeded_and_safe() -> None:
    sc = builtins.get("circle_swap_8")
    kw = dict(faults__dropout_prob=0.5, faults__dropout_duration_s=2.0,
              faults__range_bias_m=0.5, faults__range_bias_sigma_m=0.5)
    a, b = run(sc, **kw), run(sc, **kw)
    np.testing.assert_array_equal(a["p_m"], b["p_m"])
    assert a["counters"]["auth_accepted"] < run(sc)["counters"]["auth_accepted"]
    assert int(np.sum(a["event_kind"] == COLLISION)) == 0


def test_latency_above_window_is_not_a_total_loss() -> None:
    """main: latency 1.0 s > max_msg_age_s 0.5 s dropped every message (== loss 1.0)."""
    sc = builtins.get("scenario1")
    late = run(sc, latency_s=1.0)
    lost = run(sc, loss_prob=1.0)
    assert late["counters"]["auth_accepted"] > 0
    assert late["counters"]["rej_stale"] < late["counters"]["auth_accepted"] // 10
    assert not np.array_equal(late["p_m"], lost["p_m"])


def test_toml_faults_and_adversary_validated() -> None:
    text = """
name = "adv"
[faults]
dropout_prob = 0.2
range_bias_m = 0.3
authenticate = true
[[drones]]
id = 0
start_m = [0.0, 0.0]
goal_m = [40.0, 0.0]
adversary = "forge"
[[drones]]
id = 1
start_m = [40.0, 1.0]
goal_m = [0.0, 1.0]
transceiver_fault = "no_ranging"
"""
    sc = loads_scenario(text)
    assert sc.drones[0].adversary == "forge" and sc.faults.dropout_prob == 0.2
    assert sc.drones[1].transceiver_fault == "no_ranging"
    with pytest.raises(ScenarioError, match="adversary"):
        loads_scenario(text.replace('"forge"', '"sneaky"'))
    with pytest.raises(ScenarioError, match="transceiver_fault"):
        loads_scenario(text.replace('"no_ranging"', '"broken"'))
    with pytest.raises(ScenarioError, match="dropout_prob"):
        loads_scenario(text.replace("dropout_prob = 0.2", "dropout_prob = 2.0"))
    with pytest.raises(ScenarioError, match="latency_s"):
        loads_scenario(text + "[comms]\nlatency_s = 100.0\n")
    cfg = scenario_config(sc)
    cfg["drones"][0]["adversary"] = "sneaky"  # the C++ side validates on its own too
    with pytest.raises(ValueError, match="adversary"):
        _core.validate_sim_config(cfg)
