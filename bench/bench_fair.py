"""Fair-comparison measurements (issue 13): every planner on the same encounters, JSON out.

    python bench/bench_fair.py families    --seeds 10 --out bench/results
    python bench/bench_fair.py sensitivity --seeds 5  --out bench/results
    python bench/bench_fair.py campaign    --runs 500 --out bench/results

* ``families``: UAVF, VFH+, VFH*, ORCA over seeds 0..n-1 on the seed's two scenarios and the
  families beyond them (head-on, formations crossing, circle swaps of 8 and 16, the obstacle
  field): per (scenario, planner) the mean path length, makespan, turn-rate RMS, jerk RMS,
  success and collisions -> ``fair_families.json`` and a markdown table on stdout.
* ``sensitivity``: VFH+ and VFH* in Scenario 1 over active windows (window_time_s; 0 = the
  fixed 20 m window) x binary thresholds (tau_low, tau_high) -> ``fair_sensitivity.json``:
  whether the side-by-side lock of docs/algorithm.md §6.1 persists (path length and makespan
  against UAVF's).
* ``campaign``: ``--runs`` random encounters per planner, the same for every planner: run i is
  family i mod 3 (the two seed scenarios, head-on) with every start moved uniformly within
  ``--perturb`` m and seed i -> ``fair_campaign.json`` with per-family and overall tables (the
  10-drone families are in ``families``: on this shared 2-core machine 500 of them per planner
  did not fit the session).

Every number is a mean over runs computed here from the runs' metrics; nothing is typed in.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import pathlib
import platform
import time
from collections.abc import Sequence
from typing import Any

import numpy as np

from uvswarm.campaign import Task, run_tasks

PLANNERS = ("uavf", "vfh_plus", "vfh_star", "orca")
SEED_SCENARIOS = ("scenario1", "scenario2")
FAMILIES = ("head_on", "formations_crossing", "circle_swap_8", "circle_swap_16",
            "formation_obstacle_field")
FIELDS = ("total_path_length_m", "makespan_s", "turn_rate_rms_radps", "jerk_rms_mps3",
          "min_gap_m", "heading_change_rad")


def _mean(runs: Sequence[dict[str, Any]], f: str) -> float | None:
    x = np.array([r[f] for r in runs if r.get(f) is not None and math.isfinite(r[f])], float)
    return float(x.mean()) if x.size else None


def summarise(metrics: Sequence[dict[str, Any]], key=("scenario", "planner")) -> list[dict]:
    groups: dict[tuple, list[dict[str, Any]]] = {}
    for m in metrics:
        groups.setdefault(tuple(m[k] for k in key), []).append(m)
    rows = []
    for k, runs in sorted(groups.items()):
        row = dict(zip(key, k))
        row.update(n_runs=len(runs), n_success=sum(bool(r["success"]) for r in runs),
                   collisions=sum(int(r["collisions"]) for r in runs),
                   obstacle_collisions=sum(int(r.get("obstacle_collisions", 0)) for r in runs))
        for f in FIELDS:
            row[f] = _mean(runs, f)
        # makespan only over successful runs is NaN-skipped above; count how many were finite
        row["n_makespan"] = sum(1 for r in runs if r.get("makespan_s") is not None)
        rows.append(row)
    return rows


def _fmt(v: float | None, nd: int = 1) -> str:
    return "n/a" if v is None else f"{v:.{nd}f}"


def table(rows: Sequence[dict[str, Any]], group: str = "scenario") -> str:
    out = [f"| {group} | planner | runs | success | collisions | path [m] | makespan [s] | "
           "turn-rate RMS [rad/s] | jerk RMS [m/s³] | mean min gap [m] |",
           "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        out.append(f"| {r[group]} | {r['planner']} | {r['n_runs']} | {r['n_success']} | "
                   f"{r['collisions'] + r['obstacle_collisions']} | "
                   f"{_fmt(r['total_path_length_m'])} | {_fmt(r['makespan_s'], 2)} | "
                   f"{_fmt(r['turn_rate_rms_radps'], 3)} | {_fmt(r['jerk_rms_mps3'], 1)} | "
                   f"{_fmt(r['min_gap_m'], 2)} |")
    return "\n".join(out)


def claims(rows: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
    """Per scenario: UAVF lowest jerk / turn-rate RMS of all planners; UAVF vs VFH* margins."""
    out = []
    for sc in sorted({r["scenario"] for r in rows}):
        mine = {r["planner"]: r for r in rows if r["scenario"] == sc}
        if "uavf" not in mine:
            continue
        e: dict[str, Any] = {"scenario": sc}
        for f in ("jerk_rms_mps3", "turn_rate_rms_radps"):
            vals = {p: r[f] for p, r in mine.items() if r[f] is not None}
            e[f"uavf_lowest_{f}"] = bool(vals) and min(vals, key=vals.get) == "uavf"
            e[f] = vals
        if "vfh_star" in mine:
            for f in ("total_path_length_m", "makespan_s"):
                a, b = mine["uavf"][f], mine["vfh_star"][f]
                e[f"uavf_vs_vfh_star_{f}_pct"] = (None if a is None or b is None
                                                  else 100.0 * (a - b) / b)
        out.append(e)
    return out


def _run(tasks: list[Task], workers: int) -> list[dict[str, Any]]:
    outs = run_tasks(tasks, backend="processes", n_workers=workers, progress=False)
    bad = [o for o in outs if o["error"]]
    if bad:
        raise RuntimeError(f"{len(bad)} runs failed; first {bad[0]['task']}: {bad[0]['error']}")
    return [o["metrics"] for o in outs]


def _meta(extra: dict[str, Any]) -> dict[str, Any]:
    return {"python": platform.python_version(), "cpu_count": os.cpu_count(),
            "load_1min": os.getloadavg()[0], **extra}


def _options(a: argparse.Namespace, planner: str) -> tuple:
    """--planner-params (a JSON object) for UAVF runs, e.g. '{"commit": 0}'."""
    pp = json.loads(a.planner_params) if a.planner_params else {}
    return (("planner_params", pp),) if pp and planner == "uavf" else ()


def families(a: argparse.Namespace) -> dict[str, Any]:
    scs = a.scenarios or (*SEED_SCENARIOS, *FAMILIES)
    tasks = [Task(sc, pl, s, options=_options(a, pl)) for sc in scs for pl in a.planners
             for s in range(a.seeds)]
    ms = _run(tasks, a.workers)
    rows = summarise(ms)
    print(table(rows))
    return {"rows": rows, "claims": claims(rows), "runs": ms}


def sensitivity(a: argparse.Namespace) -> dict[str, Any]:
    windows = (0.0, 1.0, 2.0, 3.0, 4.0, 6.0)          # 0: fixed 20 m; else T·v_max + braking
    thresholds = ((1.5, 2.5), (1.2, 2.0), (2.0, 3.0), (3.0, 4.0))
    tasks = []
    for pl in ("vfh_plus", "vfh_star"):
        for w in windows:
            for lo, hi in thresholds:
                pp = {"window_time_s": w, "tau_low": lo, "tau_high": hi}
                tasks += [Task("scenario1", pl, s, options=(("planner_params", pp),))
                          for s in range(a.seeds)]
    ms = _run(tasks, a.workers)
    for t, m in zip(tasks, ms):
        pp = dict(t.options).get("planner_params", {})
        m["window_time_s"] = pp.get("window_time_s")
        m["tau"] = f"{pp['tau_low']}/{pp['tau_high']}" if pp else None
    rows = summarise(ms, key=("planner", "window_time_s", "tau"))
    straight = 509.1
    for r in rows:
        r["locked"] = (r["total_path_length_m"] or 0.0) > 1.3 * straight
    print("| planner | window_time_s | tau | path [m] | makespan [s] | locked |")
    print("|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['planner']} | {r['window_time_s']} | {r['tau']} | "
              f"{_fmt(r['total_path_length_m'])} | {_fmt(r['makespan_s'], 2)} | {r['locked']} |")
    return {"rows": rows, "straight_line_m": straight, "runs": ms}


def campaign(a: argparse.Namespace) -> dict[str, Any]:
    fams = (*SEED_SCENARIOS, "head_on")
    tasks = [Task(fams[i % len(fams)], pl, i, perturb_m=a.perturb)
             for i in range(a.start, a.start + a.runs) for pl in a.planners]
    ms = _run(tasks, a.workers)
    for m in ms:
        m["family"] = m["scenario"]
        m["all"] = "all"
    rows = summarise(ms, key=("family", "planner"))
    overall = summarise(ms, key=("all", "planner"))
    print(table(rows, "family"))
    print(table(overall, "all"))
    return {"rows": rows, "overall": overall, "families": fams, "perturb_m": a.perturb,
            "runs": [{k: m[k] for k in ("scenario", "planner", "seed", "success", "collisions",
                                         *FIELDS)} for m in ms]}


def merge(a: argparse.Namespace) -> dict[str, Any]:
    """Families or campaign JSONs run in parts (e.g. one planner rebuilt later): all runs
    re-summarised together."""
    docs = [json.loads(pathlib.Path(f).read_text()) for f in a.inputs]
    ms = [m for d in docs for m in d["runs"]]
    if all("family" not in m for m in ms) and "families" not in docs[0]:
        rows = summarise(ms)
        print(table(rows))
        return {"rows": rows, "claims": claims(rows), "runs": ms, "inputs": list(a.inputs)}
    for m in ms:
        m["family"], m["all"] = m["scenario"], "all"
    rows = summarise(ms, key=("family", "planner"))
    overall = summarise(ms, key=("all", "planner"))
    print(table(rows, "family"))
    print(table(overall, "all"))
    return {"rows": rows, "overall": overall, "families": docs[0]["families"],
            "perturb_m": docs[0]["perturb_m"], "runs": ms, "inputs": list(a.inputs)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("what", choices=("families", "sensitivity", "campaign", "merge"))
    ap.add_argument("--tag", default="", help="suffix of the JSON file name")
    ap.add_argument("--inputs", nargs="+", default=(), help="merge: JSON files of one kind")
    ap.add_argument("--out", default="bench/results")
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--runs", type=int, default=500)
    ap.add_argument("--start", type=int, default=0, help="campaign: first run index (chunks)")
    ap.add_argument("--perturb", type=float, default=10.0)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--planners", nargs="+", default=list(PLANNERS))
    ap.add_argument("--scenarios", nargs="+", default=None)
    ap.add_argument("--planner-params", default="",
                    help='families: JSON of UAVF parameters, e.g. \'{"commit": 0}\'')
    a = ap.parse_args()
    t0 = time.perf_counter()
    doc = {"families": families, "sensitivity": sensitivity, "campaign": campaign,
           "merge": merge}[a.what](a)
    doc["meta"] = _meta({"what": a.what, "seeds": a.seeds, "runs": a.runs,
                         "uavf_planner_params": a.planner_params,
                         "wall_s": round(time.perf_counter() - t0, 1)})
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    path = out / f"fair_{a.what}{'_' + a.tag if a.tag else ''}.json"
    from uvswarm.metrics import jsonable
    path.write_text(json.dumps(jsonable(doc), indent=1, allow_nan=False), encoding="utf-8")
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
