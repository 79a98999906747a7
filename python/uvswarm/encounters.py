"""Seeded random encounters for safety campaigns, one generator per family.

``generate(family, index, seed, **params)`` returns a validated
:class:`~uvswarm.scenario.Scenario` that depends only on (family, index, seed, params): the
random stream is ``numpy.random.default_rng([seed, crc32(family), index])``, so encounter 17 of
a family is the same on every machine, worker and run, independent of how many others exist.

Families (parameters and their allowed ranges in :data:`FAMILY_PARAMS`; ranges ``[lo, hi]`` are
drawn uniformly, drone counts of circle swaps log-uniformly so small and large swarms both
appear):

* ``head_on``: two drones on one line flying at each other (lateral offset, a share exactly
  symmetric);
* ``crossing``: two drones whose paths cross at an angle in ``angle_deg`` (seed issue: 30-150°),
  timed to meet near the crossing point (``stagger_m``);
* ``overtaking``: a cooperative drone behind a slower non-cooperative one on the same track
  (``slow_speed_mps``);
* ``circle_swap``: N drones on a circle fly to their antipodes (angle and radius jitter);
* ``four_way``: four columns of ``per_arm`` drones cross a junction from four sides;
* ``dense_random``: N drones with random starts and goals in a square sized by
  ``area_per_drone_m2``;
* ``random_obstacles``: drones cross a field of random circles and star-shaped polygons.

Every encounter: all starts pairwise farther apart than ``min_separation_m`` (which must exceed
the fence's R1, the link-establishment radius), all goals likewise, cooperative initial speeds
in ``speed_mps`` within the kinematic limits, initial headings toward the goal, a random
rotation of the whole scene, and ``t_max_s`` = 3 x straight-line time at v_max + 60 s.
"""

from __future__ import annotations

import math
import zlib
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from .scenario import CircleSpec, DroneSpec, FenceSpec, LimitsSpec, PolygonSpec, Scenario
from .scenario_check import check_scenario

__all__ = ["FAMILIES", "FAMILY_PARAMS", "COMMON_PARAMS", "EncounterError", "Param",
           "generate", "resolve_params"]

Pt = tuple[float, float]
_TRIES = 100


class EncounterError(ValueError):
    """Bad generator parameters, or no valid encounter found (names the family/parameter)."""


@dataclass(frozen=True)
class Param:
    """One generator parameter: a default, the allowed bounds, ``pair`` = a [min, max] range."""

    default: Any
    lo: float
    hi: float
    doc: str
    integer: bool = False
    pair: bool = True


COMMON_PARAMS: dict[str, Param] = {
    "speed_mps": Param((0.0, 10.0), 0.0, 10.0, "initial speed of cooperative drones [m/s]"),
    "min_separation_m": Param(12.0, 0.0, 1000.0, "minimum start-start and goal-goal distance "
                              "[m]; must exceed fence R1", pair=False),
}

