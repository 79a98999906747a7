"""UAVF variants on the first encounters of every family of the `fair` campaign (issue 13).

    PYTHONPATH=python python3 bench/bench_fair_subset.py --variants off: on:w_pass_side=3 \
        --per-family 20 --tag pass_side

A variant is ``name:key=value,key=value`` (UAVF planner parameters; ``name:`` alone = the
defaults). Every variant flies the same encounters: encounter i of family f is the campaign's
(same generator, parameters, seed and simulation seed as ``uvswarm campaign --spec fair``), so
the numbers of a variant equal those of the full campaign's first ``--per-family`` encounters.
Per (variant, family): success, encounters with contact, timeouts, min gap p50, makespan ratio
median, turn-rate RMS mean and jerk RMS mean -> ``bench/results/fair_subset_<tag>.json`` and a
markdown table on stdout. Every number is computed here from the runs' metrics.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import pathlib
import platform
import time
from concurrent.futures import ProcessPoolExecutor
from typing import Any

import numpy as np

from uvswarm.campaign import straight_line_reference
from uvswarm.campaign_spec import encounter_sim_seed, load_spec
from uvswarm.encounters import generate
from uvswarm.metrics import compute_metrics
from uvswarm.simulate import simulate


def parse_variant(text: str) -> tuple[str, dict[str, float]]:
    """``name:k=v,k=v`` -> (name, {k: v}); ValueError naming the bad part."""
    name, sep, rest = text.partition(":")
    if not sep or not name:
        raise ValueError(f"variant {text!r}: expected name:key=value,... (name: alone = defaults)")
    params: dict[str, float] = {}
    for kv in filter(None, rest.split(",")):
        k, eq, v = kv.partition("=")
        if not eq:
            raise ValueError(f"variant {text!r}: {kv!r} is not key=value")
        params[k.strip()] = float(v)
    return name, params


def run_one(task: tuple[str, dict[str, float], str, int]) -> dict[str, Any]:
    name, params, family, index = task
    spec = load_spec("fair")
    sc = generate(family, index, spec.seed, **spec.families[family][1])
    res = simulate(sc, "uavf", seed=encounter_sim_seed(family, index, spec.seed),
                   record_prediction_errors=False, planner_params=params)
    m = compute_metrics(res)
    ref = straight_line_reference(sc)
    return {"variant": name, "family": family, "index": index, "success": bool(m.success),
            "all_arrived": bool(m.all_arrived),
            "contact": bool(m.collisions or m.obstacle_collisions),
            "min_gap_m": m.min_gap_m, "turn_rate_rms_radps": m.turn_rate_rms_radps,
            "jerk_rms_mps3": m.jerk_rms_mps3,
            "makespan_ratio": (m.makespan_s / ref["straight_time_s"]
                               if m.all_arrived and ref["straight_time_s"] > 0 else None)}


def _stat(vals: list[float | None], f) -> float | None:
    x = np.array([v for v in vals if v is not None and math.isfinite(v)], float)
    return float(f(x)) if x.size else None


def summarise(runs: list[dict[str, Any]]) -> list[dict[str, Any]]:
    rows = []
    keys = dict.fromkeys((r["variant"], r["family"]) for r in runs)
    for v, fam in keys:
        rs = [r for r in runs if r["variant"] == v and r["family"] == fam]
        rows.append({"variant": v, "family": fam, "n": len(rs),
                     "success": sum(r["success"] for r in rs),
                     "contacts": sum(r["contact"] for r in rs),
                     "timeouts": sum(not r["all_arrived"] for r in rs),
                     "min_gap_p50_m": _stat([r["min_gap_m"] for r in rs], np.median),
                     "makespan_ratio_median": _stat([r["makespan_ratio"] for r in rs], np.median),
                     "turn_rate_rms_radps_mean": _stat([r["turn_rate_rms_radps"] for r in rs],
                                                       np.mean),
                     "jerk_rms_mps3_mean": _stat([r["jerk_rms_mps3"] for r in rs], np.mean)})
    return rows


def _f(x: float | None, nd: int) -> str:
    return "n/a" if x is None else f"{x:.{nd}f}"


def table(rows: list[dict[str, Any]]) -> str:
    out = ["| family | variant | success | contacts | timeouts | min gap p50 [m] | makespan "
           "ratio median | turn-rate RMS mean [rad/s] | jerk RMS mean [m/s³] |",
           "|---|---|---|---|---|---|---|---|---|"]
    for fam in dict.fromkeys(r["family"] for r in rows):
        for r in (x for x in rows if x["family"] == fam):
            out.append(f"| {fam} | {r['variant']} | {r['success']}/{r['n']} | {r['contacts']} "
                       f"| {r['timeouts']} | {_f(r['min_gap_p50_m'], 2)} "
                       f"| {_f(r['makespan_ratio_median'], 2)} "
                       f"| {_f(r['turn_rate_rms_radps_mean'], 3)} "
                       f"| {_f(r['jerk_rms_mps3_mean'], 1)} |")
    return "\n".join(out)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--variants", nargs="+", default=["off:"])
    ap.add_argument("--per-family", type=int, default=20)
    ap.add_argument("--families", nargs="+", default=None, help="default: all of the spec")
    ap.add_argument("--workers", type=int, default=1)
    ap.add_argument("--tag", default="")
    ap.add_argument("--out", default="bench/results")
    a = ap.parse_args()
    if a.per_family < 1:
        raise SystemExit("--per-family must be >= 1")
    variants = [parse_variant(v) for v in a.variants]
    fams = a.families or list(load_spec("fair").families)
    tasks = [(n, p, f, i) for n, p in variants for f in fams for i in range(a.per_family)]
    t0, load0 = time.time(), os.getloadavg()[0]
    if a.workers > 1:
        with ProcessPoolExecutor(a.workers) as ex:
            runs = list(ex.map(run_one, tasks))
    else:
        runs = [run_one(t) for t in tasks]
    rows = summarise(runs)
    print(table(rows))
    meta = {"python": platform.python_version(), "cpu_count": os.cpu_count(),
            "load_1min_start": load0, "load_1min_end": os.getloadavg()[0],
            "wall_s": time.time() - t0, "per_family": a.per_family,
            "variants": {n: p for n, p in variants}}
    out = pathlib.Path(a.out) / f"fair_subset{'_' + a.tag if a.tag else ''}.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({"meta": meta, "rows": rows, "runs": runs}, indent=1))
    print(f"wrote {out} (load {load0:.2f} -> {meta['load_1min_end']:.2f}, "
          f"{meta['wall_s']:.0f} s)")


if __name__ == "__main__":
    main()
