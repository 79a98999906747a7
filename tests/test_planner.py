"""Planner conformance suite from Python (every planner): free-space goal reaching in closed
loop with the seed's G_B, a head-on encounter with constant-acceleration predictions and fence
threat states, determinism, limits (hypothesis), parameters by name and bad input."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import uvswarm as uv

NAMES = ["uavf", "vfh_plus", "vfh_star", "orca"]
DT = 0.1
RADIUS = 0.5


def test_names_and_factory() -> None:
    assert sorted(uv.planner_names()) == sorted(NAMES)
    for name in NAMES:
        assert uv.make_planner(name).name == name
    with pytest.raises(ValueError, match="unknown planner"):
        uv.make_planner("dwa")


def _agent(p, heading, goal, planner):
    mem = uv.PlannerMemory()
    planner.setup(uv.SetupInput(start_m=np.array(p, float), goal_m=np.array(goal, float)), mem)
    state = uv.DroneState(p_m=np.array(p, float), heading_rad=heading)
    return {"s": state, "goal": np.array(goal, float), "mem": mem, "v_prev": np.zeros(2),
            "threat": {}, "arrived": False}


def _run(planner, agents, t_max=60.0):
    """Two-phase closed loop; returns (min separation, all arrived, limits respected)."""
    lim = uv.KinematicLimits()
    zones, tparams = uv.ZoneRadii(), uv.ThreatParams()
    min_sep, limits_ok = math.inf, True
    t = 0.0
    while t < t_max:
        cmds = []
        for i, a in enumerate(agents):
            vel = a["s"].velocity()
            acc = (vel - a["v_prev"]) / DT
            own = uv.extrapolate_constant_acceleration(a["s"].p_m, vel, acc, t, 3.0, DT)
            nbs = []
            for j, b in enumerate(agents):
                if j == i:
                    continue
                bv = b["s"].velocity()
                ba = (bv - b["v_prev"]) / DT
                pred = uv.extrapolate_constant_acceleration(b["s"].p_m, bv, ba, t, 3.0, DT)
                ca = uv.closest_approach(own, pred)
                prev = a["threat"].get(j, uv.ThreatState.Safe)
                a["threat"][j] = uv.assess_threat(ca, zones, tparams, prev)
                nbs.append(uv.NeighbourTrack(id=j, p_m=b["s"].p_m, v_mps=bv, a_mps2=ba,
                                             radius_m=RADIUS, prediction=pred,
                                             threat=a["threat"][j]))
            pin = uv.PlanInput(t_s=t, dt_s=DT, self_state=a["s"], radius_m=RADIUS,
                               goal_m=a["goal"], limits=lim, neighbours=nbs)
            out = planner.plan(pin, a["mem"])
            dv = out.v_cmd_mps - a["s"].v_mps
            limits_ok &= (lim.v_min_mps <= out.v_cmd_mps <= lim.v_max_mps
                          and abs(out.omega_cmd_radps) <= lim.omega_max_radps + 1e-12
                          and lim.a_min_mps2 * DT - 1e-9 <= dv <= lim.a_max_mps2 * DT + 1e-9)
            if out.status == uv.PlanStatus.GoalReached:
                a["arrived"] = True
            cmds.append((out.v_cmd_mps, out.omega_cmd_radps))
        old = [a["s"].p_m.copy() for a in agents]
        for a, (v, w) in zip(agents, cmds):
            a["v_prev"] = a["s"].velocity()
            s = uv.arc_step(a["s"], v, w, DT)
            s.v_mps, s.omega_radps = v, w
            a["s"] = s
        for i in range(len(agents)):
            for j in range(i + 1, len(agents)):
                # minimum of the linear relative motion over the step
                d0 = old[i] - old[j]
                dd = (agents[i]["s"].p_m - agents[j]["s"].p_m) - d0
                den = float(dd @ dd)
                u = 0.0 if den == 0 else min(1.0, max(0.0, -float(d0 @ dd) / den))
                min_sep = min(min_sep, float(np.linalg.norm(d0 + u * dd)))
        t += DT
        if all(a["arrived"] and a["s"].v_mps == 0.0 for a in agents):
            return min_sep, True, limits_ok
    return min_sep, False, limits_ok


@pytest.mark.parametrize("name", NAMES)
def test_free_space_goal(name: str) -> None:
    pl = uv.make_planner(name)
    agents = [_agent((0.0, 0.0), math.pi / 2, (60.0, 40.0), pl)]
    _, arrived, limits_ok = _run(pl, agents)
    assert arrived and limits_ok
    assert np.linalg.norm(agents[0]["s"].p_m - agents[0]["goal"]) <= 1.5


@pytest.mark.parametrize("name", NAMES)
@pytest.mark.parametrize("offset", [0.0, 0.4])
def test_head_on_no_collision(name: str, offset: float) -> None:
    pl = uv.make_planner(name)
    agents = [_agent((0.0, -40.0), math.pi / 2, (offset, 40.0), pl),
              _agent((offset, 40.0), -math.pi / 2, (0.0, -40.0), pl)]
    min_sep, arrived, limits_ok = _run(pl, agents)
    assert min_sep > 2 * RADIUS
    assert arrived and limits_ok


def _input(n_nb: int = 3, seed: int = 0) -> uv.PlanInput:
    rng = np.random.default_rng(seed)
    pin = uv.PlanInput(t_s=0.0, dt_s=DT, radius_m=RADIUS, goal_m=np.array([60.0, 10.0]),
                       self_state=uv.DroneState(p_m=np.zeros(2), heading_rad=0.2, v_mps=5.0))
    p = rng.uniform(-25, 25, (n_nb, 2))
    v = rng.uniform(-5, 5, (n_nb, 2))
    pin.set_neighbours_from_arrays(p, v, np.zeros((n_nb, 2)), np.full(n_nb, RADIUS),
                                   np.ones(n_nb, dtype=np.int32))
    return pin


@pytest.mark.parametrize("name", NAMES)
def test_deterministic(name: str) -> None:
    pl = uv.make_planner(name)
    pin = _input(8, seed=3)
    m1, m2 = uv.PlannerMemory(), uv.PlannerMemory()
    a, b = pl.plan(pin, m1), pl.plan(pin, m2)
    assert (a.v_cmd_mps, a.omega_cmd_radps, a.status) == (b.v_cmd_mps, b.omega_cmd_radps, b.status)
    np.testing.assert_array_equal(a.diag.histogram, b.diag.histogram)
    np.testing.assert_array_equal(m1.prev_binary, m2.prev_binary)
    if "n_sectors" in pl.param_dict():  # histogram planners (ORCA has no histogram)
        assert a.diag.histogram.shape == (int(pl.get_param("n_sectors")),)


@settings(max_examples=40, deadline=None)
@given(name=st.sampled_from(NAMES), v=st.floats(0.0, 10.0), heading=st.floats(-4.0, 4.0),
       seed=st.integers(0, 10_000), n_nb=st.integers(0, 12))
def test_limits_respected(name: str, v: float, heading: float, seed: int, n_nb: int) -> None:
    pl = uv.make_planner(name)
    pin = _input(n_nb, seed)
    s = pin.self_state
    s.v_mps, s.heading_rad = v, heading
    pin.self_state = s
    out = pl.plan(pin, uv.PlannerMemory())
    lim = uv.KinematicLimits()
    assert lim.v_min_mps <= out.v_cmd_mps <= lim.v_max_mps
    assert abs(out.omega_cmd_radps) <= lim.omega_max_radps + 1e-12
    assert lim.a_min_mps2 * DT - 1e-9 <= out.v_cmd_mps - v <= lim.a_max_mps2 * DT + 1e-9


@pytest.mark.parametrize("name", NAMES)
def test_params_by_name(name: str) -> None:
    pl = uv.make_planner(name)
    infos = pl.params()
    assert infos and all(i.min <= i.value <= i.max and i.doc for i in infos)
    assert set(pl.param_dict()) == {i.name for i in infos}
    ip = "n_sectors" if "n_sectors" in pl.param_dict() else "max_neighbors"  # an integer one
    pl.set_param(ip, 90)
    assert pl.get_param(ip) == 90
    with pytest.raises(ValueError, match=ip):
        pl.set_param(ip, 0)
    with pytest.raises(ValueError, match=ip):
        pl.set_param(ip, 36.5)
    with pytest.raises(ValueError, match="safety_margin_m"):
        pl.set_param("safety_margin_m", -1.0)
    if "mu1" in pl.param_dict():
        with pytest.raises(ValueError, match="mu1"):
            pl.set_param("mu1", 1.0)  # mu1 must dominate the other weights
    with pytest.raises(ValueError, match="nonexistent"):
        pl.set_param("nonexistent", 1.0)
    assert pl.get_param(ip) == 90


@pytest.mark.parametrize("name", NAMES)
def test_bad_input(name: str) -> None:
    pl = uv.make_planner(name)
    mem = uv.PlannerMemory()
    pin = _input(2)
    s = pin.self_state
    s.heading_rad = float("nan")
    pin.self_state = s
    with pytest.raises(ValueError, match="heading_rad"):
        pl.plan(pin, mem)
    pin = _input(2)
    pin.limits = uv.KinematicLimits(v_min_mps=5.0, v_max_mps=2.0)
    with pytest.raises(ValueError, match="v_m"):
        pl.plan(pin, mem)
    pin = _input(2)
    pin.radius_m = -0.5
    with pytest.raises(ValueError, match="radius_m"):
        pl.plan(pin, mem)
    nbs = pin.neighbours
    nbs[0].radius_m = -1.0
    pin = _input(2)
    pin.neighbours = nbs
    with pytest.raises(ValueError, match="neighbour.radius_m"):
        pl.plan(pin, mem)
    with pytest.raises(ValueError, match="shape"):
        pin.set_neighbours_from_arrays(np.zeros((3, 3)), np.zeros((3, 2)), np.zeros((3, 2)),
                                       np.ones(3), np.ones(3, dtype=np.int32))
    with pytest.raises(ValueError, match="unknown field"):
        uv.PlanInput(speed=3.0)


def test_uavf_emergency_replans_and_diagnostics() -> None:
    pl = uv.make_planner("uavf")
    pin = _input(0)
    pin.set_neighbours_from_arrays(np.array([[8.0, 1.0]]), np.array([[-6.0, 0.0]]),
                                   np.zeros((1, 2)), np.array([RADIUS]),
                                   np.array([2], dtype=np.int32))
    out = pl.plan(pin, uv.PlannerMemory())
    assert out.diag.replanned
    assert out.diag.cost_terms.shape == (4,)
    assert np.all((out.diag.cost_terms >= 0) & (out.diag.cost_terms <= 1))
    assert out.diag.blocked.dtype == np.uint8


def test_bench_plan_runs_in_cpp() -> None:
    pl = uv.make_planner("uavf")
    t = pl.bench_plan(_input(10), uv.PlannerMemory(), 20)
    assert t["wall_us"] > 0.0 and t["cpu_us"] > 0.0
    with pytest.raises(ValueError):
        pl.bench_plan(_input(1), uv.PlannerMemory(), 0)
