"""Horizon prediction error per neighbour predictor (ca, ct, imm, intent): the rows of the
``uvswarm reproduce`` prediction table and of bench/bench_prediction.py.

A run's ``pred_err_horizon`` rows are (t, observer, target, horizon_s, error_m); an error is
the distance between a neighbour's position predicted ``horizon_s`` ago and its true position.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from typing import Any

import numpy as np

#: Horizons [s] recorded by the prediction runs of ``uvswarm reproduce``.
PRED_HORIZONS_S = (0.5, 1.0, 1.5, 2.0, 2.5, 3.0)
#: Horizons [s] shown in the table.
TABLE_HORIZONS_S = (1.0, 2.0, 3.0)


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
    """runs: dicts with "scenario", "planner", "predictor", "pred_err_horizon" -> one row per
    (scenario, planner, predictor) with the errors per horizon."""
    groups: dict[tuple[str, str, str], list[np.ndarray]] = {}
    for r in runs:
        groups.setdefault((r["scenario"], r["planner"], r["predictor"]), []).append(
            r["pred_err_horizon"])
    return [{"scenario": s, "planner": p, "predictor": q, "runs": len(v),
             "horizons": {str(h): st for h, st in horizon_errors(v).items()}}
            for (s, p, q), v in sorted(groups.items())]


def render_prediction_table(rows: Sequence[Mapping[str, Any]]) -> list[str]:
    """Markdown: per scenario, mean / p95 position error of the 1, 2, 3 s predictions."""
    out = ["## Horizon prediction error per predictor", "",
           "Mean / 95th percentile of |predicted − true| neighbour position [m] "
           "(all observer–neighbour pairs, all recorded times).", ""]
    head = "| Scenario | Planner | Predictor | " + " | ".join(
        f"{h:g} s mean / p95" for h in TABLE_HORIZONS_S) + " |"
    out += [head, "|" + "---|" * (3 + len(TABLE_HORIZONS_S))]
    for r in rows:
        cells = []
        for h in TABLE_HORIZONS_S:
            st = r["horizons"].get(str(float(h)))
            cells.append("–" if st is None else f"{st['mean_m']:.2f} / {st['p95_m']:.2f}")
        out.append(f"| {r['scenario']} | {r['planner']} | {r['predictor']} | " + " | ".join(cells)
                   + " |")
    return out + [""]
