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
