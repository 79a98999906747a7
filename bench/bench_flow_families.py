"""Issue 9 fifth pass (docs §5.20): the roundabout flow rule on the safety campaign's families.

Runs the first K encounters of each family of a campaign spec (same generators and parameters as
``uvswarm campaign``) with UAVF, once with ``flow_rule = 0`` (the planner of §5.19) and once with
the defaults, and reports per family and variant: collisions, obstacle collisions, timeouts,
smallest gap and the median makespan ratio to the straight line (at v_max).

    python bench/bench_flow_families.py --count 3 --out bench/results/flow5_families.json
    python bench/bench_flow_families.py --count 3 --loss 0.2 --latency 0.2 --variants on
"""

from __future__ import annotations

import argparse
import json
import math
import os
import statistics
import time
from pathlib import Path

from uvswarm.campaign_spec import encounter_sim_seed, load_spec
from uvswarm.encounters import generate
from uvswarm.generators import straight_line_time_s
from uvswarm.metrics import compute_metrics
from uvswarm.simulate import simulate

VARIANTS = {"off": {"flow_rule": 0.0}, "on": {"flow_rule": 1.0}}


def run(sc, params, seed, faults):
    kw = {"record_prediction_errors": False, **faults}
    if params:
        kw["planner_params"] = params
    m = compute_metrics(simulate(sc, planner="uavf", seed=seed, **kw))
    t_sl = straight_line_time_s(sc)
    return {"collisions": m.collisions, "obstacle_collisions": m.obstacle_collisions,
            "timeout": not m.all_arrived, "min_gap_m": m.min_gap_m,
            "ratio": m.makespan_s / t_sl if math.isfinite(m.makespan_s) and t_sl > 0 else None}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--spec", default="safety_medium")
    ap.add_argument("--count", type=int, default=3)
    ap.add_argument("--max-drones", type=int, default=32, help="skip larger encounters")
    ap.add_argument("--variants", nargs="*", default=list(VARIANTS))
    ap.add_argument("--loss", type=float, default=0.0)
    ap.add_argument("--latency", type=float, default=0.0)
    ap.add_argument("--out", default="bench/results/flow5_families.json")
    a = ap.parse_args()
    spec = load_spec(a.spec)
    faults = {k: v for k, v in (("loss_prob", a.loss), ("latency_s", a.latency)) if v > 0.0}
    rows = []
    for fam, (count, params) in spec.families.items():
        for i in range(min(count, a.count)):
            sc = generate(fam, i, spec.seed, **params)
            if len(sc.drones) > a.max_drones:
                continue
            for var in a.variants:
                t0 = time.perf_counter()
                r = {"family": fam, "index": i, "n_drones": len(sc.drones), "variant": var,
                     **run(sc, VARIANTS[var], encounter_sim_seed(fam, i, spec.seed), faults), "wall_s": time.perf_counter() - t0}
                rows.append(r)
                print(json.dumps(r), flush=True)
    summary = {}
    for fam in spec.families:
        for var in a.variants:
            rs = [r for r in rows if r["family"] == fam and r["variant"] == var]
            if not rs:
                continue
            ratios = [r["ratio"] for r in rs if r["ratio"] is not None]
            summary[f"{fam}|{var}"] = {
                "runs": len(rs), "collisions": sum(r["collisions"] for r in rs),
                "obstacle_collisions": sum(r["obstacle_collisions"] for r in rs),
                "timeouts": sum(r["timeout"] for r in rs),
                "min_gap_m": min(r["min_gap_m"] for r in rs),
                "ratio_median": statistics.median(ratios) if ratios else None}
    out = {"bench": "flow_families", "spec": a.spec, "faults": faults, "summary": summary,
           "rows": rows, "load": os.getloadavg()}
    Path(a.out).parent.mkdir(parents=True, exist_ok=True)
    Path(a.out).write_text(json.dumps(out, indent=1))
    for k, v in summary.items():
        print(k, v)


if __name__ == "__main__":
    main()
