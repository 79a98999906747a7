"""Prediction benchmark: horizon error of every neighbour predictor (ca, ct, imm, intent) at
1, 2 and 3 s on Scenario 1, Scenario 2, a 16-drone circle swap and a 12-drone random field
(default noise, loss and latency), the oracle floors on the same rows (perfect-knowledge
extrapolation and perfect intent, docs/algorithm.md §4.8), the planner outcomes of the same
runs, and the filter cost
per predict+update of every model (C++ vs filterpy, ratio in one run). Writes JSON (default
bench/results/prediction.json).

    python bench/bench_prediction.py [--quick] [--out DIR] [--seeds N] [--planners uavf,...]
"""

from __future__ import annotations

import argparse
import json
import math
import os
import platform
import time
from pathlib import Path
from typing import Any

import numpy as np
from filterpy.kalman import IMMEstimator, MerweScaledSigmaPoints, UnscentedKalmanFilter

import uvswarm
from uvswarm import builtins
from uvswarm import _core as core
from uvswarm.metrics import compute_metrics
from uvswarm.prediction_floors import FLOORS, floor_rows
from uvswarm.prediction_report import rows_within
from uvswarm.scenario import DroneSpec, Scenario
from uvswarm.simulate import PREDICTORS, simulate
from bench_ukf import best_time  # the same best-of-n timer as the UKF bench (bench/ is on sys.path when run as a script)

HORIZONS = (1.0, 2.0, 3.0)
DT = 0.1


def random_field(n: int = 12, seed: int = 5, size_m: float = 160.0) -> Scenario:
    """n cooperative drones with random starts and goals in a size x size field (starts and
    goals >= 12 m apart, legs >= 0.6 size), all heading to their goals at rest."""
    rng = np.random.default_rng(seed)
    starts: list[np.ndarray] = []
    goals: list[np.ndarray] = []
    while len(starts) < n:
        s, g = rng.uniform(0, size_m, 2), rng.uniform(0, size_m, 2)
        if np.linalg.norm(g - s) < 0.6 * size_m:
            continue
        if any(np.linalg.norm(s - o) < 12.0 for o in starts) or any(
                np.linalg.norm(g - o) < 12.0 for o in goals):
            continue
        starts.append(s)
        goals.append(g)
    drones = tuple(
        DroneSpec(id=i, start_m=(float(s[0]), float(s[1])), goal_m=(float(g[0]), float(g[1])),
                  heading_rad=float(math.atan2(g[1] - s[1], g[0] - s[0])))
        for i, (s, g) in enumerate(zip(starts, goals)))
    return Scenario(name=f"random_field_{n}", drones=drones, t_max_s=120.0,
                    description=f"{n} drones, random starts and goals in {size_m:g} m")


def scenarios() -> dict[str, Scenario]:
    return {"scenario1": builtins.get("scenario1"), "scenario2": builtins.get("scenario2"),
            "circle_swap_16": builtins.get("circle_swap_16"), "random_field_12": random_field()}


def horizon_stats(rows: np.ndarray) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for h in HORIZONS:
        e = rows[np.isclose(rows[:, 3], h), 4] if len(rows) else np.zeros(0)
        out[f"{h:g}s"] = {"mean_m": float(e.mean()) if len(e) else None,
                          "p95_m": float(np.percentile(e, 95)) if len(e) else None,
                          "n": int(len(e))}
    return out


def near_stats(r, rows: np.ndarray, radius_m: float | None = None) -> np.ndarray:
    """Rows whose observer and target were within radius_m (default R2) of each other when the
    prediction was made (true positions). R2: the pairs that exchange state messages, so the
    only ones an intent can reach; R3: every pair the fence and the planner use (docs §4.7)."""
    return rows_within(r, rows, r.scenario.fence.R2_m if radius_m is None else radius_m, DT)


def floor_parts(r, sc: Scenario) -> dict[str, dict[str, np.ndarray]]:
    """{floor: {"all", "R3", "R2": rows}}: the oracle floors of docs §4.8 on the run's rows."""
    fr = floor_rows(r, r.pred_err_horizon)
    return {f: {"all": x, "R3": near_stats(r, x, sc.fence.R3_m), "R2": near_stats(r, x)}
            for f, x in fr.items()}


