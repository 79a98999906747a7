"""`uvswarm replay`: one self-contained HTML file (no network: no external src/href), whose
data is the run's, rendered by headless Chromium (Debian package ``chromium``, listed in
scripts/apt-packages.txt) into a screenshot that is not blank and changes with the frame."""

from __future__ import annotations

import json
import re
import shutil
import subprocess

import numpy as np
import pytest
from PIL import Image
from test_metrics_synth import demo_result
from uvswarm import builtins
from uvswarm.cli import main
from uvswarm.replay_html import replay_data, write_replay
from uvswarm.resultio import save_npz

BROWSERS = ("chromium", "chromium-browser", "google-chrome", "chrome")


def _data_of(page: str) -> dict:
    m = re.search(r'<script id="data" type="application/json">(.*?)</script>', page, re.S)
    assert m, "no inline data block"
    return json.loads(m.group(1))


def test_page_is_self_contained_and_carries_the_run(tmp_path):
    r = demo_result(seed=4)
    page = write_replay(r, tmp_path / "r.html").read_text(encoding="utf-8")
    assert not re.search(r"""(src|href)\s*=\s*["']?(https?:)?//""", page)
    assert "<script src" not in page and "@import" not in page and "<link" not in page
    d = _data_of(page)
    T, n = r.p_m.shape[:2]
    assert d["n"] == n and d["seed"] == 4 and len(d["t_s"]) == T
    assert np.allclose(np.array(d["p_m"], float).reshape(T, n, 2), r.p_m, atol=0.005)
    assert d["threat"] == [int(v) for v in np.asarray(r.threat).ravel()]
    assert d["fence_m"] == [r.scenario.fence.R1_m, r.scenario.fence.R2_m, r.scenario.fence.R3_m]
    # the horizon error per frame and observer is the mean of pred_err_horizon rows at that t
    h = np.asarray(r.pred_err_horizon)
    k = int(np.argmin(np.abs(r.t_s - h[0, 0])))
    obs = int(h[0, 1])
    rows = h[(np.abs(h[:, 0] - r.t_s[k]) <= 0.05 + 1e-9) & (h[:, 1] == obs)]
    assert d["horizon_err_m"][k * n + obs] == pytest.approx(rows[:, 4].mean(), abs=0.006)


def test_decimation_keeps_first_and_last_frame():
    r = demo_result()
    d = replay_data(r, max_frames=10)
    assert len(d["t_s"]) == 10 and d["t_s"][0] == 0.0
    assert d["t_s"][-1] == pytest.approx(float(r.t_s[-1]), abs=0.005)


def test_script_end_tag_in_a_name_cannot_break_out(tmp_path):
    from dataclasses import replace

    r = demo_result()
    r.scenario = replace(r.scenario, name="x</script><b>")
    page = write_replay(r, tmp_path / "x.html").read_text(encoding="utf-8")
    assert _data_of(page)["scenario"] == "x</script><b>"
    assert "<title>uvswarm replay: x&lt;/script&gt;&lt;b&gt;" in page


def _browser() -> str:
    for b in BROWSERS:
        if shutil.which(b):
            return b
    raise AssertionError("no headless Chromium found: install the Debian package 'chromium' "
                         "(scripts/apt-packages.txt; make deps)")


def _shot(page, png, frag: str) -> np.ndarray:
    cmd = [_browser(), "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
           "--no-first-run", "--disable-extensions", f"--user-data-dir={png.parent / 'prof'}",
           "--window-size=1200,760", "--virtual-time-budget=5000", f"--screenshot={png}",
           page.as_uri() + frag]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=180, check=False)
    assert png.is_file(), f"no screenshot (exit {p.returncode}): {p.stderr[-2000:]}"
    return np.asarray(Image.open(png).convert("RGB")).astype(int)


def test_headless_chromium_renders_a_non_blank_replay(tmp_path):
    sc = builtins.get("scenario2")
    from test_metrics_synth import fake_simulate

    r = fake_simulate(sc, "uavf", 0)
    save_npz(r, tmp_path / "result.npz")
    assert main(["replay", str(tmp_path)]) == 0
    page = tmp_path / "replay.html"
    late = _shot(page, tmp_path / "late.png", "#frame=%d" % (r.t_s.size - 1))
    early = _shot(page, tmp_path / "early.png", "#frame=0")
    canvas = late[40:720, 10:700]  # the canvas area (680 px square under the heading)
    colours = {tuple(c) for c in canvas.reshape(-1, 3)[::7]}
    assert canvas.std() > 20 and len(colours) > 50, "the canvas looks blank"
    # drone 0's colour (#1f77b4) is drawn: trail and marker
    blue = np.all(np.abs(canvas - [31, 119, 180]) < 30, axis=2)
    assert blue.sum() > 100
    # the frame in the address changes the picture (trails grow): the script ran
    assert np.abs(late - early).sum(axis=2).astype(bool).sum() > 2000


# ---------------------------------------------------------------- recorded predictions
def _dom(page, frag: str, tmp) -> str:
    cmd = [_browser(), "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
           "--disable-extensions", f"--user-data-dir={tmp / 'prof'}",
           "--virtual-time-budget=5000", "--dump-dom", page.as_uri() + frag]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=180, check=False).stdout


def _footer(dom: str) -> str:
    m = re.search(r'<footer id="foot">(.*?)</footer>', dom, re.S)
    assert m, "no footer in the rendered page"
    return m.group(1)


