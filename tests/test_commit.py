"""UAVF plan commitment (docs/algorithm.md §5.9): a clear plan is continued with its original
start time, the flown path is the announced primitive (predict_along_intent is its oracle), an
unsafe or out-of-date continuation is dropped, and commit = 0 decides afresh every period."""

from __future__ import annotations

import math

import numpy as np
import pytest

import uvswarm._core as core
from uvswarm.builtins import get as builtin
from uvswarm.metrics import compute_metrics
from uvswarm.simulate import simulate

DT = 0.1


def _planner(mode: int) -> core.Planner:
    pl = core.make_planner("uavf")
    pl.set_param("commit", float(mode))
    return pl


def _start() -> core.DroneState:
    # at cruise speed, 40 degrees off the goal bearing: the first primitive turns
    return core.DroneState(p_m=np.zeros(2), heading_rad=math.radians(40.0), v_mps=8.0)


def _pin(t: float, s: core.DroneState, nbs: list | None = None) -> core.PlanInput:
    pin = core.PlanInput(t_s=t, dt_s=DT, radius_m=0.5, goal_m=np.array([200.0, 0.0]),
                         self_state=s)
    if nbs:
        pin.neighbours = nbs
    return pin


def _fly(pl: core.Planner, n: int, mem: core.PlannerMemory):
    s, states, outs = _start(), [], []
    for k in range(n):
        out = pl.plan(_pin(k * DT, s), mem)
        states.append(s)
        outs.append((out, mem.commit_t_s, mem.commit_omega_radps, mem.commit_turn_s))
        nxt = core.arc_step(s, out.v_cmd_mps, out.omega_cmd_radps, DT)
        s = core.DroneState(p_m=nxt.p_m, heading_rad=nxt.heading_rad, v_mps=out.v_cmd_mps,
                            omega_radps=out.omega_cmd_radps)
    return states, outs


def test_free_flight_plan_is_continued_with_its_original_start_time_and_flown_exactly():
    # the intent format announces a step turn profile: exact only for the seed's candidates
    # (the smooth set of §5.13 ramps its turns, so it is switched off here)
    mem = core.PlannerMemory()
    pl = _planner(2)
    pl.set_param("jerk_max_mps3", 0.0)
    states, outs = _fly(pl, 30, mem)
    first, t_s, w, turn = outs[0]
    assert not first.diag.continued and abs(w) > 0.1 and t_s == 0.0 and turn > 0.0
    kept = [o for o, *_ in outs[1:]]
    assert sum(o.diag.continued for o in kept) >= 25  # a clear plan is not re-decided
    run = next(i for i, o in enumerate(kept) if not o.diag.continued) if not all(
        o.diag.continued for o in kept) else len(kept)
    assert all(t == 0.0 for _, t, _, _ in outs[:run + 1])  # the original stamp, not re-stamped
    # turn at w for `turn` seconds, then straight: what was announced is what was flown
    n = run + 1
    tr = core.predict_along_intent(states[0].p_m, states[0].heading_rad, 0.0,
                                   core.Intent(t_s=0.0, v_mps=8.0, omega_radps=w, turn_s=turn),
                                   0.0, (n - 1) * DT, DT)
    flown = np.array([s.p_m for s in states[:n]])
    assert np.max(np.linalg.norm(np.asarray(tr.mean_m) - flown, axis=1)) < 1e-9