FAMILY_PARAMS: dict[str, dict[str, Param]] = {
    "head_on": {
        "distance_m": Param((60.0, 250.0), 20.0, 5000.0, "start-to-start distance [m]"),
        "offset_m": Param((0.0, 3.0), 0.0, 100.0, "lateral offset between the two lines [m]"),
        "p_symmetric": Param(0.25, 0.0, 1.0, "share with offset exactly 0", pair=False),
    },
    "crossing": {
        "angle_deg": Param((30.0, 150.0), 1.0, 179.0, "angle between the two tracks [deg]"),
        "distance_m": Param((40.0, 150.0), 15.0, 5000.0, "start to crossing point [m]"),
        "stagger_m": Param((-10.0, 10.0), -500.0, 500.0, "second drone's extra distance [m]"),
    },
    "overtaking": {
        "slow_speed_mps": Param((1.0, 6.0), 0.1, 10.0, "non-cooperative drone's speed [m/s]"),
        "gap_m": Param((15.0, 40.0), 1.0, 1000.0, "initial along-track gap [m]"),
        "length_m": Param((150.0, 300.0), 50.0, 5000.0, "overtaker's track length [m]"),
        "offset_m": Param((0.0, 2.0), 0.0, 100.0, "lateral offset of the slow drone [m]"),
    },
    "circle_swap": {
        "n_drones": Param((4, 128), 2, 512, "drones on the circle (log-uniform)", integer=True),
        "radius_m": Param((40.0, 80.0), 10.0, 5000.0, "minimum circle radius [m] (grown so "
                          "neighbours keep min_separation_m)"),
    },
    "four_way": {
        "per_arm": Param((1, 4), 1, 64, "drones per arm", integer=True),
        "distance_m": Param((40.0, 100.0), 10.0, 5000.0, "junction to first drone [m]"),
        "spacing_m": Param((13.0, 20.0), 1.0, 1000.0, "spacing within a column [m]"),
        "lane_offset_m": Param((0.0, 4.0), 0.0, 100.0, "lateral lane offset per arm [m]"),
        "angle_jitter_deg": Param((0.0, 10.0), 0.0, 45.0, "arm direction jitter [deg]"),
    },
    "dense_random": {
        "n_drones": Param((2, 32), 2, 512, "drones", integer=True),
        "area_per_drone_m2": Param((600.0, 2500.0), 150.0, 1e7, "square area per drone [m²]"),
        "min_path_m": Param(30.0, 2.0, 5000.0, "minimum start-goal distance [m]", pair=False),
    },
    "random_obstacles": {
        "n_drones": Param((2, 8), 1, 256, "drones", integer=True),
        "n_obstacles": Param((2, 8), 1, 256, "obstacles (circles and polygons)", integer=True),
        "obstacle_radius_m": Param((3.0, 10.0), 0.5, 500.0, "obstacle bounding radius [m]"),
        "length_m": Param((150.0, 250.0), 40.0, 5000.0, "start line to goal line [m]"),
        "width_m": Param((30.0, 80.0), 0.0, 5000.0, "width of the start/goal lines [m]"),
        "p_polygon": Param(0.5, 0.0, 1.0, "share of polygon obstacles", pair=False),
    },
}
FAMILIES: tuple[str, ...] = tuple(FAMILY_PARAMS)


# --------------------------------------------------------------------------------- parameters
def _check_value(key: str, p: Param, v: Any) -> Any:
    def scalar(x: Any, k: str) -> float:
        if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x):
            raise EncounterError(f"{k}: must be a finite number (got {x!r})")
        if p.integer and x != int(x):
            raise EncounterError(f"{k}: must be an integer (got {x!r})")
        if not p.lo <= x <= p.hi:
            raise EncounterError(f"{k}: must be in [{p.lo:g}, {p.hi:g}] (got {x!r})")
        return int(x) if p.integer else float(x)

    if not p.pair:
        return scalar(v, key)
    if not isinstance(v, (list, tuple)) or len(v) != 2:
        raise EncounterError(f"{key}: must be a range [min, max] (got {v!r})")
    a, b = scalar(v[0], f"{key}[0]"), scalar(v[1], f"{key}[1]")
    if a > b:
        raise EncounterError(f"{key}: min {a:g} exceeds max {b:g}")
    return (a, b)


def resolve_params(family: str, params: Mapping[str, Any] | None = None,
                   where: str | None = None) -> dict[str, Any]:
    """Defaults updated by ``params``, validated; errors name ``where.key`` (default family)."""
    if family not in FAMILY_PARAMS:
        raise EncounterError(f"unknown encounter family {family!r}; known: "
                             f"{', '.join(FAMILIES)}")
    where = where or family
    table = {**COMMON_PARAMS, **FAMILY_PARAMS[family]}
    given = dict(params or {})
    unknown = sorted(set(given) - set(table))
    if unknown:
        raise EncounterError(f"{where}.{unknown[0]}: unknown parameter; allowed: "
                             f"{', '.join(table)}")
    out = {k: p.default for k, p in table.items()}
    for k, v in given.items():
        out[k] = _check_value(f"{where}.{k}", table[k], v)
    lim, fence = LimitsSpec(), FenceSpec()
    lo, hi = out["speed_mps"]
    if lo < lim.v_min_mps or hi > lim.v_max_mps:
        raise EncounterError(f"{where}.speed_mps: must lie within the limits "
                             f"[{lim.v_min_mps:g}, {lim.v_max_mps:g}] m/s")
    if out["min_separation_m"] <= fence.R1_m:
        raise EncounterError(f"{where}.min_separation_m: must exceed fence R1 = "
                             f"{fence.R1_m:g} m (got {out['min_separation_m']:g})")
    return out


