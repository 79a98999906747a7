"""Issue 12, "inputs that crash, hang or lie" — the C++ core through the bindings: each case
below used to hang, return inf/NaN, throw bad_alloc, overflow an integer or accept nonsense.
Each test runs the bad input in a subprocess where a hang is possible, so a regression fails
instead of blocking the suite."""

from __future__ import annotations

import math
import subprocess
import sys
import textwrap

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import uvswarm as u


def _run_isolated(code: str, timeout_s: float = 60.0) -> subprocess.CompletedProcess:
    """Runs `code` in a fresh interpreter (the call releases the GIL: a hang cannot be
    interrupted in-process). A hang fails the test through TimeoutExpired."""
    return subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True,
                          text=True, timeout=timeout_s)


# --- range_from_power_numeric: bounded iteration -------------------------------------------
@pytest.mark.parametrize("args", [(1e-9, 1e-3, 1e-20, 1e-8), (1.0, 0.0, 1e-300, 2.0),
                                  (1.0, 1e-3, 1e-300, 0.5), (1e-300, 0.0, 1e-3, 1e-3)])
def test_numeric_inverse_returns_or_raises_clearly(args):
    """Used to spin forever (hi += 1 lost to rounding at |hi| ~ 1e20)."""
    proc = _run_isolated(f"""
        import uvswarm as u
        try:
            r = u.range_from_power_numeric({args[0]!r}, {args[1]!r}, {args[2]!r}, [{args[3]!r}])
            print("value", float(r[0]))
        except ValueError as exc:
            print("error", exc)
        """)
    assert proc.returncode == 0, proc.stderr
    kind, _, text = proc.stdout.strip().partition(" ")
    if kind == "value":
        assert math.isfinite(float(text)) and float(text) > 0
    else:
        assert kind == "error" and "range" in text and "representable" in text


@settings(max_examples=200, deadline=None)
@given(st.floats(1e-6, 1e3), st.floats(0.0, 1.0), st.floats(0.05, 5.0), st.floats(0.1, 500.0))
def test_numeric_inverse_round_trip(A, B, alpha, r):
    """The bounded solver still inverts Pr = A e^{-Br}/r^alpha to full precision."""
    pr = A * math.exp(-B * r) / r**alpha
    got = u.range_from_power_numeric(A, B, alpha, [pr])[0]
    assert got == pytest.approx(r, rel=1e-9)


# --- denormal extinction ---------------------------------------------------------------------
@pytest.mark.parametrize("field", ["Ka_per_m", "Kr_per_m", "Km_per_m"])
@pytest.mark.parametrize("value", [1e-308, 5e-324, 1e3])
def test_extinction_outside_physical_range_is_rejected(field, value):
    """Ka = 1e-308 (with Kr = Km = 0) made the inverse and detection_range_m inf/NaN."""
    ch = u.ChannelSet.defaults().lambda3
    atm = ch.atmosphere
    atm.Kr_per_m, atm.Km_per_m = 0.0, 0.0
    setattr(atm, field, value)
    ch.atmosphere = atm
    with pytest.raises(ValueError, match=field):
        u.detection_range_m(ch)
    with pytest.raises(ValueError, match=field):
        u.range_from_power(ch, np.array([1e-12]))


def test_inverse_never_returns_non_finite():
    """Pure spreading loss with a tiny alpha: (A/Pr)^(1/alpha) overflows -> clear error."""
    ch = u.ChannelParams(model=u.ChannelModel.NLOS)
    geo = ch.nlos
    geo.alpha = 1e-3
    ch.nlos = geo
    atm = ch.atmosphere
    atm.Ka_per_m = atm.Kr_per_m = 0.0
    atm.Km_per_m = 1e-3
    ch.atmosphere = atm
    for pr in (1e-30, 1e-12, 1e3):
        try:
            r = u.range_from_power(ch, np.array([pr]))[0]
        except ValueError as exc:
            assert "range" in str(exc)
        else:
            assert math.isfinite(r) and r > 0


# --- limits and planner inputs ---------------------------------------------------------------
@pytest.mark.parametrize("field,value", [("v_max_mps", 1e100), ("v_max_mps", 1e4),
                                         ("a_max_mps2", 1e300), ("a_min_mps2", -1e300),
                                         ("omega_max_radps", 1e9), ("v_min_mps", 2e3)])
def test_kinematic_limits_have_physical_upper_bounds(field, value):
    with pytest.raises(ValueError, match=field):
        u.KinematicLimits(**{field: value}).validate()


@pytest.mark.parametrize("name", ["uavf", "vfh_plus", "vfh_star"])
@pytest.mark.parametrize("speed", [-1.0, 1e308, 10.5])
def test_planners_reject_impossible_current_speed(name, speed):
    """Used to accept v = -1 or 1e308 and command v = 1e308."""
    pl = u.make_planner(name)
    pin = u.PlanInput(t_s=0.0, dt_s=0.1, radius_m=0.5, goal_m=np.array([60.0, 10.0]),
                      self_state=u.DroneState(p_m=np.zeros(2), heading_rad=0.2, v_mps=speed))
    with pytest.raises(ValueError, match="self.v_mps"):
        pl.plan(pin, u.PlannerMemory())


