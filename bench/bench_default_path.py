"""Issue 10, sixth pass: CPU of the default ``simulate()`` path (prediction errors recorded, so
no horizon thinning) on bench_sim's dense random field, or with ``--no-pred-err`` the options
bench_sim uses (records off, thinning on). Prints CPU µs per drone-step of the run (thread
CPU of the simulate call) as JSON; use with bench/ab_cpu.py to compare builds.

    PYTHONPATH=python python bench/bench_default_path.py --n 1000 --steps 10 [--no-pred-err]
"""
from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from bench_sim import dense_field  # noqa: E402

from uvswarm.simulate import simulate  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--n", type=int, default=1000)
    ap.add_argument("--steps", type=int, default=10)
    ap.add_argument("--area", type=float, default=400.0)
    ap.add_argument("--no-pred-err", action="store_true")
    args = ap.parse_args()
    sc = dense_field(args.n, args.area, seed=args.n, t_max_s=args.steps * 0.1)
    opts = {"record_prediction_errors": False} if args.no_pred_err else {}
    t0 = time.thread_time()
    res = simulate(sc, **opts)
    cpu = time.thread_time() - t0
    print(json.dumps({"n": args.n, "steps": args.steps, "area": args.area,  # noqa: T201
                      "record_prediction_errors": not args.no_pred_err,
                      "cpu_us_per_drone_step": 1e6 * cpu / (args.n * args.steps),
                      "pred_err_rows": int(len(res.pred_err))}))


if __name__ == "__main__":
    main()
