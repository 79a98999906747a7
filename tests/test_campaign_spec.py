"""Safety-campaign specs and summaries: strict TOML (unknown keys named with their path and
line), planners from the core's registry, paired deterministic tasks, Wilson intervals against
scipy, and the per-family summary computed from known records."""

from __future__ import annotations

import math

import pytest
from scipy.stats import binomtest
from uvswarm import campaign_spec
from uvswarm.campaign_safety import render_safety_markdown, summarize, wilson_interval
from uvswarm.campaign_spec import BUILTIN_SPECS, SpecError, load_spec, loads_spec, safety_tasks
from uvswarm.scenario_check import known_planners

GOOD = """
name = "t"
seed = 3
planners = ["uavf"]
[[faults]]
name = "nominal"
[[faults]]
name = "lossy"
loss_prob = 0.2
latency_s = 0.2
[families.crossing]
count = 2
angle_deg = [30, 150]
[families.head_on]
count = 1
"""


def test_builtin_specs_load_and_the_full_one_meets_issue_9():
    for name in BUILTIN_SPECS:
        load_spec(name)
    full = load_spec("safety")
    assert full.n_encounters >= 2000
    assert {f.name: (f.loss_prob, f.latency_s) for f in full.faults} == {
        "nominal": (0.0, 0.0), "loss20_lat200ms": (0.2, 0.2)}
    assert set(full.families) == {"head_on", "crossing", "overtaking", "circle_swap",
                                  "four_way", "dense_random", "random_obstacles"}
    assert full.families["circle_swap"][1]["n_drones"] == (4, 128)
    assert full.families["dense_random"][1]["n_drones"] == (2, 32)
    assert full.families["crossing"][1]["angle_deg"] == (30.0, 150.0)
    assert full.planners == tuple(known_planners())
    small = load_spec("safety_small")
    assert small.n_encounters * len(small.faults) == 60 and small.planners == ("uavf",)
    assert max(len(t.scenario.drones) for t in safety_tasks(small)) <= 16


def test_tasks_are_paired_deterministic_and_tagged():
    spec = loads_spec(GOOD)
    tasks = safety_tasks(spec)
    assert len(tasks) == spec.n_tasks == 6
    assert [(t.tags[0][1], t.tags[1][1], t.tags[2][1]) for t in tasks] == [
        ("crossing", 0, "nominal"), ("crossing", 0, "lossy"), ("head_on", 0, "nominal"),
        ("head_on", 0, "lossy"), ("crossing", 1, "nominal"), ("crossing", 1, "lossy")]
    assert tasks[0].scenario == tasks[1].scenario and tasks[0].seed == tasks[1].seed
    assert dict(tasks[1].options) == {"latency_s": 0.2, "loss_prob": 0.2,
                                      "record_prediction_errors": False}
    assert [t.scenario for t in safety_tasks(loads_spec(GOOD))] == [t.scenario for t in tasks]


def test_planner_names_come_from_the_core_registry(monkeypatch):
    monkeypatch.setattr(campaign_spec, "known_planners", lambda: ["uavf", "orca"])
    spec = loads_spec(GOOD.replace('planners = ["uavf"]', 'planners = ["uavf", "orca"]'))
    assert spec.planners == ("uavf", "orca")
    assert loads_spec(GOOD.replace('planners = ["uavf"]\n', "")).planners == ("uavf", "orca")


@pytest.mark.parametrize("edit, msg", [
    (("seed = 3", "sed = 3"), r"<spec>:3: sed: unknown key 'sed'"),
    (("angle_deg = [30, 150]", "angle_dg = [30, 150]"),
     r"<spec>:13: families.crossing.angle_dg: unknown parameter; allowed:"),
    (("angle_deg = [30, 150]", "angle_deg = [150, 30]"),
     r"families.crossing.angle_deg: min 150 exceeds max 30"),
    (("[families.head_on]", "[families.head_butt]"), r"families.head_butt: unknown key"),
    (("latency_s = 0.2", "latency_s = 2.0"), r"faults\[1\].latency_s: must be in \[0, 0.5\]"),
    (("loss_prob = 0.2", "loss_prob = 1.0"), r"faults\[1\].loss_prob: must be in \[0, 1\)"),
    (('name = "lossy"', 'name = "nominal"'), r"faults\[1\].name: duplicate"),
    (("loss_prob = 0.2", "loss = 0.2"), r"faults\[1\].loss: unknown key 'loss'"),
    (('planners = ["uavf"]', 'planners = ["uavf", "warp"]'), r"planners\[1\]: unknown planner"),
    (("count = 2", "count = -1"), r"families.crossing.count: must be an integer in \[0,"),
    (("count = 2", "count = 2.5"), r"families.crossing.count: must be an integer"),
    (("count = 2", "number = 2"), r"families.crossing.count: missing required key"),
    (("seed = 3", "seed = true"), r"seed: must be an integer"),
    (('name = "t"', 'name = "a b/c"'), r"name: must be 1-64 characters"),
    (("[families.crossing]", "[families.crossing]\nspeed_mps = [0, 11]"),
     r"families.crossing.speed_mps\[1\]: must be in \[0, 10\]"),
])
def test_bad_specs_name_the_key(edit, msg):
    with pytest.raises(SpecError, match=msg):
        loads_spec(GOOD.replace(*edit))


