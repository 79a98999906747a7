"""Issue 10: does a build change any result bit? Runs the built-in scenarios (longer than
tests/test_trajectory_reference.py: up to T_CAP_S, every size) and dense random fields with the
default ``simulate()`` options (prediction errors recorded, so no horizon thinning) and with
thinning (records off), and stores every array of the raw result; ``--compare`` reports each
array that differs in any bit (timings and profile counters excluded).

    PYTHONPATH=<python dir of build A> python bench/bitwise_vs_main.py --dump a.npz
    PYTHONPATH=<python dir of build B> python bench/bitwise_vs_main.py --dump b.npz
    python bench/bitwise_vs_main.py --compare a.npz b.npz --out bench/results/x.json
"""
from __future__ import annotations

import argparse
import dataclasses
import json
import sys
from pathlib import Path

import numpy as np

T_CAP_S = 30.0
SKIP_KEYS = ("wall_time_s", "prof_ns_", "plan_time_us")


def cases():
    from uvswarm import builtins
    sys.path.insert(0, str(Path(__file__).parent))
    from bench_sim import dense_field

    for name in builtins.names():
        sc = builtins.get(name)
        cap = T_CAP_S if len(sc.drones) <= 32 else 8.0
        yield name, dataclasses.replace(sc, t_max_s=min(sc.t_max_s, cap)), {}
    for n, area in ((60, 400.0), (40, 1100.0)):
        sc = dense_field(n, area, seed=n, t_max_s=6.0)
        yield f"dense_{n}_{int(area)}", sc, {}
        yield f"dense_{n}_{int(area)}_thin", sc, {"record_prediction_errors": False}


def flatten(prefix: str, obj, out: dict) -> None:
    if isinstance(obj, dict):
        for k, v in obj.items():
            flatten(f"{prefix}.{k}", v, out)
    elif isinstance(obj, (list, tuple)) and obj and isinstance(obj[0], dict):
        for i, v in enumerate(obj):
            flatten(f"{prefix}[{i}]", v, out)
    else:
        try:
            out[prefix] = np.asarray(obj)
        except Exception:  # noqa: BLE001 (opaque objects are not results)
            pass


def dump(path: Path) -> None:
    from uvswarm import _core
    from uvswarm.simulate import effective_scenario, scenario_config

    out: dict = {}
    for name, sc, opts in cases():
        ran, options = effective_scenario(sc, "uavf", opts)
        raw = _core.run_simulation(scenario_config(ran, "uavf", 3, 1, **options))
        flatten(name, dict(raw), out)
    keep = {k: v for k, v in out.items()
            if not any(s in k for s in SKIP_KEYS) and v.dtype != object}
    np.savez_compressed(path, **keep)


def compare(a: Path, b: Path) -> dict:
    A, B = np.load(a), np.load(b)
    diff = []
    for k in sorted(set(A.files) | set(B.files)):
        if k not in A.files or k not in B.files:
            diff.append(f"{k}: only in one")
            continue
        x, y = A[k], B[k]
        if x.shape != y.shape or x.dtype != y.dtype or x.tobytes() != y.tobytes():
            diff.append(k)
    return {"arrays": len(set(A.files) | set(B.files)), "differ": diff}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--dump", type=Path)
    ap.add_argument("--compare", type=Path, nargs=2)
    ap.add_argument("--out", type=Path)
    args = ap.parse_args()
    if args.dump:
        dump(args.dump)
    if args.compare:
        r = compare(*args.compare)
        text = json.dumps(r, indent=1)
        if args.out:
            args.out.write_text(text)
        print(text)  # noqa: T201 (a script)


if __name__ == "__main__":
    main()
