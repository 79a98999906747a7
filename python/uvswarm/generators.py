"""Seeded scenario generators for dense swarms (issue 9): circle swaps up to 128 drones, random
dense fields with optional obstacles, four-way and multi-lane crossings, pairwise crossings at
any angle, and a circle swap crossed by a non-cooperative intruder.

Every generator returns a validated-by-construction :class:`~uvswarm.scenario.Scenario` whose
``t_max_s`` comes from the geometry: ``3 × straight_line_time_s + 60 s``
(:func:`t_max_for`), so every planner has time to finish and a timeout means a real failure.
Random generators take an integer ``seed`` (numpy ``default_rng([seed, tag])``): the same
arguments give the same scenario. Names (``builtins.get``) are listed in docs/algorithm.md §7.
"""

from __future__ import annotations

import math
from typing import Sequence

import numpy as np

from .scenario import CircleSpec, DroneSpec, LimitsSpec, Scenario
from .scenario_check import ScenarioError

__all__ = [
    "CIRCLE_SWAP_N_MAX", "circle_swap", "circle_swap_intruder", "crossing_pair",
    "four_way_crossing", "multi_lane_crossing", "random_field", "straight_line_time_s",
    "t_max_for",
]

#: Largest N of a generated circle swap.
CIRCLE_SWAP_N_MAX = 128


def _err(msg: str, key: str) -> ScenarioError:
    return ScenarioError(msg, source="<builtin>", key=key)


def _check_int(name: str, v, lo: int, hi: int) -> int:
    if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or not lo <= v <= hi:
        what = "N" if name.endswith("_N") else name
        raise _err(f"{what} must be an integer in [{lo}, {hi}] (got {v!r})", name)
    return int(v)


def _check_float(name: str, v, lo: float, hi: float) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float, np.floating, np.integer)) \
            or not math.isfinite(float(v)) or not lo <= float(v) <= hi:
        raise _err(f"{name} must be a number in [{lo:g}, {hi:g}] (got {v!r})", name)
    return float(v)


def _drone(i: int, start, goal, **kw) -> DroneSpec:
    s = (float(start[0]), float(start[1]))
    g = (float(goal[0]), float(goal[1]))
    kw.setdefault("heading_rad", math.atan2(g[1] - s[1], g[0] - s[0]))
    return DroneSpec(id=i, start_m=s, goal_m=g, **kw)


def _straight_time(dist_m: float, v0: float, v_ref: float, a_max: float) -> float:
    """Minimum time over dist from speed v0: accelerate at a_max to v_ref, then cruise."""
    if dist_m <= 0.0:
        return 0.0
    v0 = min(v0, v_ref)
    d_acc = (v_ref * v_ref - v0 * v0) / (2.0 * a_max)
    if d_acc >= dist_m:
        return (math.sqrt(v0 * v0 + 2.0 * a_max * dist_m) - v0) / a_max
    return (v_ref - v0) / a_max + (dist_m - d_acc) / v_ref


def straight_line_time_s(sc: Scenario, v_ref_mps: float | None = None) -> float:
    """Longest straight-line time of the cooperative drones: each flies its straight line,
    from its initial speed, accelerating at a_max up to ``v_ref_mps`` (default v_max), until
    it is within ``goal_radius_m`` of the goal (the simulator's arrival rule). The denominator
    of the makespan ratio reported by bench/bench_dense.py."""
    lim = sc.limits
    v_ref = lim.v_max_mps if v_ref_mps is None else float(v_ref_mps)
    if not (math.isfinite(v_ref) and v_ref > 0.0):
        raise ValueError(f"v_ref_mps must be a finite number > 0 (got {v_ref_mps!r})")
    times = [_straight_time(math.dist(d.start_m, d.goal_m) - sc.goal_radius_m, d.speed_mps,
                            v_ref, lim.a_max_mps2) for d in sc.drones if d.cooperative]
    return max(times) if times else 0.0


def t_max_for(drones: Sequence[DroneSpec], limits: LimitsSpec | None = None,
              goal_radius_m: float = 1.0) -> float:
    """t_max of a generated scenario: 3 × straight-line time (at v_max) + 60 s, rounded up
    to 0.1 s."""
    sc = Scenario(name="tmp", drones=tuple(drones), limits=limits or LimitsSpec(),
                  goal_radius_m=goal_radius_m)
    return math.ceil(10.0 * (3.0 * straight_line_time_s(sc) + 60.0)) / 10.0


def _bounds(points: np.ndarray, pad: float = 40.0) -> tuple[float, float, float, float]:
    lo, hi = points.min(axis=0) - pad, points.max(axis=0) + pad
    return (float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1]))