def test_smooth_ramped_plan_is_announced_with_its_ramp_and_flown_exactly():
    """The smooth set (§5.13) ramps its turns: the committed primitive's ramp (omega0 and the
    turn acceleration d_omega_step / dt) announced in the intent (docs §4.8) predicts the flown
    path exactly while the plan is continued; the same turn announced as a step (the previous
    format) does not."""
    mem = core.PlannerMemory()
    pl = _planner(2)
    # a lone drone is calm (§5.16): the calm cap would turn it at 0.3 rad/s with no ramp to see
    pl.set_param("calm_omega_max_radps", 0.0)
    s, states, outs, ramp0 = _start(), [], [], None
    for k in range(30):
        out = pl.plan(_pin(k * DT, s), mem)
        states.append(s)
        outs.append(out)
        if k == 0:
            ramp0 = (mem.commit_omega_radps, mem.commit_turn_s, mem.commit_omega0_radps,
                     mem.commit_d_omega_step)
        nxt = core.arc_step(s, out.v_cmd_mps, out.omega_cmd_radps, DT)
        s = core.DroneState(p_m=nxt.p_m, heading_rad=nxt.heading_rad, v_mps=out.v_cmd_mps,
                            omega_radps=out.omega_cmd_radps)
    states.append(s)
    w, turn, w0, d_omega = ramp0
    assert not outs[0].diag.continued and abs(w) > 0.1 and 0.0 < d_omega < 1.0
    run = next((i for i, o in enumerate(outs[1:]) if not o.diag.continued), len(outs) - 1)
    assert run >= 3  # the plan is continued for a while (then re-timed by a fresh candidate)
    speeds = [o.v_cmd_mps for o in outs[:run + 1]]
    assert np.ptp(speeds) == 0.0, speeds  # the speed is held at cruise here
    n = run + 2  # states 0 .. run + 1: every period flown on the first plan
    ramp = core.Intent(t_s=0.0, v_mps=speeds[0], omega_radps=w, turn_s=turn, omega0_radps=w0,
                       turn_accel_radps2=d_omega / DT)
    tr = core.predict_along_intent(states[0].p_m, states[0].heading_rad, 0.0, ramp, 0.0,
                                   (n - 1) * DT, DT)
    flown = np.array([x.p_m for x in states[:n]])
    assert np.max(np.linalg.norm(np.asarray(tr.mean_m) - flown, axis=1)) < 1e-9
    step = core.Intent(t_s=0.0, v_mps=speeds[0], omega_radps=w, turn_s=turn)
    ts = core.predict_along_intent(states[0].p_m, states[0].heading_rad, 0.0, step, 0.0,
                                   (n - 1) * DT, DT)
    assert np.max(np.linalg.norm(np.asarray(ts.mean_m) - flown, axis=1)) > 0.1


def test_commit_zero_decides_afresh_every_period():
    mem = core.PlannerMemory()
    _, outs = _fly(_planner(0), 15, mem)
    assert not any(o.diag.continued for o, *_ in outs)
    assert [t for _, t, _, _ in outs] == pytest.approx([k * DT for k in range(15)])


def test_mode_one_commits_only_while_a_neighbour_threatens():
    mem = core.PlannerMemory()
    _, outs = _fly(_planner(1), 10, mem)
    assert not any(o.diag.continued for o, *_ in outs)


def _intruder(threat: core.ThreatState, p: tuple[float, float]) -> core.NeighbourTrack:
    nb = core.NeighbourTrack(id=7, p_m=np.array(p), v_mps=np.array([-8.0, 0.0]),
                             a_mps2=np.zeros(2), radius_m=0.5)
    nb.threat = threat
    nb.msg_age_s = 0.0
    return nb


def test_new_threat_or_blocked_continuation_is_dropped():
    pl = _planner(2)
    mem = core.PlannerMemory()
    s = core.DroneState(p_m=np.zeros(2), heading_rad=0.0, v_mps=8.0)
    pl.plan(_pin(0.0, s), mem)          # straight at the goal: a clear plan
    s1 = core.arc_step(s, 8.0, 0.0, DT)
    s1 = core.DroneState(p_m=s1.p_m, heading_rad=s1.heading_rad, v_mps=8.0)
    assert pl.plan(_pin(DT, s1), mem).diag.continued
    # a cooperative neighbour now head-on 12 m ahead: a new threat drops the plan
    s2 = core.arc_step(s1, 8.0, 0.0, DT)
    s2 = core.DroneState(p_m=s2.p_m, heading_rad=s2.heading_rad, v_mps=8.0)
    out = pl.plan(_pin(2 * DT, s2, [_intruder(core.ThreatState.Emergency, (13.6, 0.0))]), mem)
    assert not out.diag.continued
    assert not mem.commit_valid or mem.commit_t_s == pytest.approx(2 * DT)  # a new plan, new stamp
    # the straight continuation into the closing neighbour is not what it flies
    assert abs(out.omega_cmd_radps) > 0.0 or out.v_cmd_mps < 8.0


def test_bad_commit_parameters_name_the_field():
    pl = core.make_planner("uavf")
    with pytest.raises(ValueError, match="commit"):
        pl.set_param("commit", 3.0)
    with pytest.raises(ValueError, match="commit_margin"):
        pl.set_param("commit_margin", -0.1)


def test_committed_uavf_head_on_stays_safe():
    r = simulate(builtin("head_on"), planner="uavf", seed=0, predictor="intent",
                 planner_params={"commit": 2})
    m = compute_metrics(r)
    assert m.success and m.collisions == 0 and m.min_gap_m > 0.0