def test_bad_spec_documents():
    with pytest.raises(SpecError, match="invalid TOML"):
        loads_spec("name = ")
    with pytest.raises(SpecError, match="missing required key 'families'"):
        loads_spec('name = "x"')
    with pytest.raises(SpecError, match="every family has count = 0"):
        loads_spec("[families.head_on]\ncount = 0\n")
    with pytest.raises(SpecError, match="nested too deeply|invalid TOML"):
        loads_spec("a = " + "[" * 5000 + "]" * 5000)
    assert loads_spec("\ufeff" + GOOD).seed == 3  # a UTF-8 BOM is not an error
    with pytest.raises(SpecError, match="cannot read campaign spec"):
        load_spec("/nonexistent/spec.toml")


@pytest.mark.parametrize("k, n", [(0, 1), (0, 60), (3, 60), (60, 60), (1, 2000), (17, 40)])
def test_wilson_interval_matches_scipy(k, n):
    ci = binomtest(k, n).proportion_ci(confidence_level=0.95, method="wilson")
    lo, hi = wilson_interval(k, n)
    assert math.isclose(lo, ci.low, abs_tol=1e-9) and math.isclose(hi, ci.high, abs_tol=1e-9)
    assert wilson_interval(0, 0) is None


def _rec(fam, planner, fault, idx, gap, coll=0, arrived=True, ratio=1.2, n=2):
    m = {"collisions": coll, "obstacle_collisions": 0, "all_arrived": arrived,
         "success": arrived and not coll, "min_gap_m": gap, "n_arrived": n if arrived else 0,
         "n_drones": n, "min_obstacle_clearance_m": None,
         "makespan_ratio": ratio if arrived else None, "path_ratio": 1.05 if arrived else None}
    return {"id": f"{fam}{idx}|{planner}|{fault}", "task": {"planner": planner},
            "tags": {"family": fam, "index": idx, "fault": fault, "n_drones": n}, "metrics": m,
            "error": None}


def test_summary_counts_rates_percentiles_and_lists_failures():
    recs = [_rec("crossing", "uavf", "nominal", k, gap=float(k)) for k in range(10)]
    recs.append(_rec("crossing", "uavf", "nominal", 10, gap=-0.3, coll=2))
    recs.append(_rec("crossing", "uavf", "nominal", 11, gap=4.0, arrived=False))
    recs += [_rec("circle_swap", "vfh_plus", "lossy", 0, gap=1.0, n=50, ratio=2.0)]
    s = summarize(recs, planners=["uavf", "vfh_plus"], faults=["nominal", "lossy"])
    row = s["rows"][0]
    assert (row["fault"], row["family"], row["planner"]) == ("nominal", "crossing", "uavf")
    assert row["n"] == 12 and row["success"] == 10 and row["collided"] == 1
    assert row["timeouts"] == 1 and row["drone_collisions"] == 2
    assert row["collision_ci95"] == wilson_interval(1, 12)
    assert row["min_gap_p0_m"] == -0.3 and row["min_gap_p50_m"] == 4.0
    assert row["makespan_ratio_median"] == 1.2
    assert [f["id"] for f in row["failures"]] == ["crossing10|uavf|nominal",
                                                  "crossing11|uavf|nominal"]
    assert s["circle_swap_by_size"][0]["n_drones"] == "33-64"
    md = render_safety_markdown(s, {"name": "t"})
    assert md.index("`nominal`") < md.index("`lossy`")
    assert "8.3 % [1.5, 35.4]" in md and "timeout (0/2 arrived)" in md


def test_summary_smoothness_mean_and_median_per_family_and_planner():
    recs = []
    for k, (turn, jerk) in enumerate([(0.1, 4.0), (0.2, 6.0), (0.6, 20.0)]):
        r = _rec("head_on", "orca", "nominal", k, gap=1.0)
        r["metrics"].update(turn_rate_rms_radps=turn, jerk_rms_mps3=jerk)
        recs.append(r)
    nan = _rec("head_on", "orca", "nominal", 3, gap=1.0)   # a run without motion: NaN RMS
    nan["metrics"].update(turn_rate_rms_radps=float("nan"), jerk_rms_mps3=float("nan"))
    recs.append(nan)
    row = summarize(recs)["rows"][0]
    assert math.isclose(row["turn_rate_rms_radps_mean"], 0.3)
    assert math.isclose(row["jerk_rms_mps3_mean"], 10.0)
    assert row["turn_rate_rms_radps_median"] == 0.2 and row["jerk_rms_mps3_median"] == 6.0
    md = render_safety_markdown(summarize(recs), {"name": "t"})
    assert "| head_on | orca | 4 | 0.300 (0.200) | 10.0 (6.0) |" in md
    old = summarize([_rec("head_on", "uavf", "nominal", 0, gap=1.0)])["rows"][0]
    assert old["turn_rate_rms_radps_mean"] is None   # records of older runs: n/a, no error