def _cat(parts: list[np.ndarray]) -> np.ndarray:
    parts = [x for x in parts if len(x)]
    return np.concatenate(parts) if parts else np.zeros((0, 5))


def run_cells(scs: dict[str, Scenario], planners: list[str], seeds: int,
              planner_params: dict | None = None, predictors: tuple[str, ...] = PREDICTORS,
              sim_options: dict | None = None, floors: bool = True) -> list[dict[str, Any]]:
    cells = []
    for name, sc in scs.items():
        for planner in planners:
            for pred in predictors:
                rows, near, near3, outs, fl = [], [], [], [], []
                t0 = time.perf_counter()
                for seed in range(seeds):
                    kw = {"planner_params": planner_params} if planner_params and \
                        planner == "uavf" else {}
                    r = simulate(sc, planner=planner, seed=seed, predictor=pred,
                                 pred_err_horizons_s=list(HORIZONS), **kw, **(sim_options or {}))
                    rows.append(r.pred_err_horizon)
                    near.append(near_stats(r, r.pred_err_horizon))
                    near3.append(near_stats(r, r.pred_err_horizon, sc.fence.R3_m))
                    if floors:
                        fl.append(floor_parts(r, sc))
                    m = compute_metrics(r)
                    outs.append({"success": bool(m.success), "path_m": m.total_path_length_m,
                                 "makespan_s": m.makespan_s, "min_gap_m": m.min_gap_m,
                                 "collisions": int(m.collisions)})
                allr = np.concatenate([x for x in rows if len(x)]) if any(len(x) for x in rows) \
                    else np.zeros((0, 5))
                alln, all3 = (np.concatenate([x for x in nn if len(x)]) if any(len(x) for x in nn)
                              else np.zeros((0, 5)) for nn in (near, near3))
                cell = {"scenario": name, "planner": planner, "predictor": pred, "seeds": seeds,
                        "horizon_error": horizon_stats(allr),
                        "horizon_error_within_R3": horizon_stats(all3),
                        "horizon_error_within_R2": horizon_stats(alln),
                        "success_rate": float(np.mean([o["success"] for o in outs])),
                        "path_m": float(np.mean([o["path_m"] for o in outs])),
                        "makespan_s": float(np.nanmean([o["makespan_s"] for o in outs])),
                        "min_gap_m": float(np.min([o["min_gap_m"] for o in outs])),
                        "collisions": int(sum(o["collisions"] for o in outs)),
                        "wall_s": time.perf_counter() - t0}
                if floors:
                    cell["floors"] = {f: {ps: horizon_stats(_cat([x[f][ps] for x in fl]))
                                          for ps in ("all", "R3", "R2")} for f in FLOORS}
                e3 = cell["horizon_error"]["3s"]["mean_m"]
                n3 = cell["horizon_error_within_R2"]["3s"]["mean_m"]
                r3 = cell["horizon_error_within_R3"]["3s"]["mean_m"]
                print(f"{name:16s} {planner:9s} {pred:7s} 3s mean "
                      f"{e3 if e3 is None else round(e3, 2)} m (within R3 "
                      f"{r3 if r3 is None else round(r3, 2)}, R2 "
                      f"{n3 if n3 is None else round(n3, 2)} m)  success {cell['success_rate']:.2f}"
                      f"  gap {cell['min_gap_m']:.2f}  ({cell['wall_s']:.1f} s)", flush=True)
                if floors:
                    print("    floors 3 s mean R3 / R2: " + ", ".join(
                        f"{f} {_fmt(cell['floors'][f]['R3'])} / {_fmt(cell['floors'][f]['R2'])}"
                        for f in FLOORS), flush=True)
                cells.append(cell)
    return cells


def _fmt(st: dict) -> str:
    x = st["3s"]["mean_m"]
    return "–" if x is None else f"{x:.2f}"


