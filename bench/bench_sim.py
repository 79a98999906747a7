"""Simulator throughput at scale (issue 10): µs per drone-step, per-phase breakdown, thread
speed-up, memory, and RVO2/ORCA side by side.

UAVF random fields: N drones uniform in a square sized for a fixed area per drone (400 m²:
about π·60²/400 ≈ 28 neighbours within R3 = 60 m; 1,100 m²: about 10), each flying to a random
goal, for a few seconds of simulated time, on 1 and 2 threads, prediction-error recording off.
Every case runs in its own subprocess, so its peak RSS (getrusage) is its own: bytes per drone =
(peak RSS - RSS before the run) / N (tracks, buffers and the recorded samples).

ORCA: the same fields (and a circle swap) stepped directly by RVO2 through pyrvo (holonomic
agents, no acceleration limit, perfect knowledge of every neighbour: no sensing, no tracking),
single-threaded, timing only do_step(); neighbour distance 60 m, 10 neighbours, tau 5 s, radius
0.5 + 0.5 m margin, preferred velocity 8 m/s towards the goal (the repo's orca planner defaults).

    python bench/bench_sim.py            # N = 100, 1000, 10000 -> bench/results/sim.json
    python bench/bench_sim.py --quick    # N = 100, 1000, fewer steps
"""

from __future__ import annotations

import argparse
import json
import math
import os
import platform
import resource
import subprocess
import sys
import time
from pathlib import Path
from typing import Any, Dict, List

import numpy as np

from uvswarm import _core
from uvswarm.generators import circle_swap
from uvswarm.scenario import DroneSpec, Scenario
from uvswarm.simulate import effective_scenario, scenario_config

R3_M = 60.0
PHASES = ("sensing", "tracking", "prediction", "threat", "planning", "broadcast", "motion",
          "recording", "contacts")


def dense_field(n: int, area_per_drone_m2: float, seed: int, t_max_s: float) -> Scenario:
    side = math.sqrt(n * area_per_drone_m2)
    rng = np.random.default_rng(seed)
    starts = rng.uniform(0, side, (n, 2))
    goals = rng.uniform(0, side, (n, 2))
    drones = []
    for i in range(n):
        g = goals[i] - starts[i]
        if np.linalg.norm(g) < 5.0:
            goals[i] = starts[i] + 5.0
            g = goals[i] - starts[i]
        drones.append(
            DroneSpec(id=i, start_m=tuple(starts[i]), goal_m=tuple(goals[i]),
                      heading_rad=math.atan2(g[1], g[0]), speed_mps=3.0)
        )
    return Scenario(name=f"dense-{n}", drones=tuple(drones), t_max_s=t_max_s,
                    bounds_m=(-50.0, -50.0, side + 50.0, side + 50.0))


def scenario_for(case: Dict[str, Any]) -> Scenario:
    if case["field"] == "circle_swap":
        return circle_swap(case["n"])
    return dense_field(case["n"], case["area"], seed=case["n"], t_max_s=case["steps"] * 0.1)


def mean_neighbours(sc: Scenario) -> float:
    from scipy.spatial import cKDTree

    p = np.array([d.start_m for d in sc.drones])
    return 2.0 * len(cKDTree(p).query_pairs(R3_M)) / len(p)


def rss_kb() -> int:
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") // 1024


def cpu_s() -> float:
    """User + system CPU seconds of this process so far (every thread)."""
    r = resource.getrusage(resource.RUSAGE_SELF)
    return r.ru_utime + r.ru_stime


def run_uavf(case: Dict[str, Any]) -> Dict[str, Any]:
    sc = scenario_for(case)
    ran, opt = effective_scenario(sc, "uavf", {"record_prediction_errors": False,
                                               "profile_phases": case["profile"]})
    cfg = scenario_config(ran, "uavf", 1, case["threads"], **opt)
    rss0 = rss_kb()
    cpu0 = cpu_s()
    raw = _core.run_simulation(cfg)
    cpu = cpu_s() - cpu0
    steps = len(raw["t_s"]) - 1
    ds = case["n"] * max(steps, 1)
    arrived = np.isfinite(np.asarray(raw["arrived_s"], dtype=float))
    kinds = list(raw["event_kind"])
    out = {
        "steps": steps,
        "wall_s": raw["wall_time_s"],
        "us_per_drone_step": 1e6 * raw["wall_time_s"] / ds,
        # CPU time of the process (all threads) over the run: on a shared machine the robust
        # figure for 1 thread (wall time includes preemption); setup and recording included
        "cpu_s": cpu,
        "cpu_us_per_drone_step": 1e6 * cpu / ds,
        "ms_per_step": 1e3 * raw["wall_time_s"] / max(steps, 1),
        "collisions": int(sum(1 for k in kinds if k in ("collision", 3))),
        "arrived": int(arrived.sum()),
        "peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0,
        "bytes_per_drone": 1024.0 * (resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - rss0)
        / case["n"],
    }
    if case["profile"]:
        c = raw["counters"]
        out["phase_us_per_drone_step"] = {p: c[f"prof_ns_{p}"] / 1e3 / ds for p in PHASES}
        # the phase timers read wall time: scaled by CPU / wall of the run, an estimate of
        # the CPU time per phase when the preemption is spread evenly over the phases
        f = cpu / raw["wall_time_s"] if raw["wall_time_s"] > 0 else 1.0
        out["phase_cpu_us_per_drone_step_est"] = {
            p: f * v for p, v in out["phase_us_per_drone_step"].items()}
    return out


