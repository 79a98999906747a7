"""Monte Carlo campaigns: many encounters (scenario x planner x seed, optional random
perturbation of the starts), one task each, run on Dask or a local process pool.

Backends (:mod:`uvswarm.campaign_exec`): ``dask`` (an existing cluster via ``scheduler``
address, else a ``dask.distributed.LocalCluster``; the ``campaign`` extra), ``processes``
(``concurrent.futures.ProcessPoolExecutor``), ``serial``; ``auto`` picks dask when it is
installed, else processes, and says so. Each task returns its metrics (and the full Result only
when asked), so a campaign ships kilobytes per run back to the client. With an output directory
a campaign is resumable and crash-safe (:mod:`uvswarm.campaign_run`).
"""

from __future__ import annotations

import functools
import logging
import math
import os
import traceback
from collections.abc import Callable, Iterable, Sequence
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from . import builtins
from .campaign_exec import BACKENDS, execute, resolve_backend
from .metrics import compute_metrics
from .scenario import Scenario
from .scenario_check import ScenarioError, check_scenario
from .scenario_io import load_scenario

log = logging.getLogger(__name__)

__all__ = ["BACKENDS", "Task", "campaign", "make_tasks", "perturb_starts", "resolve_scenario",
           "run_task", "run_tasks", "straight_line_reference", "task_record"]


@dataclass(frozen=True)
class Task:
    """One encounter. ``scenario`` is a built-in name, a TOML path or a Scenario."""

    scenario: str | Scenario
    planner: str
    seed: int
    perturb_m: float = 0.0
    keep_result: bool = False
    threads: int = 1
    #: extra ``simulate()`` keyword overrides as (name, value) pairs
    options: tuple[tuple[str, Any], ...] = ()
    #: labels copied into the output for grouping, e.g. (("family", "head_on"), ("index", 3))
    tags: tuple[tuple[str, Any], ...] = ()


def task_record(task: Task) -> dict[str, Any]:
    """JSON-ready description of a task (a Scenario object is named, not inlined)."""
    d = asdict(task) if not isinstance(task.scenario, Scenario) else \
        {**asdict(replace(task, scenario="")), "scenario": task.scenario.name}
    d["options"] = {str(k): v for k, v in task.options}
    d["tags"] = {str(k): v for k, v in task.tags}
    return d


def straight_line_reference(sc: Scenario) -> dict[str, float]:
    """Straight-line references of the cooperative drones: ``straight_path_m`` = sum of
    max(0, |goal - start| - goal_radius) and ``straight_time_s`` = the longest of those at
    v_max (no acceleration phase), the denominators of the path-length and makespan ratios."""
    lengths = [max(0.0, math.dist(d.start_m, d.goal_m) - sc.goal_radius_m)
               for d in sc.drones if d.cooperative]
    if not lengths:
        return {"straight_path_m": math.nan, "straight_time_s": math.nan}
    return {"straight_path_m": float(sum(lengths)),
            "straight_time_s": float(max(lengths) / sc.limits.v_max_mps)}


def _ratios(m: dict[str, Any], ref: dict[str, float]) -> None:
    """Adds the straight-line references and the ratios to a metrics dict (None = undefined)."""
    m.update(ref)
    path, mk = m.get("total_path_length_m"), m.get("makespan_s")
    sp, st = ref["straight_path_m"], ref["straight_time_s"]
    m["path_ratio"] = path / sp if path is not None and sp > 0 else None
    m["makespan_ratio"] = mk / st if mk is not None and st > 0 else None


def resolve_scenario(spec: str | Scenario) -> Scenario:
    """A Scenario from a built-in name or a ``.toml`` path (ScenarioError otherwise)."""
    if isinstance(spec, Scenario):
        return spec
    if spec.endswith(".toml") or os.sep in spec or Path(spec).is_file():
        return load_scenario(spec)
    return builtins.get(spec)


def perturb_starts(sc: Scenario, radius_m: float, seed: int, tries: int = 50) -> Scenario:
    """Moves every cooperative drone's start uniformly inside a disk of ``radius_m`` (seeded);
    redraws until the scenario validates (no overlaps, clear of obstacles)."""
    if not (math.isfinite(radius_m) and radius_m >= 0.0):
        raise ValueError(f"perturb_m must be a finite number >= 0 (got {radius_m!r})")
    if radius_m == 0.0:
        return sc
    rng = np.random.default_rng([int(seed), 0x5EED])
    for _ in range(tries):
        drones = []
        for d in sc.drones:
            if not d.cooperative:
                drones.append(d)
                continue
            r = radius_m * math.sqrt(rng.uniform())
            a = rng.uniform(0.0, 2.0 * math.pi)
            drones.append(replace(d, start_m=(d.start_m[0] + r * math.cos(a),
                                              d.start_m[1] + r * math.sin(a))))
        cand = replace(sc, drones=tuple(drones))
        try:
            check_scenario(cand, source=f"{sc.name} perturbed")
            return cand
        except ScenarioError:
            continue
    raise ScenarioError(f"no valid start perturbation of {radius_m:g} m in {tries} draws",
                        source=sc.name, key="perturb_m")


def _default_simulate() -> Callable[..., Any]:
    from .simulate import simulate

    return simulate


