"""`uvswarm campaign` as a user meets it: described options with defaults, the backend that ran
is said, a campaign on non-seed scenarios is not dressed up as the seed reproduction, and spec
mistakes are exit 2 with the key path."""

from __future__ import annotations

import json

import pytest
import uvswarm.campaign_exec as ex
from uvswarm.cli import build_parser, main


def test_help_describes_every_option_with_its_default(capsys):
    with pytest.raises(SystemExit):
        build_parser().parse_args(["campaign", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    for opt in ("--spec", "--scenarios", "--planners", "--seeds", "--seed0", "--perturb-m",
                "--out", "--fresh", "--max-tasks", "--summary-only", "--backend", "--scheduler",
                "--workers", "--no-progress"):
        assert opt in text
    assert text.count("(default") >= 12
    assert "default: scenario1 scenario2" in text and "default: auto" in text
    assert "every planner of the core" in text


def test_non_seed_campaign_is_not_titled_as_the_reproduction(tmp_path, capsys):
    code = main(["campaign", "--scenarios", "head_on", "--planners", "uavf", "--seeds", "2",
                 "--backend", "serial", "--no-progress", "--out", str(tmp_path)])
    out, err = capsys.readouterr()
    assert code == 0, err
    assert "backend serial (requested), 1 worker(s); 0 of 2 task(s) already done" in err
    md = (tmp_path / "table.md").read_text()
    for text in (out, md):
        assert text.startswith("# uvswarm campaign")
        assert "reproduction" not in text and "*seed*" not in text and "n/a %" not in text
        assert "Seed claims" not in text and "UAVF vs VFH*" not in text
        assert "## Safety checks" in text and "head_on: every planner is collision-free" in text
    assert json.loads((tmp_path / "results.json").read_text())["meta"]["backend"] == "serial"


def test_seed_scenario_keeps_its_seed_columns_without_a_missing_comparison(tmp_path, capsys):
    assert main(["campaign", "--scenarios", "scenario1", "--planners", "uavf", "--seeds", "1",
                 "--backend", "serial", "--no-progress", "--out", str(tmp_path)]) == 0
    md = (tmp_path / "table.md").read_text()
    assert "| *seed* |" in md and "| 398 |" in md and "UAVF vs VFH*" not in md
    assert "## Seed claims checked against our runs" in md and "n/a %" not in md


def test_auto_backend_says_which_ran(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(ex, "have_dask", lambda: False)
    assert main(["campaign", "--scenarios", "head_on", "--planners", "uavf", "--seeds", "1",
                 "--workers", "1", "--no-progress", "--out", str(tmp_path)]) == 0
    err = capsys.readouterr().err
    assert "backend processes (auto: dask.distributed is not installed (pip install " \
           "'uvswarm[campaign]'))" in err


def test_missing_dask_is_a_user_error_naming_the_extra(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(ex, "have_dask", lambda: False)
    assert main(["campaign", "--backend", "dask", "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert "needs dask.distributed: pip install 'uvswarm[campaign]'" in err
    assert "internal error" not in err
    assert main(["campaign", "--backend", "serial", "--scheduler", "tcp://x:1",
                 "--out", str(tmp_path)]) == 2


def test_rerun_resumes_and_summary_only_reads(tmp_path, capsys):
    args = ["campaign", "--scenarios", "head_on", "--planners", "uavf", "--seeds", "3",
            "--backend", "serial", "--no-progress", "--out", str(tmp_path)]
    assert main([*args, "--max-tasks", "1"]) == 0
    assert "2 task(s) still pending" in capsys.readouterr().err
    assert main([*args, "--summary-only"]) == 0
    assert "1 of 3 task(s)" not in capsys.readouterr().err
    assert main(args) == 0
    assert "1 of 3 task(s) already done, running 2" in capsys.readouterr().err
    assert len((tmp_path / "runs.jsonl").read_text().splitlines()) == 3


@pytest.mark.parametrize("extra, msg", [
    (["--spec", "safety_small", "--seeds", "3"], "--seeds cannot be combined with --spec"),
    (["--spec", "nope.toml"], "cannot read campaign spec"),
    (["--spec", "safety_small", "--planners", "warp"], "unknown planner 'warp'"),
    (["--summary-only", "--fresh"], "--summary-only cannot be combined"),
])
def test_user_mistakes_are_exit_2(tmp_path, capsys, extra, msg):
    assert main(["campaign", "--out", str(tmp_path), *extra]) == 2
    assert msg in capsys.readouterr().err


def test_bad_spec_file_names_key_and_line(tmp_path, capsys):
    spec = tmp_path / "s.toml"
    spec.write_text('name = "x"\n[families.crossing]\ncount = 1\nangle_dg = [30, 150]\n')
    assert main(["campaign", "--spec", str(spec), "--out", str(tmp_path / "o")]) == 2
    assert f"{spec}:4: families.crossing.angle_dg: unknown parameter" in capsys.readouterr().err


def test_spec_campaign_from_the_cli(tmp_path, capsys):
    spec = tmp_path / "s.toml"
    spec.write_text('name = "mini"\nplanners = ["uavf"]\n[families.head_on]\ncount = 2\n'
                    '[families.crossing]\ncount = 1\n')
    assert main(["campaign", "--spec", str(spec), "--backend", "serial", "--no-progress",
                 "--out", str(tmp_path / "o")]) == 0
    out = capsys.readouterr().out
    assert "# uvswarm safety campaign: mini" in out and "| head_on | uavf | 2 | 2/2 |" in out
    assert "## Failed encounters" in out
