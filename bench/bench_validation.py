"""Scenario-validation benchmark (issue 12: validation was quadratic): a large simple polygon
and a large swarm through uvswarm.scenario_io.validate_scenario, against the pairwise loops it
replaced (run on a smaller size and extrapolated by n², since the full size takes minutes).
Writes JSON.

    python bench/bench_validation.py --out bench/results [--vertices 20000] [--drones 6000]
"""

from __future__ import annotations

import argparse
import json
import math
import pathlib
import platform
import time

import numpy as np

from uvswarm.scenario import DroneSpec, PolygonSpec, Scenario
from uvswarm.scenario_check import _segments_cross
from uvswarm.scenario_io import validate_scenario


def ngon(n: int) -> tuple:
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    r = 100.0 * (1 + 0.05 * np.sin(37 * t))
    return tuple((float(x), float(y)) for x, y in zip(r * np.cos(t), r * np.sin(t)))


def swarm(n: int) -> tuple:
    side = int(math.ceil(math.sqrt(n)))
    return tuple(DroneSpec(k, (3.0 * (k % side), 3.0 * (k // side)),
                           (3.0 * (k % side) + 1.5, 3.0 * (k // side) + 1000.0))
                 for k in range(n))


def pairwise_polygon(v) -> None:
    n = len(v)
    for a in range(n):
        for b in range(a + 2, n):
            if not (a == 0 and b == n - 1):
                _segments_cross(v[a], v[(a + 1) % n], v[b], v[(b + 1) % n])


def pairwise_drones(ds) -> None:
    for i in range(len(ds)):
        for j in range(i + 1, len(ds)):
            _ = math.dist(ds[i].start_m, ds[j].start_m) < ds[i].radius_m + ds[j].radius_m


def timed(fn) -> float:
    t0 = time.perf_counter()
    fn()
    return time.perf_counter() - t0


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--out", default="bench/results")
    ap.add_argument("--vertices", type=int, default=20_000)
    ap.add_argument("--drones", type=int, default=6_000)
    a = ap.parse_args()
    far = (DroneSpec(0, (-300.0, 0.0), (300.0, 0.0)), DroneSpec(1, (0.0, -300.0), (0.0, 300.0)))
    poly_sc = Scenario(name="poly", drones=far, polygons=(PolygonSpec(ngon(a.vertices)),))
    swarm_sc = Scenario(name="swarm", drones=swarm(a.drones), t_max_s=10.0)
    small_v, small_d = 2000, 1000
    res = {
        "polygon_vertices": a.vertices,
        "polygon_validate_s": timed(lambda: validate_scenario(poly_sc)),
        "polygon_pairwise_extrapolated_s": timed(lambda: pairwise_polygon(ngon(small_v)))
        * (a.vertices / small_v) ** 2,
        "drones": a.drones,
        "drones_validate_s": timed(lambda: validate_scenario(swarm_sc)),
        "drones_pairwise_extrapolated_s": timed(lambda: pairwise_drones(swarm(small_d)))
        * 2 * (a.drones / small_d) ** 2,  # start_m and goal_m
        "machine": platform.platform(),
    }
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "validation.json").write_text(json.dumps(res, indent=1))
    print(json.dumps(res, indent=1))


if __name__ == "__main__":
    main()
