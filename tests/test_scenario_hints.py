"""Scenario-file hints a newcomer needs: an angle that looks like degrees warns with its line,
an R1 >= R2 error points at R1's line, and scenario1.toml's commented obstacle example is
valid TOML the loader accepts once uncommented."""

from __future__ import annotations

import math
import re
import warnings
from importlib import resources

import pytest
from uvswarm.cli import main
from uvswarm.scenario_check import ScenarioWarning
from uvswarm.scenario_io import ScenarioError, loads_scenario

SC1 = resources.files("uvswarm").joinpath("scenarios/scenario1.toml").read_text("utf-8")


def _line_of(text: str, needle: str, nth: int = 0) -> int:
    lines = [k + 1 for k, ln in enumerate(text.splitlines()) if ln.strip().startswith(needle)]
    return lines[nth]


@pytest.mark.parametrize("heading,warns", [(90.0, True), (-7.0, True), (2 * math.pi, False),
                                           (-6.2, False), (0.0, False)])
def test_heading_outside_two_pi_warns_with_the_line(heading, warns):
    text = SC1.replace("heading_rad = 1.5707963267948966", f"heading_rad = {heading!r}", 1)
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        sc = loads_scenario(text, source="s1.toml")
    assert sc.drones[0].heading_rad == heading  # a warning, never a silent change
    got = [str(x.message) for x in w if issubclass(x.category, ScenarioWarning)]
    if not warns:
        assert got == []
        return
    assert len(got) == 1
    line = _line_of(text, "heading_rad")
    assert got[0].startswith(f"s1.toml:{line}: drones[0].heading_rad: ")
    assert "[-2π, 2π]" in got[0] and "radians" in got[0]


def test_cli_prints_the_warning_once_per_drone(tmp_path, capsys, monkeypatch):
    import types
    import sys

    from test_metrics_synth import fake_simulate

    mod = types.ModuleType("uvswarm.simulate")
    mod.simulate = fake_simulate
    monkeypatch.setitem(sys.modules, "uvswarm.simulate", mod)
    f = tmp_path / "deg.toml"
    f.write_text(SC1.replace("heading_rad = 1.5707963267948966", "heading_rad = 90"))
    assert main(["run", str(f), "--out", str(tmp_path / "o")]) == 0
    err = capsys.readouterr().err
    assert err.count("uvswarm run: warning: ") == 2, err
    assert f"deg.toml:{_line_of(f.read_text(), 'heading_rad', 1)}: drones[1].heading_rad" in err


@pytest.mark.parametrize("r1,r2,r3,key", [(40.0, 30.0, 60.0, "fence.R1_m"),
                                          (30.0, 30.0, 60.0, "fence.R1_m"),
                                          (10.0, 70.0, 60.0, "fence.R2_m")])
def test_fence_order_error_names_the_smaller_radius_line(r1, r2, r3, key):
    text = (SC1.replace("R1_m = 10.0", f"R1_m = {r1}").replace("R2_m = 30.0", f"R2_m = {r2}")
            .replace("R3_m = 60.0", f"R3_m = {r3}"))
    with pytest.raises(ScenarioError) as e:
        loads_scenario(text, source="f.toml")
    line = _line_of(text, key.split(".")[1])
    assert str(e.value).startswith(f"f.toml:{line}: {key}: must be below"), str(e.value)
    assert "R1 < R2 < R3" in str(e.value)


def test_scenario1_obstacle_example_loads_when_uncommented():
    block = SC1[SC1.index("# [[circles]]"):]
    assert "[[polygons]]" in block
    text = SC1[:SC1.index("# [[circles]]")] + re.sub(r"(?m)^# ?", "", block)
    sc = loads_scenario(text, source="s1-obstacles.toml")
    assert len(sc.circles) == 1 and len(sc.polygons) == 1
    assert sc.circles[0].radius_m > 0 and len(sc.polygons[0].vertices_m) == 3
    assert loads_scenario(SC1).circles == ()  # as shipped: no obstacles
