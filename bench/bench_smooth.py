"""Jerk and turn-rate decomposition of single runs (docs/algorithm.md §5.10).

    PYTHONPATH=python python3 bench/bench_smooth.py --scenarios scenario1 scenario2 --seed 0 \
        [--planner-params '{"w_domega": 2}'] [--planners uavf orca] [--out bench/results]

The metrics (``metrics.smoothness``) take jerk as the third difference of the sampled positions
/ dt³ and the turn rate as the heading difference / dt, pooled over active samples. Here the
planar acceleration a = v̇·t̂ + v·ω·n̂ is split, per sample, into its speed part (Δv̇/dt: steps
between speed levels) and its turn part (Δ(v·ω)/dt: steps of the lateral acceleration); the
rotation of t̂ itself (v̇·ω) is a small remainder. Σω² is split into the first 3 s (the start's
alignment turn) and the rest (encounters). JSON: ``<out>/smooth_<tag>.json``.
"""
from __future__ import annotations

import argparse
import json
import os
from pathlib import Path

import numpy as np

from uvswarm import builtins
from uvswarm.metrics import compute_metrics, wrap_angle
from uvswarm.simulate import simulate


def decompose(res) -> dict:
    """Mean-square jerk split into speed / turn parts and Σω² split into start / rest."""
    t = np.asarray(res.t_s, float)
    dt = float(np.mean(np.diff(t)))
    act = np.asarray(res.active, bool)
    v = np.asarray(res.v_mps, float)
    h = np.asarray(res.heading_rad, float)
    w = wrap_angle(np.diff(h, axis=0)) / dt                      # (T-1, N) realised turn rate
    vd = np.diff(v, axis=0) / dt                                 # (T-1, N) dv/dt per step
    lat = v[:-1] * w                                              # lateral acceleration v·ω
    j_speed = np.diff(vd, axis=0) / dt                           # (T-2, N)
    j_turn = np.diff(lat, axis=0) / dt
    ok = act[:-2] & act[1:-1] & act[2:]
    okw = act[:-1]
    start = (t[:-1] - t[0] < 3.0)[:, None] & okw
    m = compute_metrics(res)
    return {"jerk_rms_mps3": m.jerk_rms_mps3, "turn_rate_rms_radps": m.turn_rate_rms_radps,
            "jerk_speed_rms_mps3": float(np.sqrt(np.sum(np.where(ok, j_speed ** 2, 0)) / ok.sum())),
            "jerk_turn_rms_mps3": float(np.sqrt(np.sum(np.where(ok, j_turn ** 2, 0)) / ok.sum())),
            "sum_omega2_per_drone_start": float(np.sum(np.where(start, w ** 2, 0)) / act.shape[1]),
            "sum_omega2_per_drone_rest": float(np.sum(np.where(okw & ~start, w ** 2, 0))
                                               / act.shape[1]),
            "speed_flips_per_drone": float(np.sum(ok & (np.abs(j_speed) * dt > 1.0)) / act.shape[1]),
            "path_m": m.total_path_length_m, "makespan_s": m.makespan_s,
            "success": m.success, "collisions": m.collisions,
            "obstacle_collisions": m.obstacle_collisions}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenarios", nargs="+", default=["scenario1", "scenario2"])
    ap.add_argument("--planners", nargs="+", default=["uavf"])
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--planner-params", default="")
    ap.add_argument("--tag", default="default")
    ap.add_argument("--out", default="bench/results")
    a = ap.parse_args()
    pp = json.loads(a.planner_params) if a.planner_params else {}
    rows = []
    for sc in a.scenarios:
        for pl in a.planners:
            kw = {"planner_params": pp} if pp and pl == "uavf" else {}
            r = decompose(simulate(builtins.get(sc), planner=pl, seed=a.seed, **kw))
            r.update(scenario=sc, planner=pl, seed=a.seed)
            rows.append(r)
            print(json.dumps(r))
    Path(a.out).mkdir(parents=True, exist_ok=True)
    doc = {"meta": {"planner_params": pp, "load_1min": os.getloadavg()[0]}, "rows": rows}
    (Path(a.out) / f"smooth_{a.tag}.json").write_text(json.dumps(doc, indent=1), encoding="utf-8")


if __name__ == "__main__":
    main()
