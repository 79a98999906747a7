"""Animated GIF replay of one run: axes in metres, the scenario bounds and obstacles, a legend
naming each drone, trails from the start that stay after arrival, the threat state as the
marker's edge, and the seed and time in the title.

For an interactive replay (play/pause/scrub, fences, threat per drone) see
:mod:`uvswarm.replay_html`.
"""

from __future__ import annotations

import logging
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from .plot_frame import drone_colors, drone_handles, draw_bounds, shared_limits

log = logging.getLogger(__name__)

#: Marker edge colour per threat state (0 safe, 1 potential danger, 2 emergency).
THREAT_EDGE = ("none", "orange", "red")


def _frames(T: int, max_frames: int) -> np.ndarray:
    return np.unique(np.linspace(0, T - 1, min(max_frames, T)).round().astype(int))


def _render(fig, dynamic: list, update: Callable[[int], None], frames: np.ndarray, dpi: int,
            progress: Callable[[int, int], None] | None) -> list:
    """Blitted rendering: the static figure (axes, legend, obstacles) is drawn once, then per
    frame only the moving artists over a copy of it (about 5x faster than redrawing all)."""
    from PIL import Image

    fig.set_dpi(dpi)
    canvas = fig.canvas
    for a in dynamic:
        a.set_visible(False)
    canvas.draw()
    background = canvas.copy_from_bbox(fig.bbox)
    for a in dynamic:
        a.set_visible(True)
    images = []
    for j, k in enumerate(frames):
        update(int(k))
        canvas.restore_region(background)
        for a in dynamic:
            fig.draw_artist(a)
        images.append(Image.fromarray(np.asarray(canvas.buffer_rgba())[..., :3].copy()))
        if progress is not None:
            progress(j + 1, len(frames))
    return images


def animate_run(result: Any, path: str | Path, max_frames: int = 100, fps: int = 10,
                dpi: int = 80, trail_steps: int | None = None,
                progress: Callable[[int, int], None] | None = None) -> Path:
    """Writes an animated GIF (Pillow), 8 x 6.4 in (640 x 512 px at the default dpi).

    Frames are subsampled to at most ``max_frames``. ``trail_steps`` None draws each trail from
    the start (it stays after arrival); an int keeps only the last that many samples.
    ``progress(done, total)`` is called after each frame is rendered.
    """
    from matplotlib.lines import Line2D

    from .plots import _draw_obstacles, _figure, label

    p = np.asarray(result.p_m, float)
    act = np.asarray(result.active, bool)
    threat = np.asarray(result.threat, int)
    T, n, _ = p.shape
    frames = _frames(T, max_frames)
    fig = _figure(8.0, 6.4, layout=None)  # a layout engine per frame costs more than drawing
    ax = fig.add_axes((0.08, 0.08, 0.6, 0.84))
    sc = result.scenario
    draw_bounds(ax, sc)
    _draw_obstacles(ax, sc)
    cols = drone_colors(n)
    (x0, x1), (y0, y1) = shared_limits([result])
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.grid(True, linewidth=0.3)
    for i in range(n):
        ax.plot(*sc.drones[i].start_m, "o", color=cols[i], markersize=4, alpha=0.6, zorder=4)
        ax.plot(*result.goal_m[i], "*", color=cols[i], markersize=10, markeredgecolor="k",
                markeredgewidth=0.4, zorder=4)
    trails = [ax.plot([], [], color=cols[i], linewidth=1.2, zorder=3)[0] for i in range(n)]
    dots = ax.scatter(p[0, :, 0], p[0, :, 1], c=cols, s=36, zorder=5, linewidths=1.5)
    extra = [Line2D([], [], marker="o", color="w", markerfacecolor="0.6", markeredgecolor=c,
                    markeredgewidth=1.5, markersize=7, label=f"threat: {name}")
             for c, name in (("orange", "potential danger"), ("red", "emergency"))]
    extra.append(Line2D([], [], marker="o", color="w", markerfacecolor="none",
                        markeredgecolor="0.3", markersize=6, label="arrived (landed)"))
    fig.legend(handles=drone_handles(result, cols, extra), loc="center left",
               bbox_to_anchor=(0.69, 0.5), fontsize=8, frameon=False)
    title = ax.set_title("", fontsize=10)

    def update(k: int):
        k0 = 0 if trail_steps is None else max(0, k - trail_steps)
        for i, tr in enumerate(trails):
            tr.set_data(p[k0:k + 1, i, 0], p[k0:k + 1, i, 1])
        dots.set_offsets(p[k])
        face = [c if a else "none" for c, a in zip(cols, act[k])]
        edge = [THREAT_EDGE[min(2, max(0, t))] if a else c
                for c, a, t in zip(cols, act[k], threat[k])]
        dots.set_facecolors(face)
        dots.set_edgecolors(edge)
        title.set_text(f"{sc.name} / {label(result.planner)} / seed {int(result.seed)}   "
                       f"t = {result.t_s[k]:5.1f} s")

    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    images = _render(fig, [*trails, dots, title], update, frames, dpi, progress)
    images[0].save(out, save_all=True, append_images=images[1:], duration=int(1000 / fps),
                   loop=0)
    log.info("wrote %s (%d frames, %.0f kB)", out, len(images), out.stat().st_size / 1e3)
    return out
