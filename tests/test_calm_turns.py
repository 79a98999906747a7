"""The calm turn-rate cap and the link grace of UAVF's smooth set (docs/algorithm.md §5.16):
alone, the alignment turn is spread at most calm_omega_max_radps (lower Σω² than the full
ramp, the same arrival), a neighbour in range lifts the cap, and a cooperative drone crossing
into R2 before its first state message is no intruder (no EmergencyStop, no sharp turn in
Scenario 1), while with the grace off the transient comes back."""

from __future__ import annotations

import math

import numpy as np
import pytest

import uvswarm._core as core
from uvswarm import builtins
from uvswarm.metrics import compute_metrics, wrap_angle
from uvswarm.simulate import simulate

DT = 0.1


def _planner(params: dict) -> core.Planner:
    pl = core.make_planner("uavf")
    for k, v in params.items():
        pl.set_param(k, float(v))
    return pl


def _fly(pl, s: core.DroneState, goal, n: int, neighbours=None):
    """Closed loop with the plant's arc_step; returns the ω commands and the final state."""
    mem, w = core.PlannerMemory(), []
    for k in range(n):
        pin = core.PlanInput(t_s=k * DT, dt_s=DT, radius_m=0.5, goal_m=np.asarray(goal, float),
                             self_state=s, neighbours=neighbours or [])
        out = pl.plan(pin, mem)
        if out.status == core.PlanStatus.GoalReached:
            break
        w.append(out.omega_cmd_radps)
        nxt = core.arc_step(s, out.v_cmd_mps, out.omega_cmd_radps, DT)
        s = core.DroneState(p_m=nxt.p_m, heading_rad=nxt.heading_rad, v_mps=out.v_cmd_mps,
                            omega_radps=out.omega_cmd_radps)
    return np.array(w), s


def test_defaults_and_bad_values_name_the_field():
    pl = core.make_planner("uavf")
    assert pl.get_param("calm_omega_max_radps") == 0.3
    assert pl.get_param("calm_range_m") == 60.0 and pl.get_param("noncoop_grace_s") == 0.5
    assert pl.get_param("w_turn2") == 0.0
    for name, bad in (("calm_omega_max_radps", -0.1), ("calm_range_m", float("nan")),
                      ("calm_obstacle_range_m", 1e5), ("w_turn2", -1.0),
                      ("noncoop_grace_s", 11.0)):
        with pytest.raises(ValueError, match=name):
            pl.set_param(name, bad)


@pytest.mark.parametrize("off", [math.pi / 4, -math.pi / 2, 2.5])
def test_alone_the_alignment_turn_is_spread_within_the_calm_cap(off):
    """Alone at rest, off the goal bearing by off: the turn rate stays within the calm cap
    max(0.3, |off|/3 s) for the seed scenarios' 45° (a soft cap: for larger errors a sharper
    turn may still win B(c)), Σω² up to the arrival is lower than with the full ramp, and
    both arrive."""
    s0 = core.DroneState(p_m=np.zeros(2), heading_rad=off, v_mps=0.0)
    w_calm, s_calm = _fly(_planner({}), s0, (120.0, 0.0), 400)
    w_full, s_full = _fly(_planner({"calm_omega_max_radps": 0.0}), s0, (120.0, 0.0), 400)
    if abs(off) <= math.pi / 4 + 1e-9:
        assert np.max(np.abs(w_calm)) <= 0.3 + 1e-9 < np.max(np.abs(w_full))
        assert np.sum(w_calm ** 2) < 0.6 * np.sum(w_full ** 2)
    assert np.sum(w_calm ** 2) < np.sum(w_full ** 2)  # the turn-rate RMS is quadratic
    for s in (s_calm, s_full):  # both arrive (_fly stops at GoalReached)
        assert np.linalg.norm(np.asarray(s.p_m) - [120.0, 0.0]) <= 1.0


def _neighbour(p, v, threat=core.ThreatState.Safe, msg_age=0.0) -> core.NeighbourTrack:
    nb = core.NeighbourTrack(id=7, p_m=np.array(p, float), v_mps=np.array(v, float),
                             a_mps2=np.zeros(2), radius_m=0.5)
    nb.threat = threat
    nb.msg_age_s = msg_age
    return nb


def test_a_neighbour_in_range_lifts_the_cap():
    # 45° off at 4 m/s: the smooth set's ramp step is min(4, 30/4)·dt = 0.4 rad/s > the cap
    # max(0.3, (π/4)/3 s) = 0.3 rad/s
    s0 = core.DroneState(p_m=np.zeros(2), heading_rad=math.pi / 4, v_mps=4.0)
    far = [_neighbour((-50.0, -50.0), (0.0, 0.0))]       # Safe, 71 m away: still calm
    near = [_neighbour((-30.0, -30.0), (0.0, 0.0))]      # Safe but 42 m away: not calm
    w_far, _ = _fly(_planner({}), s0, (200.0, 0.0), 1, far)
    w_near, _ = _fly(_planner({}), s0, (200.0, 0.0), 1, near)
    assert abs(w_far[0]) <= 0.3 + 1e-9
    assert abs(w_near[0]) == pytest.approx(0.4, abs=1e-9)


def _turn_spikes(seed: int, params: dict) -> tuple[int, float]:
    r = simulate(builtins.get("scenario1"), "uavf", seed=seed, planner_params=params,
                 record_prediction_errors=False)
    act = np.asarray(r.active, bool)
    w = wrap_angle(np.diff(np.asarray(r.heading_rad), axis=0)) / r.dt_s
    stops = int(np.sum((np.asarray(r.status) == int(core.PlanStatus.EmergencyStop)) & act))
    assert compute_metrics(r).success
    return stops, float(np.max(np.abs(np.where(act[:-1], w, 0.0))))


def test_link_grace_removes_the_r2_transient_in_scenario1():
    """Seeds 6 and 7 of Scenario 1: without the grace each drone saw the other as a silent
    UV-only track for the first periods inside R2 (30 m, no state message yet), the hard
    intruder check found every straight candidate in conflict over its 8 s and the drone
    swerved at up to 4 rad/s (§5.16)."""
    with_grace = [_turn_spikes(s, {}) for s in (6, 7)]
    # §5.22's rules (the hard check at the estimate's error, its deferral) remove most of the
    # same transient on their own, so the witness switches them off as well
    without = [_turn_spikes(s, {"noncoop_grace_s": 0.0, "noncoop_estimate_sigma": 0,
                                "noncoop_defer_s": 0.0}) for s in (6, 7)]
    # 2 rad/s: half the swerve's 4 rad/s; the passing turn at ~10 m (seed 6: 1.44 rad/s for one
    # period, status Ok) is the encounter itself, not the transient at R2
    assert all(n == 0 and w_max < 2.0 for n, w_max in with_grace)
    assert any(n > 0 or w_max > 3.0 for n, w_max in without)