# ------------------------------------------------------------------------------------ helpers
def _u(rng: np.random.Generator, r: tuple[float, float]) -> float:
    return float(r[0]) if r[0] == r[1] else float(rng.uniform(r[0], r[1]))


def _i(rng: np.random.Generator, r: tuple[int, int], log: bool = False) -> int:
    if not log:
        return int(rng.integers(r[0], r[1] + 1))
    x = math.exp(rng.uniform(math.log(r[0]), math.log(r[1] + 1)))
    return int(min(r[1], max(r[0], math.floor(x))))


def _unit(a: float) -> np.ndarray:
    return np.array([math.cos(a), math.sin(a)])


def _far_enough(pts: list[np.ndarray], p: np.ndarray, d: float) -> bool:
    if not pts:
        return True
    return bool(np.min(np.sum((np.asarray(pts) - p) ** 2, axis=1)) > d * d)


def _min_pairwise(pts: list[Pt]) -> float:
    a = np.asarray(pts, float)
    if len(a) < 2:
        return math.inf
    d = np.linalg.norm(a[:, None] - a[None], axis=-1)
    return float(np.min(d[np.triu_indices(len(a), 1)]))


@dataclass
class _Draft:
    """Starts/goals/speeds before rotation; ``coop[i]`` False = non-cooperative."""

    starts: list[np.ndarray]
    goals: list[np.ndarray]
    speeds: list[float]
    coop: list[bool]
    circles: list[tuple[np.ndarray, float]]
    polygons: list[list[np.ndarray]]
    description: str


def _draft(starts, goals, speeds, desc, coop=None, circles=(), polygons=()) -> _Draft:
    return _Draft([np.asarray(s, float) for s in starts], [np.asarray(g, float) for g in goals],
                  [float(v) for v in speeds], list(coop or [True] * len(starts)),
                  list(circles), [list(p) for p in polygons], desc)


# ---------------------------------------------------------------------------------- families
def _head_on(rng, p) -> _Draft | None:
    d = _u(rng, p["distance_m"])
    off = 0.0 if rng.uniform() < p["p_symmetric"] else _u(rng, p["offset_m"])
    a, b = np.array([-d / 2, -off / 2]), np.array([d / 2, off / 2])
    ext = 10.0
    goals = [np.array([d / 2 + ext, -off / 2]), np.array([-d / 2 - ext, off / 2])]
    v = [_u(rng, p["speed_mps"]) for _ in range(2)]
    return _draft([a, b], goals, v, f"head-on, {d:.0f} m apart, lateral offset {off:.2f} m")


def _crossing(rng, p) -> _Draft | None:
    th = math.radians(_u(rng, p["angle_deg"]))
    u1, u2 = _unit(0.0), _unit(th)
    d1 = _u(rng, p["distance_m"])
    d2 = d1 + _u(rng, p["stagger_m"])
    if d2 < 15.0:
        return None
    g1, g2 = _u(rng, p["distance_m"]), _u(rng, p["distance_m"])
    v = [_u(rng, p["speed_mps"]) for _ in range(2)]
    return _draft([-d1 * u1, -d2 * u2], [g1 * u1, g2 * u2], v,
                  f"crossing at {math.degrees(th):.1f} deg, {d1:.0f} / {d2:.0f} m to the "
                  "crossing point")


def _overtaking(rng, p) -> _Draft | None:
    L, gap = _u(rng, p["length_m"]), _u(rng, p["gap_m"])
    slow, off = _u(rng, p["slow_speed_mps"]), _u(rng, p["offset_m"])
    lo, hi = p["speed_mps"]
    v0 = _u(rng, (max(lo, min(hi, slow)), hi))
    starts = [np.array([0.0, 0.0]), np.array([gap, off])]
    goals = [np.array([L, 0.0]), np.array([L + gap + 50.0, off])]
    return _draft(starts, goals, [v0, slow], f"overtaking a non-cooperative drone at "
                  f"{slow:.1f} m/s, {gap:.0f} m ahead", coop=[True, False])


