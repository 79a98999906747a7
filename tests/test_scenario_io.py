"""Scenario TOML: round trips and strict validation (every message names the file, the key
path, the line where it can be found, and the allowed range)."""

from __future__ import annotations

import math
import re
from pathlib import Path

import pytest
from uvswarm.scenario import DroneSpec, Scenario
from uvswarm.scenario_io import (
    KeyLocator,
    ScenarioError,
    dumps_scenario,
    load_scenario,
    loads_scenario,
    save_scenario,
    validate_scenario,
)

BASE = """\
name = "t"
dt_s = 0.1
t_max_s = 60.0
goal_radius_m = 1.0

[fence]
R1_m = 10.0
R2_m = 30.0
R3_m = 60.0

[limits]
v_min_mps = 0.0
v_max_mps = 10.0

[[drones]]
id = 0
start_m = [0.0, 0.0]
goal_m = [100.0, 0.0]
radius_m = 0.5

[[drones]]
id = 1
start_m = [100.0, 5.0]
goal_m = [0.0, 5.0]
radius_m = 0.5

[[circles]]
center_m = [50.0, 40.0]
radius_m = 5.0

[[polygons]]
vertices_m = [[40.0, -40.0], [60.0, -40.0], [50.0, -20.0]]
"""


def line_of(text: str, needle: str, nth: int = 0) -> int:
    hits = [i for i, ln in enumerate(text.splitlines(), 1) if ln.startswith(needle)]
    return hits[nth]


def sub(old: str, new: str, nth: int = 0):
    def f(text: str) -> str:
        parts = text.split(old)
        assert len(parts) > nth + 1, old
        return old.join(parts[:nth + 1]) + new + old.join(parts[nth + 1:])
    return f


