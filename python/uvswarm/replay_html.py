"""``uvswarm replay``: one self-contained interactive HTML replay of a run (no network access
needed to open it: the script, style and data are inline).

The page shows, on a canvas in metres: the scenario bounds, obstacles, start and goal of each
drone, the trails, the fence circles R1/R2/R3 around each flying drone, each drone's threat
state (marker edge and a table row per drone), and over the horizon each drone's commanded
(v, ω) arc, i.e. the motion the planner chose at that instant. Controls: play/pause, a scrub
slider, playback speed, toggles for fences / arcs / trails.

When the run recorded the planners' predictions (``Result.predictions``: ``uvswarm run``
does for at most 50 drones, see :mod:`uvswarm.predictions`), the page also draws, for the
observer chosen in a selector (or by clicking a drone; "all" by default), each neighbour's
predicted trajectory at the latest recorded decision: a polyline through the recorded samples
and, at each, a circle of the 1-σ radius of the largest covariance axis. What the result does
not hold is not invented: without recorded predictions the page shows the commanded arcs and
the mean horizon-prediction error per observer, and says in its footer what is missing.
"""

from __future__ import annotations

import html
import json
import math
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

#: Frames kept in the page at most (every sample when the run is shorter).
MAX_FRAMES = 1500
#: Prediction rows kept in the page at most (≈ 130 B of JSON each at 7 samples); above it
#: every m-th recorded decision is kept and the footer says so.
MAX_PREDICTION_ROWS = 40_000


def _r(x: np.ndarray, nd: int) -> list:
    """Rounded nested lists with NaN -> None (JSON has no NaN)."""
    a = np.round(np.asarray(x, float), nd)
    return [None if not math.isfinite(v) else float(v) for v in a.ravel()]


def _horizon_error(result: Any, t_frames: np.ndarray, n: int, ids: list[int]) -> list:
    """Per frame and observer: mean position error [m] of the predictions made horizon_s
    before that instant (NaN when none), from ``pred_err_horizon``."""
    h = np.asarray(result.pred_err_horizon, float).reshape(-1, 5)
    out = np.full((t_frames.size, n), np.nan)
    if h.shape[0] == 0:
        return _r(out, 2)
    col = {int(i): k for k, i in enumerate(ids)}
    dt = float(result.scenario.dt_s)
    fi = np.clip(np.searchsorted(t_frames, h[:, 0] - 0.5 * dt), 0, t_frames.size - 1)
    close = np.abs(t_frames[fi] - h[:, 0]) <= 0.5 * dt + 1e-9
    obs = np.array([col.get(int(o), -1) for o in h[:, 1]])
    ok = close & (obs >= 0) & np.isfinite(h[:, 4])
    sums = np.zeros_like(out)
    cnt = np.zeros_like(out)
    np.add.at(sums, (fi[ok], obs[ok]), h[ok, 4])
    np.add.at(cnt, (fi[ok], obs[ok]), 1.0)
    with np.errstate(invalid="ignore", divide="ignore"):
        out = np.where(cnt > 0, sums / cnt, np.nan)
    return _r(out, 2)


def _predictions(result: Any, ids: list[int],
                 max_rows: int = MAX_PREDICTION_ROWS) -> dict[str, Any] | None:
    """Recorded predictions grouped by decision time (CSR: rows start[i]..start[i+1] belong
    to times[i]), observers and targets as columns, or None when the run has none."""
    p = getattr(result, "predictions", None)
    if p is None:
        return None
    col = {int(i): k for k, i in enumerate(ids)}
    obs = np.array([col.get(int(o), -1) for o in p.observer], dtype=int)
    tgt = np.array([col.get(int(g), -1) for g in p.target], dtype=int)
    keep = (obs >= 0) & (tgt >= 0)
    times, inv = np.unique(p.t_s, return_inverse=True)
    stride = 1
    if keep.sum() > max_rows:  # keep every stride-th decision time
        stride = math.ceil(keep.sum() / max_rows)
        keep &= inv % stride == 0
    rows = np.flatnonzero(keep)  # already ordered by time
    kept_times, inv_rows = np.unique(p.t_s[rows], return_inverse=True)
    start = np.searchsorted(inv_rows, np.arange(kept_times.size + 1)) if rows.size else [0]
    dt = float(result.scenario.dt_s)
    return {
        "offset_s": _r(p.offset_s, 3), "every_s": round(p.every_steps * dt * stride, 6),
        "times": _r(kept_times, 3), "start": [int(v) for v in start],
        "obs": [int(v) for v in obs[rows]], "tgt": [int(v) for v in tgt[rows]],
        "mean": _r(p.mean_m[rows], 2), "sigma": _r(p.sigma_m()[rows], 2),
        "stride": stride, "truncated_at_s": None if not p.truncated else float(p.truncated_at_s),
    }


def replay_data(result: Any, max_frames: int = MAX_FRAMES) -> dict[str, Any]:
    """The JSON document the page replays (decimated to at most ``max_frames`` frames)."""
    sc = result.scenario
    t = np.asarray(result.t_s, float)
    T = t.size
    if T == 0:
        raise ValueError("replay: the result has no samples")
    k = np.unique(np.linspace(0, T - 1, min(max_frames, T)).round().astype(int))
    ids = [int(i) for i in np.asarray(result.ids)]
    n = len(ids)
    coop = {d.id: bool(d.cooperative) for d in sc.drones}
    f = sc.fence
    return {
        "scenario": sc.name, "planner": str(result.planner), "seed": int(result.seed),
        "dt_s": float(sc.dt_s), "horizon_s": float(sc.horizon_s), "n": n, "ids": ids,
        "cooperative": [coop.get(i, True) for i in ids],
        "fence_m": [f.R1_m, f.R2_m, f.R3_m],
        "radius_m": _r(result.radius_m, 3), "goal_m": _r(result.goal_m, 2),
        "start_m": _r(np.array([d.start_m for d in sc.drones], float), 2),
        "bounds_m": list(sc.bounds_m) if sc.bounds_m is not None else None,
        "circles": [[*c.center_m, c.radius_m] for c in sc.circles],
        "polygons": [[list(v) for v in p.vertices_m] for p in sc.polygons],
        "t_s": _r(t[k], 2),
        "p_m": _r(np.asarray(result.p_m)[k], 2),
        "heading_rad": _r(np.asarray(result.heading_rad)[k], 3),
        "v_mps": _r(np.asarray(result.v_mps)[k], 2),
        "omega_radps": _r(np.asarray(result.omega_radps)[k], 3),
        "threat": [int(v) for v in np.asarray(result.threat)[k].ravel()],
        "active": [bool(v) for v in np.asarray(result.active, bool)[k].ravel()],
        "arrived_s": _r(result.arrived_s, 2),
        "horizon_err_m": _horizon_error(result, t[k], n, ids),
        "pred": _predictions(result, ids),
    }


def write_replay(result: Any, path: str | Path, max_frames: int = MAX_FRAMES) -> Path:
    """Writes the self-contained HTML replay of ``result`` to ``path`` and returns the path."""
    data = json.dumps(replay_data(result, max_frames), separators=(",", ":"), allow_nan=False)
    template = resources.files("uvswarm").joinpath("replay_template.html").read_text("utf-8")
    title = html.escape(f"{result.scenario.name} / {result.planner} / seed {int(result.seed)}")
    # "</" inside a <script> would end it early; JSON allows the escaped form "<\/".
    page = template.replace("__TITLE__", title).replace("__DATA__", data.replace("</", "<\\/"))
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(page, encoding="utf-8")
    return out
