"""Dense swarms (issue 9): collisions, minimum gap, makespan ratio and timeouts of a planner on
circle swaps, random dense fields, crossing families and the intruder swap.

The makespan ratio is makespan / straight-line time (``generators.straight_line_time_s``: the
longest drone's straight line from its initial speed at a_max up to v_max, until within the
goal radius); ``ratio_cruise`` uses UAVF's cruise speed (8 m/s) instead of v_max. A timeout is
a run in which some cooperative drone did not arrive by t_max (3 × straight-line + 60 s).

    python bench/bench_dense.py                       # default families -> bench/results/dense.json
    python bench/bench_dense.py --cases circle_swap_50 circle_swap_100 --seeds 0
    python bench/bench_dense.py --quick               # small cases only (about a minute)
    python bench/bench_dense.py --cases circle_swap_50 --loss 0.2 --latency 0.2   # faulty links

Cases are built-in names (``uvswarm.builtins.get``), so any family member can be measured.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import platform
import statistics
import time
from pathlib import Path
from typing import Any, Dict, List

from uvswarm import builtins
from uvswarm.generators import straight_line_time_s
from uvswarm.metrics import compute_metrics
from uvswarm.simulate import simulate

DEFAULT_CASES = [
    "circle_swap_8", "circle_swap_16", "circle_swap_32", "circle_swap_50", "circle_swap_64",
    "random_field_16_s0", "random_field_32_s1", "random_field_13_s1_c3", "four_way_4",
    "multi_lane_3x3", "crossing_45", "crossing_150", "head_on",
    "circle_swap_8_intruder_v6", "circle_swap_8_intruder_v10",
]
QUICK_CASES = ["circle_swap_8", "circle_swap_16", "random_field_16_s0", "four_way_4",
               "crossing_90", "circle_swap_8_intruder_v10"]


def run_case(name: str, planner: str, seed: int, params: Dict[str, float],
             faults: Dict[str, float] | None = None) -> Dict[str, Any]:
    sc = builtins.get(name)
    t0 = time.perf_counter()
    kw: Dict[str, Any] = {"record_prediction_errors": False, **(faults or {})}
    if params:
        kw["planner_params"] = params
    res = simulate(sc, planner=planner, seed=seed, **kw)
    wall = time.perf_counter() - t0
    m = compute_metrics(res)
    t_sl = straight_line_time_s(sc)
    t_cr = straight_line_time_s(sc, v_ref_mps=min(8.0, sc.limits.v_max_mps))
    ms = m.makespan_s
    return {
        "case": name, "planner": planner, "seed": seed, "n_drones": len(sc.drones),
        "faults": dict(faults or {}),
        "t_max_s": sc.t_max_s, "collisions": m.collisions,
        "obstacle_collisions": m.obstacle_collisions, "min_gap_m": m.min_gap_m,
        "timeout": not m.all_arrived, "n_arrived": m.n_arrived, "makespan_s": ms,
        "straight_line_s": t_sl,
        "ratio": ms / t_sl if math.isfinite(ms) and t_sl > 0 else None,
        "ratio_cruise": ms / t_cr if math.isfinite(ms) and t_cr > 0 else None,
        "plan_time_mean_us": m.plan_time_mean_us, "wall_s": wall,
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cases", nargs="*", default=None)
    ap.add_argument("--seeds", nargs="*", type=int, default=[0])
    ap.add_argument("--planner", default="uavf")
    ap.add_argument("--param", nargs="*", default=[], help="planner params NAME=VALUE")
    ap.add_argument("--loss", type=float, default=0.0, help="message loss probability")
    ap.add_argument("--latency", type=float, default=0.0, help="message latency [s]")
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out", default="bench/results/dense.json")
    a = ap.parse_args()
    cases = a.cases or (QUICK_CASES if a.quick else DEFAULT_CASES)
    params = {k: float(v) for k, v in (p.split("=", 1) for p in a.param)}
    faults = {k: v for k, v in (("loss_prob", a.loss), ("latency_s", a.latency)) if v > 0.0}
    rows: List[Dict[str, Any]] = []
    for name in cases:
        for seed in a.seeds:
            r = run_case(name, a.planner, seed, params, faults)
            rows.append(r)
            print(f"{name:30s} seed {seed}: collisions {r['collisions']} obst "
                  f"{r['obstacle_collisions']} min gap {r['min_gap_m']:.2f} m timeout "
                  f"{r['timeout']} makespan {r['makespan_s']:.1f} s ratio {r['ratio']} "
                  f"({r['wall_s']:.0f} s wall)", flush=True)
    swaps = [r["ratio"] for r in rows if r["case"].startswith("circle_swap_")
             and "intruder" not in r["case"] and r["ratio"] is not None]
    summary = {
        "runs": len(rows), "collisions": sum(r["collisions"] for r in rows),
        "obstacle_collisions": sum(r["obstacle_collisions"] for r in rows),
        "timeouts": sum(bool(r["timeout"]) for r in rows),
        "min_gap_m": min(r["min_gap_m"] for r in rows) if rows else None,
        "circle_swap_ratio_median": statistics.median(swaps) if swaps else None,
    }
    out = {"bench": "dense", "planner": a.planner, "params": params, "faults": faults,
           "summary": summary,
           "rows": rows, "machine": {"python": platform.python_version(),
                                     "cpus": os.cpu_count(), "load": os.getloadavg()}}
    path = Path(a.out)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".tmp")
    tmp.write_text(json.dumps(out, indent=1, default=float))
    tmp.replace(path)
    print(json.dumps(summary))


if __name__ == "__main__":
    main()
