"""Cost of recording the planners' predictions (uvswarm.predictions, prediction_log.hpp).

    PYTHONPATH=python python3 bench/bench_prediction_log.py [--quick] [--repeats 3] \
        [--scenarios scenario2 circle_swap_16 circle_swap_32] [--out bench/results]

Per scenario, runs recording off, every step, and at the period ``uvswarm run`` chooses
(uvswarm.predictions.auto_options), interleaved ``--repeats`` times; reports the best CPU time of
the calling thread (the C++ loop runs in it with threads=1, so preemption by other processes
on a loaded machine does not count) and the best C++ wall time (Result.wall_time_s), each with
its ratio to "off" measured in the same run (also for the C++ call alone,
``_core.run_simulation``, without the Python wrapping of the arrays), the rows
kept, the bytes they take (16 + 48 S per row, and the numpy arrays' nbytes), the extra bytes
in the saved .npz and the replay page's size. Off must be bit-identical to a run without the
option (checked here too). JSON: ``<out>/prediction_log.json`` with the 1-min load average.
"""
from __future__ import annotations

import argparse
import json
import os
import tempfile
import time
from pathlib import Path

import numpy as np

from uvswarm import _core, builtins
from uvswarm.predictions import auto_options, bytes_per_row
from uvswarm.replay_html import write_replay
from uvswarm.resultio import save_npz
from uvswarm.simulate import scenario_config, simulate


def _sizes(res, tmp: Path, tag: str) -> dict:
    npz = save_npz(res, tmp / f"{tag}.npz").stat().st_size
    page = write_replay(res, tmp / f"{tag}.html").stat().st_size
    return {"npz_bytes": npz, "html_bytes": page}


def bench_scenario(name: str, repeats: int, tmp: Path) -> dict:
    sc = builtins.get(name)
    auto = auto_options(len(sc.drones), sc.t_max_s, sc.dt_s, sc.horizon_s)
    configs = {"off": {}, "every_1": {"record_predictions_every": 1}, "auto": auto}
    best: dict[str, float] = {k: float("inf") for k in configs}
    cpu: dict[str, float] = dict(best)
    core: dict[str, float] = dict(best)
    last = {}
    cfg = scenario_config(sc)
    for _ in range(repeats):
        for k, opts in configs.items():  # interleaved: load drifts hit all alike
            c0 = time.thread_time()
            _core.run_simulation({**cfg, **opts})
            core[k] = min(core[k], time.thread_time() - c0)
            c0 = time.thread_time()
            r = simulate(sc, **opts)
            cpu[k] = min(cpu[k], time.thread_time() - c0)
            best[k] = min(best[k], r.wall_time_s)
            last[k] = r
    for k in ("every_1", "auto"):
        assert np.array_equal(last[k].p_m, last["off"].p_m), "recording changed the run"
    out = {"scenario": name, "n_drones": len(sc.drones), "steps": int(last["off"].n_samples),
           "auto_every_steps": auto["record_predictions_every"], "runs": {}}
    base = _sizes(last["off"], tmp, "off")
    for k, r in last.items():
        p = r.predictions
        row = {"core_cpu_s": core[k], "core_cpu_ratio_to_off": core[k] / core["off"],
               "cpu_s": cpu[k], "cpu_ratio_to_off": cpu[k] / cpu["off"],
               "wall_s": best[k], "wall_ratio_to_off": best[k] / best["off"]}
        if p is not None:
            s = _sizes(r, tmp, k)
            row.update(rows=p.n_rows, samples=int(p.offset_s.size),
                       record_bytes=p.n_rows * bytes_per_row(p.offset_s.size),
                       numpy_bytes=int(sum(getattr(p, f).nbytes for f in
                                           ("t_s", "observer", "target", "mean_m", "cov_m2"))),
                       npz_extra_bytes=s["npz_bytes"] - base["npz_bytes"],
                       html_bytes=s["html_bytes"], html_bytes_off=base["html_bytes"])
        out["runs"][k] = row
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenarios", nargs="+",
                    default=["scenario2", "circle_swap_16", "circle_swap_32"])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--quick", action="store_true", help="scenario2 and circle_swap_16, 2 repeats")
    ap.add_argument("--out", default="bench/results")
    a = ap.parse_args()
    if a.quick:
        a.scenarios, a.repeats = ["scenario2", "circle_swap_16"], 2
    load0 = os.getloadavg()[0]
    with tempfile.TemporaryDirectory() as d:
        rows = [bench_scenario(s, a.repeats, Path(d)) for s in a.scenarios]
    for r in rows:
        print(json.dumps(r))
    doc = {"meta": {"load_1min_start": load0, "load_1min_end": os.getloadavg()[0],
                    "repeats": a.repeats, "cpus": os.cpu_count()}, "rows": rows}
    Path(a.out).mkdir(parents=True, exist_ok=True)
    (Path(a.out) / "prediction_log.json").write_text(json.dumps(doc, indent=1), encoding="utf-8")


if __name__ == "__main__":
    main()
