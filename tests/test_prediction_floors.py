"""Oracle floors of the horizon error (docs/algorithm.md §4.8): perfect-knowledge extrapolation
is exact for the model a trajectory follows and not for the others (closed-form circle and
braking line), and the perfect intent is exact for senders that fly what they announce."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from uvswarm.prediction_floors import FLOORS, extrapolate, floor_rows, floor_runs
from uvswarm.prediction_report import prediction_rows, render_prediction_table
from uvswarm.scenario import DroneSpec, Scenario
from uvswarm.simulate import simulate

DT = 0.1


def _fake(p: np.ndarray, th: np.ndarray, v: np.ndarray, w: np.ndarray) -> SimpleNamespace:
    T = p.shape[0]
    return SimpleNamespace(p_m=p[:, None, :], heading_rad=th[:, None], v_mps=v[:, None],
                           omega_radps=w[:, None], dt_s=DT, ids=np.array([4]),
                           t_s=DT * np.arange(T), intent_log=None)


def _rows(T: int, horizons=(1.0, 2.0, 3.0)) -> np.ndarray:
    """pred_err_horizon rows of observer 9 predicting target 4 (error column unused)."""
    return np.array([[DT * k, 9, 4, h, -1.0] for h in horizons
                     for k in range(int(round(h / DT)) + 1, T)], float)


def test_circle_is_exact_for_ctrv_and_ctra_not_for_ca():
    R, v, T = 12.0, 6.0, 120
    w = v / R
    t = DT * np.arange(T)
    th = 0.3 + w * t
    p = np.stack([R * np.sin(th), -R * np.cos(th)], axis=1)  # centre at the origin
    res = _fake(p, th, np.full(T, v), np.full(T, w))
    fr = floor_rows(res, _rows(T), ("ca", "ctrv", "ctra", "ctra_decay", "best"))
    assert np.max(fr["ctrv"][:, 4]) < 1e-3 and np.max(fr["ctra"][:, 4]) < 1e-3
    assert np.max(fr["best"][:, 4]) < 1e-3
    h3 = np.isclose(fr["ca"][:, 3], 3.0)
    # CA holds the acceleration vector: on a circle it is off by metres after 3 s
    assert np.mean(fr["ca"][h3, 4]) > 1.0
    assert np.mean(fr["ctra_decay"][h3, 4]) > 1.0  # the decayed turn opens the circle


def test_braking_line_is_exact_for_ca_and_ctra_until_rest():
    T, v0, a = 60, 9.0, -1.5
    t = DT * np.arange(T)
    x = v0 * t + 0.5 * a * t ** 2  # continuous braking, before rest (t < 6 s)
    p = np.stack([x, np.zeros(T)], axis=1)
    res = _fake(p, np.zeros(T), v0 + a * t, np.zeros(T))
    fr = floor_rows(res, _rows(T - 1, (1.0, 2.0)), ("ca", "ctrv", "ctra"))
    # the backward-difference acceleration is exact for linear speed
    assert np.max(fr["ca"][:, 4]) < 1e-6
    assert np.max(fr["ctra"][:, 4]) < 1e-3
    assert np.mean(fr["ctrv"][np.isclose(fr["ctrv"][:, 3], 2.0), 4]) > 2.9  # |a| t²/2 = 3 m


def test_perfect_intent_is_exact_for_straight_lanes_and_rows_keep_their_pairs():
    drones = tuple(DroneSpec(id=i, start_m=(0.0, 25.0 * i), goal_m=(120.0, 25.0 * i),
                             heading_rad=0.0, speed_mps=8.0) for i in range(3))
    r = simulate(Scenario(name="lanes", drones=drones, t_max_s=8.0), planner="vfh_plus",
                 predictor="intent", pred_err_horizons_s=[1.0, 2.0])
    assert r.intent_log is not None and r.intent_log.shape == (len(r.t_s), 3, 10)
    fr = floor_rows(r, r.pred_err_horizon)
    assert set(fr) == set(FLOORS)
    assert len(fr["intent_perfect"]) == len(r.pred_err_horizon)
    for f in FLOORS:
        assert np.max(fr[f][:, 4]) < 1e-6, f
        np.testing.assert_array_equal(fr[f][:, :4], r.pred_err_horizon[:, :4])
    # the reproduce table's floor rows (§4.8): labelled by the run, every pair set, no outcome
    runs = floor_runs({"scenario": "lanes", "planner": "vfh_plus", "predictor": "intent"}, r)
    rows = prediction_rows(runs)
    assert [x["predictor"] for x in rows] == ["intent run, floor: best extrapolation",
                                              "intent run, floor: perfect intent"]
    assert all("outcome" not in x and "horizons_within_R2" in x for x in rows)
    assert "floor: perfect intent" in "\n".join(render_prediction_table(rows))
    r.intent_log = None
    assert floor_runs({"scenario": "lanes", "planner": "vfh_plus", "predictor": "intent"}, r) == []


def test_bad_model_and_missing_intent_log_raise_value_error():
    res = _fake(np.zeros((5, 2)), np.zeros(5), np.ones(5), np.zeros(5))
    with pytest.raises(ValueError, match="model"):
        extrapolate(res, "singer", 3)
    with pytest.raises(ValueError, match="intent_log"):
        floor_rows(res, _rows(5, (0.2,)), ("intent_perfect",))
    assert math.isfinite(float(extrapolate(res, "ctra", 2)[4, 0, 1, 0]))
