"""uvswarm.simulate / Result: shapes, determinism, order and thread independence, closed-form
intruder flights, contact events against an independent numpy recomputation, npz round trip,
bad input."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from uvswarm.result import EVENT_KINDS, Result
from uvswarm.scenario import CircleSpec, DroneSpec, Scenario
from uvswarm.simulate import OVERRIDE_KEYS, simulate

PLANNERS = ("uavf", "vfh_plus", "vfh_star", "orca")


def crossing(t_max_s: float = 30.0) -> Scenario:
    """Two drones on crossing paths (the seed's scenario 1 shape, small) and one obstacle."""
    return Scenario(
        name="tiny-crossing",
        drones=(
            DroneSpec(id=1, start_m=(0.0, 0.0), goal_m=(40.0, 40.0), heading_rad=math.pi / 4),
            DroneSpec(id=2, start_m=(40.0, 0.0), goal_m=(0.0, 40.0), heading_rad=3 * math.pi / 4),
        ),
        circles=(CircleSpec(center_m=(5.0, 30.0), radius_m=2.0),),
        t_max_s=t_max_s,
    )


def ring(n: int = 6, r: float = 15.0) -> Scenario:
    drones = []
    for k in range(n):
        a = 2 * math.pi * k / n
        s = (r * math.cos(a), r * math.sin(a))
        drones.append(
            DroneSpec(id=100 - 7 * k, start_m=s, goal_m=(-s[0], -s[1]), heading_rad=a + math.pi,
                      speed_mps=2.0)
        )
    return Scenario(name="ring", drones=tuple(drones), t_max_s=6.0)


def per_id(res: Result) -> dict:
    return {
        int(i): (res.p_m[:, k], res.heading_rad[:, k], res.threat[:, k], res.arrived_s[k])
        for k, i in enumerate(res.ids)
    }


def assert_same_run(a: Result, b: Result) -> None:
    pa, pb = per_id(a), per_id(b)
    assert pa.keys() == pb.keys()
    for i in pa:
        for x, y in zip(pa[i], pb[i]):
            np.testing.assert_array_equal(x, y)
    assert a.events == b.events
    np.testing.assert_array_equal(a.pred_err, b.pred_err)
    np.testing.assert_array_equal(a.pred_err_horizon, b.pred_err_horizon)


@pytest.mark.parametrize("planner", PLANNERS)
def test_runs_with_every_planner(planner: str) -> None:
    sc = crossing()
    res = simulate(sc, planner=planner, seed=3)
    T, N = res.n_samples, 2
    assert res.planner == planner and res.seed == 3 and res.scenario == sc
    assert res.t_s.shape == (T,) and res.p_m.shape == (T, N, 2)
    for name in ("heading_rad", "v_mps", "omega_radps", "threat", "status", "plan_time_us",
                 "active"):
        assert getattr(res, name).shape == (T, N), name
    assert res.threat.dtype == np.int8 and res.status.dtype == np.int8
    assert res.active.dtype == bool
    assert res.arrived_s.shape == (N,) and res.goal_m.shape == (N, 2)
    np.testing.assert_array_equal(res.ids, [1, 2])
    assert res.pred_err.shape[1] == 6 and res.pred_err_horizon.shape[1] == 5
    np.testing.assert_allclose(np.diff(res.t_s), sc.dt_s, atol=1e-9)
    np.testing.assert_allclose(res.p_m[0], [[0, 0], [40, 0]])
    # The drones meet within sensing range: tracks, threat assessment and decisions happen.
    assert res.pred_err.shape[0] > 0
    decided = res.active[:-1]
    assert np.all(np.isfinite(res.plan_time_us[:-1][decided]))
    assert np.all(np.isnan(res.plan_time_us[-1]))
    assert set(np.unique(res.threat)) <= {0, 1, 2}
    # Speeds stay within the limits; arrival flags agree with arrival events.
    assert np.all(res.v_mps <= sc.limits.v_max_mps + 1e-9)
    arrived = {e["drone"]: e["t_s"] for e in res.events_of("arrived")}
    for k, i in enumerate(res.ids):
        if math.isfinite(res.arrived_s[k]):
            assert arrived[int(i)] == pytest.approx(res.arrived_s[k])
            after = res.t_s >= res.arrived_s[k] - 1e-9
            assert not res.active[after, k].any() and res.active[~after, k].all()
        else:
            assert int(i) not in arrived
    # Determinism: same seed, same record; threads do not matter.
    assert_same_run(res, simulate(sc, planner=planner, seed=3))
    assert_same_run(res, simulate(sc, planner=planner, seed=3, threads=2))


def test_drone_order_does_not_matter() -> None:
    sc = ring()
    res = simulate(sc, seed=11)
    assert res.pred_err.shape[0] > 0
    rev = dataclasses.replace(sc, drones=tuple(reversed(sc.drones)))
    res_rev = simulate(rev, seed=11)
    np.testing.assert_array_equal(res_rev.ids, res.ids[::-1])
    assert_same_run(res, res_rev)


def test_seed_changes_noise() -> None:
    a = simulate(ring(), seed=1)
    b = simulate(ring(), seed=2)
    assert a.pred_err.shape[0] > 0
    assert not np.array_equal(a.pred_err, b.pred_err)


@settings(max_examples=25, deadline=None)
@given(
    x0=st.floats(-50, 50), y0=st.floats(-50, 50), angle=st.floats(-math.pi, math.pi),
    length=st.floats(5, 60), v0=st.floats(0.5, 10.0),
)
def test_noncooperative_straight_flight_closed_form(x0, y0, angle, length, v0) -> None:
    # A non-cooperative drone heading at its goal flies p(t) = p0 + v0·t·u and has arrived at
    # the first step whose chord reaches within goal_radius of the goal.
    u = np.array([math.cos(angle), math.sin(angle)])
    start = np.array([x0, y0])
    goal = start + length * u
    sc = Scenario(
        name="intruder",
        drones=(DroneSpec(id=0, start_m=tuple(start), goal_m=tuple(goal), heading_rad=angle,
                          speed_mps=v0, cooperative=False),),
        t_max_s=200.0,
    )
    steps = (length - sc.goal_radius_m) / (v0 * sc.dt_s)
    assume(abs(steps - round(steps)) > 1e-6)  # an exact boundary is decided by rounding
    res = simulate(sc)
    expected = start + v0 * res.t_s[:, None] * u
    np.testing.assert_allclose(res.p_m[:, 0], expected, atol=1e-6)
    n_steps = math.ceil(steps)
    assert res.arrived_s[0] == pytest.approx(n_steps * sc.dt_s, abs=1e-9)
    assert np.all(res.status == -1)


def _contact_entries(res: Result, margin: float) -> set:
    """(step, id_a, id_b) where the pair enters distance < r_a + r_b + margin: numpy oracle."""
    out = set()
    p, act, r = res.p_m, res.active, res.radius_m
    prev = np.zeros((res.n_drones, res.n_drones), dtype=bool)
    for k in range(1, res.n_samples):
        # Contacts are checked after each step among drones still active after it.
        alive = act[k] if k < res.n_samples - 1 else act[k]
        d = np.linalg.norm(p[k][:, None, :] - p[k][None, :, :], axis=-1)
        close = (d < r[:, None] + r[None, :] + margin) & alive[:, None] & alive[None, :]
        np.fill_diagonal(close, False)
        for a, b in zip(*np.nonzero(close & ~prev)):
            if res.ids[a] < res.ids[b]:
                out.add((k, int(res.ids[a]), int(res.ids[b])))
        prev = close
    return out


def test_contact_events_match_numpy_oracle() -> None:
    # Dense non-cooperative traffic (no avoidance): many near misses and collisions.
    rng = np.random.default_rng(5)
    drones = []
    for i in range(30):
        s = rng.uniform(-20, 20, 2)
        g = rng.uniform(-20, 20, 2)
        if np.linalg.norm(g - s) < 5:
            g = s + 5.0
        h = math.atan2(g[1] - s[1], g[0] - s[0])
        drones.append(DroneSpec(id=i, start_m=tuple(s), goal_m=tuple(g), heading_rad=h,
                                speed_mps=float(rng.uniform(1, 4)), cooperative=False))
    sc = Scenario(name="dense-intruders", drones=tuple(drones), t_max_s=20.0)
    res = simulate(sc)
    k_of = {round(t / sc.dt_s) for t in res.t_s}
    assert len(k_of) == res.n_samples
    for kind, margin in (("collision", 0.0), ("near_miss", sc.safety_margin_m)):
        got = {(round(e["t_s"] / sc.dt_s), e["drone"], e["other"]) for e in res.events_of(kind)}
        want = _contact_entries(res, margin)
        assert len(want) > 3
        assert got == want, kind


def test_overrides_reach_the_simulator() -> None:
    sc = ring()
    base = simulate(sc, seed=4)
    off = simulate(sc, seed=4, record_prediction_errors=False)
    assert off.pred_err.shape == (0, 6) and off.pred_err_horizon.shape == (0, 5)
    np.testing.assert_array_equal(off.p_m, base.p_m)  # recording never feeds back
    exact = simulate(sc, seed=4, noisy=False)
    assert not np.array_equal(exact.pred_err, base.pred_err)
    turning = simulate(sc, seed=4, threat_self_turning=True)
    assert turning.events != base.events
    h = simulate(sc, seed=4, pred_err_horizons_s=[0.5, 1.0])
    assert set(np.unique(h.pred_err_horizon[:, 3])) == {0.5, 1.0}
    for key in ("latency_s", "loss_prob", "sensing__bearing_sigma_rad", "tracking__timeout_s"):
        assert key in OVERRIDE_KEYS


def test_scenario_overrides_are_recorded() -> None:
    sc = crossing(t_max_s=3.0)
    res = simulate(sc, dt_s=0.05, latency_s=0.1, zones__R1_m=8.0, bearing_sigma_rad=0.02)
    assert res.scenario.dt_s == 0.05 and res.scenario.comms.latency_s == 0.1
    assert res.scenario.fence.R1_m == 8.0 and sc.fence.R1_m == 10.0  # input untouched
    assert res.options == {"bearing_sigma_rad": 0.02}
    np.testing.assert_allclose(np.diff(res.t_s), 0.05, atol=1e-9)
    assert res.n_samples == round(3.0 / 0.05) + 1


def test_npz_round_trip(tmp_path) -> None:
    res = simulate(crossing(t_max_s=8.0), seed=9, pred_err_horizons_s=np.array([1.0, 2.0]))
    path = tmp_path / "run.npz"
    res.to_npz(path)
    back = Result.from_npz(path)
    assert back.scenario == res.scenario
    assert back.planner == res.planner and back.seed == res.seed
    assert back.wall_time_s == res.wall_time_s
    assert back.options == {"pred_err_horizons_s": [1.0, 2.0]}
    assert back.events == res.events
    for f in dataclasses.fields(Result):
        v = getattr(res, f.name)
        if isinstance(v, np.ndarray):
            w = getattr(back, f.name)
            assert w.dtype == v.dtype and w.shape == v.shape, f.name
            np.testing.assert_array_equal(w, v, err_msg=f.name)
    assert {e["kind"] for e in res.events} <= set(EVENT_KINDS)


@pytest.mark.parametrize(
    "kwargs, match",
    [
        (dict(planner="no_such_planner"), "planner"),
        (dict(seed=-1), "seed"),
        (dict(seed=1.5), "seed"),
        (dict(threads=0), "threads"),
        (dict(no_such_option=1), "no_such_option"),
        (dict(dt_s=-0.1), "dt_s"),
        (dict(latency_s=-1.0), "latency_s"),
        (dict(loss_prob=2.0), "loss_prob"),
        (dict(bearing_sigma_rad=float("nan")), "bearing_sigma_rad"),
        (dict(zones__R2_m=5.0), "zones"),
        (dict(ranging_channel="lambda7"), "ranging_channel"),
        (dict(planner_params={"no_such_param": 1.0}), "no_such_param"),
        (dict(bounds_m=(0.0, 0.0, 1.0)), "bounds_m"),
    ],
)
def test_bad_arguments_raise_value_error(kwargs, match) -> None:
    with pytest.raises(ValueError, match=match):
        simulate(crossing(t_max_s=2.0), **kwargs)


@pytest.mark.parametrize(
    "change, match",
    [
        (dict(radius_m=-1.0), r"drones\[0\]\.radius_m"),
        (dict(goal_m=(0.0, 0.0)), "goal equals start"),
        (dict(id=2), "duplicate drone id 2"),
        (dict(start_m=(float("nan"), 0.0)), r"drones\[0\]\.start_m"),
        (dict(speed_mps=50.0), r"drones\[0\]\.v0_mps"),
        (dict(cooperative=False, speed_mps=0.0), "non-cooperative"),
    ],
)
def test_bad_drones_raise_value_error(change, match) -> None:
    sc = crossing(t_max_s=2.0)
    bad = dataclasses.replace(sc, drones=(dataclasses.replace(sc.drones[0], **change),
                                          sc.drones[1]))
    with pytest.raises(ValueError, match=match):
        simulate(bad)


def test_bad_scenario_values() -> None:
    sc = crossing(t_max_s=2.0)
    with pytest.raises(ValueError, match="t_max_s"):
        simulate(dataclasses.replace(sc, t_max_s=0.01))
    with pytest.raises(ValueError, match="radius"):
        simulate(dataclasses.replace(sc, circles=(CircleSpec(center_m=(0, 9), radius_m=-2),)))
    with pytest.raises(ValueError, match="drones"):
        simulate(dataclasses.replace(sc, drones=()))
    with pytest.raises(TypeError):
        simulate({"drones": []})  # type: ignore[arg-type]
