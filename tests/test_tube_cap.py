"""The braking tube's reach cap and the Emergency replanning at its onset (docs/algorithm.md
§5.18, issue 13).

Was (merged tree, Scenario 2 seeds 3, 4, 7): a neighbour whose last state message is 4-6 s old
(tracked by UV only, 60-70 m away, 1-sigma position error 10-20 m, velocity error 13 m/s) got a
braking tube whose radius grew with the velocity error to more than its distance; every
candidate touched it, both drones of the pair took the braking fallback (EmergencyStop) at
once, swerved at 1.44 rad/s and turned back (S2 turn-rate RMS 0.151 against 0.127 without).
The tube is now capped by the reach of any braking drone within the limits from the k-sigma
disc of the estimate, which contains every position the tube is meant to cover."""

from __future__ import annotations

import math

import numpy as np
import pytest

import uvswarm._core as core
from uvswarm import builtins
from uvswarm.simulate import simulate

DT = 0.1


def _planner(**params: float) -> core.Planner:
    pl = core.make_planner("uavf")
    for k, v in params.items():
        pl.set_param(k, float(v))
    return pl


def test_defaults_and_bad_values_name_the_field():
    pl = core.make_planner("uavf")
    assert pl.get_param("tube_reach_cap") == 1.0 and pl.get_param("emergency_onset") == 1.0
    for name, bad in (("tube_reach_cap", 2.0), ("tube_reach_cap", -1.0),
                      ("emergency_onset", 3.0), ("emergency_onset", float("nan"))):
        with pytest.raises(ValueError, match=name):
            pl.set_param(name, bad)


def _stale_track(p_own: np.ndarray, dist_m: float, sig_p: float, sig_v: float) -> core.NeighbourTrack:
    """A neighbour last heard 4.6 s ago, dist_m away, with the errors of a UV-only track."""
    p = p_own + np.array([dist_m, 0.0])
    v = np.array([-1.0, 4.9])
    pred = core.extrapolate_constant_acceleration(p, v, np.zeros(2), 0.0, 3.0, DT)
    return core.NeighbourTrack(id=1, p_m=p, v_mps=v, a_mps2=np.zeros(2), radius_m=0.5,
                               prediction=pred, threat=core.ThreatState.PotentialDanger,
                               msg_age_s=4.6, pos_cov_m2=np.eye(2) * sig_p ** 2,
                               vel_cov_m2ps2=np.eye(2) * sig_v ** 2)


@pytest.mark.parametrize("dist_m,sig_p,sig_v", [(64.7, 12.7, 13.2), (60.0, 9.5, 13.2),
                                                 (73.0, 16.5, 13.6)])
def test_stale_far_track_no_longer_blocks_every_candidate(dist_m, sig_p, sig_v):
    """The S2 seed-7 state: flying at 8 m/s, goal 50 m ahead, the stale track abeam. Uncapped,
    no candidate is braking-safe (the tube is wider than the distance); capped, the drone flies
    on (a drone 64 m away cannot reach the own braking path within the 2 s of the manoeuvre
    even from the edge of its 2-sigma disc)."""
    own = core.DroneState(p_m=np.array([0.0, 0.0]), heading_rad=math.pi / 2, v_mps=8.0)
    goal = np.array([0.0, 50.0])
    nb = _stale_track(own.p_m, dist_m, sig_p, sig_v)
    out = {}
    for cap in (0, 1):
        pin = core.PlanInput(t_s=0.0, dt_s=DT, radius_m=0.5, goal_m=goal, self_state=own,
                             neighbours=[nb])
        out[cap] = _planner(tube_reach_cap=cap).plan(pin, core.PlannerMemory())
    assert out[0].status == core.PlanStatus.EmergencyStop   # the phantom: every option touches
    assert out[1].status == core.PlanStatus.Ok
    assert abs(out[1].omega_cmd_radps) < 0.2 and out[1].v_cmd_mps >= 7.5