# (id, mutation, key path, message regex, line needle (text, nth) or None)
BAD = [
    ("unknown_top_key", sub('dt_s = 0.1', 'dt_s = 0.1\nspeed = 3'), "speed",
     r"unknown key 'speed'; allowed keys: name, description", ("speed", 0)),
    ("unknown_drone_key", sub('radius_m = 0.5', 'radius_m = 0.5\nmass_kg = 1', 1),
     r"drones[1].mass_kg", r"unknown key 'mass_kg'", ("mass_kg", 0)),
    ("unknown_fence_key", sub('R3_m = 60.0', 'R3_m = 60.0\nR4_m = 90.0'), "fence.R4_m",
     r"unknown key 'R4_m'; allowed keys: R1_m, R2_m, R3_m", ("R4_m", 0)),
    ("dt_string", sub('dt_s = 0.1', 'dt_s = "0.1"'), "dt_s",
     r"must be a number \(got string '0.1'\)", ("dt_s", 0)),
    ("radius_bool", sub('radius_m = 0.5', 'radius_m = true', 1), "drones[1].radius_m",
     r"must be a number \(got boolean True\)", ("radius_m", 1)),
    ("id_float", sub('id = 1', 'id = 1.5'), "drones[1].id",
     r"must be an integer \(got float 1.5\)", ("id", 1)),
    ("nan_coordinate", sub('goal_m = [100.0, 0.0]', 'goal_m = [nan, 0.0]'),
     "drones[0].goal_m[0]", r"must be a finite number \(got nan\)", ("goal_m", 0)),
    ("inf_tmax", sub('t_max_s = 60.0', 't_max_s = inf'), "t_max_s",
     r"must be a finite number \(got inf\)", ("t_max_s", 0)),
    ("negative_radius", sub('radius_m = 0.5', 'radius_m = -0.5', 1), "drones[1].radius_m",
     r"must be in \(0, inf\) m \(got -0.5\)", ("radius_m", 1)),
    ("negative_circle_radius", sub('radius_m = 5.0', 'radius_m = -5.0'), "circles[0].radius_m",
     r"must be in \(0, inf\) m \(got -5\)", ("radius_m", 2)),
    ("R1_ge_R2", sub('R1_m = 10.0', 'R1_m = 30.0'), "fence.R1_m",
     r"must be below fence.R2_m = 30 m \(R1 < R2 < R3; got R1 = 30 m\)", ("R1_m", 0)),
    ("R2_ge_R3", sub('R3_m = 60.0', 'R3_m = 20.0'), "fence.R2_m",
     r"must be below fence.R3_m = 20 m \(R1 < R2 < R3; got R2 = 30 m\)", ("R2_m", 0)),
    ("R3_too_large", sub('R3_m = 60.0', 'R3_m = 1e308'), "fence.R3_m",
     r"must be in \[0.01, 10000\] m \(got 1e\+308\)", ("R3_m", 0)),
    ("vmin_gt_vmax", sub('v_min_mps = 0.0', 'v_min_mps = 12.0'), "limits.v_max_mps",
     r"must be in \(12, 1000\] m/s \(above v_min_mps\) \(got 10\)", ("v_max_mps", 0)),
    ("negative_vmin", sub('v_min_mps = 0.0', 'v_min_mps = -1.0'), "limits.v_min_mps",
     r"must be in \[0, 1000\] m/s \(got -1\)", ("v_min_mps", 0)),
    ("start_eq_goal", sub('goal_m = [0.0, 5.0]', 'goal_m = [100.0, 5.0]'), "drones[1].goal_m",
     r"must be farther than goal_radius_m = 1 m from start_m \(distance 0 m\)",
     ("goal_m", 1)),
    ("duplicate_id", sub('id = 1', 'id = 0'), "drones[1].id",
     r"duplicate id 0 \(also drones\[0\].id\)", ("id", 1)),
    ("negative_id", sub('id = 1', 'id = -3'), "drones[1].id",
     r"must be an integer in \[0, 2147483647\] \(got -3\)", ("id", 1)),
    ("empty_drones", lambda t: t.split("[[drones]]")[0].replace('dt_s =', 'drones = []\ndt_s ='), "drones",
     r"needs at least one drone", ("drones", 0)),
    ("no_drones", lambda t: t.split("[[drones]]")[0], "drones",
     r"missing required array of tables \[\[drones\]\]", None),
    ("dt_zero", sub('dt_s = 0.1', 'dt_s = 0.0'), "dt_s",
     r"must be in \(0, 1\] s \(got 0\)", ("dt_s", 0)),
    ("dt_negative", sub('dt_s = 0.1', 'dt_s = -0.1'), "dt_s",
     r"must be in \(0, 1\] s \(got -0.1\)", ("dt_s", 0)),
    ("point_three_values", sub('start_m = [0.0, 0.0]', 'start_m = [0.0, 0.0, 1.0]'),
     "drones[0].start_m", r"must be a point \[x, y\] of 2 numbers \(got 3 values\)",
     ("start_m", 0)),
    ("missing_goal", sub('goal_m = [100.0, 0.0]\n', ''), "drones[0].goal_m",
     r"missing required key 'goal_m'", ("[[drones]]", 0)),
    ("polygon_two_vertices", sub('[[40.0, -40.0], [60.0, -40.0], [50.0, -20.0]]',
                                 '[[40.0, -40.0], [60.0, -40.0]]'),
     "polygons[0].vertices_m", r"needs at least 3 vertices \(got 2\)", ("vertices_m", 0)),
    ("polygon_collinear", sub('[50.0, -20.0]]', '[50.0, -40.0]]'), "polygons[0].vertices_m",
     r"has zero area", ("vertices_m", 0)),
    ("polygon_bowtie", sub('[[40.0, -40.0], [60.0, -40.0], [50.0, -20.0]]',
                           '[[40.0, -40.0], [60.0, -20.0], [60.0, -40.0], [42.0, -25.0]]'),
     "polygons[0].vertices_m", r"edges 0 and 2 cross: the polygon must be simple",
     ("vertices_m", 0)),
    ("goal_inside_circle", sub('goal_m = [100.0, 0.0]', 'goal_m = [52.0, 41.0]'),
     "drones[0].goal_m", r"lies within 0.5 m of circles\[0\] \(clearance -2.76", ("goal_m", 0)),
    ("start_inside_polygon", sub('start_m = [0.0, 0.0]', 'start_m = [50.0, -35.0]'),
     "drones[0].start_m", r"lies within 0.5 m of polygons\[0\]", ("start_m", 0)),
    ("overlapping_starts", sub('start_m = [100.0, 5.0]', 'start_m = [0.5, 0.5]'),
     "drones[1].start_m", (r"overlaps drones\[0\].start_m: centre distance 0.707107 m must be "
     r">= radius sum 1 m"), ("start_m", 1)),
    ("speed_above_vmax", sub('radius_m = 0.5', 'radius_m = 0.5\nspeed_mps = 11.0'),
     "drones[0].speed_mps", (r"must be in \[0, 10\] m/s \(limits.v_min_mps..v_max_mps\) "
     r"\(got 11\)"), ("speed_mps", 0)),
    ("loss_prob_one", sub('[[drones]]', '[comms]\nloss_prob = 1.0\n\n[[drones]]'),
     "comms.loss_prob", r"must be in \[0, 1\) \(got 1\)", ("loss_prob", 0)),
    ("unknown_planner", sub('[[drones]]', '[planner_params.astar]\nw = 1.0\n\n[[drones]]'),
     "planner_params.astar", r"unknown planner 'astar'; known: .*uavf", ("[planner_params", 0)),
    ("horizon_below_dt", sub('dt_s = 0.1', 'dt_s = 0.1\nhorizon_s = 0.05'), "horizon_s",
     r"must be in \[0.1, 60\] s \(at least dt_s\) \(got 0.05\)", ("horizon_s", 0)),
    ("bounds_inverted", sub('dt_s = 0.1', 'dt_s = 0.1\nbounds_m = [10.0, 0.0, 0.0, 10.0]'),
     "bounds_m", r"needs xmin < xmax and ymin < ymax", ("bounds_m", 0)),
    ("goal_out_of_bounds", sub('dt_s = 0.1', 'dt_s = 0.1\nbounds_m = [-10.0, -50.0, 90.0, 50.0]'),
     "drones[0].goal_m", r"\(100.0, 0.0\) lies outside bounds_m", ("goal_m", 0)),
    ("drones_not_array", lambda t: t.split("[[drones]]")[0].replace('dt_s =', 'drones = "many"\ndt_s ='), "drones",
     r"must be an array \(got string\)", ("drones", 0)),
    ("fence_not_table", lambda t: t.replace("[fence]\nR1_m = 10.0\nR2_m = 30.0\nR3_m = 60.0\n",
                                            "").replace('dt_s = 0.1', 'dt_s = 0.1\nfence = 3'),
     "fence", r"must be a table \(got integer\)", ("fence", 0)),
    ("empty_name", sub('name = "t"', 'name = "  "'), "name", r"must be a non-empty string",
     ("name", 0)),
]