def run_rvo2(case: Dict[str, Any]) -> Dict[str, Any]:
    import pyrvo  # test extra, installed with --no-deps (Makefile)
    from scipy.spatial import cKDTree

    sc = scenario_for(case)
    dt, v_pref, r_body = 0.1, 8.0, 0.5
    sim = pyrvo.RVOSimulator()
    sim.set_time_step(dt)
    sim.set_agent_defaults(R3_M, 10, 5.0, 5.0, r_body + 0.5, 10.0, [0.0, 0.0])
    goals = np.array([d.goal_m for d in sc.drones])
    for d in sc.drones:
        sim.add_agent([float(d.start_m[0]), float(d.start_m[1])])
    n = len(sc.drones)
    steps = case["steps"] if case["field"] != "circle_swap" else int(round(sc.t_max_s / dt))
    arrived = np.zeros(n, dtype=bool)
    pairs: set = set()
    t_step = 0.0
    for _ in range(steps):
        p = np.array([[q.x, q.y] for q in (sim.get_agent_position(i) for i in range(n))])
        arrived |= np.linalg.norm(goals - p, axis=1) <= 1.0
        pairs |= {(i, j) for i, j in cKDTree(p[~arrived]).query_pairs(2 * r_body)}
        if arrived.all():
            break
        to_goal = goals - p
        dist = np.linalg.norm(to_goal, axis=1)
        speed = np.minimum(v_pref, dist / dt)
        pref = np.where(arrived[:, None], 0.0, to_goal / np.maximum(dist, 1e-9)[:, None] * speed[:, None])
        for i in range(n):
            sim.set_agent_pref_velocity(i, [float(pref[i, 0]), float(pref[i, 1])])
        t0 = time.perf_counter()
        sim.do_step()
        t_step += time.perf_counter() - t0
        steps_done = _ + 1
    return {"steps": steps_done, "wall_s": t_step, "us_per_drone_step": 1e6 * t_step / (n * steps_done),
            "collisions": len(pairs), "arrived": int(arrived.sum()),
            "note": "RVO2 via pyrvo: holonomic, no acceleration limit, perfect knowledge; "
                    "collisions = distinct pairs of active agents closer than 1 m (body radii)"}


def child(case: Dict[str, Any]) -> None:
    sc = scenario_for(case)
    out = {"mean_neighbours_r3": mean_neighbours(sc)}
    out.update(run_rvo2(case) if case["planner"] == "rvo2" else run_uavf(case))
    print(json.dumps(out))  # noqa: T201 (a script)


