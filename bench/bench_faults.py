"""UAVF collisions on the built-in encounters under message loss and latency, and under each
injected fault / attack (failed transceiver, drop-outs, ranging bias, adversarial drone).

For every built-in up to circle_swap_16 (8 encounters) x 3 seeds: loss 0, 0.5, 0.9 at latency
0, latency 0.2, 0.5, 1.0 s at loss 0, and each fault / adversary on the first drone. Writes the
drone-drone collision counts (events of kind "collision", each pair counted once per contact)
to bench/results/faults.json.

    python bench/bench_faults.py            # everything (several minutes on 2 cores)
    python bench/bench_faults.py --quick    # 1 seed, fewer cases
    python bench/bench_faults.py --cases transceiver   # only the cases whose name contains it

The blind drone (transceiver=no_ranging on drone 0) holds by default (docs/algorithm.md §7b);
The full run adds the "messages" policy (the former behaviour) for comparison (`--cases blind_policy`).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import os
import platform
import time
from pathlib import Path
from typing import Any, Dict, List

import numpy as np

from uvswarm import _core, builtins
from uvswarm.simulate import scenario_config

ENCOUNTERS = ["scenario1", "scenario2", "head_on", "overtaking", "formations_crossing",
              "formation_obstacle_field", "circle_swap_4", "circle_swap_8"]
COLLISION = 3


def cases(quick: bool) -> List[Dict[str, Any]]:
    out: List[Dict[str, Any]] = [{"name": f"loss={p}", "kw": {"loss_prob": p}}
                                 for p in (0.0, 0.5, 0.9)]
    out += [{"name": f"latency={L}", "kw": {"latency_s": L}} for L in (0.2, 0.5, 1.0)]
    out += [{"name": f"transceiver={f}", "drone0": {"transceiver_fault": f}, "kw": {}}
            for f in ("no_broadcast", "no_ranging", "unrangeable")]
    blind_messages = {"name": "transceiver=no_ranging,blind_policy=messages",
                      "drone0": {"transceiver_fault": "no_ranging"},
                      "kw": {"faults__blind_policy": "messages"}}
    out += [{"name": f"adversary={a}", "drone0": {"adversary": a}, "kw": {}}
            for a in ("forge", "replay", "future", "outsider")]
    out += [{"name": "dropout=0.5x2s", "kw": {"faults__dropout_prob": 0.5,
                                               "faults__dropout_duration_s": 2.0}},
            {"name": "range_bias=1m", "kw": {"faults__range_bias_m": 1.0}}]
    return out[:6] if quick else out + [blind_messages]


def one(name: str, case: Dict[str, Any], seed: int) -> Dict[str, Any]:
    sc = builtins.get(name)
    if "drone0" in case:
        drones = list(sc.drones)
        drones[0] = dataclasses.replace(drones[0], **case["drone0"])
        sc = dataclasses.replace(sc, drones=tuple(drones))
    cfg = scenario_config(sc, "uavf", seed, record_prediction_errors=False, **case["kw"])
    raw = _core.run_simulation(cfg)
    return {"encounter": name, "case": case["name"], "seed": seed,
            "collisions": int(np.sum(raw["event_kind"] == COLLISION)),
            "all_arrived": bool(raw["all_arrived"]),
            "counters": {k: int(v) for k, v in raw["counters"].items() if v}}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--cases", default="", help="run only the cases whose name contains this")
    ap.add_argument("--out", default=str(Path(__file__).parent / "results" / "faults.json"))
    args = ap.parse_args()
    seeds = [1] if args.quick else [1, 2, 3]
    load0 = os.getloadavg()
    t0, c0 = time.perf_counter(), time.process_time()
    chosen = [c for c in cases(args.quick) if args.cases in c["name"]]
    rows = [one(n, c, s) for c in chosen for n in ENCOUNTERS for s in seeds]
    summary: Dict[str, Dict[str, int]] = {}
    for r in rows:
        s = summary.setdefault(r["case"], {"collisions": 0, "runs": 0, "not_arrived": 0})
        s["collisions"] += r["collisions"]
        s["runs"] += 1
        s["not_arrived"] += 0 if r["all_arrived"] else 1
    doc = {"machine": platform.platform(), "planner": "uavf", "encounters": ENCOUNTERS,
           "seeds": seeds, "wall_s": time.perf_counter() - t0, "cpu_s": time.process_time() - c0,
           "load_avg_start": load0, "load_avg_end": os.getloadavg(), "summary": summary,
           "runs": rows}
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(doc, indent=1))
    for k, v in summary.items():
        print(f"{k:28s} collisions {v['collisions']:3d} in {v['runs']} runs "
              f"(not arrived: {v['not_arrived']})")


if __name__ == "__main__":
    main()
