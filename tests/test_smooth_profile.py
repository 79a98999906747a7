"""UAVF's smooth candidate set (docs/algorithm.md §5.13): in free flight every command is
reachable smoothly from the previous one (|Δa| ≤ j_max·dt, |Δω| ≤ min(α_s, j_lat/v)·dt), the
speed follows the jerk-limited approach of the cruise speed (closed-form time-optimal bound,
no overshoot), it is off by default, and safety (braking check) is unchanged in encounters."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import uvswarm._core as core
from uvswarm.metrics import compute_metrics
from uvswarm.scenario import DroneSpec, Scenario
from uvswarm.simulate import simulate

DT = 0.1
A_MAX = 6.0  # KinematicLimits defaults
# calm cap off: these tests are about the §5.13 ramp itself (the cap is tested in
# test_calm_turns.py)
SMOOTH = {"jerk_max_mps3": 10.0, "lateral_jerk_max_mps3": 30.0, "turn_accel_max_radps2": 4.0,
          "calm_omega_max_radps": 0.0}


def _planner(params: dict) -> core.Planner:
    pl = core.make_planner("uavf")
    for k, v in params.items():
        pl.set_param(k, float(v))
    return pl


def _fly(pl, s: core.DroneState, goal, n: int):
    """Closed loop with the plant's arc_step; returns the (v, ω) commands of each period."""
    mem, cmds = core.PlannerMemory(), []
    for k in range(n):
        pin = core.PlanInput(t_s=k * DT, dt_s=DT, radius_m=0.5, goal_m=np.asarray(goal, float),
                             self_state=s)
        out = pl.plan(pin, mem)
        cmds.append((s.v_mps, out.v_cmd_mps, out.omega_cmd_radps, int(out.status)))
        nxt = core.arc_step(s, out.v_cmd_mps, out.omega_cmd_radps, DT)
        s = core.DroneState(p_m=nxt.p_m, heading_rad=nxt.heading_rad, v_mps=out.v_cmd_mps,
                            omega_radps=out.omega_cmd_radps)
    return cmds, s


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(off=st.floats(-math.pi, math.pi), v0=st.floats(0.0, 10.0),
       j=st.floats(4.0, 40.0), jl=st.floats(5.0, 60.0), alpha=st.floats(0.5, 8.0))
def test_free_flight_commands_stay_within_the_jerk_and_turn_acceleration_limits(
        off, v0, j, jl, alpha):
    # w_rough = 1e3: the seed's candidates only as a fallback (none is needed in free flight),
    # so this is the property of the smooth set itself; with the default 1.5 a sharp seed turn
    # may win a large alignment turn
    p = {"jerk_max_mps3": j, "lateral_jerk_max_mps3": jl, "turn_accel_max_radps2": alpha,
         "w_rough": 1e3}
    s = core.DroneState(p_m=np.zeros(2), heading_rad=off, v_mps=v0)
    cmds, _ = _fly(_planner(p), s, (150.0, 0.0), 120)
    a_prev = 0.0  # the first decision has no previous command: a_prev = 0
    w_prev = 0.0
    for v_now, v_cmd, w_cmd, status in cmds:
        a = (v_cmd - v_now) / DT
        # a speed outside the reachable band (none here) would let the kinematics win
        assert abs(a - a_prev) <= j * DT + 1e-9 or (v_cmd in (0.0, 10.0))
        assert abs(w_cmd - w_prev) <= min(alpha, jl / max(v_cmd, 1e-6)) * DT + 1e-9
        assert status == 0  # free flight: the smooth set is always braking-safe and clear
        a_prev, w_prev = a, w_cmd


def _min_time_jerk_limited(v_target: float, a_max: float, j: float) -> float:
    """Continuous time-optimal rest-to-rest-acceleration speed change under |a| ≤ a_max,
    |da/dt| ≤ j (trapezoidal acceleration; triangular when v < a_max²/j)."""
    if v_target >= a_max * a_max / j:
        return v_target / a_max + a_max / j
    return 2.0 * math.sqrt(v_target / j)


