"""UAVF against a non-cooperative intruder (issue 12, docs/algorithm.md §5.12): drone-drone
collisions of ``circle_swap_intruder(n, v, offset)`` per intruder speed, lateral offset and seed.

    python bench/bench_intruder.py                       # v 4, 6, 8, 10; offsets 0, 3, -7 m; seeds 0-2
    python bench/bench_intruder.py --speeds 10 --seeds 0 1 2 3 4
"""

from __future__ import annotations

import argparse
import json
import os
from pathlib import Path

import numpy as np

from uvswarm import _core, generators
from uvswarm.simulate import scenario_config

COLLISION = 3


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=8)
    ap.add_argument("--speeds", nargs="*", type=float, default=[4.0, 6.0, 8.0, 10.0])
    ap.add_argument("--offsets", nargs="*", type=float, default=[0.0, 3.0, -7.0])
    ap.add_argument("--seeds", nargs="*", type=int, default=[0, 1, 2])
    ap.add_argument("--out", default=str(Path(__file__).parent / "results" / "intruder.json"))
    a = ap.parse_args()
    rows = []
    for v in a.speeds:
        for off in a.offsets:
            for seed in a.seeds:
                sc = generators.circle_swap_intruder(a.n, v, off)
                raw = _core.run_simulation(scenario_config(sc, "uavf", seed,
                                                           record_prediction_errors=False))
                rows.append({"v_intruder_mps": v, "offset_m": off, "seed": seed,
                             "collisions": int(np.sum(raw["event_kind"] == COLLISION)),
                             "all_arrived": bool(raw["all_arrived"])})
        hit = sum(r["collisions"] > 0 for r in rows if r["v_intruder_mps"] == v)
        print(f"v_I = {v:g} m/s: {hit} of {len(a.offsets) * len(a.seeds)} runs with a collision",
              flush=True)
    out = {"bench": "intruder", "n": a.n, "rows": rows, "load": os.getloadavg()}
    path = Path(a.out)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".tmp")
    tmp.write_text(json.dumps(out, indent=1))
    tmp.replace(path)


if __name__ == "__main__":
    main()