def spawn(case: Dict[str, Any]) -> Dict[str, Any]:
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    proc = subprocess.run([sys.executable, __file__, "--child", json.dumps(case)],
                          capture_output=True, text=True, env=env, check=True)
    row = dict(case)
    row.update(json.loads(proc.stdout.strip().splitlines()[-1]))
    row["load_average_1_5_15"] = list(os.getloadavg())
    return row


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true", help="N = 100, 1000; 10 steps")
    ap.add_argument("--sizes", type=int, nargs="*", default=None)
    ap.add_argument("--threads", type=int, nargs="*", default=[1, 2])
    ap.add_argument("--steps", type=int, default=None, help="steps for N <= 1000")
    ap.add_argument("--steps-big", type=int, default=5, help="steps for N > 1000")
    ap.add_argument("--areas", type=float, nargs="*", default=[400.0, 1100.0],
                    help="m² per drone (≈ 28 and ≈ 10 neighbours within R3)")
    ap.add_argument("--swap-n", type=int, default=None, help="circle swap size (4..128)")
    ap.add_argument("--out", type=Path, default=Path(__file__).parent / "results",
                    help="directory; writes sim.json there")
    ap.add_argument("--child", default=None, help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.child:
        child(json.loads(args.child))
        return
    sizes = args.sizes or ([100, 1000] if args.quick else [100, 1000, 10000])
    steps = args.steps or (10 if args.quick else 30)
    swap_n = args.swap_n or (32 if args.quick else 100)
    rows: List[Dict[str, Any]] = []

    def go(case: Dict[str, Any]) -> None:
        row = spawn(case)
        rows.append(row)
        print(f"{case['planner']:5s} {case['field']:11s} N={case['n']:6d} area={case.get('area', 0):5.0f} "  # noqa: T201
              f"threads={case['threads']}: {row['us_per_drone_step']:9.1f} us/drone-step "
              f"(cpu {row.get('cpu_us_per_drone_step', float('nan')):9.1f}) "
              f"(neighbours {row['mean_neighbours_r3']:.1f}, load {row['load_average_1_5_15'][0]:.2f})")

    for area in args.areas:
        for n in sizes:
            st = steps if n <= 1000 else args.steps_big
            for th in args.threads:
                go({"planner": "uavf", "field": "random", "n": n, "area": area, "steps": st,
                    "threads": th, "profile": th == 1})
            go({"planner": "rvo2", "field": "random", "n": n, "area": area, "steps": st,
                "threads": 1, "profile": False})
    # profiling overhead (timers on vs off, 1 thread), and the circle swap run to the end
    go({"planner": "uavf", "field": "random", "n": sizes[min(1, len(sizes) - 1)],
        "area": args.areas[0], "steps": steps, "threads": 1, "profile": False})
    for planner in ("uavf", "rvo2"):
        go({"planner": planner, "field": "circle_swap", "n": swap_n, "area": 0.0, "steps": 0,
            "threads": 1, "profile": False})
    summary = summarise(rows)
    args.out.mkdir(parents=True, exist_ok=True)
    meta = {
        "machine": platform.machine(), "python": platform.python_version(),
        "cpu_count": os.cpu_count(), "load_average_1_5_15_end": list(os.getloadavg()),
        "dt_s": 0.1, "command": " ".join(["python", "bench/bench_sim.py"] + sys.argv[1:]),
        "note": ("wall times on a shared machine (load beside every row); uavf profile rows "
                 "time each phase with steady_clock (phase_us_per_drone_step); rvo2 rows time "
                 "RVO2's do_step only: holonomic, no acceleration limit, perfect knowledge"),
    }
    (args.out / "sim.json").write_text(json.dumps({"meta": meta, "summary": summary,
                                                   "runs": rows}, indent=2))


def summarise(rows: List[Dict[str, Any]]) -> Dict[str, Any]:
    """Per (area, N): µs per drone-step on 1 and 2 threads, speed-up, RVO2 and the ratio."""
    out: Dict[str, Any] = {}
    for r in rows:
        if r["field"] != "random":
            continue
        key = f"area{r['area']:.0f}_N{r['n']}"
        s = out.setdefault(key, {"n": r["n"], "area_per_drone_m2": r["area"],
                                 "mean_neighbours_r3": r["mean_neighbours_r3"]})
        if r["planner"] == "rvo2":
            s["rvo2_us_per_agent_step"] = r["us_per_drone_step"]
        elif r["profile"] or r["threads"] != 1:
            s[f"uavf_us_per_drone_step_{r['threads']}t"] = r["us_per_drone_step"]
            s[f"uavf_cpu_us_per_drone_step_{r['threads']}t"] = r.get("cpu_us_per_drone_step")
            s[f"load_{r['threads']}t"] = r["load_average_1_5_15"][0]
            if "phase_us_per_drone_step" in r:
                s["uavf_phase_us_per_drone_step"] = r["phase_us_per_drone_step"]
                s["uavf_phase_cpu_us_per_drone_step_est"] = r["phase_cpu_us_per_drone_step_est"]
                s["peak_rss_mb"] = r["peak_rss_mb"]
                s["bytes_per_drone"] = r["bytes_per_drone"]
    for s in out.values():
        one, two = s.get("uavf_us_per_drone_step_1t"), s.get("uavf_us_per_drone_step_2t")
        if one and two:
            s["speedup_2t"] = one / two
        if one and s.get("rvo2_us_per_agent_step"):
            s["uavf_over_rvo2"] = one / s["rvo2_us_per_agent_step"]
        cpu1 = s.get("uavf_cpu_us_per_drone_step_1t")
        if cpu1 and s.get("rvo2_us_per_agent_step"):  # RVO2's timer is wall time of do_step
            s["uavf_cpu_over_rvo2"] = cpu1 / s["rvo2_us_per_agent_step"]
    return out


if __name__ == "__main__":
    main()
