"""Figures of runs: trajectories with obstacles and fence zones, separation over time, UKF
prediction errors, and an animated GIF replay.

Uses matplotlib's object API with the Agg canvas (no pyplot, no global backend switch), so it
is safe in worker processes and headless machines. Every function writes one file and returns
its path.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from .metrics import separation_over_time
from .plot_frame import drone_colors, drone_handles, draw_bounds, seed_text, shared_limits

log = logging.getLogger(__name__)

PLANNER_LABELS = {"uavf": "UAVF", "vfh_plus": "VFH+", "vfh_star": "VFH*", "orca": "ORCA"}
PLANNER_COLORS = {"uavf": "tab:green", "vfh_plus": "tab:red", "vfh_star": "tab:blue",
                  "orca": "tab:purple"}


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
    return drone_colors(n)


def _draw_run(ax, result: Any, instant_s: float | None, show_fence: bool = True,
              limits: tuple | None = None) -> None:
    sc = result.scenario
    p = np.asarray(result.p_m)
    act = np.asarray(result.active, bool)
    n = p.shape[1]
    cols = _drone_colors(n)
    draw_bounds(ax, sc)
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
    if limits is not None:
        ax.set_xlim(*limits[0])
        ax.set_ylim(*limits[1])
        ax.set_aspect("equal", adjustable="box")
    else:
        ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.grid(True, linewidth=0.3)


def plot_trajectories(results: Sequence[Any], path: str | Path,
                      instant_s: float | None = None, show_fence: bool = True) -> Path:
    """One figure for one scenario: one panel per run (e.g. per planner) on the same axis
    limits, obstacles, the scenario bounds (dashed), start (o) and goal (*) markers, and the
    fence zones R1 (solid), R2 (dashed), R3 (dotted) around the active drones at
    ``instant_s`` (default: the instant of minimum separation of each run). The legend below
    names each drone; the title states the seed."""
    if not results:
        raise ValueError("plot_trajectories needs at least one result")
    fig = _figure(4.2 * len(results) + 0.4, 5.3)
    axes = fig.subplots(1, len(results), squeeze=False, sharex=True, sharey=True)[0]
    limits = shared_limits(results)
    for ax, r in zip(axes, results):
        _draw_run(ax, r, instant_s, show_fence, limits)
    extra = []
    if show_fence:
        from matplotlib.lines import Line2D

        f = results[0].scenario.fence
        extra = [Line2D([], [], color="0.3", linestyle=ls, linewidth=0.8,
                        label=f"fence {name} = {r:g} m")
                 for name, r, ls in (("R1", f.R1_m, "-"), ("R2", f.R2_m, "--"),
                                     ("R3", f.R3_m, ":"))]
    handles = drone_handles(results[0], _drone_colors(len(results[0].ids)), extra)
    fig.legend(handles=handles, loc="outside lower center", fontsize=7,
               ncol=min(len(handles), 8), frameon=False)
    fig.suptitle(f"{results[0].scenario.name}: trajectories ({seed_text(results)})",
                 fontsize=11)
    return _save(fig, path)


def plot_separation(results: Sequence[Any], path: str | Path) -> Path:
    """Minimum surface gap (centre distance minus radius sum) over time, one line per run.
    The y axis is linear below 1 m and logarithmic above (symlog); it starts at 0 unless a run
    has a negative gap (a collision), so no height is spent on an empty negative region."""
    fig = _figure(7.0, 3.6)
    ax = fig.subplots()
    margin = results[0].scenario.safety_margin_m if results else 0.0
    lowest = 0.0
    for r in results:
        s = separation_over_time(r)
        ok = np.isfinite(s["min_gap_m"])
        if ok.any():
            lowest = min(lowest, float(np.min(s["min_gap_m"][ok])))
        ax.plot(s["t_s"][ok], s["min_gap_m"][ok], label=label(r.planner),
                color=PLANNER_COLORS.get(r.planner), linewidth=1.2)
    if lowest < 0.0:
        ax.axhline(0.0, color="k", linewidth=0.8, label="collision (gap 0)")
    ax.axhline(margin, color="k", linestyle="--", linewidth=0.8,
               label=f"safety margin {margin:g} m (near miss below)")
    ax.set_yscale("symlog", linthresh=1.0)
    ax.set_ylim(bottom=1.15 * lowest if lowest < 0.0 else 0.0)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("min pairwise gap [m]")
    if results:
        ax.set_title(f"{results[0].scenario.name}: separation over time "
                     f"({seed_text(results)})", fontsize=10)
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


def _horizon_panel(ax, results: Sequence[Any]) -> None:
    """Mean position error versus prediction horizon: a line per run over every horizon the
    result holds (``pred_err_horizon`` may carry several), or bars when each run has a single
    horizon (one point per planner reads badly as a line plot)."""
    per_run = []
    for r in results:
        h = np.asarray(r.pred_err_horizon, float).reshape(-1, 5)
        h = h[np.isfinite(h[:, 4])]
        hz = np.unique(h[:, 3])
        per_run.append((r, hz, [float(np.mean(h[h[:, 3] == z, 4])) for z in hz]))
    if all(hz.size <= 1 for _, hz, _ in per_run):
        shown = [(r, hz, m) for r, hz, m in per_run if hz.size == 1]
        ax.bar([label(r.planner) for r, _, _ in shown], [m[0] for _, _, m in shown],
               color=[PLANNER_COLORS.get(r.planner, "0.5") for r, _, _ in shown])
        hs = sorted({float(hz[0]) for _, hz, _ in shown})
        ax.set_xlabel("planner (prediction horizon "
                      + ", ".join(f"{z:g}" for z in hs) + " s)" if hs else "planner")
    else:
        for r, hz, m in per_run:
            if hz.size:
                ax.plot(hz, m, "o-", label=label(r.planner), color=PLANNER_COLORS.get(r.planner))
        ax.set_xlabel("prediction horizon [s]")
    ax.set_ylabel("mean position error [m]")


def plot_prediction_error(results: Sequence[Any], path: str | Path) -> Path:
    """UKF errors: (left) relative-distance error over time, (right) mean distance error versus
    prediction horizon (see :func:`_horizon_panel`), one colour per run."""
    fig = _figure(9.0, 3.6)
    ax_t, ax_h = fig.subplots(1, 2)
    for r in results:
        col = PLANNER_COLORS.get(r.planner)
        e = np.asarray(r.pred_err, float).reshape(-1, 6)
        if e.shape[0]:
            bins = np.linspace(float(np.min(e[:, 0])), float(np.max(e[:, 0])) + 1e-9, 31)
            c, m = _binned_mean(e[:, 0], e[:, 3], bins)
            ax_t.plot(c, m, label=label(r.planner), color=col)
    _horizon_panel(ax_h, results)
    ax_t.set_xlabel("t [s]")
    ax_t.set_ylabel("mean relative-distance error [m]")
    for ax in (ax_t, ax_h):
        ax.grid(True, linewidth=0.3)
        if ax.lines:
            ax.legend(fontsize=8)
    if results:
        fig.suptitle(f"{results[0].scenario.name}: UKF prediction error "
                     f"({seed_text(results)})", fontsize=10)
    return _save(fig, path)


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
    seeds = sorted({int(x) for r in rows for x in r.get("seeds", ())})
    if seeds:  # the seeds of the runs shown, like every other figure
        fig.suptitle("neighbour prediction error by predictor (" + (
            f"seed {seeds[0]}" if len(seeds) == 1 else "seeds " + ", ".join(map(str, seeds)))
            + ")", fontsize=10)
    return _save(fig, path)


from .plots_gif import animate_run  # noqa: E402,F401  (re-exported: plots.animate_run)
