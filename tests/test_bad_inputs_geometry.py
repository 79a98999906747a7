"""Issue 12: scenario validation was quadratic (a 20,000-vertex polygon took > 60 s to load,
6,000 drones 25 s). The grid-based checks of uvswarm.geometry_check must report exactly what
the pairwise loops reported (oracles below), and do bounded work (candidate-pair counts, not
timings: figures are measured by bench/bench_validation.py)."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from uvswarm.geometry_check import _candidate_pairs, first_disc_overlap, first_edge_crossing
from uvswarm.scenario import DroneSpec, PolygonSpec, Scenario
from uvswarm.scenario_check import _segments_cross, polygon_clearance, point_in_polygon
from uvswarm.scenario_io import validate_scenario


def brute_crossing(v):
    n = len(v)
    for a in range(n):
        for b in range(a + 2, n):
            if a == 0 and b == n - 1:
                continue
            if _segments_cross(v[a], v[(a + 1) % n], v[b], v[(b + 1) % n]):
                return (a, b)
    return None


def brute_overlap(c, r):
    for i in range(len(c)):
        for j in range(i + 1, len(c)):
            if math.dist(c[i], c[j]) < r[i] + r[j]:
                return (i, j)
    return None


coord = st.floats(-50, 50, allow_nan=False)
grid_coord = st.integers(-4, 4).map(float)  # axis-aligned, collinear and touching edges


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(coord, coord), min_size=3, max_size=25))
def test_edge_crossing_matches_pairwise_loop(v):
    assert first_edge_crossing(v) == brute_crossing(v)


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(grid_coord, grid_coord), min_size=3, max_size=14))
def test_edge_crossing_matches_on_degenerate_lattice_polygons(v):
    assert first_edge_crossing(v) == brute_crossing(v)


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(coord, coord), min_size=1, max_size=40),
       st.lists(st.floats(0.01, 8.0), min_size=40, max_size=40))
def test_disc_overlap_matches_pairwise_loop(c, r):
    r = r[: len(c)]
    assert first_disc_overlap(np.array(c), np.array(r)) == brute_overlap(c, r)


def _ngon(n: int, radius: float = 100.0, wobble: float = 0.0) -> list[tuple[float, float]]:
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    rr = radius * (1 + wobble * np.sin(37 * t))
    return [(float(x), float(y)) for x, y in zip(rr * np.cos(t), rr * np.sin(t))]


def test_large_polygon_candidate_pairs_are_linear():
    """An ordinary 20,000-gon: O(n) candidate pairs, not n²/2 = 2e8."""
    v = np.array(_ngon(20_000, wobble=0.05))
    a, b = v, np.roll(v, -1, axis=0)
    pairs = _candidate_pairs(np.minimum(a, b), np.maximum(a, b))
    assert len(pairs) < 20 * len(v)


def test_large_polygon_scenario_validates_and_finds_a_crossing():
    v = _ngon(20_000, wobble=0.05)
    drones = (DroneSpec(0, (-300.0, 0.0), (300.0, 0.0)), DroneSpec(1, (0.0, -300.0), (0.0, 300.0)))
    sc = Scenario(name="big-polygon", drones=drones, polygons=(PolygonSpec(tuple(v)),))
    # The drones' straight paths cross the polygon, but starts and goals are clear of it.
    validate_scenario(sc)
    bad = list(v)
    bad[5000], bad[5001] = bad[5001], bad[5000]  # a bow tie in the boundary
    sc_bad = Scenario(name="big-polygon", drones=drones, polygons=(PolygonSpec(tuple(bad)),))
    try:
        validate_scenario(sc_bad)
    except ValueError as exc:
        assert "edges 4999 and 5001 cross" in str(exc)
    else:
        raise AssertionError("self-crossing polygon accepted")


def test_polygon_clearance_vectorised_matches_scalar():
    rng = np.random.default_rng(0)
    v = _ngon(300, radius=20.0, wobble=0.1)
    for p in rng.uniform(-30, 30, (50, 2)):
        p = (float(p[0]), float(p[1]))
        d_scalar = min(math.dist(p, q) for q in v)  # vertex distance: an upper bound
        d = polygon_clearance(p, v)
        assert abs(d) <= d_scalar + 1e-9
        assert (d < 0) == point_in_polygon(p, v)


def test_six_thousand_drones_validate_and_overlaps_are_found():
    n = 6000
    side = int(math.ceil(math.sqrt(n)))
    drones = [DroneSpec(k, (3.0 * (k % side), 3.0 * (k // side)),
                        (3.0 * (k % side) + 1.5, 3.0 * (k // side) + 1000.0)) for k in range(n)]
    sc = Scenario(name="grid", drones=tuple(drones), t_max_s=10.0)
    validate_scenario(sc)
    drones[4321] = DroneSpec(4321, (3.0 * (4000 % side) + 0.4, 3.0 * (4000 // side)),
                             (5000.0, 5000.0))
    try:
        validate_scenario(Scenario(name="grid", drones=tuple(drones), t_max_s=10.0))
    except ValueError as exc:
        assert "drones[4321].start_m" in str(exc) and "overlaps drones[4000].start_m" in str(exc)
    else:
        raise AssertionError("overlapping drones accepted")
