"""UAVF's close-range rule at rest (issue 9, docs/algorithm.md §5.26, close_range.hpp).

Was (safety campaign, 20 % loss + 200 ms latency, circle_swap_00018_s0 on ed40f6b, §5.24): two
drones at rest in EmergencyStop 0.3 m apart; one crept at 0.6 m/s into the other because its
track of the other was off by more than the gap, so "out of the braking tube" pointed into the
real drone. Now a drone that can stop within the period never commands a chord with a component
towards the position its own UV range+bearing measures for a close neighbour.

Oracles: the plant's own arc step (the distance to each measured position after the period) and
the closed loop of two planners with exact states but biased tracks; the simulator cases are the
random close starts of §5.19 that touched under 20 % loss + 200 ms latency without the rule."""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from uvswarm import _core as uv
from uvswarm.metrics import compute_metrics
from uvswarm.simulate import simulate

sys.path.insert(0, str(Path(__file__).parent))
from test_dense_liveness import _close_start  # noqa: E402  (the §5.19 generator)

DT = 0.1
SIG_B = 0.02  # bearing sigma of the default UV sensor [rad]


def _track(i, true_p, obs_p, track_p, v=(0.0, 0.0), sig_p=0.1, sig_v=0.3, age=0.3, rng=None):
    """A cooperative track of drone i estimated at track_p, with the exact UV fix of true_p."""
    r = np.asarray(true_p, float) - np.asarray(obs_p, float)
    rng_m, brg = float(np.linalg.norm(r)), math.atan2(r[1], r[0])
    if rng is not None:  # a noisy fix at the sensor's sigmas
        rng_m += 0.005 * rng.standard_normal()
        brg += SIG_B * rng.standard_normal()
    tp, vv = np.asarray(track_p, float), np.asarray(v, float)
    pred = uv.extrapolate_constant_acceleration(tp, vv, np.zeros(2), 0.0, 3.0, DT)
    return uv.NeighbourTrack(
        id=i, p_m=tp, v_mps=vv, a_mps2=np.zeros(2), radius_m=0.5, prediction=pred,
        threat=uv.ThreatState.Emergency, msg_age_s=age, pos_cov_m2=np.eye(2) * sig_p ** 2,
        vel_cov_m2ps2=np.eye(2) * sig_v ** 2, uv_age_s=0.0, uv_range_m=rng_m,
        uv_bearing_rad=brg, uv_range_sigma_m=0.005, uv_bearing_sigma_rad=SIG_B)


def _plan(rule, self_state, goal, tracks, t=0.0, mem=None, self_id=0):
    pl = uv.make_planner("uavf")
    pl.set_param("close_range", rule)
    pin = uv.PlanInput(t_s=t, dt_s=DT, self_state=self_state, radius_m=0.5,
                       goal_m=np.asarray(goal, float), limits=uv.KinematicLimits(),
                       neighbours=tracks, self_id=self_id)
    return pl.plan(pin, mem if mem is not None else uv.PlannerMemory())


def _closing(self_state, out, true_p):
    """How much the period's own motion (the plant's arc step) shortens the distance to true_p."""
    nxt = uv.arc_step(self_state, out.v_cmd_mps, out.omega_cmd_radps, DT)
    p = np.asarray(true_p, float)
    return float(np.linalg.norm(self_state.p_m - p) - np.linalg.norm(nxt.p_m - p))


@pytest.mark.parametrize("track_p,heading", [((-0.2, 0.0), 0.0), ((-0.2, 0.0), 0.5),
                                             ((0.0, -1.0), 0.0), ((0.8, 0.8), -1.0)])
def test_regression_at_rest_the_command_never_closes_the_measured_gap(track_p, heading):
    """Drone at rest, the neighbour 1.3 m away (gap 0.3 m) at +x as measured, its track off by
    0.8-1.5 m (more than the gap): without the rule the fallback creeps at 0.6 m/s towards it."""
    s = uv.DroneState(p_m=np.zeros(2), heading_rad=heading)
    true_p = (1.3, 0.0)
    nb = [_track(1, true_p, s.p_m, track_p)]
    off = _plan(0, s, (30.0, 0.0), nb)
    on = _plan(1, s, (30.0, 0.0), nb)
    assert _closing(s, off, true_p) > 0.02  # the regression: it moves into the neighbour
    assert _closing(s, on, true_p) <= 1e-12
    assert on.status == off.status  # same mode (EmergencyStop here): only the command differs


def _pair_biased(d0, bias_ang, bias_mag, rule, steps=200):
    """Two planners in closed loop, exact states and exact UV fixes, at rest d0 apart facing
    each other, each goal behind the other; each track of the other off by bias_mag, rotated by
    bias_ang from the line of sight (a track worse than the gap, as under loss and latency)."""
    u = np.array([1.0, 0.0])
    ps = [-0.5 * d0 * u, 0.5 * d0 * u]
    goals = [ps[0] + 30 * u, ps[1] - 30 * u]
    sts = [uv.DroneState(p_m=ps[0].copy(), heading_rad=0.0),
           uv.DroneState(p_m=ps[1].copy(), heading_rad=math.pi)]
    mems = [uv.PlannerMemory(), uv.PlannerMemory()]
    seps = []
    for k in range(steps):
        outs = []
        for i in range(2):
            b = sts[1 - i]
            r = b.p_m - sts[i].p_m
            a = math.atan2(r[1], r[0]) + bias_ang
            tp = b.p_m + bias_mag * np.array([math.cos(a), math.sin(a)])
            nb = _track(1 - i, b.p_m, sts[i].p_m, tp, v=b.velocity(), sig_v=0.5)
            outs.append(_plan(rule, sts[i], goals[i], [nb], t=k * DT, mem=mems[i], self_id=i))
        for i in range(2):
            sts[i] = uv.arc_step(sts[i], outs[i].v_cmd_mps, outs[i].omega_cmd_radps, DT)
        seps.append(float(np.linalg.norm(sts[0].p_m - sts[1].p_m)))
    return np.array(seps)


