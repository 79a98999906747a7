"""Random encounter generators: deterministic per (family, index, seed), starts and goals farther
apart than R1, speeds within the limits, each family's geometry as documented (crossing angle,
circle antipodes, slower non-cooperative drone ahead, obstacles clear of starts and goals),
t_max from the straight line, and every bad parameter named."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from uvswarm.encounters import FAMILIES, EncounterError, generate, resolve_params
from uvswarm.scenario import FenceSpec, LimitsSpec
from uvswarm.scenario_check import check_scenario, polygon_clearance

R1 = FenceSpec().R1_m
LIM = LimitsSpec()


def _pairwise_min(pts) -> float:
    a = np.asarray(pts, float)
    d = np.linalg.norm(a[:, None] - a[None], axis=-1)
    return float(np.min(d[np.triu_indices(len(a), 1)])) if len(a) > 1 else math.inf


@settings(max_examples=60)
@given(fam=st.sampled_from(FAMILIES), index=st.integers(0, 10**6), seed=st.integers(0, 2**31))
def test_every_encounter_is_valid_separated_and_within_limits(fam, index, seed):
    kw = {"n_drones": (2, 20)} if fam in ("circle_swap", "dense_random") else {}
    if fam == "circle_swap":
        kw["n_drones"] = (4, 20)
    sc = generate(fam, index, seed, **kw)
    check_scenario(sc)
    assert _pairwise_min([d.start_m for d in sc.drones]) > R1
    assert _pairwise_min([d.goal_m for d in sc.drones]) > R1
    for d in sc.drones:
        assert LIM.v_min_mps <= d.speed_mps <= LIM.v_max_mps
        to_goal = math.atan2(d.goal_m[1] - d.start_m[1], d.goal_m[0] - d.start_m[0])
        assert math.isclose(d.heading_rad, to_goal, abs_tol=1e-12)
    coop = [d for d in sc.drones if d.cooperative]
    t_line = max(math.dist(d.start_m, d.goal_m) - sc.goal_radius_m for d in coop) / LIM.v_max_mps
    assert math.isclose(sc.t_max_s, 3 * t_line + 60.0, abs_tol=0.06)
    assert sc.name == f"{fam}_{index:05d}_s{seed}"


def test_deterministic_per_family_index_seed_and_independent_of_order():
    a = [generate("dense_random", k, 3) for k in (5, 1, 9)]
    b = [generate("dense_random", k, 3) for k in (9, 5, 1)]
    assert a[0] == b[1] and a[1] == b[2] and a[2] == b[0]
    assert generate("dense_random", 5, 3) != generate("dense_random", 5, 4)
    assert generate("crossing", 5, 3) != generate("crossing", 6, 3)


def test_crossing_angle_lies_in_the_requested_range():
    for k in range(40):
        sc = generate("crossing", k, 0, angle_deg=(30.0, 150.0))
        u = [np.subtract(d.goal_m, d.start_m) for d in sc.drones]
        cos = np.dot(u[0], u[1]) / (np.linalg.norm(u[0]) * np.linalg.norm(u[1]))
        assert 30.0 - 1e-6 <= math.degrees(math.acos(np.clip(cos, -1, 1))) <= 150.0 + 1e-6


def test_head_on_is_opposite_and_partly_exactly_symmetric():
    offsets = []
    for k in range(40):
        a, b = generate("head_on", k, 0).drones
        ua, ub = np.subtract(a.goal_m, a.start_m), np.subtract(b.goal_m, b.start_m)
        assert np.dot(ua, ub) / (np.linalg.norm(ua) * np.linalg.norm(ub)) < -0.999
        n = ua / np.linalg.norm(ua)
        w = np.subtract(b.start_m, a.start_m)
        offsets.append(abs(n[0] * w[1] - n[1] * w[0]))
    assert min(offsets) < 1e-9 and max(offsets) <= 3.0 + 1e-9


def test_circle_swap_flies_to_antipodes_and_covers_the_size_range():
    sizes = set()
    for k in range(60):
        sc = generate("circle_swap", k, 0, n_drones=(4, 128))
        sizes.add(len(sc.drones))
        mids = np.array([np.add(d.start_m, d.goal_m) / 2 for d in sc.drones])
        assert np.allclose(mids, mids[0], atol=1e-9)  # one common centre: antipodal swaps
    assert min(sizes) < 10 and max(sizes) > 60 and max(sizes) <= 128


def test_overtaking_slow_noncooperative_drone_ahead():
    for k in range(20):
        fast, slow = generate("overtaking", k, 0, slow_speed_mps=(1.0, 6.0)).drones
        assert fast.cooperative and not slow.cooperative
        assert 1.0 <= slow.speed_mps <= 6.0 and fast.speed_mps >= slow.speed_mps
        u = np.subtract(fast.goal_m, fast.start_m)
        assert np.dot(np.subtract(slow.start_m, fast.start_m), u) > 0  # ahead on the track


def test_obstacles_clear_of_starts_and_goals():
    for k in range(20):
        sc = generate("random_obstacles", k, 0, n_obstacles=(2, 8))
        assert 2 <= len(sc.circles) + len(sc.polygons) <= 8
        for d in sc.drones:
            for p in (d.start_m, d.goal_m):
                for c in sc.circles:
                    assert math.dist(p, c.center_m) - c.radius_m > 5.0
                for poly in sc.polygons:
                    assert polygon_clearance(p, poly.vertices_m) > 5.0


def test_four_way_arms_and_dense_sizes():
    sc = generate("four_way", 0, 0, per_arm=(3, 3))
    assert len(sc.drones) == 12
    sizes = {len(generate("dense_random", k, 0, n_drones=(2, 32)).drones) for k in range(30)}
    assert min(sizes) >= 2 and max(sizes) <= 32 and len(sizes) > 8


@pytest.mark.parametrize("fam, kw, msg", [
    ("nope", {}, "unknown encounter family 'nope'"),
    ("crossing", {"angle_dg": (30, 40)}, "crossing.angle_dg: unknown parameter"),
    ("crossing", {"angle_deg": (150, 30)}, "crossing.angle_deg: min 150 exceeds max 30"),
    ("crossing", {"angle_deg": (0, 30)}, r"crossing.angle_deg\[0\]: must be in \[1, 179\]"),
    ("head_on", {"speed_mps": (0, 12)}, r"head_on.speed_mps\[1\]: must be in \[0, 10\]"),
    ("head_on", {"min_separation_m": 9.0}, "min_separation_m: must exceed fence R1 = 10 m"),
    ("circle_swap", {"n_drones": (4.5, 8)}, r"n_drones\[0\]: must be an integer"),
    ("dense_random", {"n_drones": 8}, "n_drones: must be a range"),
    ("head_on", {"p_symmetric": math.nan}, "p_symmetric: must be a finite number"),
])
def test_bad_parameters_are_named(fam, kw, msg):
    with pytest.raises(EncounterError, match=msg):
        generate(fam, 0, 0, **kw)


def test_impossible_packing_fails_clearly_and_bad_index():
    with pytest.raises(EncounterError, match="no encounter with all starts and goals farther"):
        generate("dense_random", 0, 0, n_drones=(30, 30), area_per_drone_m2=(150, 150),
                 min_separation_m=20.0)
    with pytest.raises(EncounterError, match="index must be an integer"):
        generate("head_on", -1, 0)
    assert resolve_params("head_on")["distance_m"] == (60.0, 250.0)
