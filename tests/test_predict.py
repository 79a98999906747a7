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


def test_intent_falls_back_to_track_without_messages():
    """Total message loss: no intent ever arrives, so "intent" == the IMM track prediction."""
    a = simulate(parallel_lanes(), predictor="intent", loss_prob=1.0, pred_err_horizons_s=[2.0])
    b = simulate(parallel_lanes(), predictor="imm", loss_prob=1.0, pred_err_horizons_s=[2.0])
    np.testing.assert_array_equal(a.pred_err_horizon, b.pred_err_horizon)


def _turning_track(model: str) -> tuple[float, list[float]]:
    """A neighbour on a 20 m circle at 6 m/s, state messages + range-bearing for 10 s; error of
    the 2 s prediction."""
    p = core.TrackManagerParams()
    p.model = model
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
                      ("intent.omega_radps", core.Intent(omega_radps=float("inf")))):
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


def test_cli_predictor_option(tmp_path, capsys):
    from uvswarm.cli import main

    assert main(["run", "head_on", "--predictor", "bogus", "--out", str(tmp_path)]) == 2
    assert "predictor" in capsys.readouterr().err


def test_public_names():
    assert tuple(core.PREDICTORS) == PREDICTORS
    assert uvswarm.simulate is not None
