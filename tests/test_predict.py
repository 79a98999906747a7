"""Predictor choice end to end: intent prediction exact for neighbours flying what they
announce, turn-aware tracks beat CA on a turning target, bad input names the field."""

from __future__ import annotations

import math

import numpy as np
import pytest

import uvswarm
import uvswarm._core as core
from uvswarm.scenario import DroneSpec, Scenario
from uvswarm.scenario_io import ScenarioError, dumps_scenario, loads_scenario
from uvswarm.simulate import PREDICTORS, scenario_config, simulate


def parallel_lanes() -> Scenario:
    """Three cooperative drones in parallel lanes 25 m apart, already at cruise speed towards
    their goals. Under VFH+ each flies exactly straight at constant speed (its announced
    primitive); neighbours 25 m apart talk over lambda2 (< R2 = 30 m), 50 m apart only range."""
    drones = tuple(DroneSpec(id=i, start_m=(0.0, 25.0 * i), goal_m=(120.0, 25.0 * i),
                             heading_rad=0.0, speed_mps=8.0) for i in range(3))
    return Scenario(name="lanes", drones=drones, t_max_s=10.0)


def _talking_pairs(e: np.ndarray) -> np.ndarray:
    """Rows of neighbours 25 m apart whose prediction was made after the link was up (1 s)."""
    return (np.abs(e[:, 1] - e[:, 2]) == 1) & (e[:, 0] - e[:, 3] >= 1.0)


def test_intent_prediction_exact_for_neighbours_flying_their_primitive():
    r = simulate(parallel_lanes(), planner="vfh_plus", predictor="intent",
                 pred_err_horizons_s=[1.0, 2.0, 3.0])
    assert np.ptp(r.v_mps[:-1]) == 0.0 and np.max(np.abs(r.omega_radps)) == 0.0
    e = r.pred_err_horizon[_talking_pairs(r.pred_err_horizon)]
    assert len(e) > 100
    assert np.max(e[:, 4]) < 1e-6, np.max(e[:, 4])
    # the tracking-only predictors on the same run are not exact (noisy UV ranging)
    r_ca = simulate(parallel_lanes(), planner="vfh_plus", predictor="ca",
                    pred_err_horizons_s=[3.0])
    e_ca = r_ca.pred_err_horizon[_talking_pairs(r_ca.pred_err_horizon)]
    assert np.mean(e_ca[:, 4]) > 1e-3


def _worst_intent_error(states, it, t0, dt, messages):
    """Worst |predicted - flown| over messages at the periods in `messages` (stamped t0 + m dt)
    and latencies of 0-2 periods; states holds the sender's state per period."""
    worst = 0.0
    for m in messages:
        for lag in range(3):
            tr = core.predict_along_intent(states[m].p_m, states[m].heading_rad, t0 + m * dt, it,
                                           t0 + (m + lag) * dt, 3.0, dt)
            flown = np.array([x.p_m for x in states[m + lag:m + lag + len(tr.mean_m)]])
            worst = max(worst, float(np.max(np.linalg.norm(np.asarray(tr.mean_m) - flown, axis=1))))
    return worst


@pytest.mark.parametrize("v0,v_target,accel,w,turn", [(2.0, 8.0, 6.0, 1.5, 0.7),
                                                      (9.0, 0.0, 6.0, -0.9, 0.3),
                                                      (5.0, 5.0, 3.0, 0.0, 0.0)])
def test_intent_speed_plan_exact_for_a_sender_flying_it(v0, v_target, accel, w, turn):
    """A sender decides at t_v = 0.4 s: speed v0 for that period, then towards v_target by
    accel*dt per period (its own loop here, not Intent.speed_at_period), turning at w for turn
    from t_s = 0.4 s. Predicted from each later message (with latency): exact to 1e-9 m."""
    dt, t_v = 0.1, 0.4
    it = core.Intent(t_s=t_v, v_mps=v0, omega_radps=w, turn_s=turn, t_v_s=t_v,
                     v_target_mps=v_target, accel_mps2=accel)
    s = core.DroneState(p_m=np.array([3.0, -1.0]), heading_rad=0.7, v_mps=v0)
    states, v = [s], v0
    for j in range(70):
        if j > 0:
            v = min(v_target, v + accel * dt) if v_target >= v else max(v_target, v - accel * dt)
        s = core.arc_step(s, v, w if j < round(turn / dt) else 0.0, dt)
        states.append(s)
    assert _worst_intent_error(states, it, t_v, dt, range(1, 8)) < 1e-9


