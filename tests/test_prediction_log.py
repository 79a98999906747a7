"""The opt-in record of the neighbour predictions each planner used (prediction_log.hpp,
uvswarm.predictions): exact against the simulator's own error rows, on the line for a
straight-flying intruder, quadratic for the CA predictor, off by default with bit-identical
runs, independent of threads, capped explicitly, saved and loaded, bad values rejected."""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest
from uvswarm import _core, builtins
from uvswarm.predictions import bytes_per_row
from uvswarm.resultio import load_npz, save_npz
from uvswarm.scenario import DroneSpec, Scenario
from uvswarm.simulate import scenario_config, simulate

PREDICTORS = ("ca", "ct", "imm", "intent")


def intruder_scene() -> Scenario:
    """A cooperative drone flying east; a non-cooperative intruder 30 m to its left flying a
    straight line y = 30 m at a constant 3 m/s (heading exactly at its goal: never turns)."""
    return Scenario(
        name="line_intruder",
        drones=(DroneSpec(id=0, start_m=(0.0, 0.0), goal_m=(200.0, 0.0), heading_rad=0.0),
                DroneSpec(id=1, start_m=(-20.0, 30.0), goal_m=(400.0, 30.0), heading_rad=0.0,
                          speed_mps=3.0, cooperative=False)),
        t_max_s=25.0, bounds_m=(-60.0, -60.0, 460.0, 90.0))


def _truth_at(r, drone_id: int, t: np.ndarray) -> np.ndarray:
    """True positions of one drone at times t (on the sample grid), NaN past the run."""
    col = r.index_of(drone_id)
    k = np.rint(t / r.dt_s).astype(int)
    out = np.full((t.size, 2), np.nan)
    ok = k < r.n_samples
    out[ok] = r.p_m[k[ok], col]
    return out


def test_off_by_default_and_bit_identical_when_on():
    sc = builtins.get("scenario2")
    cfg = scenario_config(sc, "uavf", 3, 1)
    off = _core.run_simulation(cfg)
    assert "predictions" not in off
    on = _core.run_simulation({**cfg, "record_predictions_every": 1})
    for key in ("p_m", "heading_rad", "v_mps", "omega_radps", "threat", "status", "pred_err",
                "pred_err_horizon", "event_t_s", "event_kind", "event_value"):
        assert np.array_equal(off[key], on[key], equal_nan=True), key
    assert on["predictions"]["t_s"].size > 100
    assert simulate(sc, seed=3).predictions is None


@pytest.mark.parametrize("predictor", PREDICTORS)
def test_record_is_what_the_error_rows_saw(predictor):
    """pred_err_horizon compares the planner's prediction at the horizon with the truth one
    horizon later; pred_err compares the track estimate (= sample 0 for the UKF predictors):
    the recorded rows must reproduce both exactly (same trajectories, ids and times)."""
    r = simulate(builtins.get("scenario2"), predictor=predictor, record_predictions_every=1)
    p = r.predictions
    h = float(r.scenario.horizon_s)
    assert p.offset_s[0] == 0.0 and p.offset_s[-1] == pytest.approx(h)
    key = {(round(t / r.dt_s), o, g): i
           for i, (t, o, g) in enumerate(zip(p.t_s, p.observer, p.target))}
    rows = r.pred_err_horizon[np.isclose(r.pred_err_horizon[:, 3], h)]
    assert rows.shape[0] > 50
    for t, o, g, _, err in rows:
        i = key[(round((t - h) / r.dt_s), int(o), int(g))]
        truth = _truth_at(r, int(g), np.array([t]))[0]
        assert np.linalg.norm(p.mean_m[i, -1] - truth) == pytest.approx(err, abs=1e-9)
    if predictor == "intent":  # sample 0 is along the announced primitive, not the track
        return
    for t, o, g, err, _, _ in r.pred_err:
        i = key[(round(t / r.dt_s), int(o), int(g))]
        truth = _truth_at(r, int(g), np.array([t]))[0]
        assert np.linalg.norm(p.mean_m[i, 0] - truth) == pytest.approx(err, abs=1e-6)


def test_predictions_of_a_straight_line_intruder_lie_on_its_line():
    r = simulate(intruder_scene(), predictor="ca", noisy=False, record_predictions_every=2)
    p = r.predictions
    sel = (p.observer == 0) & (p.target == 1)
    assert sel.sum() > 40
    t0 = p.t_s[sel].min()
    late = sel & (p.t_s >= t0 + 4.0)  # the UKF has converged on exact range and bearing
    m = p.mean_m[late]  # (R, S, 2)
    assert np.abs(m[..., 1] - 30.0).max() < 0.2  # cross-track: on the line y = 30 m
    truth = np.stack([_truth_at(r, 1, p.t_s[late] + o) for o in p.offset_s], axis=1)
    ok = np.isfinite(truth[..., 0])
    along = np.abs(m[..., 0] - truth[..., 0])[ok]
    assert along.max() < 0.25  # measured 0.06 m at 3 m/s over the 3 s horizon
    assert np.median(np.abs(m[:, -1, 0] - m[:, 0, 0]) - 3.0 * p.offset_s[-1]) < 0.3
    # CA: the mean is exactly quadratic in the offset (x + v o + a o^2 / 2)
    V = np.vander(p.offset_s, 3)
    for i in np.flatnonzero(sel)[::5]:
        coef, *_ = np.linalg.lstsq(V, p.mean_m[i], rcond=None)
        assert np.abs(V @ coef - p.mean_m[i]).max() < 1e-6
    # covariances: symmetric, PSD, growing over the horizon (process noise accumulates)
    c = p.cov_m2[sel]
    assert np.allclose(c, np.swapaxes(c, -1, -2), atol=1e-12)
    assert np.linalg.eigvalsh(0.5 * (c + np.swapaxes(c, -1, -2))).min() > -1e-9
    s = p.sigma_m()[sel]
    assert np.all(s[:, -1] >= s[:, 0])


