"""CLI: exit codes (0 ok, 2 user error without traceback, 1 internal failure) and outputs."""

from __future__ import annotations

import json
import subprocess
import sys
import types
from pathlib import Path

import pytest
from test_metrics_synth import fake_simulate
from uvswarm import builtins
from uvswarm.cli import main
from uvswarm.resultio import save_npz



@pytest.fixture
def fake_sim_module(monkeypatch):
    """Installs a uvswarm.simulate module whose simulate() is the closed-form fake."""
    mod = types.ModuleType("uvswarm.simulate")
    mod.simulate = fake_simulate
    monkeypatch.setitem(sys.modules, "uvswarm.simulate", mod)
    return mod


def test_help_exits_zero(capsys):
    with pytest.raises(SystemExit) as e:
        main(["--help"])
    assert e.value.code == 0 and "reproduce" in capsys.readouterr().out


def test_missing_command_is_usage_error(capsys):
    with pytest.raises(SystemExit) as e:
        main([])
    assert e.value.code == 2 and "COMMAND" in capsys.readouterr().err


def test_bad_option_value_is_usage_error(capsys):
    with pytest.raises(SystemExit) as e:
        main(["reproduce", "--seeds", "0"])
    assert e.value.code == 2 and "must be an integer >= 1" in capsys.readouterr().err


def test_list_shows_scenarios_and_planners(capsys):
    assert main(["list"]) == 0
    out = capsys.readouterr().out
    for name in ("scenario1", "scenario2", "head_on", "circle_swap_16", "uavf", "vfh_plus",
                 "vfh_star"):
        assert name in out


def test_bad_scenario_file_exit_2_with_location(tmp_path, capsys):
    f = tmp_path / "bad.toml"
    f.write_text('name = "x"\ndt_s = -1.0\n[[drones]]\nid = 0\nstart_m = [0.0, 0.0]\n'
                 'goal_m = [9.0, 0.0]\n')
    assert main(["run", str(f)]) == 2
    err = capsys.readouterr().err
    assert f"{f}:2: dt_s: must be in (0, 1] s (got -1)" in err and "Traceback" not in err


@pytest.mark.parametrize("argv,msg", [
    (["run", "no_such_scenario"], "unknown built-in scenario 'no_such_scenario'"),
    (["run", "scenario1", "--planner", "astar"], "unknown planner 'astar'"),
    (["run", "circle_swap_129"], "N must be an integer in [4, 128]"),
    (["plot", "missing.npz"], "no such result file"),
    (["campaign", "--planners", "nope"], "unknown planner 'nope'"),
    (["campaign", "--perturb-m", "-1"], "--perturb-m must be >= 0"),
])
def test_user_errors_exit_2(argv, msg, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert msg in err and "Traceback" not in err


def test_plot_of_a_foreign_npz_exit_2(tmp_path, capsys):
    import numpy as np

    np.savez(tmp_path / "x.npz", a=np.zeros(2))
    assert main(["plot", str(tmp_path / "x.npz")]) == 2
    assert "not a uvswarm result" in capsys.readouterr().err


def test_run_writes_npz_metrics_and_png(tmp_path, capsys, fake_sim_module):
    out = tmp_path / "o"
    assert main(["run", "scenario1", "--planner", "vfh_star", "--seed", "2",
                 "--out", str(out)]) == 0
    m = json.loads((out / "metrics.json").read_text())
    assert m["planner"] == "vfh_star" and m["seed"] == 2 and m["scenario"] == "scenario1"
    assert (out / "result.npz").stat().st_size > 0 and (out / "trajectories.png").stat().st_size
    assert "scenario1 / vfh_star / seed 2" in capsys.readouterr().out
    assert main(["plot", str(out / "result.npz"), "--out", str(tmp_path / "p")]) == 0
    assert sorted(p.name for p in (tmp_path / "p").iterdir()) == [
        "separation.png", "trajectories.png", "ukf.png"]
    # plotting in place regenerates run's trajectories.png instead of writing a copy of it
    assert main(["plot", str(out)]) == 0
    pngs = sorted(out.glob("*.png"))
    assert [p.name for p in pngs] == ["separation.png", "trajectories.png", "ukf.png"]
    assert len({p.read_bytes() for p in pngs}) == 3


def test_run_from_toml_path(tmp_path, fake_sim_module):
    from uvswarm.scenario_io import save_scenario

    f = save_scenario(builtins.get("head_on"), tmp_path / "h.toml")
    assert main(["run", str(f), "--out", str(tmp_path / "o")]) == 0


def test_internal_failure_exit_1(tmp_path, capsys, monkeypatch):
    mod = types.ModuleType("uvswarm.simulate")

    def broken(*a, **k):
        raise RuntimeError("solver exploded")

    mod.simulate = broken
    monkeypatch.setitem(sys.modules, "uvswarm.simulate", mod)
    assert main(["run", "scenario1", "--out", str(tmp_path)]) == 1
    err = capsys.readouterr().err
    assert "internal error: RuntimeError: solver exploded" in err and "--debug" in err
    assert main(["--debug", "run", "scenario1", "--out", str(tmp_path)]) == 1
    assert "Traceback" in capsys.readouterr().err


def _python_m(*args, cwd):
    # The interpreter running the tests has uvswarm installed (wheel or editable); putting the
    # source tree on PYTHONPATH would shadow a wheel install with a package lacking _core.
    return subprocess.run([sys.executable, "-m", "uvswarm", *args], capture_output=True,
                          text=True, cwd=cwd, timeout=300, check=False)


def test_python_dash_m_entry_point(tmp_path):
    ok = _python_m("list", cwd=tmp_path)
    assert ok.returncode == 0 and "scenario2" in ok.stdout
    (tmp_path / "b.toml").write_text('name = "b"\n[[drones]]\nid = 0\nstart_m = [0, 0]\n'
                                     'goal_m = [0, 0]\n')
    bad = _python_m("run", "b.toml", cwd=tmp_path)
    assert bad.returncode == 2 and "Traceback" not in bad.stderr
    assert "b.toml:5: drones[0].goal_m: must be farther than goal_radius_m" in bad.stderr


def test_plot_saved_result_with_gif(tmp_path):
    r = fake_simulate(builtins.get("head_on"), "uavf", 0)
    f = save_npz(r, tmp_path / "h.npz")
    assert main(["plot", str(f), "--gif"]) == 0
    assert (tmp_path / "h_replay.gif").stat().st_size > 0


def test_list_into_a_closed_pipe_is_not_an_error():
    """`uvswarm list | head -1` must not report an internal error."""
    import subprocess
    import sys

    proc = subprocess.Popen([sys.executable, "-m", "uvswarm", "list"], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE)
    assert proc.stdout is not None
    proc.stdout.close()  # before the CLI writes: every write then hits a closed pipe
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 0, err
    assert b"internal error" not in err