@pytest.mark.parametrize("w0,w,turn,alpha,v0,v_target,accel", [
    (0.0, 1.44, 0.5, 3.75, 8.0, 8.0, 0.0), (-0.6, 0.64, 0.3, 1.0, 6.0, 8.0, 6.0),
    (0.9, 0.0, 0.0, 3.75, 8.0, 0.0, 6.0), (0.2, -2.0, 1.2, 12.0, 3.0, 3.0, 0.0)])
def test_intent_ramped_turn_exact_for_a_sender_flying_it(w0, w, turn, alpha, v0, v_target, accel):
    """A sender that ramps its turn rate (UAVF's smooth set, docs §4.8): from w0 towards w by at
    most alpha*dt per period for turn seconds, then back to 0 as fast — its own loop here,
    not Intent.omega_at_period — with a speed plan. Predicted from each later message (with
    latency): exact to 1e-9 m; the same turn announced as a step is not."""
    dt, t0 = 0.1, 0.4
    it = core.Intent(t_s=t0, v_mps=v0, omega_radps=w, turn_s=turn, t_v_s=t0,
                     v_target_mps=v_target, accel_mps2=accel, omega0_radps=w0,
                     turn_accel_radps2=alpha)
    s = core.DroneState(p_m=np.array([-2.0, 5.0]), heading_rad=-2.1, v_mps=v0)
    states, v, om = [s], v0, w0
    for j in range(70):
        if j > 0:
            v = min(v_target, v + accel * dt) if v_target >= v else max(v_target, v - accel * dt)
        target = w if j < round(turn / dt) else 0.0
        om += float(np.clip(target - om, -alpha * dt, alpha * dt))
        s = core.arc_step(s, v, om, dt)
        states.append(s)
    assert _worst_intent_error(states, it, t0, dt, range(0, 8)) < 1e-9
    step = core.Intent(t_s=t0, v_mps=v0, omega_radps=w, turn_s=turn, t_v_s=t0,
                       v_target_mps=v_target, accel_mps2=accel)
    tr = core.predict_along_intent(states[0].p_m, states[0].heading_rad, t0, step, t0, 3.0, dt)
    assert np.linalg.norm(np.asarray(tr.mean_m)[-1] - states[30].p_m) > 0.1


def test_intent_falls_back_to_track_without_messages():
    """Total message loss: no intent ever arrives, so "intent" == the IMM track prediction."""
    a = simulate(parallel_lanes(), predictor="intent", loss_prob=1.0, pred_err_horizons_s=[2.0])
    b = simulate(parallel_lanes(), predictor="imm", loss_prob=1.0, pred_err_horizons_s=[2.0])
    np.testing.assert_array_equal(a.pred_err_horizon, b.pred_err_horizon)


def _turning_track(model: str) -> tuple[float, list[float]]:
    """A neighbour on a 20 m circle at 6 m/s, state messages + range-bearing for 10 s; error of
    the 2 s prediction (the plain models: no decay of acceleration and turn rate over the
    horizon, which assumes turn-then-straight manoeuvres, docs §4.7)."""
    p = core.TrackManagerParams()
    p.model = model
    p.horizon_tau_acc_s = p.horizon_tau_omega_s = 0.0
    tm = core.TrackManager(p)
    v, w, dt = 6.0, 0.3, 0.1
    rng = np.random.default_rng(1)
    truth = []
    for k in range(121):
        t = k * dt
        th = w * t
        pos = np.array([20 * math.sin(th), 20 * (1 - math.cos(th))])
        vel = v * np.array([math.cos(th), math.sin(th)])
        truth.append(pos)
        if k >= 100:
            continue
        d = pos - np.array([0.0, -30.0])
        tm.update_range_bearing(core.RangeBearingMeasurement(
            1, t, float(np.hypot(*d)) + rng.normal(0, 0.3), 0.3,
            float(math.atan2(d[1], d[0])) + rng.normal(0, 0.01), 0.01, [0.0, -30.0]))
        tm.update_state_message(core.StateMessage(sender_id=1, timestamp_s=t, p_m=pos, v_mps=vel))
    tr = tm.predict_trajectory(1, 9.9, 2.0, dt)
    err = float(np.linalg.norm(np.asarray(tr.mean_m)[-1] - truth[119]))
    return err, tm.mode_probabilities(1)