def test_decimation_samples_and_threads():
    sc = builtins.get("scenario2")
    r1 = simulate(sc, record_predictions_every=3, record_predictions_samples=5)
    p = r1.predictions
    k = np.rint(p.t_s / r1.dt_s).astype(int)
    assert np.all(k % 3 == 0) and np.all(np.diff(p.t_s) >= 0) and p.every_steps == 3
    n = round(sc.horizon_s / sc.dt_s)  # offsets: round-half-up of j n / (S - 1) steps
    assert np.allclose(p.offset_s, np.floor(np.arange(5) * n / 4 + 0.5) * sc.dt_s)
    assert p.mean_m.shape == (p.n_rows, 5, 2) and p.cov_m2.shape == (p.n_rows, 5, 2, 2)
    assert set(np.unique(p.observer)) <= {d.id for d in sc.drones if d.cooperative}
    assert np.all(p.observer != p.target)
    r2 = simulate(sc, threads=2, record_predictions_every=3, record_predictions_samples=5)
    for f in ("t_s", "observer", "target", "mean_m", "cov_m2"):
        assert np.array_equal(getattr(p, f), getattr(r2.predictions, f)), f


def test_cap_stops_recording_explicitly_and_keeps_a_prefix():
    sc = builtins.get("scenario2")
    full = simulate(sc, record_predictions_every=1).predictions
    cap_mb = 0.02
    with pytest.warns(RuntimeWarning, match="record_predictions_max_mb"):
        part = simulate(sc, record_predictions_every=1, record_predictions_max_mb=cap_mb)
    q = part.predictions
    assert q.truncated and not full.truncated
    assert q.n_rows * bytes_per_row(7) <= cap_mb * 2**20
    assert np.all(q.t_s < q.truncated_at_s)
    prefix = full.t_s < q.truncated_at_s
    assert np.array_equal(full.mean_m[prefix], q.mean_m)
    # the next step would not have fitted
    nxt = full.t_s == q.truncated_at_s
    assert (q.n_rows + nxt.sum()) * bytes_per_row(7) > cap_mb * 2**20


def test_saved_runs_keep_predictions_and_old_files_still_load(tmp_path):
    sc = builtins.get("head_on")
    r = simulate(sc, record_predictions_every=4)
    back = load_npz(save_npz(r, tmp_path / "with.npz"))
    for f in ("offset_s", "t_s", "observer", "target", "mean_m", "cov_m2"):
        assert np.array_equal(getattr(back.predictions, f), getattr(r.predictions, f)), f
    assert back.predictions.every_steps == 4 and math.isnan(back.predictions.truncated_at_s)
    old = save_npz(simulate(sc), tmp_path / "old.npz")  # the format before predictions
    with np.load(old) as z:
        assert not any(f.startswith("predictions") for f in z.files)
    assert load_npz(old).predictions is None


@pytest.mark.parametrize("bad, field", [
    ({"record_predictions_every": -1}, "record_predictions_every"),
    ({"record_predictions_every": 2.5}, "record_predictions_every"),
    ({"record_predictions_every": 1, "record_predictions_samples": 1},
     "record_predictions_samples"),
    ({"record_predictions_every": 1, "record_predictions_samples": 32},
     "record_predictions_samples"),
    ({"record_predictions_max_mb": 0.0}, "record_predictions_max_mb"),
    ({"record_predictions_max_mb": float("nan")}, "record_predictions_max_mb"),
    ({"record_predictions_max_mb": 1e-7}, "record_predictions_max_mb"),
    ({"record_predictions_max_mb": 1e9}, "record_predictions_max_mb"),
])
def test_bad_recording_options_name_the_field(bad, field):
    sc = builtins.get("head_on")
    with pytest.raises(ValueError, match=field):
        _core.validate_sim_config({**scenario_config(sc), **bad})
    with pytest.raises(ValueError, match=field):
        simulate(sc, **bad)


def test_short_horizon_does_not_reject_a_run_that_records_nothing():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        r = simulate(builtins.get("head_on"), horizon_s=0.3, t_max_s=2.0)
    assert r.predictions is None
    with pytest.raises(ValueError, match=r"record_predictions_samples = 7 \(allowed: \[2, 4\]"):
        simulate(builtins.get("head_on"), horizon_s=0.3, t_max_s=2.0,
                 record_predictions_every=1)
