"""Figures of runs: trajectories with obstacles and fence zones, separation over time, UKF
prediction errors, and an animated GIF replay.

Uses matplotlib's object API with the Agg canvas (no pyplot, no global backend switch), so it
is safe in worker processes and headless machines. Every function writes one file and returns
its path.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from .metrics import separation_over_time

log = logging.getLogger(__name__)

PLANNER_LABELS = {"uavf": "UAVF", "vfh_plus": "VFH+", "vfh_star": "VFH*"}
PLANNER_COLORS = {"uavf": "tab:green", "vfh_plus": "tab:red", "vfh_star": "tab:blue"}


def _figure(width_in: float, height_in: float, layout: str | None = "constrained"):
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(width_in, height_in), layout=layout)
    FigureCanvasAgg(fig)
    return fig


def label(planner: str) -> str:
    return PLANNER_LABELS.get(planner, planner)


def _draw_obstacles(ax, scenario) -> None:
    from matplotlib.patches import Circle, Polygon

    for c in scenario.circles:
        ax.add_patch(Circle(c.center_m, c.radius_m, facecolor="0.55", edgecolor="0.2", zorder=2))
    for p in scenario.polygons:
        ax.add_patch(Polygon(np.asarray(p.vertices_m), closed=True, facecolor="0.55",
                             edgecolor="0.2", zorder=2))


def _draw_fence(ax, scenario, centres: np.ndarray, colors: Sequence) -> None:
    from matplotlib.patches import Circle

    f = scenario.fence
    for c, col in zip(centres, colors):
        for r, ls in ((f.R1_m, "-"), (f.R2_m, "--"), (f.R3_m, ":")):
            ax.add_patch(Circle(tuple(c), r, fill=False, edgecolor=col, linestyle=ls,
                                linewidth=0.8, alpha=0.6, zorder=1))


def _instant_index(result: Any, instant_s: float | None) -> int:
    t = np.asarray(result.t_s)
    if instant_s is not None:
        return int(np.argmin(np.abs(t - instant_s)))
    sep = separation_over_time(result)["min_gap_m"]
    return int(np.argmin(sep)) if np.isfinite(sep).any() else 0


def _drone_colors(n: int) -> list:
    from matplotlib import colormaps

    cmap = colormaps["tab10" if n <= 10 else "turbo"]
    return [cmap(i % 10) if n <= 10 else cmap(i / max(1, n - 1)) for i in range(n)]


def _draw_run(ax, result: Any, instant_s: float | None, show_fence: bool = True) -> None:
    sc = result.scenario
    p = np.asarray(result.p_m)
    act = np.asarray(result.active, bool)
    n = p.shape[1]
    cols = _drone_colors(n)
    _draw_obstacles(ax, sc)
    for i in range(n):
        last = np.flatnonzero(act[:, i])
        end = min(p.shape[0], (last[-1] + 2) if last.size else 1)
        ax.plot(p[:end, i, 0], p[:end, i, 1], color=cols[i], linewidth=1.3, zorder=3)
        ax.plot(*sc.drones[i].start_m, "o", color=cols[i], markersize=5, zorder=4)
        ax.plot(*result.goal_m[i], "*", color=cols[i], markersize=10, markeredgecolor="k",
                markeredgewidth=0.4, zorder=4)
    k = _instant_index(result, instant_s)
    live = act[k] if act[k].any() else np.ones(n, bool)
    if show_fence:
        _draw_fence(ax, sc, p[k, live], [c for c, ok in zip(cols, live) if ok])
    ax.plot(p[k, live, 0], p[k, live, 1], "s", color="k", markersize=3, zorder=5)
    ax.set_title(f"{label(result.planner)}  (fence at t = {result.t_s[k]:.1f} s)", fontsize=9)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.grid(True, linewidth=0.3)


def plot_trajectories(results: Sequence[Any], path: str | Path,
                      instant_s: float | None = None, show_fence: bool = True) -> Path:
    """One figure for one scenario: one panel per run (e.g. per planner), obstacles, start (o)
    and goal (*) markers, and the fence zones R1 (solid), R2 (dashed), R3 (dotted) around the
    active drones at ``instant_s`` (default: the instant of minimum separation of each run)."""
    if not results:
        raise ValueError("plot_trajectories needs at least one result")
    fig = _figure(4.2 * len(results) + 0.4, 4.6)
    axes = fig.subplots(1, len(results), squeeze=False)[0]
    for ax, r in zip(axes, results):
        _draw_run(ax, r, instant_s, show_fence)
    if show_fence:
        from matplotlib.lines import Line2D

        f = results[0].scenario.fence
        handles = [Line2D([], [], color="0.3", linestyle=ls, linewidth=0.8,
                          label=f"{name} = {r:g} m")
                   for name, r, ls in (("R1", f.R1_m, "-"), ("R2", f.R2_m, "--"),
                                       ("R3", f.R3_m, ":"))]
        axes[0].legend(handles=handles, fontsize=7, loc="best", title="fence", title_fontsize=7)
    fig.suptitle(f"{results[0].scenario.name}: trajectories (o start, * goal)", fontsize=11)
    return _save(fig, path)


def plot_separation(results: Sequence[Any], path: str | Path) -> Path:
    """Minimum surface gap (centre distance minus radius sum) over time, one line per run."""
    fig = _figure(7.0, 3.6)
    ax = fig.subplots()
    margin = results[0].scenario.safety_margin_m if results else 0.0
    for r in results:
        s = separation_over_time(r)
        ok = np.isfinite(s["min_gap_m"])
        ax.plot(s["t_s"][ok], s["min_gap_m"][ok], label=label(r.planner),
                color=PLANNER_COLORS.get(r.planner), linewidth=1.2)
    ax.axhline(0.0, color="k", linewidth=0.8, label="collision (gap 0)")
    ax.axhline(margin, color="k", linestyle="--", linewidth=0.8,
               label=f"safety margin {margin:g} m")
    ax.set_yscale("symlog", linthresh=1.0)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("min pairwise gap [m]")
    if results:
        ax.set_title(f"{results[0].scenario.name}: separation over time", fontsize=10)
    ax.legend(fontsize=8)
    ax.grid(True, linewidth=0.3)
    return _save(fig, path)


def _binned_mean(x: np.ndarray, y: np.ndarray, bins: np.ndarray):
    idx = np.digitize(x, bins) - 1
    ok = (idx >= 0) & (idx < bins.size - 1)
    sums = np.bincount(idx[ok], weights=y[ok], minlength=bins.size - 1)
    cnt = np.bincount(idx[ok], minlength=bins.size - 1)
    with np.errstate(invalid="ignore"):
        return 0.5 * (bins[1:] + bins[:-1]), sums / cnt


def plot_prediction_error(results: Sequence[Any], path: str | Path) -> Path:
    """UKF errors: (left) relative-distance error over time, (right) mean distance error versus
    prediction horizon, one line per run."""
    fig = _figure(9.0, 3.6)
    ax_t, ax_h = fig.subplots(1, 2)
    for r in results:
        col = PLANNER_COLORS.get(r.planner)
        e = np.asarray(r.pred_err, float).reshape(-1, 6)
        if e.shape[0]:
            bins = np.linspace(float(np.min(e[:, 0])), float(np.max(e[:, 0])) + 1e-9, 31)
            c, m = _binned_mean(e[:, 0], e[:, 3], bins)
            ax_t.plot(c, m, label=label(r.planner), color=col)
        h = np.asarray(r.pred_err_horizon, float).reshape(-1, 5)
        if h.shape[0]:
            hz = np.unique(h[:, 3])
            ax_h.plot(hz, [np.mean(h[h[:, 3] == z, 4]) for z in hz], "o-",
                      label=label(r.planner), color=col)
    ax_t.set_xlabel("t [s]")
    ax_t.set_ylabel("mean relative-distance error [m]")
    ax_h.set_xlabel("prediction horizon [s]")
    ax_h.set_ylabel("mean position error [m]")
    for ax in (ax_t, ax_h):
        ax.grid(True, linewidth=0.3)
        if ax.lines:
            ax.legend(fontsize=8)
    if results:
        fig.suptitle(f"{results[0].scenario.name}: UKF prediction error", fontsize=10)
    return _save(fig, path)


def animate_run(result: Any, path: str | Path, max_frames: int = 100, fps: int = 10,
                dpi: int = 60, trail_steps: int = 30) -> Path:
    """Animated GIF replay (PillowWriter). Frames are subsampled to at most ``max_frames`` so
    the file stays small (about 1 MB at the defaults)."""
    from matplotlib.animation import FuncAnimation, PillowWriter

    p = np.asarray(result.p_m)
    act = np.asarray(result.active, bool)
    T, n, _ = p.shape
    frames = np.unique(np.linspace(0, T - 1, min(max_frames, T)).round().astype(int))
    stride = max(1, math.ceil(T / max(1, frames.size)))
    fig = _figure(5.0, 5.0, layout=None)  # a layout engine per frame costs more than drawing
    ax = fig.add_axes((0.12, 0.08, 0.84, 0.84))
    _draw_obstacles(ax, result.scenario)
    cols = _drone_colors(n)
    lo = np.nanmin(p.reshape(-1, 2), axis=0) - 10.0
    hi = np.nanmax(p.reshape(-1, 2), axis=0) + 10.0
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_aspect("equal")
    for i in range(n):
        ax.plot(*result.goal_m[i], "*", color=cols[i], markersize=8)
    trails = [ax.plot([], [], color=cols[i], linewidth=1.0)[0] for i in range(n)]
    dots = ax.scatter(p[0, :, 0], p[0, :, 1], c=cols, s=18, zorder=5)
    title = ax.set_title("")

    def update(k: int):
        k0 = max(0, k - trail_steps * stride)
        for i, tr in enumerate(trails):
            tr.set_data(p[k0:k + 1, i, 0], p[k0:k + 1, i, 1])
        dots.set_offsets(p[k])
        dots.set_alpha(None)
        dots.set_sizes(np.where(act[k], 18, 6))
        title.set_text(f"{result.scenario.name} / {label(result.planner)}  "
                       f"t = {result.t_s[k]:.1f} s")
        return [*trails, dots, title]

    anim = FuncAnimation(fig, update, frames=frames, blit=False)
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    anim.save(out, writer=PillowWriter(fps=fps), dpi=dpi)
    log.info("wrote %s (%d frames, %.0f kB)", out, frames.size, out.stat().st_size / 1e3)
    return out


def _save(fig, path: str | Path, dpi: int = 120) -> Path:
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=dpi)
    log.info("wrote %s", out)
    return out


def plot_horizon_error_by_predictor(rows: Sequence[Any], path: str | Path) -> Path:
    """Mean (line) and 95th-percentile (dashed) neighbour position error against the
    prediction horizon, one colour per predictor, one panel per scenario.

    ``rows``: :func:`uvswarm.prediction_report.prediction_rows` output."""
    scen = sorted({r["scenario"] for r in rows})
    fig = _figure(4.2 * max(1, len(scen)), 3.6)
    axes = np.atleast_1d(fig.subplots(1, max(1, len(scen))))
    colors = {"ca": "tab:gray", "ct": "tab:blue", "imm": "tab:green", "intent": "tab:red"}
    for ax, sc in zip(axes, scen):
        for r in (r for r in rows if r["scenario"] == sc):
            hz = sorted(float(h) for h in r["horizons"])
            if not hz:
                continue
            mean = [r["horizons"][str(h)]["mean_m"] for h in hz]
            p95 = [r["horizons"][str(h)]["p95_m"] for h in hz]
            col = colors.get(r["predictor"])
            ax.plot(hz, mean, "o-", color=col, label=f"{r['predictor']} ({r['planner']})")
            ax.plot(hz, p95, "--", color=col, linewidth=0.8)
        ax.set_title(sc, fontsize=9)
        ax.set_xlabel("prediction horizon [s]")
        ax.set_ylabel("position error [m] (— mean, -- p95)")
        ax.grid(True, linewidth=0.3)
        if ax.lines:
            ax.legend(fontsize=7)
    return _save(fig, path)