# ---- filter cost ---------------------------------------------------------------------------

def _truth(K: int, rng) -> tuple[np.ndarray, np.ndarray]:
    th, p, v, w = 0.3, np.zeros(2), 6.0, 0.5
    zs = []
    for k in range(K):
        if k % 80 == 0:
            w = rng.uniform(0.3, 0.9) * rng.choice([-1, 1])
        th += w * DT
        p = p + v * DT * np.array([np.cos(th), np.sin(th)])
        zs.append(np.r_[p, v * np.cos(th), v * np.sin(th)] + rng.normal(0, [0.3, 0.3, 0.1, 0.1]))
    return np.array(zs), np.diag([0.09, 0.09, 0.01, 0.01])


def _polar_fx(ctra: bool):
    def fx(x, dt):
        return (core.ctra_fx if ctra else core.ctrv_fx)(x, dt)
    return fx


def filter_costs(quick: bool) -> dict[str, Any]:
    """Seconds per predict+update (state-message update), C++ batch vs filterpy (pure-Python
    model functions, as a filterpy user writes them)."""
    rng = np.random.default_rng(0)
    K_cpp, K_fp = (2000, 100) if quick else (20000, 400)
    z, R = _truth(K_cpp, rng)
    out: dict[str, Any] = {}
    mean_hx = lambda x: np.array([x[0], x[1], x[2] * np.cos(x[3]), x[2] * np.sin(x[3])])  # noqa
    # CA (existing 6-state model)
    x6, P6 = np.r_[z[0], 0, 0], np.eye(6)
    ca = core.CaUkf2D(x6, P6, 1.0, DT)
    t_cpp = best_time(lambda: core.CaUkf2D(x6, P6, 1.0, DT).run_filter(z, R, kind="state", dt=DT)) / K_cpp
    phi, Q = core.ca_phi(DT, 2), core.ca_Q(DT, 1.0, 2)
    kf = UnscentedKalmanFilter(6, 4, DT, hx=lambda x: x[:4], fx=lambda x, dt: phi @ x,
                               points=MerweScaledSigmaPoints(6, 1.0, 2.0, 0.0))
    kf.x, kf.P, kf.Q, kf.R = x6.copy(), P6.copy(), Q, R

    def fp_run(f, steps):
        for k in range(steps):
            f.predict()
            f.update(z[k])
    t_fp = best_time(lambda: fp_run(kf, K_fp), 1) / K_fp
    out["ca"] = {"cpp_s": t_cpp, "filterpy_s": t_fp, "ratio": t_fp / t_cpp}
    del ca
    for name, ctra in (("ctrv", False), ("ctra", True)):
        n = 6 if ctra else 5
        x0 = np.r_[z[0, :2], 6.0, 0.3, 0.5, *([0.0] if ctra else [])]
        P0 = np.eye(n) * 0.5
        cls = core.CtraUkf if ctra else core.CtrvUkf
        t_cpp = best_time(lambda: cls(x0, P0, 0.5, 0.3).run_filter(z, R, "state", DT)) / K_cpp
        Qn = cls(x0, P0, 0.5, 0.3).Q(DT)
        kf = UnscentedKalmanFilter(n, 4, DT, hx=mean_hx, fx=_polar_fx(ctra),
                                   points=MerweScaledSigmaPoints(n, 1.0, 2.0, 0.0))
        kf.x, kf.P, kf.Q, kf.R = x0.copy(), P0.copy(), Qn, R
        t_fp = best_time(lambda: fp_run(kf, K_fp), 1) / K_fp
        out[name] = {"cpp_s": t_cpp, "filterpy_s": t_fp, "ratio": t_fp / t_cpp}
    x7 = np.r_[z[0], 0, 0, 0.0]
    P7 = np.eye(7) * 0.5
    Pi = np.array(core.mode_transition([2.0, 2.0], DT))
    modes = [("ca", 1.0, 2.0), ("ct", 0.3, 2.0)]
    t_cpp = best_time(lambda: core.Imm(x7, P7, [0.5, 0.5], modes).run_filter(z, R, "state", DT, Pi)) / K_cpp
    fs = []
    for kind, q, qw in modes:
        f = UnscentedKalmanFilter(7, 4, DT, hx=lambda x: x[:4],
                                  fx=lambda x, dt, k=kind: core.mode_fx(k, x, dt),
                                  points=MerweScaledSigmaPoints(7, 1.0, 2.0, 0.0))
        f.x, f.P, f.Q, f.R = x7.copy(), P7.copy(), np.array(core.mode_Q(kind, DT, q, qw)), R
        fs.append(f)
    imm = IMMEstimator(fs, np.array([0.5, 0.5]), Pi)
    t_fp = best_time(lambda: fp_run(imm, K_fp), 1) / K_fp
    out["imm_ca_ct"] = {"cpp_s": t_cpp, "filterpy_s": t_fp, "ratio": t_fp / t_cpp}
    out["note"] = ("seconds per predict + state-message update; C++ batch run_filter (GIL "
                   "released) vs filterpy with the C++ model functions as fx (CT/CTRV/CTRA/IMM) "
                   "or a numpy Phi (CA); same process")
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--out", default=str(Path(__file__).resolve().parent / "results"))
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--seeds", type=int, default=None)
    ap.add_argument("--planners", default="uavf,vfh_plus,vfh_star")
    ap.add_argument("--scenarios", default="")
    ap.add_argument("--planner-params", default="", help='JSON of UAVF parameters')
    ap.add_argument("--no-filter-cost", action="store_true", help="skip the filter timing")
    ap.add_argument("--no-floors", action="store_true", help="skip the oracle floors (docs 4.8)")
    ap.add_argument("--tag", default="", help="suffix of the JSON file name")
    ap.add_argument("--predictors", default=",".join(PREDICTORS))
    ap.add_argument("--sim-options", default="",
                    help='JSON of simulate() overrides, e.g. {"tracking__q_omega": 1.0}')
    a = ap.parse_args()
    seeds = a.seeds or (1 if a.quick else 3)
    scs = scenarios()
    if a.scenarios:
        scs = {k: v for k, v in scs.items() if k in a.scenarios.split(",")}
    planners = [p for p in a.planners.split(",") if p]
    t0 = time.perf_counter()
    pp = json.loads(a.planner_params) if a.planner_params else None
    so = json.loads(a.sim_options) if a.sim_options else None
    preds = tuple(p for p in a.predictors.split(",") if p)
    cells = run_cells(scs, planners, seeds, pp, preds, so, floors=not a.no_floors)
    costs = None if a.no_filter_cost else filter_costs(a.quick)
    out = {"bench": "prediction", "version": getattr(uvswarm, "__version__", "dev"),
           "machine": platform.machine(), "python": platform.python_version(),
           "horizons_s": list(HORIZONS), "seeds": seeds, "planners": planners,
           "predictors": list(PREDICTORS), "settings": "default noise (noisy UV ranging, "
           "bearing sigma 0.01 rad), loss 0, latency 0 (the defaults)",
           "targets": {"uavf_3s_mean_tracking_m": 4.0, "uavf_3s_mean_intent_m": 1.0},
           "uavf_planner_params": pp or {}, "sim_options": so or {}, "load_1min": os.getloadavg()[0],
           "pairs": "horizon_error: all observer-neighbour pairs; _within_R3 / _within_R2: pairs "
           "within R3 / R2 (true distance) when the prediction was made (docs 4.7)",
           "floors": "perfect-knowledge extrapolation of the true state (ca, ca_decay, ctrv, "
           "ctra, ctra_decay; best = per-row minimum) and the perfect intent (the intent flown "
           "from the prediction time, no loss, no latency), same rows and pair sets (docs 4.8)",
           "cells": cells, "filter_cost": costs, "wall_s": time.perf_counter() - t0}
    path = Path(a.out)
    path.mkdir(parents=True, exist_ok=True)
    name = f"prediction{'_' + a.tag if a.tag else ''}.json"
    (path / name).write_text(json.dumps(out, indent=1))
    print(f"wrote {path / name}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
