"""Figures a reader understands without the code: every trajectory panel on the same axis
limits covering every run, the scenario bounds drawn, a legend naming each drone, the seed in
every title, the separation axis starting at 0 (no empty negative half), the horizon panel
over every recorded horizon, and a GIF with axes, legend and trails that outlive arrival."""

from __future__ import annotations


import numpy as np
import pytest
from PIL import Image
from test_metrics_synth import demo_result, fake_simulate
from uvswarm import builtins, plots
from uvswarm.plot_frame import flown_extent, shared_limits


@pytest.fixture
def figs(monkeypatch):
    """Captures each Figure plots would save (and still writes it)."""
    got = []
    real = plots._save

    def keep(fig, path, dpi=120):
        got.append(fig)
        return real(fig, path, dpi=60)

    monkeypatch.setattr(plots, "_save", keep)
    return got


def _runs():
    sc = builtins.get("scenario1")
    rs = [fake_simulate(sc, p, 3) for p in ("vfh_plus", "vfh_star", "uavf")]
    rs[0].p_m = rs[0].p_m.copy()
    rs[0].p_m[:, 0, 1] += np.linspace(0.0, 400.0, rs[0].t_s.size)  # one run flies far away
    return rs


def test_trajectory_panels_share_limits_bounds_legend_and_seed(tmp_path, figs):
    rs = _runs()
    plots.plot_trajectories(rs, tmp_path / "t.png")
    fig = figs[-1]
    axes = [a for a in fig.axes if a.get_title()]
    assert len(axes) == 3
    lims = {(a.get_xlim(), a.get_ylim()) for a in axes}
    assert len(lims) == 1
    (x0, x1), (y0, y1) = lims.pop()
    for r in rs:  # every run and the bounds lie inside the common limits
        e = flown_extent(r)
        assert x0 <= e[0] and e[2] <= x1 and y0 <= e[1] and e[3] <= y1
    bx0, by0, bx1, by1 = rs[0].scenario.bounds_m
    for a in axes:  # the bounds rectangle is on every panel
        rects = [p for p in a.patches if type(p).__name__ == "Rectangle"]
        assert any(np.allclose(p.get_xy(), (bx0, by0)) and p.get_width() == bx1 - bx0
                   for p in rects)
    texts = [t.get_text() for lg in fig.legends for t in lg.get_texts()]
    assert "drone 0" in texts and "drone 1" in texts and "scenario bounds" in texts
    assert "seed 3" in fig.get_suptitle()


def test_shared_limits_are_square_and_cover_all():
    rs = _runs()
    (x0, x1), (y0, y1) = shared_limits(rs)
    assert x1 - x0 == pytest.approx(y1 - y0)
    ext = np.array([flown_extent(r) for r in rs])
    assert x0 < ext[:, 0].min() and x1 > ext[:, 2].max() and y1 > ext[:, 3].max()


def test_separation_axis_starts_at_zero_without_collisions(tmp_path, figs):
    from uvswarm.metrics import separation_over_time

    rs = [demo_result("uavf", 3), demo_result("vfh_plus", 3)]
    assert np.nanmin(separation_over_time(rs[0])["min_gap_m"]) > 0.0
    plots.plot_separation(rs, tmp_path / "s.png")
    ax = figs[-1].axes[0]
    assert ax.get_ylim()[0] == 0.0 and "seed 3" in ax.get_title()


def test_separation_axis_shows_a_collision(tmp_path, figs):
    from test_metrics_synth import crossing_pair

    r = crossing_pair(0.2)  # centres 0.2 m apart: gap < 0
    plots.plot_separation([r], tmp_path / "c.png")
    lo = figs[-1].axes[0].get_ylim()[0]
    assert lo < 0.0


def test_horizon_panel_draws_every_horizon(tmp_path, figs):
    r = demo_result(seed=2)  # four horizons 0.5, 1, 2, 3 s
    plots.plot_prediction_error([r], tmp_path / "u.png")
    ax_h = figs[-1].axes[1]
    xs = ax_h.lines[0].get_xdata()
    assert list(xs) == [0.5, 1.0, 2.0, 3.0]
    h = np.asarray(r.pred_err_horizon)
    assert ax_h.lines[0].get_ydata()[2] == pytest.approx(h[h[:, 3] == 2.0, 4].mean())
    assert "seed 2" in figs[-1].get_suptitle()


def test_single_horizon_is_a_bar_per_planner(tmp_path, figs):
    rs = [demo_result(p, 1) for p in ("uavf", "vfh_star")]
    for r in rs:
        r.pred_err_horizon = r.pred_err_horizon[r.pred_err_horizon[:, 3] == 3.0]
    plots.plot_prediction_error(rs, tmp_path / "u1.png")
    ax_h = figs[-1].axes[1]
    assert len(ax_h.patches) == 2 and "3 s" in ax_h.get_xlabel()


def test_gif_is_large_with_trails_that_stay_after_arrival(tmp_path):
    r = demo_result()  # drone 0 arrives at step 110 of 120
    seen = []
    f = plots.animate_run(r, tmp_path / "a.gif", max_frames=12,
                          progress=lambda k, n: seen.append((k, n)))
    im = Image.open(f)
    assert im.size == (640, 512) and im.n_frames == 12
    assert seen[-1] == (12, 12) and len(seen) == 12
    im.seek(im.n_frames - 1)
    last = np.asarray(im.convert("RGB")).astype(int)
    blue = np.all(np.abs(last - [31, 119, 180]) < 40, axis=2)  # drone 0's trail (tab:blue)
    assert blue.sum() > 150, "the arrived drone's trail vanished"


def test_horizon_error_figure_states_the_seeds(tmp_path, figs):
    """The predictor figure of `uvswarm reproduce` names its seeds like every other figure."""
    hz = {"1.0": {"mean_m": 1.0, "p95_m": 2.0}, "2.0": {"mean_m": 2.0, "p95_m": 4.0}}
    rows = [{"scenario": "scenario1", "planner": "uavf", "predictor": q, "horizons": hz,
             "seeds": [0, 1]} for q in ("ca", "intent")]
    plots.plot_horizon_error_by_predictor(rows, tmp_path / "h.png")
    assert "seeds 0, 1" in figs[-1].get_suptitle()
