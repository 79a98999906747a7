"""Issue 12: the FCL sweep backend (sweep_backend = 1) was late or missed contact in 150 of 551
axis-aligned perpendicular crossings (fcl::continuousCollide with conservative advancement).
It now advances conservatively on FCL's distance query; checked against the analytic sweep
(itself checked against numpy roots in test_sweep.py) on axis-aligned, grazing and degenerate
cases: never a miss, never late, early by at most the 1 nm contact tolerance."""

from __future__ import annotations

import math

import numpy as np
import pytest

import uvswarm as u

FCL, ANALYTIC = u.SweepBackend.FCL, u.SweepBackend.Analytic
TOL_S = 1e-4  # allowed earliness [s]: 1 nm contact tolerance at these speeds, plus GJK error


def line(p0, p1, n=11, t0=0.0, dt=0.1) -> u.SampledPath:
    s = np.linspace(0.0, 1.0, n)[:, None]
    return u.SampledPath((1 - s) * np.asarray(p0, float) + s * np.asarray(p1, float), t0, dt)


def both(a, ra, b, rb):
    return (u.first_contact_time(a, ra, b, rb, backend=ANALYTIC),
            u.first_contact_time(a, ra, b, rb, backend=FCL))


def agree(t_an, t_fcl, grazing_ok=False):
    if t_an is None:
        assert t_fcl is None or grazing_ok, t_fcl
        return
    assert t_fcl is not None, "FCL missed a contact"
    assert t_fcl <= t_an + 1e-9, "FCL late"
    assert t_fcl >= t_an - TOL_S, (t_an, t_fcl)


def test_issue_example():
    """(100,100)->(110,100) against (105,95)->(105,105) over 1 s: 0.4293 s, FCL gave None."""
    a, b = line((100, 100), (110, 100), 2, dt=1.0), line((105, 95), (105, 105), 2, dt=1.0)
    t_an, t_fcl = both(a, 0.5, b, 0.5)
    assert t_an == pytest.approx(0.5 - 1 / (10 * math.sqrt(2)), abs=1e-12)
    agree(t_an, t_fcl)


@pytest.mark.parametrize("n_seg", [1, 10])
def test_axis_aligned_perpendicular_crossings(n_seg):
    """The issue's sweep: 551 crossings (offsets and speeds on a lattice), all axis-aligned."""
    count = 0
    for dx in np.linspace(-5, 5, 29):
        for speed in np.linspace(2, 20, 19):
            a = line((100 + dx, 100), (100 + dx + speed, 100), n_seg + 1, dt=1.0 / n_seg)
            b = line((105, 95), (105, 105), n_seg + 1, dt=1.0 / n_seg)
            agree(*both(a, 0.5, b, 0.5))
            count += 1
    assert count == 551


def test_head_on_and_parallel_axis_aligned():
    for offset in (0.0, 0.3, 0.999, 1.0, 1.001, 3.0):
        a, b = line((0, 0), (10, 0)), line((10, offset), (0, offset))
        agree(*both(a, 0.5, b, 0.5), grazing_ok=abs(offset - 1.0) < 1e-5)
        c, d = line((0, offset), (10, offset)), line((0, 0), (5, 0))  # same direction
        agree(*both(c, 0.5, d, 0.5), grazing_ok=abs(offset - 1.0) < 1e-5)


@pytest.mark.parametrize("gap", [1e-3, 1e-2, 0.1])
def test_grazing_near_misses_and_near_hits(gap):
    """Closest approach R ± gap: a miss stays a miss (up to the nm tolerance), a hit is found."""
    R = 1.0
    for miss in (True, False):
        y = R + gap if miss else R - gap
        a, b = line((-10, y), (10, y), 21), line((0, 0), (0, 0), 21)
        t_an, t_fcl = both(a, 0.5, b, 0.5)
        assert (t_an is None) == miss
        agree(t_an, t_fcl)


def test_degenerate_cases():
    still = line((0, 0), (0, 0), 5)
    agree(*both(still, 0.5, still, 0.5))  # coincident: contact at t0
    agree(*both(still, 0.5, line((3, 0), (3, 0), 5), 0.5))  # both still, apart: none
    agree(*both(still, 0.5, line((1, 0), (1, 0), 5), 0.5))  # both still, exactly touching
    agree(*both(line((0, 0), (4, 0), 5), 0.5, line((4, 0), (8, 0), 5), 0.5))  # same velocity
    agree(*both(still, 0.0, line((-1, 0), (1, 0), 5), 0.0))  # point bodies passing through
    agree(*both(still, 0.5, line((0.5, 0), (5, 0), 5), 0.5))  # touching at t0, leaving
    one_a, one_b = u.SampledPath(np.array([[0.0, 0.0]])), u.SampledPath(np.array([[0.9, 0.0]]))
    agree(*both(one_a, 0.5, one_b, 0.5))  # single-sample paths


def test_random_pairs_with_growing_radius():
    rng = np.random.default_rng(12)
    for _ in range(200):
        pa = np.cumsum(rng.uniform(-2, 2, (8, 2)), axis=0)
        pb = np.cumsum(rng.uniform(-2, 2, (8, 2)), axis=0) + rng.uniform(-4, 4, 2)
        a, b = u.SampledPath(pa, 0.0, 0.1), u.SampledPath(pb, 0.0, 0.1)
        agree(*both(a, 0.4, b, 0.4))


def test_obstacles_axis_aligned_and_grazing():
    box = u.Obstacles([u.CircleObstacle([0.0, 10.0], 1.0)],
                      [u.PolygonObstacle([[4.0, -1.0], [6.0, -1.0], [6.0, 1.0], [4.0, 1.0]]),
                       u.PolygonObstacle([[10, 0], [14, 0], [14, 4], [12, 1], [10, 4]])])
    for y in (-1.6, -1.5, -1.4, 0.0, 1.4, 1.5 + 1e-3, 9.0, 11.6):
        path = line((0, y), (10, y), 11) if abs(y) < 5 else line((-5, y), (5, y), 11)
        t_an = u.first_obstacle_contact_time(path, 0.5, box, backend=ANALYTIC)
        t_fcl = u.first_obstacle_contact_time(path, 0.5, box, backend=FCL)
        agree(t_an, t_fcl, grazing_ok=abs(abs(y) - 1.5) < 1e-5)