def _circle_swap(rng, p) -> _Draft | None:
    n = _i(rng, p["n_drones"], log=True)
    sep = p["min_separation_m"]
    r = max(_u(rng, p["radius_m"]), 1.15 * sep / (2.0 * math.sin(math.pi / n)))
    jit_a = 0.15 * (2.0 * math.pi / n)
    starts = []
    for k in range(n):
        a = 2.0 * math.pi * k / n + rng.uniform(-jit_a, jit_a) / 2
        starts.append((r + rng.uniform(-1.0, 1.0)) * _unit(a))
    v = [_u(rng, p["speed_mps"]) for _ in range(n)]
    return _draft(starts, [-s for s in starts], v, f"circle swap of {n} drones, radius "
                  f"{r:.0f} m")


def _four_way(rng, p) -> _Draft | None:
    k, d = _i(rng, p["per_arm"]), _u(rng, p["distance_m"])
    starts, goals = [], []
    for arm in range(4):
        a = arm * math.pi / 2 + math.radians(_u(rng, p["angle_jitter_deg"])) * rng.choice([-1, 1])
        out, side = _unit(a), _unit(a + math.pi / 2)
        lane = _u(rng, p["lane_offset_m"])
        s = _u(rng, p["spacing_m"])
        for j in range(k):
            starts.append((d + j * s) * out + lane * side)
            goals.append(-(d + j * s) * out + lane * side)
    v = [_u(rng, p["speed_mps"]) for _ in starts]
    return _draft(starts, goals, v, f"four-way junction, {k} drone(s) per arm, {d:.0f} m out")


def _poisson(rng, n: int, half: float, sep: float) -> list[np.ndarray] | None:
    """n points uniform in a square, pairwise farther than sep (dart throwing, bounded)."""
    if n * (sep * 0.5) ** 2 * math.pi > 0.9 * (2 * half + sep) ** 2:
        return None  # denser than any packing of disks of diameter sep
    pts: list[np.ndarray] = []
    for _ in range(n * 60):
        q = rng.uniform(-half, half, 2)
        if _far_enough(pts, q, sep):
            pts.append(q)
            if len(pts) == n:
                return pts
    return None


def _dense_random(rng, p) -> _Draft | None:
    n = _i(rng, p["n_drones"])
    side = max(60.0, math.sqrt(n * _u(rng, p["area_per_drone_m2"])))
    starts = _poisson(rng, n, side / 2, p["min_separation_m"])
    if starts is None:
        return None
    goals: list[np.ndarray] = []
    for s in starts:
        for _ in range(200):
            g = rng.uniform(-side / 2, side / 2, 2)
            if np.linalg.norm(g - s) >= p["min_path_m"] and \
                    _far_enough(goals, g, p["min_separation_m"]):
                goals.append(g)
                break
        else:
            return None
    v = [_u(rng, p["speed_mps"]) for _ in range(n)]
    return _draft(starts, goals, v, f"dense random field of {n} drones in a {side:.0f} m "
                  "square")


def _star_polygon(rng, c: np.ndarray, R: float) -> list[np.ndarray]:
    m = int(rng.integers(3, 7))
    ang = np.sort(rng.uniform(0.0, 2.0 * math.pi, m))
    ang = np.linspace(0, 2 * math.pi, m, endpoint=False) if np.min(np.diff(
        np.append(ang, ang[0] + 2 * math.pi))) < 0.3 else ang
    return [c + R * rng.uniform(0.6, 1.0) * _unit(a) for a in ang]