def run_task(task: Task, simulate_fn: Callable[..., Any] | None = None) -> dict[str, Any]:
    """Runs one task; never raises (errors are returned with their traceback)."""
    out: dict[str, Any] = {"task": task_record(task), "metrics": None, "result": None,
                           "error": None}
    try:
        sim = simulate_fn or _default_simulate()
        sc = perturb_starts(resolve_scenario(task.scenario), task.perturb_m, task.seed)
        res = sim(sc, planner=task.planner, seed=task.seed, threads=task.threads,
                  **dict(task.options))
        out["metrics"] = compute_metrics(res).to_dict()
        out["metrics"]["perturb_m"] = task.perturb_m
        _ratios(out["metrics"], straight_line_reference(res.scenario))
        if task.keep_result:
            out["result"] = res
    except Exception as exc:  # noqa: BLE001 - reported to the caller with the traceback
        out["error"] = f"{type(exc).__name__}: {exc}"
        out["traceback"] = traceback.format_exc()
    return out


class _Progress:
    """tqdm when installed (the ``progress`` extra), else a log line every ~10 %."""

    def __init__(self, total: int, desc: str, enabled: bool) -> None:
        self.total, self.done, self.desc, self.bar = total, 0, desc, None
        self.enabled = enabled
        if enabled and total > 0:
            try:
                from tqdm import tqdm

                self.bar = tqdm(total=total, desc=desc, unit="run")
            except ImportError:
                self.bar = None

    def update(self) -> None:
        self.done += 1
        if self.bar is not None:
            self.bar.update(1)
        elif self.enabled and (self.done == self.total
                               or self.done % max(1, self.total // 10) == 0):
            log.info("%s: %d/%d runs done", self.desc, self.done, self.total)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


def worker_count(n_workers: int | None, n_tasks: int) -> int:
    """Workers to start: ``n_workers`` or min(tasks, CPUs), at least 1."""
    if n_workers is not None and (isinstance(n_workers, bool) or n_workers < 1):
        raise ValueError(f"n_workers must be >= 1 (got {n_workers})")
    return n_workers or max(1, min(n_tasks, os.cpu_count() or 1))


def run_tasks(tasks: Sequence[Task], backend: str = "auto", scheduler: str | None = None,
              n_workers: int | None = None, simulate_fn: Callable[..., Any] | None = None,
              progress: bool = True, desc: str = "uvswarm") -> list[dict[str, Any]]:
    """Runs tasks in memory; returns their outputs in task order (see :func:`run_task`).
    For a resumable campaign written to disk use :func:`uvswarm.campaign_run.run_campaign`."""
    chosen, why = resolve_backend(backend, scheduler)
    n = worker_count(n_workers, len(tasks))
    log.info("%s: backend %s (%s), %d worker(s)", desc, chosen, why, n)
    outs: list[dict[str, Any] | None] = [None] * len(tasks)
    prog = _Progress(len(tasks), desc, progress)

    def keep(k: int, out: dict[str, Any]) -> None:
        outs[k] = out
        prog.update()

    try:
        execute(tasks, functools.partial(run_task, simulate_fn=simulate_fn), keep, chosen,
                scheduler, n)
    finally:
        prog.close()
    return outs  # type: ignore[return-value]


def make_tasks(scenarios: Iterable[str], planners: Iterable[str], seeds: Iterable[int],
               perturb_m: float = 0.0, options: dict[str, Any] | None = None) -> list[Task]:
    """The full factorial scenario x planner x seed."""
    seeds = list(seeds)
    opts = tuple(sorted((options or {}).items()))
    return [Task(sc, pl, int(s), perturb_m, options=opts) for sc in scenarios
            for pl in planners for s in seeds]


def campaign(scenarios: Sequence[str], planners: Sequence[str], seeds: Sequence[int],
             out_dir: str | Path | None = None, perturb_m: float = 0.0, backend: str = "auto",
             scheduler: str | None = None, n_workers: int | None = None,
             simulate_fn: Callable[..., Any] | None = None, progress: bool = True,
             fresh: bool = False, max_tasks: int | None = None,
             announce: Callable[[str], None] | None = None) -> dict[str, Any]:
    """Runs the factorial campaign and aggregates it. With ``out_dir`` every finished run is
    appended to ``runs.jsonl`` at once and a rerun resumes (``fresh`` starts over); the
    summary (``table.md`` + ``results.json``) is replaced atomically at the end. Failed runs
    are counted and listed, not dropped silently."""
    from .campaign_run import run_campaign
    from .report import aggregate, write_report

    for sc in scenarios:  # fail fast on a bad scenario, before any worker starts
        resolve_scenario(sc)
    tasks = make_tasks(scenarios, planners, seeds, perturb_m)
    run = run_campaign(tasks, out_dir, backend, scheduler, n_workers, simulate_fn, progress,
                       fresh, max_tasks, announce)
    recs = run["records"]
    metrics = [r["metrics"] for r in recs if r["metrics"] is not None]
    errors = [{"task": r["task"], "error": r["error"]} for r in recs if r["error"]]
    meta = {"runs": len(tasks), "finished": len(recs), "pending": run["pending"],
            "failed": len(errors), "perturb_m": perturb_m, "backend": run["backend"],
            "workers": run["workers"], "resumed": run["resumed"]}
    files = (write_report(out_dir, metrics, meta, extra={"errors": errors},
                          title="uvswarm campaign")
             if out_dir is not None else {})
    return {"rows": aggregate(metrics), "metrics": metrics, "errors": errors, "files": files,
            "meta": meta}
