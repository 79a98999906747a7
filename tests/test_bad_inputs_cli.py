"""Issue 12: user mistakes that ended as an internal error (CLI exit 1, a traceback) or were
accepted as nonsense (exit 0, nothing moves). Each now exits 2 with one message naming the
field, through ``uvswarm.cli.main`` (in-process, so no install is needed)."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from uvswarm import builtins
from uvswarm.cli import main
from uvswarm.resultio import load_npz, save_npz
from uvswarm.scenario_io import ScenarioError, dumps_scenario, loads_scenario

BASE = (Path(__file__).resolve().parents[1] / "python/uvswarm/scenarios/scenario1.toml"
        ).read_text(encoding="utf-8")


def _edit(old: str, new: str) -> str:
    assert old in BASE
    return BASE.replace(old, new, 1)


def _run(tmp_path: Path, text: str | bytes, capsys) -> tuple[int, str]:
    f = tmp_path / "bad.toml"
    if isinstance(text, bytes):
        f.write_bytes(text)
    else:
        f.write_text(text, encoding="utf-8")
    rc = main(["run", str(f), "--out", str(tmp_path / "out")])
    return rc, capsys.readouterr().err


CASES = [
    ("R3_m = 60.0", "R3_m = 1e308", "fence.R3_m"),
    ("R3_m = 60.0", "R3_m = 2e4", "fence.R3_m"),
    ("R1_m = 10.0\nR2_m = 30.0\nR3_m = 60.0", "R1_m = 1e-302\nR2_m = 1e-301\nR3_m = 1e-300",
     "fence.R1_m"),
    ("start_m = [0.0, 0.0]", "start_m = [1e15, 0.0]", r"drones\[0\]\.start_m\[0\]"),
    ("bounds_m = [-40.0, -40.0, 220.0, 220.0]", "bounds_m = [-1e15, -40.0, 220.0, 220.0]",
     r"bounds_m\[0\]"),
    ("id = 1", "id = 2147483648", r"drones\[1\]\.id"),
    ("v_max_mps = 10.0", "v_max_mps = 1e100", "limits.v_max_mps"),
    ("a_max_mps2 = 6.0", "a_max_mps2 = 1e300", "limits.a_max_mps2"),
    ("omega_max_radps = 4.0", "omega_max_radps = 1e6", "limits.omega_max_radps"),
    ("dt_s = 0.1", "dt_s = 1e-6", "dt_s"),
]


@pytest.mark.parametrize("old,new,field", CASES)
def test_bad_value_exits_2_naming_the_field(tmp_path, capsys, old, new, field):
    rc, err = _run(tmp_path, _edit(old, new), capsys)
    assert rc == 2, err
    assert re.search(field, err), err
    assert "internal error" not in err and "Traceback" not in err


def test_deeply_nested_toml_exits_2(tmp_path, capsys):
    """tomllib recursed until RecursionError (exit 1)."""
    rc, err = _run(tmp_path, "x = " + "[" * 5000 + "]" * 5000 + "\n" + BASE, capsys)
    assert rc == 2, err
    assert "nested too deeply" in err and "internal error" not in err


def test_utf8_bom_is_accepted(tmp_path, capsys):
    """Editors that write a byte-order mark made the file 'invalid TOML'."""
    sc = loads_scenario("\ufeff" + BASE)
    assert sc.name == "scenario1"
    f = tmp_path / "bom.toml"
    f.write_bytes(b"\xef\xbb\xbf" + BASE.encode("utf-8"))
    from uvswarm.scenario_io import load_scenario

    assert load_scenario(f) == loads_scenario(BASE)


@pytest.mark.parametrize("cut", [0.5, 0.9, 0.99])
def test_truncated_result_npz_exits_2(tmp_path, capsys, cut):
    """A truncated result.npz raised zipfile.BadZipFile (exit 1)."""
    from uvswarm.simulate import simulate

    res = simulate(builtins.get("scenario1"), t_max_s=2.0)
    good = save_npz(res, tmp_path / "result.npz")
    data = good.read_bytes()
    bad = tmp_path / "truncated.npz"
    bad.write_bytes(data[: int(len(data) * cut)])
    with pytest.raises(ValueError, match="truncated|not a readable"):
        load_npz(bad)
    rc = main(["plot", str(bad), "--out", str(tmp_path / "plots")])
    err = capsys.readouterr().err
    assert rc == 2, err
    assert "truncated.npz" in err and "internal error" not in err


def test_garbage_npz_exits_2(tmp_path, capsys):
    bad = tmp_path / "garbage.npz"
    bad.write_bytes(b"PK\x03\x04" + bytes(range(256)) * 4)
    rc = main(["plot", str(bad), "--out", str(tmp_path / "plots")])
    assert rc == 2 and "internal error" not in capsys.readouterr().err


def test_scenario_error_for_huge_coordinates_in_python_api():
    sc = builtins.get("scenario1")
    text = dumps_scenario(sc).replace("start_m = [0.0, 0.0]", "start_m = [1e15, 1e15]")
    with pytest.raises(ScenarioError, match=r"start_m\[0\]"):
        loads_scenario(text)


def test_valid_scenarios_still_load():
    for name in builtins.names():
        sc = builtins.get(name)
        assert loads_scenario(dumps_scenario(sc)) == sc
    assert np.isfinite(loads_scenario(BASE).limits.v_max_mps)