def _make(name: str, description: str, drones: list[DroneSpec], **kw) -> Scenario:
    pts = np.array([d.start_m for d in drones] + [d.goal_m for d in drones])
    kw.setdefault("bounds_m", _bounds(pts))
    return Scenario(name=name, description=description, drones=tuple(drones),
                    t_max_s=t_max_for(drones), **kw)


def circle_swap(n: int, radius_m: float | None = None, name: str | None = None) -> Scenario:
    """N drones (4..128) evenly on a circle, each flying to its antipode; radius
    max(40, 1.25·N) m keeps neighbours about 7.9 m apart for N >= 32."""
    n = _check_int("circle_swap_N", n, 4, CIRCLE_SWAP_N_MAX)
    r = max(40.0, 1.25 * n) if radius_m is None else _check_float("radius_m", radius_m, 2.0, 1e5)
    drones = []
    for i in range(n):
        a = 2.0 * math.pi * i / n
        s = (r * math.cos(a), r * math.sin(a))
        drones.append(_drone(i, s, (-s[0], -s[1])))
    m = r + 40.0
    return _make(name or f"circle_swap_{n}", f"{n} drones on a {r:g} m circle swap to antipodes",
                 drones, bounds_m=(-m, -m, m, m))


def circle_swap_intruder(n: int = 8, v_intruder_mps: float = 10.0, offset_m: float = 0.0,
                         name: str | None = None) -> Scenario:
    """circle_swap_<n> crossed through its centre (lateral offset ``offset_m``) by a
    non-cooperative drone flying straight along +x at ``v_intruder_mps`` (UV-ranged, never
    broadcasts, never avoids), timed to reach the centre with the swarm."""
    base = circle_swap(n)
    v = _check_float("v_intruder_mps", v_intruder_mps, 0.5, 10.0)
    off = _check_float("offset_m", offset_m, -50.0, 50.0)
    r = math.hypot(*base.drones[0].start_m)
    t_centre = r / 8.0                      # the swarm reaches the centre around r / v_cruise
    x0 = -max(r + 30.0, v * t_centre)
    intruder = _drone(n, (x0, off), (-x0 + 60.0, off), speed_mps=v, cooperative=False)
    drones = [*base.drones, intruder]
    lo = min(x0, -r) - 40.0
    hi = -x0 + 100.0
    return Scenario(name=name or f"circle_swap_{n}_intruder_v{v:g}",
                    description=f"circle_swap_{n} crossed by a non-cooperative drone at {v:g} m/s",
                    drones=tuple(drones), t_max_s=base.t_max_s,
                    bounds_m=(lo, -r - 40.0, hi, r + 40.0))


def crossing_pair(angle_deg: float = 90.0, dist_m: float = 100.0,
                  name: str | None = None) -> Scenario:
    """Two drones whose straight lines cross at their midpoints at ``angle_deg`` (0 < angle
    <= 180; 180 = head-on), arriving at the crossing together."""
    ang = math.radians(_check_float("angle_deg", angle_deg, 1.0, 180.0))
    d = _check_float("dist_m", dist_m, 10.0, 1e4) / 2.0
    a = _drone(0, (-d, 0.0), (d, 0.0))
    u = (math.cos(math.pi - ang), math.sin(math.pi - ang))
    b = _drone(1, (d * u[0], d * u[1]), (-d * u[0], -d * u[1]))
    return _make(name or f"crossing_{angle_deg:g}", f"two drones crossing at {angle_deg:g} deg",
                 [a, b])


def four_way_crossing(n_per_arm: int = 4, spacing_m: float = 10.0, reach_m: float = 80.0,
                      name: str | None = None) -> Scenario:
    """Four single-file streams (from W, E, S, N) of ``n_per_arm`` drones ``spacing_m`` apart,
    each crossing the origin to the opposite side (all heads ``reach_m`` from the centre)."""
    n = _check_int("n_per_arm", n_per_arm, 1, 32)
    sp = _check_float("spacing_m", spacing_m, 2.0, 100.0)
    reach = _check_float("reach_m", reach_m, 10.0, 1e4)
    drones = []
    for arm, ang in enumerate((0.0, math.pi, 0.5 * math.pi, 1.5 * math.pi)):
        u = np.array([math.cos(ang), math.sin(ang)])  # the arm's travel direction
        for k in range(n):
            s = -(reach + k * sp) * u
            g = (reach + (n - 1 - k) * sp) * u
            drones.append(_drone(len(drones), s, g))
    return _make(name or f"four_way_{n}", f"four streams of {n} drones crossing at the origin",
                 drones)


