"""End to end on the real simulator and planners: the seed's claims as outcomes.

These need uvswarm.simulate (the C++ simulator and the four planners). Baselines are run
with their documented default parameters; nothing here tunes them."""

from __future__ import annotations

import numpy as np
import pytest
from uvswarm import builtins
from uvswarm.campaign import make_tasks, run_tasks
from uvswarm.reproduce import reproduce

SCENARIOS = ("scenario1", "scenario2")
PLANNERS = ("uavf", "vfh_plus", "vfh_star", "orca")
SEEDS = tuple(range(10))  # the seeds `uvswarm reproduce` averages by default
# 10 seeds: with 5 the S2 path-length spread (sd ≈ 20 m) exceeded the UAVF–VFH* difference.


@pytest.fixture(scope="module")
def runs():
    outs = run_tasks(make_tasks(SCENARIOS, PLANNERS, SEEDS), backend="processes",
                     n_workers=2, progress=False)
    errors = [f"{o['task']}: {o['error']}\n{o.get('traceback', '')}" for o in outs
              if o["error"]]
    assert not errors, "\n".join(errors)
    return {(o["task"]["scenario"], o["task"]["planner"], o["task"]["seed"]): o["metrics"]
            for o in outs}


def test_result_honours_the_contract():
    from uvswarm.simulate import simulate

    sc = builtins.get("scenario1")
    r = simulate(sc, planner="uavf", seed=0)
    T, N = r.t_s.shape[0], len(sc.drones)
    shapes = {"p_m": (T, N, 2), "heading_rad": (T, N), "v_mps": (T, N), "omega_radps": (T, N),
              "threat": (T, N), "status": (T, N), "plan_time_us": (T, N), "active": (T, N),
              "arrived_s": (N,), "radius_m": (N,), "goal_m": (N, 2), "ids": (N,)}
    for f, shape in shapes.items():
        assert np.shape(getattr(r, f)) == shape, f
    assert np.asarray(r.pred_err).reshape(-1, 6).shape[1] == 6
    assert np.asarray(r.pred_err_horizon).reshape(-1, 5).shape[1] == 5
    assert r.planner == "uavf" and r.seed == 0 and r.scenario == sc
    assert {e["kind"] for e in r.events} <= {"threat", "replan", "near_miss", "collision",
                                             "obstacle_collision", "arrived"}


@pytest.mark.parametrize("scenario", SCENARIOS)
@pytest.mark.parametrize("planner", ("uavf", "orca"))
def test_uavf_and_orca_reach_goals_without_collision(runs, scenario, planner):
    for s in SEEDS:
        m = runs[(scenario, planner, s)]
        assert m["all_arrived"], f"seed {s}: {m['n_arrived']}/{m['n_drones']} arrived"
        assert m["collisions"] == 0, f"seed {s}: {m['encounters']}"
        assert m["obstacle_collisions"] == 0, f"seed {s}: {m['min_obstacle_clearance_m']}"
        assert m["success"]


@pytest.mark.parametrize("scenario", SCENARIOS)
@pytest.mark.parametrize("planner", ("vfh_plus", "vfh_star"))
def test_baselines_reach_goals(runs, scenario, planner):
    """The reactive baselines with their author-sized window (docs §6.2) all arrive; their
    contacts are reported, not asserted (VFH* touches once in scenario2, seed 4: docs §6.4)."""
    for s in SEEDS:
        m = runs[(scenario, planner, s)]
        assert m["all_arrived"], f"seed {s}: {m['n_arrived']}/{m['n_drones']} arrived"
        assert m["obstacle_collisions"] == 0, f"seed {s}: {m['min_obstacle_clearance_m']}"


def _mean(runs, scenario, planner, field):
    return float(np.mean([runs[(scenario, planner, s)][field] for s in SEEDS]))


def test_scenario1_uavf_beats_vfh_star_and_vfh_plus_is_least_smooth(runs):
    """Seed Scenario 1 claims, reproduced: shorter and faster than VFH*, VFH+ least smooth."""
    for field in ("total_path_length_m", "makespan_s"):
        u, s = _mean(runs, "scenario1", "uavf", field), _mean(runs, "scenario1", "vfh_star", field)
        assert u < s, f"scenario1 {field}: UAVF {u:.2f} vs VFH* {s:.2f}"
    hc = {p: _mean(runs, "scenario1", p, "heading_change_rad") for p in PLANNERS}
    assert max(hc, key=hc.get) == "vfh_plus", hc


def test_scenario2_uavf_ties_vfh_star(runs):
    """Seed Scenario 2 claims UAVF −3.90 % length and −19.06 % time vs VFH*. With the
    braking-safe UAVF (issue 9) merged with the turn-rate profiles (issue 13) UAVF flies
    ≈ 750 m / 40 s against VFH*'s ≈ 835 m / 45 s (window sized for the drone, docs §6.4).
    Asserted: UAVF no worse than VFH* by more than 5 %, and ORCA (same tracks, same global
    path as VFH*) no worse than VFH*."""
    for field in ("total_path_length_m", "makespan_s"):
        u, s = _mean(runs, "scenario2", "uavf", field), _mean(runs, "scenario2", "vfh_star", field)
        o = _mean(runs, "scenario2", "orca", field)
        assert u < 1.05 * s, f"scenario2 {field}: UAVF {u:.2f} vs VFH* {s:.2f}"
        assert o < 1.05 * s, f"scenario2 {field}: ORCA {o:.2f} vs VFH* {s:.2f}"


def test_reproduce_quick_on_the_real_simulator(tmp_path):
    rep = reproduce(tmp_path, quick=True, backend="processes", n_workers=2, progress=False)
    assert len(rep["rows"]) == 8 and (tmp_path / "table.md").is_file()
    assert (tmp_path / "scenario1_trajectories.png").stat().st_size > 10_000


def test_simulator_results_round_trip_through_npz_and_plot(tmp_path):
    from uvswarm.cli import main
    from uvswarm.metrics import compute_metrics
    from uvswarm.resultio import load_npz, save_npz
    from uvswarm.simulate import simulate

    r = simulate(builtins.get("scenario2"), planner="vfh_star", seed=1)
    back = load_npz(save_npz(r, tmp_path / "r.npz"))
    assert type(back) is type(r) and back.scenario == r.scenario
    assert compute_metrics(back).to_dict() == compute_metrics(r).to_dict()
    assert main(["plot", str(tmp_path / "r.npz")]) == 0
