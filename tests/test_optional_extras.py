"""A plain ``pip install uvswarm`` (numpy only) runs every core command: the optional extras
(matplotlib + pillow, tqdm, dask) are blocked by an import hook in a subprocess, and each
command must still do its job, say once what the extra would add, and never report an
internal error."""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
import uvswarm

TESTS = Path(__file__).resolve().parent
#: Where the uvswarm this test imports lives (a wheel's site-packages, or python/ in the dev
#: layout), so the subprocess runs the same package.
PKG_ROOT = str(Path(uvswarm.__file__).resolve().parent.parent)

SCRIPT = textwrap.dedent("""
    import sys, types
    BLOCKED = ("matplotlib", "PIL", "tqdm", "dask", "distributed")

    class Block:
        def find_spec(self, name, path=None, target=None):
            if name.split(".")[0] in BLOCKED:
                raise ModuleNotFoundError("No module named " + repr(name) + " (blocked by the test)")
            return None

    for m in [m for m in sys.modules if m.split(".")[0] in BLOCKED]:
        del sys.modules[m]
    sys.meta_path.insert(0, Block())
    sys.path[:0] = [{pkg!r}, {tests!r}]
    if {fake!r}:
        from test_metrics_synth import fake_simulate
        mod = types.ModuleType("uvswarm.simulate")
        mod.simulate = fake_simulate
        sys.modules["uvswarm.simulate"] = mod
    from uvswarm.cli import main
    raise SystemExit(main({argv!r}))
""")


def _run(argv: list[str], cwd: Path, fake: bool = True) -> subprocess.CompletedProcess:
    code = SCRIPT.format(tests=str(TESTS), pkg=PKG_ROOT, fake=fake, argv=argv)
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          cwd=cwd, timeout=600, check=False)


def _clean(proc: subprocess.CompletedProcess) -> None:
    assert "internal error" not in proc.stderr and "Traceback" not in proc.stderr, proc.stderr


def test_the_hook_really_blocks(tmp_path):
    p = subprocess.run([sys.executable, "-c", SCRIPT.format(
        tests=str(TESTS), pkg=PKG_ROOT, fake=False, argv=[]).replace(
        "from uvswarm.cli import main", "import matplotlib")], capture_output=True, text=True,
        cwd=tmp_path, timeout=120, check=False)
    assert p.returncode != 0 and "blocked by the test" in p.stderr


def test_run_without_matplotlib_writes_results_and_one_note(tmp_path):
    # the real simulator: `uvswarm run head_on` is the README's first command
    p = _run(["run", "head_on", "--out", "o", "--gif"], tmp_path, fake=False)
    _clean(p)
    assert p.returncode == 0, p.stderr
    assert (tmp_path / "o" / "result.npz").stat().st_size > 0
    assert json.loads((tmp_path / "o" / "metrics.json").read_text())["scenario"] == "head_on"
    assert not list((tmp_path / "o").glob("*.png")) and not list((tmp_path / "o").glob("*.gif"))
    assert p.stderr.count("note: ") == 1 and "uvswarm[plot]" in p.stderr
    assert "trajectories.png and the GIF skipped" in p.stderr


def test_reproduce_no_gif_without_extras_writes_the_table(tmp_path):
    p = _run(["reproduce", "--quick", "--no-gif", "--backend", "serial", "--out", "r"],
             tmp_path)
    _clean(p)
    assert p.returncode == 0, p.stderr
    table = (tmp_path / "r" / "table.md").read_text()
    assert "## scenario1" in table and "figures_wall_time_s: skipped" in table
    assert json.loads((tmp_path / "r" / "results.json").read_text())["rows"]
    assert not list((tmp_path / "r").glob("*.png"))
    assert p.stderr.count("note: figures skipped") == 1


def test_replay_needs_no_extra(tmp_path):
    from test_metrics_synth import demo_result
    from uvswarm.resultio import save_npz

    save_npz(demo_result(), tmp_path / "result.npz")
    p = _run(["replay", "result.npz"], tmp_path)
    _clean(p)
    assert p.returncode == 0, p.stderr
    assert (tmp_path / "replay.html").stat().st_size > 1000


@pytest.mark.parametrize("argv,needle", [
    (["plot", "result.npz"], "pip install 'uvswarm[plot]'"),
    (["campaign", "--backend", "dask", "--seeds", "1", "--out", "c"], "uvswarm[campaign]"),
    (["reproduce", "--quick", "--backend", "dask", "--out", "r"], "uvswarm[campaign]"),
])
def test_commands_whose_job_needs_the_extra_exit_2_naming_it(tmp_path, argv, needle):
    from test_metrics_synth import demo_result
    from uvswarm.resultio import save_npz

    save_npz(demo_result(), tmp_path / "result.npz")
    p = _run(argv, tmp_path)
    _clean(p)
    assert p.returncode == 2 and needle in p.stderr, p.stderr
    assert not (tmp_path / "c").exists() and not (tmp_path / "r").exists()
