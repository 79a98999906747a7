"""Reference trajectories of the built-in scenarios (issue 10: optimisations change no result).

``python tests/trajectory_reference.py`` regenerates tests/data/trajectory_reference.npz from the
current build; tests/test_trajectory_reference.py compares a fresh run with it. The cases are
the built-ins with at most 16 drones, each over its first T_CAP_S seconds (cheap: a few
seconds in all), with the default predictor, plus short runs with the other predictors on one
multi-drone built-in and two planners besides UAVF.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Dict, Iterator, Tuple

import numpy as np

from uvswarm import builtins
from uvswarm.simulate import DEFAULT_PREDICTOR, PREDICTORS, simulate

T_CAP_S = 10.0
MAX_DRONES = 16
DATA = Path(__file__).parent / "data" / "trajectory_reference.npz"


def cases() -> Iterator[Tuple[str, str, str, float]]:
    """(builtin, planner, predictor, t_max_s) of every reference run."""
    for name in builtins.names():
        sc = builtins.get(name)
        if len(sc.drones) <= MAX_DRONES:
            yield name, "uavf", DEFAULT_PREDICTOR, min(sc.t_max_s, T_CAP_S)
    for pred in PREDICTORS:
        if pred != DEFAULT_PREDICTOR:
            yield "formations_crossing", "uavf", pred, 8.0
    for planner in ("vfh_plus", "orca"):
        yield "random_field_16_s0", planner, "ca", 8.0


def key(name: str, planner: str, pred: str) -> str:
    return f"{name}|{planner}|{pred}"


def run(name: str, planner: str, pred: str, t_max_s: float,
        threads: int = 1) -> Dict[str, np.ndarray]:
    sc = dataclasses.replace(builtins.get(name), t_max_s=t_max_s)
    res = simulate(sc, planner=planner, seed=3, predictor=pred, threads=threads)
    return {"p_m": res.p_m, "v_mps": res.v_mps, "threat": res.threat, "status": res.status}


def main() -> None:
    out: Dict[str, np.ndarray] = {}
    for name, planner, pred, t in cases():
        for field, arr in run(name, planner, pred, t).items():
            out[key(name, planner, pred) + "|" + field] = arr
    DATA.parent.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(DATA, **out)


if __name__ == "__main__":
    main()