def test_turn_aware_tracks_beat_ca_on_a_circle():
    e_ca, mu_ca = _turning_track("ca")
    e_ct, mu_ct = _turning_track("ct")
    e_imm, mu_imm = _turning_track("imm")
    assert mu_ca == [] and mu_ct == [1.0] and len(mu_imm) == 2
    assert e_ct < 0.7 * e_ca and e_imm < 0.7 * e_ca, (e_ca, e_ct, e_imm)  # measured 0.52, 0.30
    assert all(0.0 <= m <= 1.0 for m in mu_imm) and abs(sum(mu_imm) - 1.0) < 1e-12
    # (measured: mu_CT ~ 3e-4 here: at 0.1 s steps the CA mode's white jerk also fits the
    # rotating acceleration; the mixture still predicts 3x better than CA alone)


@pytest.mark.parametrize("model", ["ct", "imm"])
def test_horizon_decay_fits_a_turn_then_straight_manoeuvre(model):
    """A neighbour flies straight, turns at 1.2 rad/s for 0.6 s, then straight again (the UAVF
    primitive). Predicted 3 s ahead from mid-turn, the horizon with decaying turn rate and
    acceleration (tau 0.5 s, the default) is far closer than the held-turn extrapolation, which
    keeps circling; on a straight leg both agree."""
    def track(tau: float) -> core.TrackManager:
        p = core.TrackManagerParams()
        p.model = model
        p.horizon_tau_acc_s = p.horizon_tau_omega_s = tau
        return core.TrackManager(p)
    dt, v = 0.1, 7.0
    s = core.DroneState(p_m=np.zeros(2), heading_rad=0.0, v_mps=v)
    states = [s]
    for k in range(90):
        s = core.arc_step(s, v, 1.2 if 50 <= k < 56 else 0.0, dt)
        states.append(s)
    err = {}
    for tau in (0.5, 0.0):
        tm = track(tau)
        for k in range(54):  # messages up to mid-turn (t = 5.3 s)
            x = states[k]
            tm.update_state_message(core.StateMessage(
                sender_id=1, timestamp_s=k * dt, p_m=x.p_m,
                v_mps=v * np.array([math.cos(x.heading_rad), math.sin(x.heading_rad)])))
        tr = tm.predict_trajectory(1, 5.3, 3.0, dt)
        err[tau] = float(np.linalg.norm(np.asarray(tr.mean_m)[-1] - states[83].p_m))
        straight = tm.predict_trajectory(1, 5.3, 0.0, dt)  # the current estimate: identical
        err[("now", tau)] = np.asarray(straight.mean_m)[0]
    assert err[0.5] < 0.5 * err[0.0], err
    np.testing.assert_allclose(err[("now", 0.5)], err[("now", 0.0)], atol=1e-12)


def test_uv_only_horizon_decay_applies_only_without_recent_messages():
    """horizon_tau_uv_s (docs §4.8) replaces the horizon decay of a track with no accepted
    state message within max_msg_age_s; a message track keeps horizon_tau_acc/omega_s; -1
    (default) is the previous prediction exactly."""
    def tm(tau_uv: float) -> core.TrackManager:
        p = core.TrackManagerParams()
        p.model = "imm"
        p.horizon_tau_uv_s = tau_uv
        return core.TrackManager(p)
    dt, v = 0.1, 7.0
    out = {}
    for tau_uv in (-1.0, 0.05):
        s = core.DroneState(p_m=np.zeros(2), heading_rad=0.0, v_mps=v)
        t = tm(tau_uv)
        for k in range(30):  # messages while turning, until t = 2.9 s
            t.update_state_message(core.StateMessage(
                sender_id=1, timestamp_s=k * dt, p_m=s.p_m,
                v_mps=v * np.array([math.cos(s.heading_rad), math.sin(s.heading_rad)])))
            s = core.arc_step(s, v, 0.8, dt) if k < 29 else s
        out[("msg", tau_uv)] = np.asarray(t.predict_trajectory(1, 2.9, 3.0, dt).mean_m)
        out[("uv", tau_uv)] = np.asarray(t.predict_trajectory(1, 3.6, 3.0, dt).mean_m)  # 0.7 s on
    np.testing.assert_array_equal(out[("msg", -1.0)], out[("msg", 0.05)])
    assert np.linalg.norm(out[("uv", -1.0)][-1] - out[("uv", 0.05)][-1]) > 0.5
    with pytest.raises(ValueError, match="horizon_tau_uv_s"):
        simulate(parallel_lanes(), predictor="imm", tracking__horizon_tau_uv_s=-2.0)


