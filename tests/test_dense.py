"""Dense swarms (issue 9): scenario generators, braking-safe UAVF on random pairs and triples
(hypothesis), and regression cases found during development (each once a UAVF failure)."""

from __future__ import annotations

import math

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from uvswarm import builtins, generators
from uvswarm.metrics import compute_metrics
from uvswarm.scenario import DroneSpec, Scenario
from uvswarm.scenario_check import ScenarioError, check_scenario
from uvswarm.simulate import simulate


@pytest.mark.parametrize("name", ["random_field_16_s0", "random_field_13_s1_c3", "four_way_4",
                                  "multi_lane_3x3", "crossing_45", "circle_swap_128",
                                  "circle_swap_8_intruder_v10"])
def test_families_validate_and_are_deterministic(name):
    a, b = builtins.get(name), builtins.get(name)
    assert a == b and a.name == name
    check_scenario(a, source=name)
    t_sl = generators.straight_line_time_s(a)
    assert a.t_max_s == pytest.approx(3.0 * t_sl + 60.0, abs=0.1)


def test_straight_line_time_closed_form():
    sc = generators.crossing_pair(90.0, dist_m=100.0)
    # from rest: 10/6 s to reach 10 m/s over 8.33 m, then (99 - 8.33)/10 s
    assert generators.straight_line_time_s(sc) == pytest.approx(10 / 6 + (99 - 100 / 12) / 10)


def test_random_field_seed_changes_geometry():
    assert builtins.get("random_field_16_s0") != builtins.get("random_field_16_s1")


@pytest.mark.parametrize("call,field", [
    (lambda: generators.circle_swap(129), "circle_swap_N"),
    (lambda: generators.random_field(1), "n"),
    (lambda: generators.random_field(8, area_per_drone_m2=float("nan")), "area_per_drone_m2"),
    (lambda: generators.four_way_crossing(0), "n_per_arm"),
    (lambda: generators.multi_lane_crossing(2, 2, angle_deg=0.0), "angle_deg"),
    (lambda: generators.circle_swap_intruder(8, 11.0), "v_intruder_mps"),
    (lambda: generators.random_field(256, area_per_drone_m2=50.0, min_sep_m=100.0),
     "random_field"),
])
def test_generator_bad_input_names_the_field(call, field):
    with pytest.raises(ScenarioError, match=field):
        call()


def _run(sc, seed=0):
    return compute_metrics(simulate(sc, "uavf", seed=seed, record_prediction_errors=False))


@settings(max_examples=6, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(n=st.integers(2, 3), ang=st.floats(0.0, 2 * math.pi), spread=st.floats(0.3, 1.0),
       d=st.floats(25.0, 45.0), off=st.floats(-3.0, 3.0), seed=st.integers(0, 3))
def test_random_pairs_and_triples_never_collide(n, ang, spread, d, off, seed):
    """UAVF drones converging on a common point from random directions (noisy UV ranging,
    UKF tracks, messages delivered within R2): no contact, everybody arrives."""
    drones = []
    for i in range(n):
        a = ang + i * spread * 2 * math.pi / n
        s = (d * math.cos(a), d * math.sin(a) + (off if i == 0 else 0.0))
        drones.append(DroneSpec(id=i, start_m=s, goal_m=(-s[0], -s[1]),
                                heading_rad=math.atan2(-s[1], -s[0])))
    sc = Scenario(name="pair", drones=tuple(drones), t_max_s=60.0)
    m = _run(sc, seed)
    assert m.collisions == 0 and m.min_gap_m > 0.0
    assert m.all_arrived


def test_regression_circle_swap_16_flows():
    """Was: 57 s for 16 drones (2σ process-noise inflation blocked every candidate)."""
    m = _run(builtins.get("circle_swap_16"))
    assert m.collisions == 0 and m.all_arrived
    assert m.makespan_s < 30.0


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_regression_intruder_at_10_mps(seed):
    """Was: a non-cooperative intruder at 10 m/s from behind drone 4 of circle_swap_8 hit it
    (3 of 3 seeds: no candidate free of its wide UV-only prediction, the drone braked)."""
    m = _run(builtins.get("circle_swap_8_intruder_v10"), seed)
    assert m.collisions == 0


def test_regression_head_on_and_random_field_with_obstacles():
    for name in ("head_on", "random_field_13_s1_c3"):
        m = _run(builtins.get(name))
        assert m.collisions == 0 and m.obstacle_collisions == 0 and m.all_arrived, name


@pytest.mark.parametrize("name,seed,faults", [
    ("formations_crossing", 1, {"loss_prob": 0.9}),
    ("formations_crossing", 1, {"latency_s": 0.2}),
    ("formations_crossing", 3, {"latency_s": 1.0}),
])
def test_regression_stale_links_keep_braking_tubes(name, seed, faults):
    """Was: one contact each (bench/bench_faults.py): with 90 % loss or 1 s latency the state
    messages were older than coop_msg_age_s, so both drones of a pair saw each other as
    non-cooperative, dropped each other's braking tube and evaded by speeding up. A neighbour
    that ever sent a message keeps its tube (docs §5.12)."""
    res = simulate(builtins.get(name), "uavf", seed=seed, record_prediction_errors=False,
                   **faults)
    m = compute_metrics(res)
    assert m.collisions == 0


def test_regression_intruder_does_not_trap_a_drone_at_rest():
    """Was: drone 0 of circle_swap_8 (head-on with an intruder at 10 m/s on its line, seed 2)
    braked to rest in the intruder's path: with a 3 s look-ahead resting looked free while the
    intruder was more than 30 m away, and once it was closer no escape was left. The hard check
    of a UV-only track now looks noncoop_horizon_s = 8 s ahead."""
    sc = generators.circle_swap_intruder(8, 10.0, 0.0)
    m = _run(sc, seed=2)
    assert m.collisions == 0