def test_recorded_predictions_are_drawn_per_observer(tmp_path):
    """`uvswarm run` records predictions for a small swarm; the page draws them (pixels
    change with the layer off, fewer trajectories for one observer) and drops the footer's
    'not stored' remark."""
    from uvswarm.resultio import load_npz

    run = tmp_path / "run"
    assert main(["run", "scenario2", "--out", str(run)]) == 0
    r = load_npz(run / "result.npz")
    p = r.predictions
    assert p is not None and p.every_steps == 1  # 3 drones: auto rule records every step
    assert main(["replay", str(run)]) == 0
    page = run / "replay.html"
    d = _data_of(page.read_text(encoding="utf-8"))["pred"]
    # the instant with the most rows; the page's rows there are the Result's
    times, counts = np.unique(p.t_s, return_counts=True)
    t_star = float(times[np.argmax(counts)])
    ti = int(np.argmin(np.abs(np.array(d["times"]) - t_star)))
    rows = np.flatnonzero(np.isclose(p.t_s, t_star))
    assert d["start"][ti + 1] - d["start"][ti] == rows.size
    S = p.offset_s.size
    mean = np.array(d["mean"], float).reshape(-1, S, 2)[d["start"][ti]:d["start"][ti + 1]]
    assert np.allclose(mean, p.mean_m[rows], atol=0.006)
    frag = "#t=%.1f" % t_star
    on = _shot(page, tmp_path / "on.png", frag)
    off = _shot(page, tmp_path / "off.png", frag + "&pred=0")
    # below the canvas' caption lines (the layer's caption alone changes ~1000 px)
    changed = np.abs(on - off).sum(axis=2)[100:720, 10:700] > 30
    assert changed.sum() > 2000, "the prediction layer draws nothing"
    obs = int(p.observer[rows[0]])
    dom = _dom(page, frag + "&obs=%d" % obs, tmp_path)
    n_rows = int(re.search(r'data-prediction-rows="(\d+)"', dom).group(1))
    n_one = int(re.search(r'data-predictions="(\d+)"', dom).group(1))
    assert n_rows == rows.size
    assert n_one == int((p.observer[rows] == obs).sum()) < n_rows  # one of several observers
    foot = _footer(dom)
    assert "Not in the result" not in foot and "Predicted trajectories: recorded" in foot


def test_page_without_predictions_has_no_layer():
    assert replay_data(demo_result())["pred"] is None  # the footer then says what is missing


def test_page_keeps_every_mth_decision_above_the_row_cap():
    from uvswarm.replay_html import _predictions
    from uvswarm.simulate import simulate

    r = simulate(builtins.get("scenario2"), record_predictions_every=1)
    full = _predictions(r, [int(i) for i in r.ids])
    cut = _predictions(r, [int(i) for i in r.ids], max_rows=200)
    assert full["stride"] == 1 and len(full["obs"]) == r.predictions.n_rows
    assert cut["stride"] >= 2 and len(cut["obs"]) <= 200 + 6
    assert len(cut["start"]) == len(cut["times"]) + 1 and cut["start"][-1] == len(cut["obs"])
    assert cut["every_s"] == pytest.approx(cut["stride"] * r.dt_s)


def test_run_records_predictions_by_rule():
    import argparse

    from uvswarm.cli import UserError, _prediction_recording
    from uvswarm.predictions import AUTO_BUDGET_ROWS, AUTO_MAX_DRONES

    def ns(mode, every=None):
        return argparse.Namespace(predictions=mode, predictions_every=every)

    small, big = builtins.get("scenario2"), builtins.get("circle_swap_64")
    assert len(big.drones) > AUTO_MAX_DRONES
    assert _prediction_recording(ns("auto"), small)["record_predictions_every"] == 1
    assert _prediction_recording(ns("auto"), big) == {}
    assert _prediction_recording(ns("off"), small) == {}
    opts = _prediction_recording(ns("on"), big)
    n, steps = len(big.drones), round(big.t_max_s / big.dt_s) + 1
    every = opts["record_predictions_every"]
    assert steps / every * n * (n - 1) <= AUTO_BUDGET_ROWS + n * (n - 1)
    assert steps / (every - 1) * n * (n - 1) > AUTO_BUDGET_ROWS  # the smallest such period
    assert _prediction_recording(ns("on", 7), big)["record_predictions_every"] == 7
    with pytest.raises(UserError, match="--predictions-every"):
        _prediction_recording(ns("off", 3), small)


def test_replay_resimulates_a_run_saved_without_predictions(tmp_path, capsys):
    from test_metrics_synth import fake_simulate
    from uvswarm.simulate import simulate

    sc = builtins.get("scenario2")
    save_npz(simulate(sc, seed=2, latency_s=0.2), tmp_path / "old" / "result.npz")
    assert main(["replay", str(tmp_path / "old")]) == 0
    assert "re-simulated with predictions" in capsys.readouterr().err
    d = _data_of((tmp_path / "old" / "replay.html").read_text(encoding="utf-8"))["pred"]
    direct = simulate(sc, seed=2, latency_s=0.2, record_predictions_every=1).predictions
    assert len(d["obs"]) == direct.n_rows
    assert np.allclose(np.array(d["mean"], float).reshape(direct.mean_m.shape), direct.mean_m,
                       atol=0.006, equal_nan=True)
    assert main(["replay", str(tmp_path / "old"), "--predictions", "off",
                 "--out", str(tmp_path / "off.html")]) == 0
    assert _data_of((tmp_path / "off.html").read_text(encoding="utf-8"))["pred"] is None
    # a run the simulator does not reproduce (synthetic): nothing is invented
    save_npz(fake_simulate(sc, "uavf", 0), tmp_path / "fake" / "result.npz")
    capsys.readouterr()
    assert main(["replay", str(tmp_path / "fake")]) == 0
    assert "did not reproduce the saved trajectories" in capsys.readouterr().err
    assert _data_of((tmp_path / "fake" / "replay.html").read_text(encoding="utf-8"))["pred"] is None
