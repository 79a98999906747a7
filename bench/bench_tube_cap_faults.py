"""UAVF under lossy, late links with and without the rules of docs/algorithm.md §5.18.

    PYTHONPATH=python python3 bench/bench_tube_cap_faults.py [--seeds 3] [--out bench/results]

The tube reach cap shrinks the braking tube of a stale track (no state message for seconds),
which is exactly what lossy links produce; this checks that it costs no safety there: per link
condition (20 % loss + 0.2 s latency, 50 % + 0.5 s) and per rule set (both rules off = main
before §5.18, the defaults), over scenario2, circle_swap_16, random_field_16_s0, four_way_4 and
formations_crossing x seeds: runs, all arrived, collisions, smallest and mean min gap.
JSON: ``<out>/tube_cap_faults.json``.
"""
from __future__ import annotations

import argparse
import json
import os
from pathlib import Path

import numpy as np

from uvswarm import builtins
from uvswarm.metrics import compute_metrics, jsonable
from uvswarm.simulate import simulate

SCENARIOS = ("scenario2", "circle_swap_16", "random_field_16_s0", "four_way_4",
             "formations_crossing")
FAULTS = ({"loss_prob": 0.2, "latency_s": 0.2}, {"loss_prob": 0.5, "latency_s": 0.5})
RULES = {"off": {"tube_reach_cap": 0, "emergency_onset": 0}, "defaults": {}}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--out", default="bench/results")
    a = ap.parse_args()
    rows = []
    for faults in FAULTS:
        for name, pp in RULES.items():
            ms = [compute_metrics(simulate(builtins.get(sc), "uavf", seed=s, planner_params=pp,
                                           **faults))
                  for sc in SCENARIOS for s in range(a.seeds)]
            gaps = [m.min_gap_m for m in ms]
            row = {**faults, "rules": name, "runs": len(ms),
                   "all_arrived": sum(bool(m.all_arrived) for m in ms),
                   "collisions": sum(m.collisions + m.obstacle_collisions for m in ms),
                   "min_gap_m": float(min(gaps)), "mean_min_gap_m": float(np.mean(gaps))}
            rows.append(row)
            print(row, flush=True)
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    doc = {"rows": rows, "scenarios": SCENARIOS, "seeds": a.seeds,
           "load_1min": os.getloadavg()[0]}
    (out / "tube_cap_faults.json").write_text(json.dumps(jsonable(doc), indent=1))


if __name__ == "__main__":
    main()
