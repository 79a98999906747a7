"""Built-in scenarios: every one validates and round-trips through TOML; the seed scenarios
match the seed's stated settings and are consistent with its totals."""

from __future__ import annotations

import math

import numpy as np
import pytest
from uvswarm import builtins
from uvswarm.scenario_check import ScenarioError, polygon_clearance
from uvswarm.scenario_io import dumps_scenario, loads_scenario

ALL = builtins.names() + ["circle_swap_5", "circle_swap_63"]


@pytest.mark.parametrize("name", ALL)
def test_every_builtin_round_trips_through_toml(name):
    sc = builtins.get(name)
    assert sc.name == name
    assert loads_scenario(dumps_scenario(sc), source=name) == sc


def straight_total(sc):
    return sum(math.dist(d.start_m, d.goal_m) for d in sc.drones if d.cooperative)


@pytest.mark.parametrize("name,lo,hi", [("scenario1", 490, 529), ("scenario2", 700, 763)])
def test_seed_scenarios_are_consistent_with_seed_totals(name, lo, hi):
    """Straight-line total (the lower bound of any planner's total path) lies just below the
    seed's smallest credible total (S1: VFH+ 529 m; S2: UAVF 763 m)."""
    sc = builtins.get(name)
    assert lo < straight_total(sc) < hi
    longest = max(math.dist(d.start_m, d.goal_m) for d in sc.drones)
    v, a = sc.limits.v_max_mps, sc.limits.a_max_mps2
    t_min = longest / v + v / (2 * a)   # from rest, accelerate then cruise
    assert t_min < {"scenario1": 29.23, "scenario2": 38.43}[name]


@pytest.mark.parametrize("name", ["scenario1", "scenario2"])
def test_seed_table_settings(name):
    sc = builtins.get(name)
    assert all(d.heading_rad == math.pi / 2 for d in sc.drones)
    assert sc.planner_params["uavf"] == {"mu1": 6.0, "mu2": 2.0, "mu3": 1.0, "mu4": 1.0}
    lim = sc.limits
    assert (lim.v_min_mps, lim.v_max_mps, lim.a_min_mps2, lim.a_max_mps2,
            lim.omega_max_radps) == (0.0, 10.0, -6.0, 6.0, 4.0)


def _segment_points(d, n=2001):
    s = np.linspace(0.0, 1.0, n)[:, None]
    return np.asarray(d.start_m) + s * (np.asarray(d.goal_m) - np.asarray(d.start_m))


def test_scenario1_paths_cross_at_the_same_time():
    a, b = builtins.get("scenario1").drones
    pa, pb = _segment_points(a), _segment_points(b)   # equal speeds, equal lengths
    d = np.linalg.norm(pa - pb, axis=1)
    assert d.min() < 1.0 and abs(np.argmin(d) - 1000) <= 1


def test_scenario2_has_circles_and_polygons_blocking_each_straight_line():
    sc = builtins.get("scenario2")
    assert len(sc.drones) >= 3 and sc.circles and sc.polygons
    for d in sc.drones:
        pts = _segment_points(d)
        clear = [np.min(np.linalg.norm(pts - c.center_m, axis=1)) - c.radius_m
                 for c in sc.circles]
        clear += [min(polygon_clearance(tuple(p), poly.vertices_m) for p in pts[::10])
                  for poly in sc.polygons]
        assert min(clear) < d.radius_m, f"drone {d.id} has a free straight line"


def test_circle_swap_geometry():
    sc = builtins.get("circle_swap_16")
    s = np.array([d.start_m for d in sc.drones])
    g = np.array([d.goal_m for d in sc.drones])
    assert np.allclose(s, -g) and np.allclose(np.linalg.norm(s, axis=1), 40.0)
    heads = np.array([d.heading_rad for d in sc.drones])
    to_centre = np.arctan2(-s[:, 1], -s[:, 0])
    assert np.allclose(np.angle(np.exp(1j * (heads - to_centre))), 0.0, atol=1e-12)


@pytest.mark.parametrize("bad", ["circle_swap_3", "circle_swap_129", "circle_swap_0"])
def test_circle_swap_range(bad):
    with pytest.raises(ScenarioError, match=r"circle_swap_N: N must be an integer in \[4, 128\]"):
        builtins.get(bad)


def test_unknown_builtin_lists_known_names():
    with pytest.raises(ValueError, match=r"unknown built-in scenario 'nope'; known: scenario1"):
        builtins.get("nope")


def test_overtaking_has_a_slow_noncooperative_drone_ahead():
    a, b = builtins.get("overtaking").drones
    sc = builtins.get("overtaking")
    assert a.cooperative and not b.cooperative and 0 < b.speed_mps < sc.limits.v_max_mps
    assert b.start_m[0] > a.start_m[0] and b.goal_m[0] < a.goal_m[0]
