"""Synthetic uvswarm.result.Result runs with closed-form trajectories (shared by the metrics, report,
plot, CLI and campaign tests), plus checks that the builders themselves are what they claim."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np
from uvswarm.result import Result
from uvswarm.scenario import DroneSpec, Scenario


def assemble(p: np.ndarray, heading: np.ndarray, dt: float, arrive_idx: Sequence[int | None],
             radius: float = 0.5, planner: str = "uavf", seed: int = 0, name: str = "synthetic",
             cooperative: Sequence[bool] | None = None) -> Result:
    """Builds a Result from positions (T, N, 2) and headings (T, N). arrive_idx[i] = step at
    which drone i arrives (active before it, inactive from it on) or None (never)."""
    T, N, _ = p.shape
    t = dt * np.arange(T)
    active = np.ones((T, N), bool)
    arrived = np.full(N, np.nan)
    for i, k in enumerate(arrive_idx):
        if k is not None:
            active[k:, i] = False
            arrived[i] = t[k]
    coop = [True] * N if cooperative is None else list(cooperative)
    goals = np.array([p[k if k is not None else -1, i] for i, k in enumerate(arrive_idx)])
    drones = tuple(DroneSpec(id=i, start_m=tuple(map(float, p[0, i])),
                             goal_m=tuple(map(float, goals[i])), radius_m=radius,
                             cooperative=coop[i]) for i in range(N))
    sc = Scenario(name=name, drones=drones, dt_s=dt, t_max_s=max(dt * T, 2 * dt))
    v = np.zeros((T, N))
    v[1:] = np.linalg.norm(np.diff(p, axis=0), axis=-1) / dt
    rng = np.random.default_rng(seed)
    return Result(
        scenario=sc, planner=planner, seed=seed, t_s=t, p_m=p, heading_rad=heading, v_mps=v,
        omega_radps=np.zeros((T, N)), threat=np.zeros((T, N), np.int8),
        status=np.zeros((T, N), np.int8),
        plan_time_us=np.where(active, rng.uniform(50, 150, (T, N)), np.nan), active=active,
        arrived_s=arrived, radius_m=np.full(N, radius), goal_m=goals, ids=np.arange(N))


def line(start, heading_rad: float, speed: float, T: int, dt: float) -> np.ndarray:
    t = dt * np.arange(T)[:, None]
    return np.asarray(start, float) + speed * t * np.array([math.cos(heading_rad),
                                                            math.sin(heading_rad)])


def circle(center, r: float, omega: float, phase: float, T: int, dt: float):
    a = phase + omega * dt * np.arange(T)
    p = np.asarray(center, float) + r * np.stack([np.cos(a), np.sin(a)], axis=1)
    return p, a + math.copysign(math.pi / 2, omega)


def crossing_pair(offset_m: float, speed: float = 5.0, T: int = 81, dt: float = 0.1,
                  **kw) -> Result:
    """Drone 0 flies +x along y = 0, drone 1 flies -x along y = offset_m; they pass abeam at
    step (T-1)/2, where the centre distance is exactly offset_m (its minimum)."""
    half = (T - 1) / 2 * dt * speed
    p = np.stack([line((-half, 0.0), 0.0, speed, T, dt),
                  line((half, offset_m), math.pi, speed, T, dt)], axis=1)
    h = np.stack([np.zeros(T), np.full(T, math.pi)], axis=1)
    return assemble(p, h, dt, [None, None], **kw)


def demo_result(planner: str = "uavf", seed: int = 0, name: str = "synthetic") -> Result:
    """Two drones (line + circle arc) arriving, with prediction errors filled in: for plots."""
    T, dt = 120, 0.1
    p0 = line((0.0, 0.0), 0.3, 8.0, T, dt)
    p1, h1 = circle((40.0, 0.0), 30.0, 0.25, math.pi / 2, T, dt)
    r = assemble(np.stack([p0, p1], axis=1), np.stack([np.full(T, 0.3), h1], axis=1), dt,
                 [110, None], planner=planner, seed=seed, name=name)
    rng = np.random.default_rng(seed)
    k = 200
    r.pred_err = np.column_stack([rng.uniform(0, 12, k), rng.integers(0, 2, k),
                                  rng.integers(0, 2, k), rng.gamma(2, 1.5, k),
                                  rng.gamma(2, 0.3, k), rng.gamma(2, 0.03, k)])
    hz = np.tile([0.5, 1.0, 2.0, 3.0], 50)
    r.pred_err_horizon = np.column_stack([rng.uniform(0, 12, hz.size), np.zeros(hz.size),
                                          np.ones(hz.size), hz, hz * rng.gamma(2, 0.5, hz.size)])
    r.events = [{"t_s": 11.0, "drone": 0, "other": -1, "kind": "arrived", "value": 0.0}]
    return r


def test_line_builder_is_straight_and_uniform():
    p = line((1.0, 2.0), 0.7, 3.0, 11, 0.5)
    step = np.diff(p, axis=0)
    assert np.allclose(np.linalg.norm(step, axis=1), 1.5)
    assert np.allclose(np.arctan2(step[:, 1], step[:, 0]), 0.7)


def test_circle_builder_stays_on_circle_with_tangent_heading():
    p, h = circle((2.0, -1.0), 4.0, 0.5, 0.0, 50, 0.1)
    assert np.allclose(np.linalg.norm(p - [2.0, -1.0], axis=1), 4.0)
    tangent = np.gradient(p, axis=0)
    assert np.allclose(np.arctan2(tangent[1:-1, 1], tangent[1:-1, 0]),
                       np.angle(np.exp(1j * h[1:-1])), atol=1e-9)


def test_crossing_pair_minimum_is_the_offset():
    r = crossing_pair(3.0)
    d = np.linalg.norm(r.p_m[:, 0] - r.p_m[:, 1], axis=1)
    assert np.argmin(d) == 40 and math.isclose(d.min(), 3.0, abs_tol=1e-12)


FAKE_SPEED = {"uavf": 10.0, "vfh_star": 8.0, "vfh_plus": 9.0, "orca": 8.5}


def fake_simulate(scenario: Scenario, planner: str = "uavf", seed: int = 0,
                  threads: int = 1, **overrides: Any) -> Result:
    """A stand-in for uvswarm.simulate.simulate with closed-form behaviour: every drone flies
    the straight line to its goal at FAKE_SPEED[planner]·(1 + 0.01·seed) (vfh_plus adds a 1 m
    lateral wiggle), arriving at step ceil(L / (v dt)). No avoidance at all."""
    if planner not in FAKE_SPEED:
        raise ValueError(f"unknown planner {planner!r}")
    # the recording options of `uvswarm run` are accepted; the fake records no predictions
    if set(overrides) - {"pred_err_horizons_s", "predictor", "record_predictions_every",
                         "record_predictions_samples"}:
        raise ValueError(f"unknown simulate() override(s) {sorted(overrides)}")
    v = FAKE_SPEED[planner] * (1.0 + 0.01 * seed)
    dt = scenario.dt_s
    starts = np.array([d.start_m for d in scenario.drones], float)
    goals = np.array([d.goal_m for d in scenario.drones], float)
    dist = np.linalg.norm(goals - starts, axis=1)
    steps = np.ceil(dist / (v * dt)).astype(int)
    T = int(steps.max()) + 5
    k = np.arange(T)[:, None]
    frac = np.minimum(k / steps[None, :], 1.0)                       # (T, N)
    u = (goals - starts) / dist[:, None]
    p = starts[None] + frac[..., None] * (goals - starts)[None]
    if planner == "vfh_plus":
        perp = np.stack([-u[:, 1], u[:, 0]], axis=1)
        p = p + (np.sin(np.pi * 8 * frac))[..., None] * perp[None]
    step = np.diff(p, axis=0)
    heading = np.vstack([np.arctan2(step[:, :, 1], step[:, :, 0]),
                         np.arctan2(step[-1:, :, 1], step[-1:, :, 0])])
    heading[frac >= 1.0] = np.arctan2(u[:, 1], u[:, 0])[np.nonzero(frac >= 1.0)[1]]
    active = k < steps[None, :]
    n = len(scenario.drones)
    rng = np.random.default_rng(seed)
    kk = 50
    return Result(
        scenario=scenario, planner=planner, seed=seed, t_s=dt * np.arange(T), p_m=p,
        heading_rad=heading, v_mps=np.where(active, v, 0.0), omega_radps=np.zeros((T, n)),
        threat=np.zeros((T, n), np.int8), status=np.zeros((T, n), np.int8),
        plan_time_us=np.where(active, 100.0 + seed, np.nan), active=active,
        arrived_s=steps * dt, radius_m=np.array([d.radius_m for d in scenario.drones]),
        goal_m=goals, ids=np.array([d.id for d in scenario.drones]),
        events=[{"t_s": float(s * dt), "drone": int(d.id), "other": -1, "kind": "arrived",
                 "value": 0.0} for s, d in zip(steps, scenario.drones)],
        pred_err=np.column_stack([rng.uniform(0, 10, kk), np.zeros(kk), np.ones(kk),
                                  np.full(kk, 2.0), np.full(kk, 0.5), np.full(kk, 0.05)]),
        pred_err_horizon=np.column_stack([rng.uniform(0, 10, kk), np.zeros(kk), np.ones(kk),
                                          np.tile([1.0, 2.0], kk // 2), np.full(kk, 1.5)]),
        wall_time_s=0.01)


def failing_simulate(scenario: Scenario, planner: str = "uavf", seed: int = 0,
                     threads: int = 1, **overrides: Any) -> Result:
    """Like fake_simulate but raises for odd seeds (to test error handling)."""
    if seed % 2:
        raise RuntimeError(f"simulated failure for seed {seed}")
    return fake_simulate(scenario, planner, seed, threads, **overrides)


def test_fake_simulate_arrives_on_straight_lines():
    from uvswarm import builtins

    sc = builtins.get("scenario1")
    r = fake_simulate(sc, "uavf", 0)
    for i, d in enumerate(sc.drones):
        k = round(r.arrived_s[i] / sc.dt_s)
        assert np.allclose(r.p_m[k, i], d.goal_m) and not r.active[k, i] and r.active[k - 1, i]
