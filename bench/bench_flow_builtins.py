"""Issue 9 fifth pass (docs §5.20): the flow rule's effect on built-in encounters beyond the swaps.

For each case and seed, UAVF with ``flow_rule = 0`` and with the defaults: collisions, arrivals,
makespan, makespan ratio to the straight line, total path, turn-rate RMS, jerk RMS, min gap.

    python bench/bench_flow_builtins.py --seeds 0 1 2 --out bench/results/flow5_builtins.json
"""

from __future__ import annotations

import argparse
import json
import math
import os
from pathlib import Path

from uvswarm import builtins
from uvswarm.generators import straight_line_time_s
from uvswarm.metrics import compute_metrics
from uvswarm.simulate import simulate

CASES = ["scenario1", "scenario2", "head_on", "crossing_45", "crossing_90", "crossing_150",
         "four_way_4", "multi_lane_3x3", "random_field_16_s0", "random_field_32_s1",
         "random_field_13_s1_c3", "formation_obstacle_field", "circle_swap_8_intruder_v10"]
VARIANTS = {"off": {"flow_rule": 0.0}, "on": {"flow_rule": 1.0}}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cases", nargs="*", default=CASES)
    ap.add_argument("--seeds", nargs="*", type=int, default=[0])
    ap.add_argument("--out", default="bench/results/flow5_builtins.json")
    a = ap.parse_args()
    rows = []
    for name in a.cases:
        sc = builtins.get(name)
        t_sl = straight_line_time_s(sc)
        for seed in a.seeds:
            for var, params in VARIANTS.items():
                kw = {"record_prediction_errors": False}
                if params:
                    kw["planner_params"] = params
                m = compute_metrics(simulate(sc, planner="uavf", seed=seed, **kw))
                r = {"case": name, "seed": seed, "variant": var, "collisions": m.collisions,
                     "obstacle_collisions": m.obstacle_collisions, "all_arrived": m.all_arrived,
                     "makespan_s": m.makespan_s,
                     "ratio": m.makespan_s / t_sl if math.isfinite(m.makespan_s) else None,
                     "path_m": m.total_path_length_m, "turn_rate_rms": m.turn_rate_rms_radps,
                     "jerk_rms": m.jerk_rms_mps3, "min_gap_m": m.min_gap_m}
                rows.append(r)
                print(json.dumps(r), flush=True)
    out = {"bench": "flow_builtins", "rows": rows, "load": os.getloadavg()}
    Path(a.out).parent.mkdir(parents=True, exist_ok=True)
    Path(a.out).write_text(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