@pytest.mark.parametrize("d0,bias_ang", [(1.2, 0.0), (1.2, 0.79), (1.3, 0.79)])
def test_regression_pair_at_rest_with_tracks_off_by_more_than_the_gap(d0, bias_ang):
    """Without the rule the pair touches (centre distance < 1.0 m: 0.82 / 0.98 / 0.98 m); with
    it the distance never falls below the start and both pass each other within 20 s (no freeze:
    the turn in place of close_range_turn points a held drone where it may move)."""
    off = _pair_biased(d0, bias_ang, 1.0, 0)
    on = _pair_biased(d0, bias_ang, 1.0, 1)
    assert off.min() < 1.0
    assert on.min() >= d0 - 1e-9
    assert on[-1] > 30.0


@pytest.mark.parametrize("k", [177, 226, 267])
def test_regression_close_start_under_loss_and_latency(k):
    """Random close starts of §5.19 (pairs and triples 1.1-2 m apart, at rest) that touched
    under 20 % loss + 200 ms latency before the rule (gaps -0.175 / -0.011 / -0.020 m): each
    drone crept towards a neighbour whose track was still off by more than the gap."""
    m = compute_metrics(simulate(_close_start(k), "uavf", seed=k, record_prediction_errors=False,
                                 loss_prob=0.2, latency_s=0.2))
    assert m.collisions == 0 and m.min_gap_m > 0.0
    assert m.all_arrived


@st.composite
def _close_scene(draw):
    """Own drone nearly at rest, 1-3 neighbours within the rule's smallest band (measured gap
    0-0.24 m), tracks off by up to 1.5 m in any direction, any goal."""
    heading = draw(st.floats(-math.pi, math.pi))
    v0 = draw(st.sampled_from([0.0, 0.0, 0.2, 0.6]))
    s = uv.DroneState(p_m=np.zeros(2), heading_rad=heading, v_mps=v0)
    n = draw(st.integers(1, 3))
    rng = np.random.default_rng(draw(st.integers(0, 2 ** 31)))
    tracks, trues = [], []
    for i in range(n):
        brg, gap = draw(st.floats(-math.pi, math.pi)), draw(st.floats(0.0, 0.24))
        p = (1.0 + gap) * np.array([math.cos(brg), math.sin(brg)])
        off = rng.uniform(0.0, 1.5) * np.array([math.cos(a := rng.uniform(-math.pi, math.pi)),
                                                 math.sin(a)])
        tracks.append(_track(i + 1, p, s.p_m, p + off, v=rng.normal(0.0, 0.5, 2),
                             sig_p=rng.uniform(0.05, 0.4), sig_v=rng.uniform(0.05, 1.0),
                             age=rng.uniform(0.0, 0.6), rng=rng))
        trues.append(p)
    ga = draw(st.floats(-math.pi, math.pi))
    goal = draw(st.floats(3.0, 40.0)) * np.array([math.cos(ga), math.sin(ga)])
    return s, goal, tracks


@settings(max_examples=60, deadline=None)
@given(_close_scene())
def test_property_at_rest_no_component_towards_a_close_measurement(scene):
    s, goal, tracks = scene
    out = _plan(1, s, goal, tracks)
    nxt = uv.arc_step(s, out.v_cmd_mps, out.omega_cmd_radps, DT)
    d = nxt.p_m - s.p_m
    for nb in tracks:  # the measured positions, not the tracks
        u = np.array([math.cos(nb.uv_bearing_rad), math.sin(nb.uv_bearing_rad)])
        assert float(d @ u) <= 1e-12
        m = nb.uv_range_m * u
        assert np.linalg.norm(nxt.p_m - m) >= np.linalg.norm(s.p_m - m) - 1e-12


def test_close_range_parameters_and_fix_fields_are_checked():
    pl = uv.make_planner("uavf")
    assert pl.get_param("close_range") == 1.0
    for name, bad in [("close_range", 2), ("close_band_min_m", -0.1), ("close_k_sigma", 11.0),
                      ("close_k_bearing", float("nan"))]:
        with pytest.raises(ValueError, match=name):
            pl.set_param(name, bad)
    pl.set_param("close_band_min_m", 1.0)
    with pytest.raises(ValueError, match="close_band_max_m"):
        pl.set_param("close_band_max_m", 0.5)  # below the smallest band
    s = uv.DroneState(p_m=np.zeros(2))
    for field, bad in [("uv_age_s", float("nan")), ("uv_age_s", -1.0), ("uv_range_m", 0.0),
                       ("uv_bearing_rad", float("inf")), ("uv_bearing_sigma_rad", -0.1)]:
        nb = _track(1, (1.3, 0.0), s.p_m, (1.3, 0.0))
        setattr(nb, field, bad)
        with pytest.raises(ValueError, match=field):
            _plan(1, s, (30.0, 0.0), [nb])
    nb = _track(1, (1.3, 0.0), s.p_m, (1.3, 0.0))
    nb.uv_age_s, nb.uv_range_m = math.inf, 0.0  # no fix: the other fields are not read
    _plan(1, s, (30.0, 0.0), [nb])
