"""Crash-safe, resumable campaigns: a SIGKILLed campaign keeps every finished run and leaves no
worker behind, the rerun finishes the rest and every task id is on disk exactly once; SIGINT
and SIGTERM reap the pool; a torn last line is survived; summaries are replaced atomically;
results of another definition are refused; Dask's LocalCluster resumes what serial started."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from test_campaign import HAVE_DASK, _strip
from test_metrics_synth import fake_simulate
from uvswarm.campaign import Task, campaign, make_tasks, run_tasks
from uvswarm.campaign_run import CampaignError, run_campaign, task_id
from uvswarm.campaign_store import RUNS_FILE, RunStore, atomic_write_text, read_finished

# circle_swap_4 x uavf x 40 seeds, ~0.05-0.4 s each: enough that a signal sent after the first
# row lands part-way even on a fast machine (the faster simulator made 16 tasks marginal)
CLI_TASKS = 40


def _cli(out: Path, backend: str = "processes") -> subprocess.Popen:
    # The interpreter running the tests has uvswarm installed (wheel or editable); putting the
    # source tree on PYTHONPATH would shadow a wheel install with a package lacking _core.
    env = dict(os.environ)
    cmd = [sys.executable, "-m", "uvswarm", "campaign", "--scenarios", "circle_swap_4",
           "--planners", "uavf", "--seeds", str(CLI_TASKS), "--backend", backend,
           "--workers", "2", "--no-progress", "--out", str(out)]
    return subprocess.Popen(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True)


def _lines(out: Path) -> list[str]:
    p = out / RUNS_FILE
    return p.read_text().splitlines() if p.exists() else []


def _wait_rows(proc: subprocess.Popen, out: Path, n: int, timeout_s: float = 120.0) -> None:
    t0 = time.monotonic()
    while len(_lines(out)) < n:
        assert proc.poll() is None, f"campaign ended early: {proc.communicate()}"
        assert time.monotonic() - t0 < timeout_s, "no rows appeared"
        time.sleep(0.05)


def _children(pid: int) -> list[int]:
    """Direct children of pid (Linux /proc)."""
    kids = []
    for d in Path("/proc").iterdir():
        if d.name.isdigit():
            try:
                stat = (d / "stat").read_text()
            except OSError:
                continue
            if int(stat.rsplit(")", 1)[1].split()[1]) == pid:
                kids.append(int(d.name))
    return kids


def _descendants(pid: int) -> list[int]:
    out, todo = [], [pid]
    while todo:
        kids = _children(todo.pop())
        out += kids
        todo += kids
    return out


def _alive(pid: int) -> bool:
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return False
    return stat.rsplit(")", 1)[1].split()[0] != "Z"


def _wait_gone(pids: list[int], timeout_s: float = 15.0) -> list[int]:
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout_s:
        left = [p for p in pids if _alive(p)]
        if not left:
            return []
        time.sleep(0.1)
    return [p for p in pids if _alive(p)]


def test_sigkill_then_resume_runs_every_task_exactly_once(tmp_path):
    proc = _cli(tmp_path)
    _wait_rows(proc, tmp_path, 2)
    workers = _children(proc.pid)
    assert workers, "the pool had no worker processes"
    proc.send_signal(signal.SIGKILL)
    proc.wait(timeout=30)
    assert _wait_gone(workers) == [], "pool workers outlived a SIGKILLed client"
    done = len(_lines(tmp_path))
    assert 2 <= done < CLI_TASKS
    with (tmp_path / RUNS_FILE).open("a") as f:  # as if killed in the middle of a write
        f.write('{"id": "circle_swap_4|uavf|seed=')
    again = _cli(tmp_path)
    out, err = again.communicate(timeout=300)
    assert again.returncode == 0, err
    assert f"{done} of {CLI_TASKS} task(s) already done, running {CLI_TASKS - done}" in err
    lines = _lines(tmp_path)
    ids = [json.loads(x)["id"] for x in lines]
    assert sorted(ids) == sorted(f"circle_swap_4|uavf|seed={s}" for s in range(CLI_TASKS))
    assert len(lines) == CLI_TASKS
    doc = json.loads((tmp_path / "results.json").read_text())
    assert doc["meta"]["finished"] == CLI_TASKS and len(doc["runs"]) == CLI_TASKS
    assert "# uvswarm campaign" in out and "backend processes" in err


@pytest.mark.parametrize("sig, code", [(signal.SIGTERM, 143), (signal.SIGINT, 130)])
def test_interrupt_reaps_workers_and_keeps_finished_runs(tmp_path, sig, code):
    proc = _cli(tmp_path)
    _wait_rows(proc, tmp_path, 1)
    workers = _children(proc.pid)
    proc.send_signal(sig)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == code, err
    assert "rerun the same command to resume" in err and "Traceback" not in err
    assert _wait_gone(workers, 15.0) == []
    assert all(json.loads(x)["metrics"] for x in _lines(tmp_path))


def test_torn_tail_is_cut_and_duplicates_refused(tmp_path):
    with RunStore(tmp_path) as st:
        st.append({"id": "a", "v": 1})
        st.append({"id": "b", "v": 2})
        with pytest.raises(ValueError, match="already stored"):
            st.append({"id": "a", "v": 3})
    p = tmp_path / RUNS_FILE
    p.write_bytes(p.read_bytes() + b'{"id": "c", "v"')
    assert list(read_finished(p)) == ["a", "b"]
    with RunStore(tmp_path) as st:
        assert list(st.finished) == ["a", "b"]
        st.append({"id": "c", "v": 3})
    assert [json.loads(x)["id"] for x in p.read_text().splitlines()] == ["a", "b", "c"]
    with RunStore(tmp_path, fresh=True) as st:
        assert st.finished == {}


def test_atomic_write_replaces_whole_file_and_leaves_no_temp(tmp_path):
    target = tmp_path / "summary.md"
    atomic_write_text(target, "old")
    atomic_write_text(target, "new " * 1000)
    assert target.read_text() == "new " * 1000
    assert [p.name for p in tmp_path.iterdir()] == ["summary.md"]
    plain = tmp_path / "plain.md"
    plain.write_text("x")
    assert target.stat().st_mode & 0o777 == plain.stat().st_mode & 0o777  # not mkstemp's 0600


def test_parts_resume_and_match_an_uninterrupted_run(tmp_path):
    kw = {"backend": "serial", "simulate_fn": fake_simulate, "progress": False}
    first = campaign(["head_on"], ["uavf", "vfh_plus"], range(3), out_dir=tmp_path,
                     max_tasks=4, **kw)
    assert first["meta"]["pending"] == 2 and first["meta"]["finished"] == 4
    second = campaign(["head_on"], ["uavf", "vfh_plus"], range(3), out_dir=tmp_path, **kw)
    assert second["meta"]["resumed"] == 4 and second["meta"]["pending"] == 0
    whole = campaign(["head_on"], ["uavf", "vfh_plus"], range(3), **kw)
    strip = [{k: v for k, v in m.items() if k != "wall_time_s"} for m in second["metrics"]]
    assert strip == [{k: v for k, v in m.items() if k != "wall_time_s"}
                     for m in whole["metrics"]]
    assert len(_lines(tmp_path)) == 6


def test_results_of_another_definition_are_refused(tmp_path):
    kw = {"backend": "serial", "simulate_fn": fake_simulate, "progress": False}
    campaign(["head_on"], ["uavf"], [0], out_dir=tmp_path, **kw)
    rec = json.loads(_lines(tmp_path)[0])
    rec["digest"] = "0" * 32
    (tmp_path / RUNS_FILE).write_text(json.dumps(rec) + "\n")
    with pytest.raises(CampaignError, match="different definition"):
        campaign(["head_on"], ["uavf"], [0], out_dir=tmp_path, **kw)
    campaign(["head_on"], ["uavf"], [0], out_dir=tmp_path, fresh=True, **kw)


def test_task_ids_are_unique_and_stable():
    tasks = make_tasks(["head_on", "scenario1"], ["uavf"], [0, 1], perturb_m=0.5,
                       options={"latency_s": 0.2})
    ids = [task_id(t) for t in tasks]
    assert len(set(ids)) == 4
    assert ids[0] == 'head_on|uavf|seed=0|perturb=0.5|{"latency_s":0.2}'
    with pytest.raises(ValueError, match="same id"):
        run_campaign([Task("head_on", "uavf", 0)] * 2, backend="serial", progress=False)


def test_dask_local_cluster_resumes_a_serial_start(tmp_path):
    """The campaign extra's path: a 2-worker LocalCluster finishes what serial started."""
    tasks = make_tasks(["head_on"], ["uavf", "vfh_star"], [0, 1, 2])
    if not HAVE_DASK:  # the Makefile installs the campaign extra; a bare install says so
        with pytest.raises(ValueError, match="needs dask.distributed"):
            run_campaign(tasks, backend="dask", simulate_fn=fake_simulate, progress=False)
        return
    run_campaign(tasks, tmp_path, backend="serial", simulate_fn=fake_simulate,
                 progress=False, max_tasks=2)
    said = []
    run = run_campaign(tasks, tmp_path, backend="auto", n_workers=2,
                       simulate_fn=fake_simulate, progress=False, announce=said.append)
    assert said == ["backend dask (auto: dask.distributed is installed), 2 worker(s); 2 of 6 "
                    "task(s) already done, running 4"]
    assert run["backend"] == "dask" and run["ran"] == 4 and run["pending"] == 0
    serial = run_tasks(tasks, backend="serial", simulate_fn=fake_simulate, progress=False)
    by_id = {r["id"]: r for r in run["records"]}
    for t, o in zip(tasks, _strip(serial)):
        m = dict(by_id[task_id(t)]["metrics"])
        m.pop("wall_time_s")
        assert m["makespan_s"] == o[1]["makespan_s"] and m["seed"] == o[1]["seed"]
    assert len(_lines(tmp_path)) == 6


def test_sigkill_of_a_dask_campaign_leaves_no_process(tmp_path):
    if not HAVE_DASK:
        proc = _cli(tmp_path, "dask")
        _, err = proc.communicate(timeout=120)
        assert proc.returncode == 2 and "needs dask.distributed" in err
        return
    proc = _cli(tmp_path, "dask")
    _wait_rows(proc, tmp_path, 2)
    procs = _descendants(proc.pid)
    assert len(procs) >= 2, "the LocalCluster had no worker processes"
    proc.send_signal(signal.SIGKILL)
    proc.wait(timeout=30)
    assert _wait_gone(procs, 30.0) == [], "Dask worker processes outlived a SIGKILLed client"
    assert all(json.loads(x)["metrics"] for x in _lines(tmp_path))
