"""Horizon prediction error per neighbour predictor (ca, ct, imm, intent): the rows of the
``uvswarm reproduce`` prediction table and of bench/bench_prediction.py.

A run's ``pred_err_horizon`` rows are (t, observer, target, horizon_s, error_m); an error is
the distance between a neighbour's position predicted ``horizon_s`` ago and its true position.

Pairs (docs/algorithm.md §4.7): the error is reported over all observer–neighbour pairs (for
transparency), over the pairs within R3 when the prediction was made (every pair the fence and
the planner use) and within R2 (the pairs that exchange state messages, the only ones an
intent can reach); "within" is the true distance at the prediction time.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from typing import Any

import numpy as np

#: Horizons [s] recorded by the prediction runs of ``uvswarm reproduce``.
PRED_HORIZONS_S = (0.5, 1.0, 1.5, 2.0, 2.5, 3.0)
#: Horizons [s] shown in the table.
TABLE_HORIZONS_S = (1.0, 2.0, 3.0)


#: Pair sets of the table: (key suffix, label, fence radius attribute or None for all pairs).
PAIR_SETS = (("", "all pairs", None), ("_within_R3", "within R3", "R3_m"),
             ("_within_R2", "within R2", "R2_m"))


def rows_within(result: Any, rows: np.ndarray, radius_m: float, dt_s: float | None = None
                ) -> np.ndarray:
    """The pred_err_horizon rows of ``result`` whose observer and target were within
    ``radius_m`` (true positions) at the time the prediction was made (t - horizon)."""
    rows = np.asarray(rows, float).reshape(-1, 5)
    if not len(rows):
        return rows
    P, T = np.asarray(result.p_m, float), np.asarray(result.t_s, float)
    dt = dt_s if dt_s is not None else (float(T[1] - T[0]) if len(T) > 1 else 0.1)
    ix = {d.id: j for j, d in enumerate(result.scenario.drones)}
    k0 = np.clip(np.rint((rows[:, 0] - rows[:, 3] - T[0]) / dt).astype(int), 0, len(T) - 1)
    a = np.array([ix[int(o)] for o in rows[:, 1]])
    b = np.array([ix[int(o)] for o in rows[:, 2]])
    return rows[np.linalg.norm(P[k0, a] - P[k0, b], axis=1) <= radius_m]


def pair_sets(result: Any) -> dict[str, np.ndarray]:
    """{"", "_within_R3", "_within_R2"} -> the run's pred_err_horizon rows of that pair set."""
    rows = np.asarray(result.pred_err_horizon, float).reshape(-1, 5)
    out = {}
    for key, _, attr in PAIR_SETS:
        out[key] = rows if attr is None else rows_within(
            result, rows, float(getattr(result.scenario.fence, attr)))
    return out


def horizon_errors(rows: Iterable[np.ndarray]) -> dict[float, dict[str, float]]:
    """{horizon: {"mean_m", "p95_m", "n"}} over the concatenated pred_err_horizon rows."""
    parts = [np.asarray(r, float).reshape(-1, 5) for r in rows]
    e = np.concatenate(parts) if parts else np.zeros((0, 5))
    out: dict[float, dict[str, float]] = {}
    for h in np.unique(e[:, 3]):
        v = e[np.isclose(e[:, 3], h), 4]
        out[float(round(h, 9))] = {"mean_m": float(v.mean()), "p95_m": float(np.percentile(v, 95)),
                                   "n": int(v.size)}
    return out


def prediction_rows(runs: Sequence[Mapping[str, Any]]) -> list[dict[str, Any]]:
    """runs: dicts with "scenario", "planner", "predictor", "pred_err_horizon" and optionally
    "pred_err_horizon_within_R3" / "_within_R2" (pair sets, :func:`pair_sets`) and "metrics"
    (:class:`uvswarm.metrics.RunMetrics` dict) -> one row per (scenario, planner, predictor)
    with the errors per horizon ("horizons", "horizons_within_R3", "horizons_within_R2") and
    the mean outcome ("outcome": success rate, path, makespan, min gap) when given."""
    groups: dict[tuple[str, str, str], list[Mapping[str, Any]]] = {}
    for r in runs:
        groups.setdefault((r["scenario"], r["planner"], r["predictor"]), []).append(r)
    out = []
    for (s, p, q), v in sorted(groups.items()):
        row: dict[str, Any] = {"scenario": s, "planner": p, "predictor": q, "runs": len(v)}
        for key, _, _ in PAIR_SETS:
            parts = [r[f"pred_err_horizon{key}"] for r in v if f"pred_err_horizon{key}" in r]
            if parts:
                row[f"horizons{key}"] = {str(h): st for h, st in horizon_errors(parts).items()}
        ms = [r["metrics"] for r in v if r.get("metrics")]
        if ms:
            row["outcome"] = _outcome(ms)
            row["seeds"] = sorted({int(m["seed"]) for m in ms if m.get("seed") is not None})
        out.append(row)
    return out


def _outcome(ms: Sequence[Mapping[str, Any]]) -> dict[str, float]:
    def mean(key: str) -> float:
        x = np.array([float(m[key]) for m in ms], float)
        return float(np.mean(x[np.isfinite(x)])) if np.isfinite(x).any() else float("nan")
    return {"success_rate": float(np.mean([bool(m["success"]) for m in ms])),
            "path_m": mean("total_path_length_m"), "makespan_s": mean("makespan_s"),
            "min_gap_m": float(np.min([float(m["min_gap_m"]) for m in ms]))}


def render_prediction_table(rows: Sequence[Mapping[str, Any]]) -> list[str]:
    """Markdown: per scenario and predictor, mean / p95 position error of the 1, 2, 3 s
    predictions over all pairs, within R3 and within R2; then the planner outcome of the same
    runs per predictor (when the rows carry one)."""
    out = ["## Horizon prediction error per predictor", "",
           "Mean / 95th percentile of |predicted − true| neighbour position [m], all recorded "
           "times; pairs: all observer–neighbour pairs, those within R3 (used by the fence and "
           "the planner) and within R2 (state messages, so intents) at the prediction time.", ""]
    head = "| Scenario | Planner | Predictor | Pairs | " + " | ".join(
        f"{h:g} s mean / p95" for h in TABLE_HORIZONS_S) + " |"
    out += [head, "|" + "---|" * (4 + len(TABLE_HORIZONS_S))]
    for r in rows:
        for key, label, _ in PAIR_SETS:
            hz = r.get(f"horizons{key}")
            if hz is None:
                continue
            cells = []
            for h in TABLE_HORIZONS_S:
                st = hz.get(str(float(h)))
                cells.append("–" if st is None else f"{st['mean_m']:.2f} / {st['p95_m']:.2f}")
            out.append(f"| {r['scenario']} | {r['planner']} | {r['predictor']} | {label} | "
                       + " | ".join(cells) + " |")
    with_outcome = [r for r in rows if "outcome" in r]
    if with_outcome:
        out += ["", "Planner outcome of the same runs per predictor (mean over seeds; min gap: "
                "smallest centre distance of any run).", "",
                "| Scenario | Planner | Predictor | runs | success | path [m] | makespan [s] "
                "| min gap [m] |", "|---|---|---|---|---|---|---|---|"]
        for r in with_outcome:
            o = r["outcome"]
            out.append(f"| {r['scenario']} | {r['planner']} | {r['predictor']} | {r['runs']} | "
                       f"{100 * o['success_rate']:.0f}% | {o['path_m']:.0f} | "
                       f"{o['makespan_s']:.1f} | {o['min_gap_m']:.2f} |")
    return out + [""]