def _random_obstacles(rng, p) -> _Draft | None:
    n, L, W = _i(rng, p["n_drones"]), _u(rng, p["length_m"]), _u(rng, p["width_m"])
    sep = p["min_separation_m"]
    W = max(W, (n - 1) * sep * 1.05)
    ys = np.linspace(-W / 2, W / 2, n) if n > 1 else np.zeros(1)
    starts = [np.array([0.0, y]) for y in rng.permutation(ys)]
    goals = [np.array([L, y]) for y in rng.permutation(ys)]
    obs: list[tuple[np.ndarray, float]] = []
    clear = 6.0  # obstacle-obstacle gap and clearance of starts/goals [m]
    want = _i(rng, p["n_obstacles"])
    for _ in range(want * 80):
        R = _u(rng, p["obstacle_radius_m"])
        c = np.array([rng.uniform(0.2 * L, 0.8 * L), rng.uniform(-W / 2 - 15, W / 2 + 15)])
        if all(np.linalg.norm(c - q) > R + clear for q in starts + goals) and \
                all(np.linalg.norm(c - oc) > R + orr + clear for oc, orr in obs):
            obs.append((c, R))
            if len(obs) == want:
                break
    if len(obs) < want:
        return None
    circles, polys = [], []
    for c, R in obs:
        if rng.uniform() < p["p_polygon"]:
            polys.append(_star_polygon(rng, c, R))
        else:
            circles.append((c, R))
    v = [_u(rng, p["speed_mps"]) for _ in range(n)]
    return _draft(starts, goals, v, f"{n} drone(s) crossing {len(obs)} random obstacles over "
                  f"{L:.0f} m", circles=circles, polygons=polys)


_GENERATORS: dict[str, Callable[[np.random.Generator, dict[str, Any]], _Draft | None]] = {
    "head_on": _head_on, "crossing": _crossing, "overtaking": _overtaking,
    "circle_swap": _circle_swap, "four_way": _four_way, "dense_random": _dense_random,
    "random_obstacles": _random_obstacles,
}
assert tuple(_GENERATORS) == FAMILIES


def _rot(R: np.ndarray, p: np.ndarray) -> Pt:
    q = R @ p
    return (float(q[0]), float(q[1]))


def _build(family: str, index: int, seed: int, d: _Draft, rng) -> Scenario:
    th = float(rng.uniform(0.0, 2.0 * math.pi))
    R = np.array([[math.cos(th), -math.sin(th)], [math.sin(th), math.cos(th)]])
    drones = []
    for k, (s, g, v, c) in enumerate(zip(d.starts, d.goals, d.speeds, d.coop)):
        s2, g2 = _rot(R, s), _rot(R, g)
        drones.append(DroneSpec(id=k, start_m=s2, goal_m=g2, speed_mps=v, cooperative=c,
                                heading_rad=math.atan2(g2[1] - s2[1], g2[0] - s2[0])))
    lim = LimitsSpec()
    goal_r = 1.0
    t_line = max(max(0.0, math.dist(x.start_m, x.goal_m) - goal_r) / lim.v_max_mps
                 for x in drones if x.cooperative)
    return Scenario(
        name=f"{family}_{index:05d}_s{seed}", description=d.description, drones=tuple(drones),
        circles=tuple(CircleSpec(_rot(R, c), float(r)) for c, r in d.circles),
        polygons=tuple(PolygonSpec(tuple(_rot(R, v) for v in poly)) for poly in d.polygons),
        goal_radius_m=goal_r, t_max_s=round(3.0 * t_line + 60.0, 1))


def generate(family: str, index: int, seed: int = 0, **params: Any) -> Scenario:
    """Encounter ``index`` of ``family`` for campaign seed ``seed`` (see module docstring).

    Raises:
        EncounterError: unknown family or parameter, a value out of range, or no valid
            encounter within the draw budget for these parameters.
    """
    for name, v in (("index", index), ("seed", seed)):
        if isinstance(v, bool) or not isinstance(v, int) or not 0 <= v < 2**63:
            raise EncounterError(f"{name} must be an integer in [0, 2**63) (got {v!r})")
    p = resolve_params(family, params)
    rng = np.random.default_rng([seed, zlib.crc32(family.encode()), index])
    sep = p["min_separation_m"]
    for _ in range(_TRIES):
        d = _GENERATORS[family](rng, p)
        if d is None:
            continue
        if _min_pairwise([tuple(s) for s in d.starts]) <= sep or \
                _min_pairwise([tuple(g) for g in d.goals]) <= sep:
            continue
        sc = _build(family, index, seed, d, rng)
        check_scenario(sc, source=f"<encounter {sc.name}>")
        return sc
    raise EncounterError(f"{family}: no encounter with all starts and goals farther than "
                         f"min_separation_m = {sep:g} m in {_TRIES} draws; widen the ranges")