@pytest.mark.parametrize("j", [5.0, 10.0, 30.0, 120.0])
def test_speed_from_rest_follows_the_time_optimal_jerk_limited_ramp(j):
    """Straight at the goal from rest: the speed reaches the cruise speed 8 m/s without
    overshoot, every Δa ≤ j·dt, in the continuous time-optimal time within two periods."""
    p = dict(SMOOTH, jerk_max_mps3=j)
    s = core.DroneState(p_m=np.zeros(2), heading_rad=0.0, v_mps=0.0)
    cmds, _ = _fly(_planner(p), s, (300.0, 0.0), 80)
    v = np.array([c[1] for c in cmds])
    assert v.max() <= 8.0 + 1e-9
    a = np.diff(np.concatenate([[0.0], v])) / DT
    assert np.all(np.abs(np.diff(np.concatenate([[0.0], a]))) <= j * DT + 1e-9)
    k_reach = int(np.argmax(v >= 8.0 - 1e-6))
    assert v[k_reach] >= 8.0 - 1e-6
    t_opt = _min_time_jerk_limited(8.0, A_MAX, j)
    assert t_opt - DT <= (k_reach + 1) * DT <= t_opt + 2 * DT
    assert np.all(np.abs(v[k_reach:] - 8.0) <= 1e-6)  # and it stays there


def test_turn_ramp_closed_form_from_straight_flight():
    """At 8 m/s, 90° off the goal: the turn rate ramps by exactly min(α, j_lat/v)·dt per
    period up to its peak (the ramp of turn_rate_profile, not a step)."""
    s = core.DroneState(p_m=np.zeros(2), heading_rad=math.pi / 2, v_mps=8.0)
    cmds, _ = _fly(_planner(SMOOTH), s, (300.0, 0.0), 30)
    w = np.array([c[2] for c in cmds])
    v = np.array([c[1] for c in cmds])
    dw = np.diff(np.concatenate([[0.0], w]))
    lim = np.minimum(4.0, 30.0 / np.maximum(v, 1e-6)) * DT
    assert np.all(np.abs(dw) <= lim + 1e-9)
    assert w[0] < 0.0 and abs(w[0]) == pytest.approx(lim[0], abs=1e-9)  # first step: full ramp
    assert np.all(np.abs(dw[:2]) >= 0.5 * lim[:2])  # a ramp, not a step nor a hold


def test_defaults_and_bad_values_name_the_field():
    pl = core.make_planner("uavf")
    assert pl.get_param("jerk_max_mps3") == 10.0 and pl.get_param("lateral_jerk_max_mps3") == 30.0
    for name, bad in (("jerk_max_mps3", -1.0), ("turn_accel_max_radps2", 0.0),
                      ("lateral_jerk_max_mps3", float("nan")), ("smooth_n_speeds", 0.0),
                      ("w_rough", 1e4)):
        with pytest.raises(ValueError, match=name):
            pl.set_param(name, bad)


@settings(max_examples=5, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(n=st.integers(2, 3), ang=st.floats(0.0, 2 * math.pi), spread=st.floats(0.3, 1.0),
       d=st.floats(25.0, 45.0), seed=st.integers(0, 3))
def test_smooth_set_keeps_random_pairs_and_triples_collision_free(n, ang, spread, d, seed):
    """The smooth set changes which braking-safe command is flown, never the check: drones
    converging on a common point (noisy UV ranging, UKF tracks) never touch and arrive."""
    drones = []
    for i in range(n):
        a = ang + i * spread * 2 * math.pi / n
        st_m = (d * math.cos(a), d * math.sin(a))
        drones.append(DroneSpec(id=i, start_m=st_m, goal_m=(-st_m[0], -st_m[1]),
                                heading_rad=math.atan2(-st_m[1], -st_m[0])))
    sc = Scenario(name="pair", drones=tuple(drones), t_max_s=60.0)
    m = compute_metrics(simulate(sc, "uavf", seed=seed, record_prediction_errors=False,
                                 planner_params=SMOOTH))
    assert m.collisions == 0 and m.min_gap_m > 0.0 and m.all_arrived
