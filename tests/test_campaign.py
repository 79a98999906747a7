"""Campaigns: the process-pool and Dask paths give the same answers as a serial loop; failed
runs are reported, not dropped; start perturbations are seeded, bounded and valid."""

from __future__ import annotations

import importlib.util
import json
import math

import pytest
from test_metrics_synth import failing_simulate, fake_simulate
from uvswarm import builtins
from uvswarm.campaign import Task, campaign, make_tasks, perturb_starts, run_tasks
from uvswarm.scenario_check import ScenarioError

HAVE_DASK = importlib.util.find_spec("dask") is not None and \
    importlib.util.find_spec("distributed") is not None


def _strip(outs):
    out = []
    for o in outs:
        m = dict(o["metrics"])
        m.pop("wall_time_s")
        out.append((o["task"], m))
    return out


def test_process_pool_matches_serial():
    tasks = make_tasks(["scenario1", "head_on"], ["uavf", "vfh_plus"], [0, 1])
    serial = run_tasks(tasks, backend="serial", simulate_fn=fake_simulate, progress=False)
    pool = run_tasks(tasks, backend="processes", n_workers=2, simulate_fn=fake_simulate,
                     progress=False)
    assert len(pool) == 8 and all(o["error"] is None for o in pool)
    assert _strip(pool) == _strip(serial)
    assert [o["task"]["seed"] for o in pool] == [t.seed for t in tasks]


def test_auto_backend_uses_dask_when_installed_else_processes(monkeypatch):
    import uvswarm.campaign_exec as ex

    chosen = []
    monkeypatch.setattr(ex, "_run_dask", lambda *a: chosen.append("dask"))
    monkeypatch.setattr(ex, "_run_pool", lambda *a: chosen.append("processes"))
    run_tasks([Task("head_on", "uavf", 0)] * 2, n_workers=2, progress=False)
    assert chosen == (["dask"] if HAVE_DASK else ["processes"])
    assert ex.resolve_backend("auto")[0] == chosen[0]
    monkeypatch.setattr(ex, "have_dask", lambda: False)
    run_tasks([Task("head_on", "uavf", 0)] * 2, n_workers=2, progress=False)
    assert chosen[-1] == "processes"
    assert ex.resolve_backend("auto") == (
        "processes", "auto: dask.distributed is not installed (pip install 'uvswarm[campaign]')")
    with pytest.raises(ValueError, match="needs dask.distributed"):
        run_tasks([Task("head_on", "uavf", 0)], backend="dask", progress=False)


def test_failures_are_reported_not_dropped(tmp_path):
    rep = campaign(["head_on"], ["uavf"], range(4), out_dir=tmp_path, backend="processes",
                   n_workers=2, simulate_fn=failing_simulate, progress=False)
    assert sorted(e["task"]["seed"] for e in rep["errors"]) == [1, 3]
    assert "simulated failure for seed 1" in rep["errors"][0]["error"]
    assert rep["rows"][0]["n_runs"] == 2 and rep["meta"]["failed"] == 2
    doc = json.loads((tmp_path / "results.json").read_text())
    assert len(doc["errors"]) == 2 and len(doc["runs"]) == 2


def test_campaign_aggregates_and_writes(tmp_path):
    rep = campaign(["scenario2"], ["uavf", "vfh_star"], range(3), out_dir=tmp_path,
                   perturb_m=2.0, backend="serial", simulate_fn=fake_simulate,
                   progress=False)
    assert [r["planner"] for r in rep["rows"]] == ["vfh_star", "uavf"]
    assert all(r["n_runs"] == 3 for r in rep["rows"])
    assert all(m["perturb_m"] == 2.0 for m in rep["metrics"])
    assert (tmp_path / "table.md").read_text().count("| UAVF |") == 2


def test_bad_scenario_fails_before_any_run():
    with pytest.raises(ScenarioError, match="unknown built-in scenario"):
        campaign(["nope"], ["uavf"], [0], simulate_fn=fake_simulate, progress=False)


def test_perturbation_is_seeded_bounded_and_valid():
    sc = builtins.get("circle_swap_32")
    a, b = perturb_starts(sc, 3.0, 7), perturb_starts(sc, 3.0, 7)
    c = perturb_starts(sc, 3.0, 8)
    assert a == b and a != c
    moved = [math.dist(d0.start_m, d1.start_m) for d0, d1 in zip(sc.drones, a.drones)]
    assert max(moved) <= 3.0 and min(moved) > 0.0
    assert [d.goal_m for d in a.drones] == [d.goal_m for d in sc.drones]
    assert perturb_starts(sc, 0.0, 1) is sc
    with pytest.raises(ValueError, match="perturb_m must be a finite number >= 0"):
        perturb_starts(sc, -1.0, 0)


def test_noncooperative_drones_are_not_perturbed():
    sc = builtins.get("overtaking")
    p = perturb_starts(sc, 5.0, 1)
    assert p.drones[1] == sc.drones[1] and p.drones[0] != sc.drones[0]


def test_bad_backend_and_workers():
    with pytest.raises(ValueError, match="backend must be one of"):
        run_tasks([], backend="mpi")
    with pytest.raises(ValueError, match="n_workers must be >= 1"):
        run_tasks([], n_workers=0)


def test_simulate_options_reach_the_simulator():
    good = make_tasks(["head_on"], ["uavf"], [0], options={"pred_err_horizons_s": [1.0]})
    assert run_tasks(good, backend="serial", simulate_fn=fake_simulate,
                     progress=False)[0]["error"] is None
    bad = make_tasks(["head_on"], ["uavf"], [0], options={"warp_drive": 1})
    out = run_tasks(bad, backend="serial", simulate_fn=fake_simulate, progress=False)[0]
    assert "unknown simulate() override(s) ['warp_drive']" in out["error"]