@pytest.mark.parametrize("case", BAD, ids=[c[0] for c in BAD])
def test_bad_input_message_names_file_key_line_and_range(case, tmp_path: Path):
    _, mutate, key, pattern, needle = case
    text = mutate(BASE)
    f = tmp_path / "bad.toml"
    f.write_text(text)
    with pytest.raises(ScenarioError) as info:
        load_scenario(f)
    err = info.value
    assert isinstance(err, ValueError)
    assert err.key == key, str(err)
    assert re.search(pattern, err.message), str(err)
    assert str(f) in str(err) and key in str(err)
    if needle is not None:
        assert err.line == line_of(text, *needle), str(err)
        assert f"{f}:{err.line}: {key}: " in str(err)


def test_enough_bad_cases():
    assert len(BAD) >= 20


def test_toml_syntax_error_reports_line(tmp_path: Path):
    f = tmp_path / "syntax.toml"
    f.write_text(BASE.replace("R2_m = 30.0", "R2_m = = 30.0"))
    with pytest.raises(ScenarioError) as info:
        load_scenario(f)
    assert info.value.line == line_of(BASE, "R2_m")
    assert "invalid TOML" in str(info.value) and str(f) in str(info.value)


def test_missing_file_is_a_scenario_error(tmp_path: Path):
    with pytest.raises(ScenarioError, match=r"cannot read scenario file"):
        load_scenario(tmp_path / "nope.toml")