@pytest.mark.parametrize("speed", [-1.0, 1e308])
def test_saturate_command_rejects_impossible_current_speed(speed):
    with pytest.raises(ValueError, match="v_now_mps"):
        u.saturate_command(u.KinematicLimits(), speed, 0.1, 1.0, 0.0)


def test_planner_commands_stay_within_limits_at_the_speed_bound():
    pl = u.make_planner("uavf")
    pin = u.PlanInput(t_s=0.0, dt_s=0.1, radius_m=0.5, goal_m=np.array([60.0, 10.0]),
                      self_state=u.DroneState(p_m=np.zeros(2), heading_rad=0.2, v_mps=10.0))
    out = pl.plan(pin, u.PlannerMemory())
    assert 0.0 <= out.v_cmd_mps <= 10.0


# --- prediction horizon ----------------------------------------------------------------------
def test_predict_trajectory_huge_horizon_is_a_clear_error():
    """horizon 1e7 s at dt 0.1 s threw std::bad_alloc (MemoryError) after allocating."""
    tm = u.TrackManager()
    m = u.StateMessage()
    m.sender_id, m.timestamp_s = 1, 0.0
    m.p_m, m.v_mps = np.array([5.0, 0.0]), np.array([1.0, 0.0])
    tm.update_state_message(m)
    with pytest.raises(ValueError, match="samples"):
        tm.predict_trajectory(1, 0.0, 1e7, 0.1)
    with pytest.raises(ValueError, match="samples"):
        tm.predict_trajectory(1, 0.0, 1e300, 1e-300)
    assert len(tm.predict_trajectory(1, 0.0, 3.0, 0.1).mean_m) == 31


# --- spatial index at huge coordinates -------------------------------------------------------
@settings(max_examples=200, deadline=None)
@given(st.lists(st.tuples(st.floats(-1e308, 1e308), st.floats(-1e308, 1e308)), min_size=1,
                max_size=20),
       st.floats(1e-3, 1e3))
def test_spatial_grid_query_always_finds_the_point_itself(points, cell):
    """Coordinates beyond int64 cells overflowed (UBSan) and the query missed the point."""
    g = u.SpatialGrid(cell)
    g.build(np.array(points, dtype=float))
    for k, p in enumerate(points):
        assert k in g.query(p, 0.0)
        assert k in g.query(p, cell)


def test_spatial_grid_huge_coordinates_match_brute_force():
    rng = np.random.default_rng(3)
    base = np.array([[1e300, -1e300], [9.3e18, 9.3e18], [-9.3e18, 4.0], [0.0, 0.0]])
    pts = np.vstack([b + rng.uniform(-2, 2, (10, 2)) for b in base])
    g = u.SpatialGrid(3.0)
    g.build(pts)
    for k, q in enumerate(pts):
        got = g.query(tuple(q), 3.0, k)
        want = [j for j in range(len(pts)) if j != k and np.hypot(*(pts[j] - q)) <= 3.0]
        assert got == want


def test_spatial_grid_rejects_non_finite_query():
    g = u.SpatialGrid(1.0)
    g.build(np.zeros((2, 2)))
    with pytest.raises(ValueError, match="q_m"):
        g.query((math.nan, 0.0), 1.0)


# --- wrong-typed arguments: TypeError, not RuntimeError -------------------------------------
def test_wrong_typed_argument_is_a_type_error():
    f = u.CaUkf2D(np.zeros(6), np.eye(6), 1.0, 0.1)
    with pytest.raises(TypeError, match="dt"):
        f.predict("a")
    f.predict(0.1)
    f.predict()


def test_config_int_overflow_names_field_and_range():
    from uvswarm import builtins
    from uvswarm.simulate import scenario_config

    cfg = scenario_config(builtins.get("scenario1"))
    cfg["drones"][1]["id"] = 2**31
    with pytest.raises(ValueError, match=r"drones\[1\]\.id = 2147483648.*integer in"):
        u.validate_sim_config(cfg)


# --- simulation step budget ------------------------------------------------------------------
def test_tiny_dt_is_rejected_not_run_forever():
    """dt = 1e-6 was accepted and the run never ended."""
    from uvswarm import builtins
    from uvswarm.simulate import scenario_config

    cfg = scenario_config(builtins.get("scenario1"), dt_s=1e-6, horizon_s=1e-4)
    with pytest.raises(ValueError, match="steps"):
        u.validate_sim_config(cfg)
    with pytest.raises(ValueError, match="steps"):
        u.run_simulation(cfg)


@pytest.mark.parametrize("xy", [(1e15, 0.0), (0.0, -2e7)])
def test_sim_config_rejects_coordinates_beyond_the_physical_range(xy):
    from uvswarm import builtins
    from uvswarm.simulate import scenario_config

    cfg = scenario_config(builtins.get("scenario1"))
    cfg["drones"][0]["start_m"] = xy
    with pytest.raises(ValueError, match=r"drones\[0\]\.start_m"):
        u.validate_sim_config(cfg)


@pytest.mark.parametrize("r3", [1e308, 2e4])
def test_zone_radii_have_physical_bounds(r3):
    with pytest.raises(ValueError, match="R3_m"):
        u.ZoneRadii(R1_m=10.0, R2_m=30.0, R3_m=r3).validate()
    with pytest.raises(ValueError, match="R_m"):
        u.pt_for_detection_range_W(u.ChannelSet.defaults().lambda3, 1e308)
