"""Issue 9 sixth pass (docs §5.23): the flow rule's roundabout gate against the swaps and the
built-ins the ungated rule slowed, one table of variants run in one process.

Each variant is NAME:param=value,param=value (planner params of UAVF; empty = defaults). Per
run: collisions, arrivals, makespan, ratio to the straight line at v_max, min gap; per
variant and case the median ratio, and the machine load beside them.

    python bench/bench_flow_gate.py --variants off: on:flow_rule=1 \\
        gate:flow_rule=1,flow_centre_min=6 --cases circle_swap_32 multi_lane_3x3 --seeds 0 1 \\
        --out bench/results/dense6_gate.json [--loss 0.2 --latency 0.2]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_dense import run_case  # noqa: E402

SWAPS = ["circle_swap_32", "circle_swap_50"]
OTHERS = ["multi_lane_3x3", "random_field_16_s0", "random_field_32_s1", "four_way_4",
          "random_field_13_s1_c3", "crossing_90"]


def parse_variant(text: str) -> tuple[str, dict]:
    name, _, rest = text.partition(":")
    params = {}
    for item in filter(None, rest.split(",")):
        k, v = item.split("=", 1)
        params[k] = float(v)
    return name, params


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--variants", nargs="+", required=True)
    ap.add_argument("--cases", nargs="*", default=SWAPS + OTHERS)
    ap.add_argument("--seeds", nargs="*", type=int, default=[0])
    ap.add_argument("--loss", type=float, default=0.0)
    ap.add_argument("--latency", type=float, default=0.0)
    ap.add_argument("--out", default="bench/results/dense6_gate.json")
    a = ap.parse_args()
    faults = {k: v for k, v in (("loss_prob", a.loss), ("latency_s", a.latency)) if v > 0.0}
    variants = [parse_variant(v) for v in a.variants]
    rows = []
    for case in a.cases:
        for seed in a.seeds:
            for name, params in variants:
                r = run_case(case, "uavf", seed, params, faults)
                r.update(variant=name, params=params, load=os.getloadavg()[0])
                rows.append(r)
                print(f"{case:24s} s{seed} {name:10s} ratio {r['ratio'] or float('nan'):.3f} "
                      f"arr {r['n_arrived']}/{r['n_drones']} coll {r['collisions']} "
                      f"gap {r['min_gap_m']:.2f} ({r['wall_s']:.0f} s, load "
                      f"{r['load']:.1f})", flush=True)
    table = {}
    for case in a.cases:
        for name, _ in variants:
            rs = [r for r in rows if r["case"] == case and r["variant"] == name]
            ok = [r["ratio"] for r in rs if r["ratio"] is not None]
            table[f"{case}|{name}"] = {
                "median_ratio": statistics.median(ok) if len(ok) == len(rs) and ok else None,
                "collisions": sum(r["collisions"] + r["obstacle_collisions"] for r in rs),
                "timeouts": sum(bool(r["timeout"]) for r in rs),
                "min_gap_m": min(r["min_gap_m"] for r in rs)}
            print(f"{case:24s} {name:10s} {table[f'{case}|{name}']}")
    out = {"bench": "flow_gate", "faults": faults, "variants": dict(variants),
           "table": table, "rows": rows, "load_end": os.getloadavg()}
    Path(a.out).parent.mkdir(parents=True, exist_ok=True)
    Path(a.out).write_text(json.dumps(out, indent=1, default=float))


if __name__ == "__main__":
    main()