def test_cap_keeps_a_close_stale_track_binding():
    """The cap only removes what no braking drone within the limits can reach: a stale track
    4 m away on a crossing course (small errors) still makes straight flight braking-unsafe."""
    own = core.DroneState(p_m=np.array([0.0, 0.0]), heading_rad=0.0, v_mps=8.0)
    p = np.array([4.0, -2.0])
    v = np.array([0.0, 8.0])
    pred = core.extrapolate_constant_acceleration(p, v, np.zeros(2), 0.0, 3.0, DT)
    nb = core.NeighbourTrack(id=1, p_m=p, v_mps=v, a_mps2=np.zeros(2), radius_m=0.5,
                             prediction=pred, threat=core.ThreatState.Emergency, msg_age_s=4.6,
                             pos_cov_m2=np.eye(2) * 0.5 ** 2, vel_cov_m2ps2=np.eye(2) * 2.0 ** 2)
    pin = core.PlanInput(t_s=0.0, dt_s=DT, radius_m=0.5, goal_m=np.array([100.0, 0.0]),
                         self_state=own, neighbours=[nb])
    for cap in (0, 1):
        out = _planner(tube_reach_cap=cap).plan(pin, core.PlannerMemory())
        assert out.v_cmd_mps < 8.0 - 0.5 or abs(out.omega_cmd_radps) > 0.5  # it must act


@pytest.mark.parametrize("seed", [3, 4])
def test_scenario2_no_braking_fallback_against_far_stale_tracks(seed):
    """Closed loop (the simulator, its trackers and links): with the cap no decision is an
    EmergencyStop while every other drone is more than 40 m away; without it the phantom
    comes back in these seeds."""
    sc = builtins.get("scenario2")
    counts = {}
    for cap in (0, 1):
        r = simulate(sc, "uavf", seed=seed, planner_params={"tube_reach_cap": cap})
        d = np.linalg.norm(r.p_m[:, :, None, :] - r.p_m[:, None, :, :], axis=-1)
        d[:, np.arange(d.shape[1]), np.arange(d.shape[1])] = np.inf
        far = d.min(axis=2) > 40.0
        counts[cap] = int(np.sum((r.status == int(core.PlanStatus.EmergencyStop)) & far))
        assert r.all_arrived
    assert counts[1] == 0
    assert counts[0] > 0


def _emergency_track(i: int, t: float) -> core.NeighbourTrack:
    p, v = np.array([40.0 - 8.0 * t, 3.0 * i]), np.array([-8.0, 0.0])
    pred = core.extrapolate_constant_acceleration(p, v, np.zeros(2), t, 3.0, DT)
    return core.NeighbourTrack(id=i, p_m=p, v_mps=v, a_mps2=np.zeros(2), radius_m=0.5,
                               prediction=pred, threat=core.ThreatState.Emergency, msg_age_s=0.1,
                               pos_cov_m2=np.eye(2) * 0.01, vel_cov_m2ps2=np.eye(2) * 0.01)


@pytest.mark.parametrize("onset", [0, 1])
def test_emergency_replans_at_its_onset(onset):
    """diag.replanned (the §5.2 immediate replanning) on the first decision with a neighbour in
    Emergency, again when another one becomes Emergency or after a gap in the decisions; with
    emergency_onset 0 at every decision while one is in Emergency."""
    pl = _planner(emergency_onset=onset)
    mem = core.PlannerMemory()
    own = core.DroneState(p_m=np.array([0.0, 0.0]), heading_rad=0.0, v_mps=8.0)
    seen = []
    times = [0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.9]   # gap before the last one
    for k, t in enumerate(times):
        nbs = [_emergency_track(0, t)] + ([_emergency_track(1, t)] if k >= 4 else [])
        pin = core.PlanInput(t_s=t, dt_s=DT, radius_m=0.5, goal_m=np.array([100.0, 0.0]),
                             self_state=own, neighbours=nbs)
        seen.append(bool(pl.plan(pin, mem).diag.replanned))
    if onset:
        assert seen == [True, False, False, False, True, False, True]
    else:
        assert all(seen)
