"""Semantic validation of a :class:`~uvswarm.scenario.Scenario` (ranges and cross-field rules).

Used by the TOML loader (with line numbers) and by the built-in scenarios (without). Every rule
raises :class:`ScenarioError` naming the key path and the allowed range; nothing is clamped.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Sequence
from typing import Callable, Optional

from .geometry_check import first_disc_overlap, first_edge_crossing
from .scenario import ADVERSARIES, BLIND_POLICIES, TRANSCEIVER_FAULTS, PolygonSpec, Scenario

Locate = Optional[Callable[[str], Optional[int]]]

#: Physical bounds, mirrored from the C++ core (kinematics.hpp, fence.cpp, sim_config.cpp) so a
#: scenario file is rejected with its key path and line before reaching it.
MAX_COORD_M = 1e7  # |x|, |y| of any point (10,000 km; at 1e15 m covariances break down)
MAX_SPEED_MPS = 1000.0
MAX_ACCEL_MPS2 = 1000.0
MAX_TURN_RATE_RADPS = 100.0
ZONE_RANGE_M = (0.01, 1e4)  # R1, R2, R3 (a fence zone inside the body .. beyond any UV link)
MAX_DRONE_ID = 2**31 - 1  # drone ids are C++ ints
MAX_STEPS = 1e6  # t_max_s / dt_s
MAX_DRONE_STEPS = 2e7  # t_max_s / dt_s × drones (≈ 60 bytes of recorded result each)

#: Planner names used when the C++ core cannot be asked (``_core.planner_names``).
FALLBACK_PLANNERS: tuple[str, ...] = ("uavf", "vfh_plus", "vfh_star", "orca")


class ScenarioError(ValueError):
    """Invalid scenario. ``str()`` reads ``file:line: key: message`` (parts when known)."""

    def __init__(self, message: str, *, source: str | None = None, key: str | None = None,
                 line: int | None = None) -> None:
        self.message = message
        self.source = source
        self.key = key
        self.line = line
        where = source or "<scenario>"
        if line is not None:
            where += f":{line}"
        text = f"{where}: {key}: {message}" if key else f"{where}: {message}"
        super().__init__(text)


class ScenarioWarning(UserWarning):
    """A valid but suspicious scenario value (e.g. an angle that looks like degrees)."""


class _Checker:
    def __init__(self, source: str, locate: Locate) -> None:
        self.source = source
        self.locate = locate

    def fail(self, key: str, message: str) -> ScenarioError:
        line = self.locate(key) if self.locate else None
        return ScenarioError(message, source=self.source, key=key, line=line)

    def warn(self, key: str, message: str) -> None:
        """A suspicious but valid value: a :class:`ScenarioWarning` reading like an error."""
        line = self.locate(key) if self.locate else None
        warnings.warn(ScenarioWarning(str(ScenarioError(message, source=self.source, key=key,
                                                        line=line))), stacklevel=4)

    def finite(self, value: float, key: str) -> float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise self.fail(key, f"must be a number (got {value!r})")
        if not math.isfinite(value):
            raise self.fail(key, f"must be a finite number (got {value!r})")
        return float(value)

    def range(self, value: float, key: str, lo: float, hi: float = math.inf, *,
              lo_open: bool = False, hi_open: bool = False, unit: str = "") -> None:
        v = self.finite(value, key)
        bad = (v <= lo if lo_open else v < lo) or (v >= hi if hi_open else v > hi)
        if bad:
            left = "(" if lo_open else "["
            right = ")" if hi_open or math.isinf(hi) else "]"
            hi_s = "inf" if math.isinf(hi) else f"{hi:g}"
            raise self.fail(key, f"must be in {left}{lo:g}, {hi_s}{right}{unit} (got {v:g})")

    def point(self, p: Sequence[float], key: str) -> tuple[float, float]:
        if len(p) != 2:
            raise self.fail(key, f"must be a point [x, y] (got {len(p)} values)")
        for i in (0, 1):
            self.range(p[i], f"{key}[{i}]", -MAX_COORD_M, MAX_COORD_M, unit=" m")
        return (float(p[0]), float(p[1]))


def _check_settings(c: _Checker, sc: Scenario) -> None:
    if not isinstance(sc.name, str) or not sc.name.strip():
        raise c.fail("name", "must be a non-empty string")
    c.range(sc.dt_s, "dt_s", 0.0, 1.0, lo_open=True, unit=" s")
    c.range(sc.t_max_s, "t_max_s", sc.dt_s, 1e6, lo_open=True, unit=" s (above dt_s)")
    c.range(sc.goal_radius_m, "goal_radius_m", 0.0, lo_open=True, unit=" m")
    c.range(sc.safety_margin_m, "safety_margin_m", 0.0, unit=" m")
    c.range(sc.horizon_s, "horizon_s", sc.dt_s, 60.0, unit=" s (at least dt_s)")
    _check_step_budget(c, sc)
    f = sc.fence
    z_lo, z_hi = ZONE_RANGE_M
    c.range(f.R1_m, "fence.R1_m", z_lo, z_hi, unit=" m")
    c.range(f.R2_m, "fence.R2_m", z_lo, z_hi, unit=" m")
    c.range(f.R3_m, "fence.R3_m", z_lo, z_hi, unit=" m")
    # An order violation is reported on the smaller radius' line (the key that broke it
    # first in reading order), naming the other one.
    if f.R1_m >= f.R2_m:
        raise c.fail("fence.R1_m", f"must be below fence.R2_m = {f.R2_m:g} m "
                     f"(R1 < R2 < R3; got R1 = {f.R1_m:g} m)")
    if f.R2_m >= f.R3_m:
        raise c.fail("fence.R2_m", f"must be below fence.R3_m = {f.R3_m:g} m "
                     f"(R1 < R2 < R3; got R2 = {f.R2_m:g} m)")
    lim = sc.limits
    c.range(lim.v_min_mps, "limits.v_min_mps", 0.0, MAX_SPEED_MPS, unit=" m/s")
    c.range(lim.v_max_mps, "limits.v_max_mps", lim.v_min_mps, MAX_SPEED_MPS, lo_open=True,
            unit=" m/s (above v_min_mps)")
    c.range(lim.a_min_mps2, "limits.a_min_mps2", -MAX_ACCEL_MPS2, 0.0, hi_open=True,
            unit=" m/s²")
    c.range(lim.a_max_mps2, "limits.a_max_mps2", 0.0, MAX_ACCEL_MPS2, lo_open=True, unit=" m/s²")
    c.range(lim.omega_max_radps, "limits.omega_max_radps", 0.0, MAX_TURN_RATE_RADPS,
            lo_open=True, unit=" rad/s")
    c.range(sc.comms.latency_s, "comms.latency_s", 0.0, 10.0, unit=" s")
    _check_faults(c, sc)
    c.range(sc.comms.loss_prob, "comms.loss_prob", 0.0, 1.0, hi_open=True)
    if sc.bounds_m is not None:
        if len(sc.bounds_m) != 4:
            raise c.fail("bounds_m", "must be [xmin, ymin, xmax, ymax]")
        for i, b in enumerate(sc.bounds_m):
            c.range(b, f"bounds_m[{i}]", -MAX_COORD_M, MAX_COORD_M, unit=" m")
        x0, y0, x1, y1 = (float(b) for b in sc.bounds_m)
        if not (x0 < x1 and y0 < y1):
            raise c.fail("bounds_m", f"needs xmin < xmax and ymin < ymax (got {sc.bounds_m})")


def _check_step_budget(c: _Checker, sc: Scenario) -> None:
    """dt_s = 1e-6 used to be accepted and the run never ended: bound steps and drone-steps."""
    if not (isinstance(sc.dt_s, (int, float)) and isinstance(sc.t_max_s, (int, float))
            and sc.dt_s > 0):
        return  # the range checks report these
    steps = sc.t_max_s / sc.dt_s
    if steps > MAX_STEPS:
        raise c.fail("dt_s", f"t_max_s / dt_s = {sc.t_max_s:g} / {sc.dt_s:g} = {steps:.3g} steps "
                     f"(allowed: at most {MAX_STEPS:g}; raise dt_s or lower t_max_s)")
    work = steps * len(sc.drones)
    if work > MAX_DRONE_STEPS:
        raise c.fail("dt_s", f"t_max_s / dt_s x drones = {steps:.3g} x {len(sc.drones)} = "
                     f"{work:.3g} drone-steps (allowed: at most {MAX_DRONE_STEPS:g}; raise dt_s, "
                     "lower t_max_s or split the swarm)")


def _check_faults(c: _Checker, sc: Scenario) -> None:
    f = sc.faults
    if not isinstance(f.authenticate, bool):
        raise c.fail("faults.authenticate", f"must be true or false (got {f.authenticate!r})")
    c.range(f.dropout_prob, "faults.dropout_prob", 0.0, 1.0)
    c.range(f.dropout_duration_s, "faults.dropout_duration_s", 0.0, 60.0, lo_open=True, unit=" s")
    c.range(f.range_bias_m, "faults.range_bias_m", -100.0, 100.0, unit=" m")
    c.range(f.range_bias_sigma_m, "faults.range_bias_sigma_m", 0.0, 100.0, unit=" m")
    c.range(f.uv_only_margin_m, "faults.uv_only_margin_m", 0.0, 10.0, unit=" m")
    c.range(f.degraded_speed_factor, "faults.degraded_speed_factor", 0.0, 1.0, lo_open=True)
    if f.blind_policy not in BLIND_POLICIES:
        raise c.fail("faults.blind_policy",
                     f"must be one of {', '.join(BLIND_POLICIES)} (got {f.blind_policy!r})")
    c.range(f.forge_offset_m, "faults.forge_offset_m", 0.0, 1e4, unit=" m")
    c.range(f.replay_lag_s, "faults.replay_lag_s", 0.0, 60.0, lo_open=True, unit=" s")
    c.range(f.future_offset_s, "faults.future_offset_s", 0.0, 1e9, lo_open=True, unit=" s")


def _inside_bounds(sc: Scenario, p: tuple[float, float]) -> bool:
    if sc.bounds_m is None:
        return True
    x0, y0, x1, y1 = sc.bounds_m
    return x0 <= p[0] <= x1 and y0 <= p[1] <= y1


def _check_drones(c: _Checker, sc: Scenario) -> None:
    if len(sc.drones) == 0:
        raise c.fail("drones", "needs at least one drone ([[drones]] table)")
    seen: dict = {}
    lim = sc.limits
    for i, d in enumerate(sc.drones):
        key = f"drones[{i}]"
        if isinstance(d.id, bool) or not isinstance(d.id, int) or not 0 <= d.id <= MAX_DRONE_ID:
            raise c.fail(f"{key}.id", f"must be an integer in [0, {MAX_DRONE_ID}] (got {d.id!r})")
        if d.id in seen:
            raise c.fail(f"{key}.id", f"duplicate id {d.id} (also drones[{seen[d.id]}].id)")
        seen[d.id] = i
        s = c.point(d.start_m, f"{key}.start_m")
        g = c.point(d.goal_m, f"{key}.goal_m")
        heading = c.finite(d.heading_rad, f"{key}.heading_rad")
        if abs(heading) > 2.0 * math.pi:
            c.warn(f"{key}.heading_rad", f"{heading:g} lies outside [-2π, 2π]: angles are in "
                   f"radians (degrees by mistake? {heading:g}° = {math.radians(heading):.4g} rad)")
        c.range(d.speed_mps, f"{key}.speed_mps", lim.v_min_mps, lim.v_max_mps,
                unit=" m/s (limits.v_min_mps..v_max_mps)")
        c.range(d.radius_m, f"{key}.radius_m", 0.0, lo_open=True, unit=" m")
        if not isinstance(d.cooperative, bool):
            raise c.fail(f"{key}.cooperative", f"must be true or false (got {d.cooperative!r})")
        for name, allowed in (("transceiver_fault", TRANSCEIVER_FAULTS),
                              ("adversary", ADVERSARIES)):
            if getattr(d, name) not in allowed:
                raise c.fail(f"{key}.{name}", f"must be one of {', '.join(allowed)} "
                             f"(got {getattr(d, name)!r})")
        if d.adversary != "none" and not d.cooperative:
            raise c.fail(f"{key}.adversary", "a non-cooperative drone never broadcasts: "
                         "adversary must be 'none'")
        dist = math.dist(s, g)
        if dist <= sc.goal_radius_m:
            raise c.fail(f"{key}.goal_m", f"must be farther than goal_radius_m = "
                         f"{sc.goal_radius_m:g} m from start_m (distance {dist:g} m)")
        for name, p in (("start_m", s), ("goal_m", g)):
            if not _inside_bounds(sc, p):
                raise c.fail(f"{key}.{name}", f"{p} lies outside bounds_m {sc.bounds_m}")
    _check_pairwise(c, sc, "start_m")
    _check_pairwise(c, sc, "goal_m")


def _check_pairwise(c: _Checker, sc: Scenario, attr: str) -> None:
    """No two bodies overlap (spatial grid: 6,000 drones took 25 s with the pairwise loop)."""
    ds = sc.drones
    hit = first_disc_overlap([getattr(d, attr) for d in ds], [d.radius_m for d in ds])
    if hit is not None:
        i, j = hit
        gap = math.dist(getattr(ds[i], attr), getattr(ds[j], attr))
        need = ds[i].radius_m + ds[j].radius_m
        raise c.fail(f"drones[{j}].{attr}",
                     f"overlaps drones[{i}].{attr}: centre distance {gap:g} m must be "
                     f">= radius sum {need:g} m")


def _segments_cross(a, b, p, q) -> bool:
    def orient(u, v, w):
        return (v[0] - u[0]) * (w[1] - u[1]) - (v[1] - u[1]) * (w[0] - u[0])

    d1, d2 = orient(p, q, a), orient(p, q, b)
    d3, d4 = orient(a, b, p), orient(a, b, q)
    return (d1 * d2 < 0) and (d3 * d4 < 0)


def polygon_area(vertices: Sequence[tuple[float, float]]) -> float:
    """Signed shoelace area [m²] (positive counter-clockwise)."""
    n = len(vertices)
    return 0.5 * sum(vertices[k][0] * vertices[(k + 1) % n][1]
                     - vertices[(k + 1) % n][0] * vertices[k][1] for k in range(n))


def _check_polygon(c: _Checker, poly: PolygonSpec, key: str) -> None:
    v = [c.point(p, f"{key}.vertices_m[{k}]") for k, p in enumerate(poly.vertices_m)]
    if len(v) < 3:
        raise c.fail(f"{key}.vertices_m", f"needs at least 3 vertices (got {len(v)})")
    if abs(polygon_area(v)) < 1e-9:
        raise c.fail(f"{key}.vertices_m", "has zero area (collinear or repeated vertices)")
    hit = first_edge_crossing(v)  # grid over edge boxes: a 20,000-gon took > 60 s pairwise
    if hit is not None:
        a, b = hit
        raise c.fail(f"{key}.vertices_m", f"edges {a} and {b} cross: the polygon "
                     "must be simple (vertices in boundary order)")


def point_in_polygon(p: tuple[float, float], vertices: Sequence[tuple[float, float]]) -> bool:
    """Even-odd rule."""
    x, y = p
    inside = False
    n = len(vertices)
    for k in range(n):
        (x1, y1), (x2, y2) = vertices[k], vertices[(k + 1) % n]
        if (y1 > y) != (y2 > y) and x < x1 + (y - y1) * (x2 - x1) / (y2 - y1):
            inside = not inside
    return inside


def _seg_dist(p, a, b) -> float:
    ax, ay, bx, by = a[0], a[1], b[0], b[1]
    dx, dy = bx - ax, by - ay
    L2 = dx * dx + dy * dy
    t = 0.0 if L2 == 0 else max(0.0, min(1.0, ((p[0] - ax) * dx + (p[1] - ay) * dy) / L2))
    return math.hypot(p[0] - ax - t * dx, p[1] - ay - t * dy)


def polygon_clearance(p: tuple[float, float], vertices: Sequence[tuple[float, float]]) -> float:
    """Signed distance from p to the polygon boundary [m] (negative inside); numpy over the
    edges, so a 20,000-vertex polygon costs milliseconds per point."""
    if len(vertices) < 64:
        n = len(vertices)
        d = min(_seg_dist(p, vertices[k], vertices[(k + 1) % n]) for k in range(n))
        return -d if point_in_polygon(p, vertices) else d
    import numpy as np

    a = np.asarray(vertices, dtype=float)
    b = np.roll(a, -1, axis=0)
    q = np.asarray(p, dtype=float)
    ab, aq = b - a, q - a
    L2 = np.einsum("ij,ij->i", ab, ab)
    t = np.clip(np.einsum("ij,ij->i", aq, ab) / np.where(L2 > 0, L2, 1.0), 0.0, 1.0)
    t = np.where(L2 > 0, t, 0.0)
    d = float(np.min(np.hypot(aq[:, 0] - t * ab[:, 0], aq[:, 1] - t * ab[:, 1])))
    (x, y), (x1, y1), (x2, y2) = q, a.T, b.T
    straddle = (y1 > y) != (y2 > y)
    with np.errstate(divide="ignore", invalid="ignore"):
        xc = x1 + (y - y1) * (x2 - x1) / (y2 - y1)
    inside = bool(np.count_nonzero(straddle & (x < xc)) % 2)
    return -d if inside else d


def _check_obstacles(c: _Checker, sc: Scenario) -> None:
    for k, circ in enumerate(sc.circles):
        c.point(circ.center_m, f"circles[{k}].center_m")
        c.range(circ.radius_m, f"circles[{k}].radius_m", 0.0, lo_open=True, unit=" m")
    for k, poly in enumerate(sc.polygons):
        _check_polygon(c, poly, f"polygons[{k}]")
    for i, d in enumerate(sc.drones):
        for attr in ("start_m", "goal_m"):
            p = getattr(d, attr)
            for k, circ in enumerate(sc.circles):
                gap = math.dist(p, circ.center_m) - circ.radius_m
                if gap < d.radius_m:
                    raise c.fail(f"drones[{i}].{attr}", f"lies within {d.radius_m:g} m of "
                                 f"circles[{k}] (clearance {gap:g} m)")
            for k, poly in enumerate(sc.polygons):
                gap = polygon_clearance(p, poly.vertices_m)
                if gap < d.radius_m:
                    raise c.fail(f"drones[{i}].{attr}", f"lies within {d.radius_m:g} m of "
                                 f"polygons[{k}] (clearance {gap:g} m)")


def known_planners() -> list[str]:
    """Planner names from the C++ core, or :data:`FALLBACK_PLANNERS` before it provides them."""
    from . import _core

    names = getattr(_core, "planner_names", None)
    return list(names()) if names is not None else list(FALLBACK_PLANNERS)


def _check_planner_params(c: _Checker, sc: Scenario) -> None:
    from . import _core

    known = known_planners()
    make = getattr(_core, "make_planner", None)
    for planner, params in sc.planner_params.items():
        key = f"planner_params.{planner}"
        if planner not in known:
            raise c.fail(key, f"unknown planner {planner!r}; known: {', '.join(known)}")
        for name, value in params.items():
            c.finite(value, f"{key}.{name}")
        if make is not None:
            _apply_params(c, make(planner), key, params)


def _apply_params(c: _Checker, obj, key: str, params) -> None:
    """Sets every parameter on a fresh planner. Cross-parameter rules (mu1 > mu2 + mu3 + mu4)
    can make one order fail where another succeeds, so failed names are retried until a pass
    makes no progress; then the first remaining error is reported."""
    pending = list(params.items())
    while pending:
        failed = []
        for name, value in pending:
            try:
                obj.set_param(name, float(value))
            except ValueError as exc:
                failed.append((name, value, exc))
        if len(failed) == len(pending):
            name, _, exc = failed[0]
            raise c.fail(f"{key}.{name}", str(exc)) from None
        pending = [(n, v) for n, v, _ in failed]


def check_scenario(sc: Scenario, source: str = "<scenario>", locate: Locate = None) -> None:
    """Raises :class:`ScenarioError` for the first rule the scenario breaks."""
    c = _Checker(source, locate)
    _check_settings(c, sc)
    _check_drones(c, sc)
    _check_obstacles(c, sc)
    _check_planner_params(c, sc)