def test_base_loads_with_defaults_and_round_trips(tmp_path: Path):
    sc = loads_scenario(BASE)
    assert sc.drones[1].start_m == (100.0, 5.0) and sc.drones[0].heading_rad == math.pi / 2
    assert sc.polygons[0].vertices_m[2] == (50.0, -20.0)
    assert isinstance(sc.dt_s, float)
    out = save_scenario(sc, tmp_path / "rt.toml")
    assert load_scenario(out) == sc
    assert loads_scenario(dumps_scenario(sc)) == sc


def test_round_trip_keeps_awkward_floats_and_strings():
    sc = Scenario(name='we"ird \\ näme', description="line1\nline2", dt_s=1 / 30,
                  drones=(DroneSpec(0, (1e-7, -0.1 + 0.2), (123456.789, 1 / 3),
                                    heading_rad=-math.pi, radius_m=0.3),),
                  planner_params={"vfh_plus": {"tau_low": 0.123456789012345}})
    assert loads_scenario(dumps_scenario(sc)) == sc


def test_validate_programmatic_scenario():
    bad = Scenario(name="p", drones=(DroneSpec(0, (0, 0), (0, 0)),))
    with pytest.raises(ScenarioError, match=r"drones\[0\].goal_m: must be farther"):
        validate_scenario(bad)


def test_key_locator_paths():
    loc = KeyLocator(BASE)
    assert loc.line("drones[1].radius_m") == line_of(BASE, "radius_m", 1)
    assert loc.line("drones[1].start_m[0]") == line_of(BASE, "start_m", 1)
    assert loc.line("fence.R1_m") == line_of(BASE, "R1_m")
    assert loc.line("drones[5].id") is None


class _FakePlanner:
    """mu1 must exceed mu2 + mu3 + mu4 (the seed's rule), like the C++ planners."""

    def __init__(self):
        self.p = {"mu1": 6.0, "mu2": 2.0, "mu3": 1.0, "mu4": 1.0}

    def set_param(self, name, value):
        if name not in self.p:
            raise ValueError(f"unknown param {name}")
        trial = dict(self.p, **{name: value})
        if not trial["mu1"] > trial["mu2"] + trial["mu3"] + trial["mu4"]:
            raise ValueError(f"{name}: mu1 must exceed mu2 + mu3 + mu4")
        self.p = trial


@pytest.fixture
def fake_core(monkeypatch):
    import uvswarm._core as core

    monkeypatch.setattr(core, "make_planner", lambda name: _FakePlanner(), raising=False)
    monkeypatch.setattr(core, "planner_names", lambda: ["uavf", "vfh_plus", "vfh_star"],
                        raising=False)


def test_planner_params_order_does_not_matter(fake_core):
    text = BASE.replace("[[drones]]", "[planner_params.uavf]\nmu2 = 8.0\nmu1 = 20.0\n\n"
                        "[[drones]]", 1)
    assert loads_scenario(text).planner_params["uavf"] == {"mu2": 8.0, "mu1": 20.0}


def test_planner_param_errors_name_key_and_line(fake_core):
    text = BASE.replace("[[drones]]", "[planner_params.uavf]\nmu1 = 6.0\nmu2 = 9.0\n\n"
                        "[[drones]]", 1)
    with pytest.raises(ScenarioError) as info:
        loads_scenario(text, source="p.toml")
    assert info.value.key == "planner_params.uavf.mu2"
    assert info.value.line == line_of(text, "mu2")
    assert "mu1 must exceed mu2 + mu3 + mu4" in str(info.value)
    text = BASE.replace("[[drones]]", "[planner_params.uavf]\ngamma = 1.0\n\n[[drones]]", 1)
    with pytest.raises(ScenarioError, match=r"p.toml:\d+: planner_params.uavf.gamma: unknown"):
        loads_scenario(text, source="p.toml")