@pytest.mark.parametrize("pred", PREDICTORS)
def test_every_predictor_runs_scenario_toml_round_trip(pred):
    sc = parallel_lanes()
    import dataclasses

    sc = dataclasses.replace(sc, predictor=pred)
    back = loads_scenario(dumps_scenario(sc))
    assert back.predictor == pred
    r = simulate(back, t_max_s=1.0)
    assert r.scenario.predictor == pred


def test_bad_predictor_and_intent_raise_value_error_naming_the_field():
    with pytest.raises(ValueError, match="predictor"):
        simulate(parallel_lanes(), predictor="kalman")
    with pytest.raises(ValueError, match="predictor"):
        simulate(parallel_lanes(), predictor=3)
    with pytest.raises(ScenarioError, match="predictor"):
        loads_scenario(dumps_scenario(parallel_lanes()) + '\npredictor = "magic"\n')
    with pytest.raises(ValueError, match="predictor"):
        cfg = scenario_config(parallel_lanes())
        cfg["predictor"] = "nope"
        core.run_simulation(cfg)
    tm = core.TrackManager()
    for field, it in (("intent.v_mps", core.Intent(v_mps=float("nan"))),
                      ("intent.turn_s", core.Intent(v_mps=1.0, turn_s=-0.5)),
                      ("intent.omega_radps", core.Intent(omega_radps=float("inf"))),
                      ("intent.v_target_mps", core.Intent(v_target_mps=float("nan"))),
                      ("intent.v_target_mps", core.Intent(v_target_mps=-1.0)),
                      ("intent.accel_mps2", core.Intent(accel_mps2=-2.0)),
                      ("intent.accel_mps2", core.Intent(accel_mps2=float("nan"))),
                      ("intent.t_v_s", core.Intent(t_v_s=float("inf"))),
                      ("intent.turn_accel_radps2", core.Intent(turn_accel_radps2=float("nan"))),
                      ("intent.turn_accel_radps2", core.Intent(turn_accel_radps2=-1.0)),
                      ("intent.omega0_radps", core.Intent(omega0_radps=float("nan")))):
        msg = core.StateMessage(sender_id=2, timestamp_s=0.0, has_intent=True, intent=it)
        with pytest.raises(ValueError, match=field.replace(".", r"\.")):
            tm.update_state_message(msg)
    assert not tm.has(2)  # the bad message changed nothing
    with pytest.raises(ValueError, match="intent.turn_s"):
        core.predict_along_intent([0, 0], 0.0, 0.0, core.Intent(turn_s=-1.0), 0.0, 3.0, 0.1)
    with pytest.raises(ValueError, match="q_dev"):
        simulate(parallel_lanes(), intent__q_dev_m2ps3=-1.0)
    with pytest.raises(ValueError, match="model"):
        core.TrackManagerParams().model = "foo"
    for key in ("tracking__horizon_tau_acc_s", "tracking__horizon_tau_omega_s"):
        with pytest.raises(ValueError, match=key.split("__")[1]):
            simulate(parallel_lanes(), predictor="imm", **{key: -0.5})


def test_cli_predictor_option(tmp_path, capsys):
    from uvswarm.cli import main

    assert main(["run", "head_on", "--predictor", "bogus", "--out", str(tmp_path)]) == 2
    assert "predictor" in capsys.readouterr().err


def test_public_names():
    assert tuple(core.PREDICTORS) == PREDICTORS
    assert uvswarm.simulate is not None
