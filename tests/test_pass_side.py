"""UAVF's pass-side memory (docs/algorithm.md §5.25): at the first head-on conflict the side
and the own half of the lateral offset are fixed and held until the closest approach, so the
side no longer follows the track noise. w_pass_side = 0 restores the planner before the rule;
the witnesses below fail with it."""

from __future__ import annotations

import math

import numpy as np
import pytest

import uvswarm._core as core
from uvswarm.campaign_spec import encounter_sim_seed, load_spec
from uvswarm.encounters import generate
from uvswarm.metrics import compute_metrics
from uvswarm.simulate import simulate

DT = 0.1
OFF = {"w_pass_side": 0.0}


def test_defaults_and_bad_values():
    pl = core.make_planner("uavf")
    assert pl.get_param("w_pass_side") == 1.0
    assert pl.get_param("pass_offset_m") == 2.0
    assert pl.get_param("pass_engage_s") == 3.0
    assert pl.get_param("pass_cos_max") == -0.5
    for name, bad in (("w_pass_side", -1.0), ("w_pass_side", 1e4), ("w_pass_side", math.nan),
                      ("pass_offset_m", 0.0), ("pass_offset_m", 101.0),
                      ("pass_engage_s", 0.0), ("pass_engage_s", 61.0),
                      ("pass_engage_s", math.inf), ("pass_cos_max", -1.5),
                      ("pass_cos_max", 1.01)):
        with pytest.raises(ValueError, match=name):
            pl.set_param(name, bad)
    assert pl.get_param("w_pass_side") == 1.0  # a rejected value changes nothing
    pl.set_param("pass_cos_max", 1.0)
    assert pl.get_param("pass_cos_max") == 1.0


def _uv_track(p: np.ndarray, v: np.ndarray, sig_p: float, sig_v: float) -> core.NeighbourTrack:
    """A UV-only track (no message yet: the head-on pair beyond R2) with a straight prediction
    whose covariance grows like the estimate's error."""
    pred = core.extrapolate_constant_acceleration(p, v, np.zeros(2), 0.0, 3.0, DT)
    t = np.arange(len(pred.mean_m)) * DT
    pred.cov_m2 = np.array([np.eye(2) * (sig_p + sig_v * x) ** 2 for x in t])
    return core.NeighbourTrack(id=7, p_m=p, v_mps=v, a_mps2=np.zeros(2), radius_m=0.5,
                               prediction=pred, threat=core.ThreatState.PotentialDanger,
                               msg_age_s=math.inf, pos_cov_m2=np.eye(2) * sig_p ** 2,
                               vel_cov_m2ps2=np.eye(2) * sig_v ** 2)


def _fly_head_on(params: dict, seed: int, n_steps: int = 22,
                 obstacles: core.Obstacles | None = None):
    """The own drone (8 m/s along +x, goal 120 m ahead) closes on a drone flying straight at it
    from 47 m (closing 16 m/s: the conflict is entering the 3 s horizon), seen through a track
    whose lateral position (1-sigma 1.4 m) and velocity (0.4 m/s) errors are AR(1) noise; the
    own state integrates the commands. Returns the own lateral position after every period
    (and, with obstacles, also the smallest clearance of the own body from them)."""
    pl = core.make_planner("uavf")
    for k, v in params.items():
        pl.set_param(k, float(v))
    rng = np.random.default_rng(seed)
    p, h, v, om = np.zeros(2), 0.0, 8.0, 0.0
    q, e, mem, ys, clear = np.array([47.0, 0.0]), np.zeros(2), core.PlannerMemory(), [], math.inf
    for k in range(n_steps):
        e = 0.8 * e + 0.6 * rng.normal(0.0, 1.0, 2)  # unit stationary variance
        nb = _uv_track(q + np.array([0.0, 1.4 * e[0]]), np.array([-8.0, 0.4 * e[1]]), 1.4, 0.4)
        own = core.DroneState(p_m=p, heading_rad=h, v_mps=v, omega_radps=om)
        pin = core.PlanInput(t_s=k * DT, dt_s=DT, radius_m=0.5, goal_m=np.array([120.0, 0.0]),
                             self_state=own, neighbours=[nb], self_id=0, obstacles=obstacles)
        out = pl.plan(pin, mem)
        v, om = out.v_cmd_mps, out.omega_cmd_radps
        h += om * DT
        p = p + v * DT * np.array([math.cos(h), math.sin(h)])
        q = q + np.array([-8.0 * DT, 0.0])
        ys.append(p[1])
        if obstacles is not None:
            clear = min(clear, obstacles.signed_distance(p) - 0.5)
    return np.array(ys) if obstacles is None else (np.array(ys), clear)


def test_side_is_held_under_noisy_tracks():
    """Twelve noise draws of the same head-on geometry: with the rule every run keeps right
    (never more than 0.3 m left of its line, > 2 m right at the end: the side fixed at the
    first conflict holds whatever the noise says later); without it the side follows the noise
    (both sides occur — two drones deciding like this independently is the dance of §5.22)."""
    on = [_fly_head_on({}, s) for s in range(12)]
    assert all(y.max() <= 0.3 and y[-1] < -2.0 for y in on)
    off = [_fly_head_on(OFF, s)[-1] for s in range(12)]
    assert min(off) < -2.0 and max(off) > 2.0


def test_held_side_yields_when_blocked():
    """The rule is soft: with a static obstacle where the right pass would go, the drone of
    the noisy head-on above passes on the left, clear of the obstacle, in every noise draw
    (the held side only adds a constant to every left candidate's score)."""
    obs = core.Obstacles(circles=[core.CircleObstacle(np.array([14.0, -6.0]), 5.0)])
    for s in range(6):
        ys, clear = _fly_head_on({}, s, n_steps=30, obstacles=obs)
        assert ys[-1] > 2.0 and clear > 2.0


def _fair_head_on(index: int, params: dict | None = None):
    spec = load_spec("fair")
    sc = generate("head_on", index, spec.seed, **spec.families["head_on"][1])
    res = simulate(sc, "uavf", seed=encounter_sim_seed("head_on", index, spec.seed),
                   record_prediction_errors=False, planner_params=params or {})
    return compute_metrics(res)


@pytest.mark.parametrize("index", [8, 17])
def test_fair_head_on_turns_less(index):
    """Two fair head-on encounters whose pair danced before (turn-rate RMS 0.27 / 0.30 rad/s
    with the rule off; 0.05 / 0.12 with it): below 0.15 rad/s with the rule, above 0.2 without,
    both arrive without contact and more than 2 m apart."""
    on, off = _fair_head_on(index), _fair_head_on(index, OFF)
    assert on.success and off.success and on.collisions == 0
    assert on.min_gap_m > 2.0
    assert on.turn_rate_rms_radps < 0.15 < 0.2 < off.turn_rate_rms_radps
