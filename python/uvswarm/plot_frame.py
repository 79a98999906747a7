"""What every trajectory figure shares so a reader needs no code to read it: one set of axis
limits for all panels (so planners compare at a glance), the scenario bounds, a legend naming
each drone, and the seed of the run(s) shown.

Pure helpers on matplotlib axes / numpy arrays; imported lazily by :mod:`uvswarm.plots` and
:mod:`uvswarm.plots_gif` (matplotlib is the optional ``plot`` extra).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

#: Drones listed by name in a legend up to this swarm size; above it the legend says so.
MAX_NAMED_DRONES = 12


def drone_colors(n: int) -> list:
    """One colour per drone (tab10 up to 10 drones, else evenly spaced on turbo)."""
    from matplotlib import colormaps

    cmap = colormaps["tab10" if n <= 10 else "turbo"]
    return [cmap(i % 10) if n <= 10 else cmap(i / max(1, n - 1)) for i in range(n)]


def flown_extent(result: Any) -> np.ndarray:
    """(xmin, ymin, xmax, ymax) [m] of the flown paths (while active), starts, goals,
    obstacles and the scenario bounds of one run."""
    p = np.asarray(result.p_m, float)
    act = np.asarray(result.active, bool)
    sc = result.scenario
    pts = [p[act].reshape(-1, 2), np.asarray(result.goal_m, float).reshape(-1, 2),
           np.asarray([d.start_m for d in sc.drones], float).reshape(-1, 2)]
    for c in sc.circles:
        cx, cy = c.center_m
        pts.append(np.array([[cx - c.radius_m, cy - c.radius_m], [cx + c.radius_m,
                                                                  cy + c.radius_m]]))
    for poly in sc.polygons:
        pts.append(np.asarray(poly.vertices_m, float).reshape(-1, 2))
    if sc.bounds_m is not None:
        x0, y0, x1, y1 = sc.bounds_m
        pts.append(np.array([[x0, y0], [x1, y1]], float))
    allp = np.concatenate([q for q in pts if q.size])
    allp = allp[np.all(np.isfinite(allp), axis=1)]
    if allp.size == 0:
        return np.array([-1.0, -1.0, 1.0, 1.0])
    return np.concatenate([allp.min(axis=0), allp.max(axis=0)])


def shared_limits(results: Sequence[Any], pad_frac: float = 0.05) -> tuple[tuple, tuple]:
    """One square (xlim, ylim) covering every run, so all planner panels use the same scale."""
    ext = np.array([flown_extent(r) for r in results])
    lo, hi = ext[:, :2].min(axis=0), ext[:, 2:].max(axis=0)
    centre, half = 0.5 * (lo + hi), 0.5 * float(np.max(hi - lo))
    half = max(half, 1.0) * (1.0 + pad_frac)
    return ((centre[0] - half, centre[0] + half), (centre[1] - half, centre[1] + half))


def draw_bounds(ax, scenario) -> bool:
    """The scenario's workspace bounds as a dashed grey rectangle; False when it has none."""
    if scenario.bounds_m is None:
        return False
    from matplotlib.patches import Rectangle

    x0, y0, x1, y1 = scenario.bounds_m
    ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, fill=False, edgecolor="0.35",
                           linestyle=(0, (6, 3)), linewidth=1.0, zorder=1))
    return True


def drone_handles(result: Any, colors: Sequence, extra: Sequence = ()) -> list:
    """Legend handles: one line per drone ("drone <id>", "(intruder)" for non-cooperative),
    the start/goal markers, the bounds, then ``extra``."""
    from matplotlib.lines import Line2D

    sc = result.scenario
    ids = [int(i) for i in np.asarray(result.ids)]
    coop = {d.id: d.cooperative for d in sc.drones}
    handles = []
    if len(ids) <= MAX_NAMED_DRONES:
        for i, col in zip(ids, colors):
            tag = "" if coop.get(i, True) else " (intruder)"
            handles.append(Line2D([], [], color=col, linewidth=1.5, label=f"drone {i}{tag}"))
    else:
        handles.append(Line2D([], [], color="0.4", linewidth=1.5,
                              label=f"{len(ids)} drones (one colour each)"))
    handles += [Line2D([], [], color="0.3", marker="o", linestyle="", label="start"),
                Line2D([], [], color="0.3", marker="*", markersize=9, linestyle="",
                       label="goal")]
    if sc.bounds_m is not None:
        handles.append(Line2D([], [], color="0.35", linestyle=(0, (6, 3)),
                              label="scenario bounds"))
    return handles + list(extra)


def seed_text(results: Sequence[Any]) -> str:
    """"seed 3" when every run shown used the same seed, else "seeds 0, 1"."""
    seeds = sorted({int(r.seed) for r in results})
    return f"seed {seeds[0]}" if len(seeds) == 1 else "seeds " + ", ".join(map(str, seeds))