def multi_lane_crossing(n_lanes: int = 3, n_per_lane: int = 3, angle_deg: float = 90.0,
                        lane_gap_m: float = 8.0, spacing_m: float = 10.0, reach_m: float = 80.0,
                        name: str | None = None) -> Scenario:
    """Two groups of ``n_lanes`` parallel lanes (``lane_gap_m`` apart, ``n_per_lane`` drones
    per lane ``spacing_m`` apart) crossing at ``angle_deg`` over the origin."""
    nl = _check_int("n_lanes", n_lanes, 1, 16)
    npl = _check_int("n_per_lane", n_per_lane, 1, 16)
    ang = math.radians(_check_float("angle_deg", angle_deg, 10.0, 170.0))
    gap = _check_float("lane_gap_m", lane_gap_m, 2.0, 100.0)
    sp = _check_float("spacing_m", spacing_m, 2.0, 100.0)
    reach = _check_float("reach_m", reach_m, 10.0, 1e4)
    drones = []
    for heading in (0.0, ang):
        u = np.array([math.cos(heading), math.sin(heading)])
        nrm = np.array([-u[1], u[0]])
        for lane in range(nl):
            off = (lane - 0.5 * (nl - 1)) * gap * nrm
            for k in range(npl):
                s = off - (reach + k * sp) * u
                g = off + (reach + (npl - 1 - k) * sp) * u
                drones.append(_drone(len(drones), s, g))
    return _make(name or f"multi_lane_{nl}x{npl}",
                 f"two groups of {nl} lanes x {npl} drones crossing at {angle_deg:g} deg", drones)


def _draw_points(rng: np.random.Generator, n: int, side: float, min_sep: float,
                 avoid: list[tuple[np.ndarray, float]], what: str) -> np.ndarray:
    pts: list[np.ndarray] = []
    for _ in range(200 * n + 1000):
        if len(pts) == n:
            break
        p = rng.uniform(-side / 2, side / 2, size=2)
        if any(np.linalg.norm(p - q) < min_sep for q in pts):
            continue
        if any(np.linalg.norm(p - c) < r for c, r in avoid):
            continue
        pts.append(p)
    if len(pts) < n:
        raise _err(f"could not place {n} {what} {min_sep:g} m apart in a {side:g} m square "
                   "(lower the density or min_sep_m)", "random_field")
    return np.array(pts)


def random_field(n: int, seed: int = 0, area_per_drone_m2: float = 400.0,
                 min_sep_m: float = 4.0, n_circles: int = 0, name: str | None = None) -> Scenario:
    """N drones (2..256) with random starts and goals in a square of area N·area_per_drone_m2,
    starts and goals pairwise >= min_sep_m apart, each goal at least half the side from its
    start (headings at the goal); optional random circular obstacles (radius 2–6 m) kept
    clear of every start and goal by 3 m. Seeded: same arguments, same scenario."""
    n = _check_int("n", n, 2, 256)
    seed = _check_int("seed", seed, 0, 2**63 - 1)
    apd = _check_float("area_per_drone_m2", area_per_drone_m2, 50.0, 1e6)
    sep = _check_float("min_sep_m", min_sep_m, 1.5, 100.0)
    nc = _check_int("n_circles", n_circles, 0, 64)
    side = math.sqrt(n * apd)
    rng = np.random.default_rng([seed, 0xF1E1D])
    starts = _draw_points(rng, n, side, sep, [], "starts")
    goals = np.empty_like(starts)
    placed: list[np.ndarray] = []
    for i in range(n):
        for _ in range(5000):
            g = rng.uniform(-side / 2, side / 2, size=2)
            if np.linalg.norm(g - starts[i]) >= side / 2 and \
                    all(np.linalg.norm(g - q) >= sep for q in placed):
                break
        else:
            raise _err(f"could not place goal {i} (lower the density)", "random_field")
        goals[i] = g
        placed.append(g)
    circles = []
    keep = [(p, 0.0) for p in np.vstack([starts, goals])]
    for _ in range(nc):
        for _ in range(1000):
            c = rng.uniform(-side / 2, side / 2, size=2)
            r = float(rng.uniform(2.0, 6.0))
            if all(np.linalg.norm(c - p) >= r + 3.0 for p, _ in keep) and \
                    all(np.linalg.norm(c - np.array(o.center_m)) >= r + o.radius_m + 4.0
                        for o in circles):
                circles.append(CircleSpec((float(c[0]), float(c[1])), r))
                break
    drones = [_drone(i, starts[i], goals[i]) for i in range(n)]
    return _make(name or f"random_field_{n}_s{seed}",
                 f"{n} drones, random starts and goals, {apd:g} m^2 per drone, seed {seed}"
                 + (f", {len(circles)} circles" if circles else ""), drones,
                 circles=tuple(circles))
