"""Resumable campaigns: stable task ids, one durable record per finished task, resume.

Each :class:`~uvswarm.campaign.Task` gets a readable id (scenario | planner | seed | perturbation
| options) and a digest (SHA-256 of the resolved scenario and every setting that changes the
outcome). :func:`run_campaign` appends one record per finished task to ``runs.jsonl``
(:class:`~uvswarm.campaign_store.RunStore`: flushed + fsynced), so after a crash, a SIGKILL or
Ctrl-C the same call resumes: ids already on disk are skipped, the rest run, and every id ends
up in the file exactly once. A stored record whose digest differs from the task of the same id
(the scenario or options were edited between runs) stops the campaign with
:class:`CampaignError` instead of mixing two definitions.
"""

from __future__ import annotations

import functools
import hashlib
import json
import logging
from collections.abc import Callable, Sequence
from dataclasses import asdict
from pathlib import Path
from typing import Any

from .campaign import Task, _Progress, resolve_scenario, run_task, task_record, worker_count
from .campaign_exec import execute, resolve_backend, sigterm_as_interrupt
from .campaign_store import RUNS_FILE, RunStore, read_finished
from .metrics import jsonable
from .scenario import Scenario

log = logging.getLogger(__name__)

#: Collision encounters kept per record (the count is always complete).
MAX_COLLISIONS_KEPT = 20


class CampaignError(ValueError):
    """The output directory holds results that do not belong to this campaign."""


def task_id(task: Task) -> str:
    """Readable, stable id: ``scenario|planner|seed=S[|perturb=P][|{options}]``."""
    name = task.scenario.name if isinstance(task.scenario, Scenario) else str(task.scenario)
    parts = [name, task.planner, f"seed={task.seed}"]
    if task.perturb_m:
        parts.append(f"perturb={task.perturb_m!r}")
    if task.options:
        parts.append(json.dumps(jsonable(dict(task.options)), sort_keys=True,
                                separators=(",", ":")))
    return "|".join(parts)


def task_digest(task: Task, scenario: Scenario) -> str:
    """SHA-256 over the resolved scenario, planner, seed, perturbation and options."""
    doc = {"scenario": asdict(scenario), "planner": task.planner, "seed": task.seed,
           "perturb_m": task.perturb_m, "options": dict(task.options)}
    text = json.dumps(jsonable(doc), sort_keys=True, separators=(",", ":"), default=str)
    return hashlib.sha256(text.encode("utf-8")).hexdigest()[:32]


def _compact(metrics: dict[str, Any] | None) -> dict[str, Any] | None:
    """Drops the per-drone list and near-miss encounters (kept: counts and collisions)."""
    if metrics is None:
        return None
    m = {k: v for k, v in metrics.items() if k not in ("drones", "encounters")}
    enc = metrics.get("encounters") or []
    m["n_encounters"] = len(enc)
    m["collision_encounters"] = [e for e in enc if e.get("kind") == "collision"][
        :MAX_COLLISIONS_KEPT]
    return m


def make_record(tid: str, digest: str, task: Task, out: dict[str, Any]) -> dict[str, Any]:
    """The runs.jsonl line of one finished task."""
    rec: dict[str, Any] = {"id": tid, "digest": digest, "task": task_record(task),
                           "tags": {str(k): v for k, v in task.tags},
                           "metrics": _compact(out.get("metrics")), "error": out.get("error")}
    if out.get("error"):
        rec["traceback"] = out.get("traceback")
    return jsonable(rec)


def _identities(tasks: Sequence[Task]) -> tuple[list[str], list[str]]:
    ids = [task_id(t) for t in tasks]
    seen: dict[str, int] = {}
    for k, i in enumerate(ids):
        if i in seen:
            raise ValueError(f"tasks {seen[i]} and {k} have the same id {i!r}")
        seen[i] = k
    cache: dict[str, Scenario] = {}

    def resolved(spec: str | Scenario) -> Scenario:
        if isinstance(spec, Scenario):
            return spec
        if spec not in cache:
            cache[spec] = resolve_scenario(spec)
        return cache[spec]

    return ids, [task_digest(t, resolved(t.scenario)) for t in tasks]


def _check_stored(store: RunStore, ids: list[str], digests: list[str]) -> int:
    """Number of this campaign's tasks already stored; CampaignError on a foreign record."""
    n = 0
    for i, d in zip(ids, digests):
        rec = store.finished.get(i)
        if rec is None:
            continue
        if rec.get("digest") != d:
            raise CampaignError(
                f"{store.path}: task {i!r} was stored from a different definition (scenario, "
                "spec or options changed since); rerun with --fresh or another --out")
        n += 1
    return n


def _read_only(ids: list[str], out_dir: str | Path | None, chosen: str,
               why: str) -> dict[str, Any]:
    path = None if out_dir is None else Path(out_dir) / RUNS_FILE
    done = read_finished(path) if path is not None else {}
    records = [done[i] for i in ids if i in done]
    return {"records": records, "backend": chosen, "backend_reason": why, "workers": 0,
            "resumed": len(records), "ran": 0, "pending": len(ids) - len(records),
            "path": None if path is None else str(path)}


def run_campaign(tasks: Sequence[Task], out_dir: str | Path | None = None,
                 backend: str = "auto", scheduler: str | None = None,
                 n_workers: int | None = None, simulate_fn: Callable[..., Any] | None = None,
                 progress: bool = True, fresh: bool = False, max_tasks: int | None = None,
                 announce: Callable[[str], None] | None = None,
                 desc: str = "campaign") -> dict[str, Any]:
    """Runs the tasks not yet in ``out_dir/runs.jsonl`` (all of them without ``out_dir``).

    Args:
        fresh: discard stored results first.
        max_tasks: run at most this many of the pending tasks (a campaign in parts); 0 runs
            nothing and only reads what is stored (safe while another process is appending).
        announce: called once with a line naming the backend that runs and the resume state.

    Returns:
        {"records": this campaign's records in task order (stored + new), "backend",
        "backend_reason", "workers", "resumed": records found on disk, "ran": tasks run now,
        "pending": tasks still without a record, "path": the runs file or None}.
    """
    if max_tasks is not None and (isinstance(max_tasks, bool) or max_tasks < 0):
        raise ValueError(f"max_tasks must be >= 0 (got {max_tasks})")
    ids, digests = _identities(tasks)
    chosen, why = resolve_backend(backend, scheduler)
    if max_tasks == 0:
        return _read_only(ids, out_dir, chosen, why)
    store = RunStore(out_dir, fresh=fresh) if out_dir is not None else None
    try:
        resumed = _check_stored(store, ids, digests) if store is not None else 0
        done = store.finished if store is not None else {}
        todo = [k for k, i in enumerate(ids) if i not in done][:max_tasks]
        n = 1 if chosen == "serial" else worker_count(n_workers, len(todo))
        line = (f"backend {chosen} ({why}), {n} worker(s); {resumed} of {len(ids)} task(s) "
                f"already done, running {len(todo)}")
        log.info("%s: %s", desc, line)
        if announce is not None:
            announce(line)
        new: dict[str, dict[str, Any]] = {}
        prog = _Progress(len(todo), desc, progress)

        def on_result(j: int, out: dict[str, Any]) -> None:
            k = todo[j]
            rec = make_record(ids[k], digests[k], tasks[k], out)
            if store is not None:
                store.append(rec)
            new[ids[k]] = rec
            prog.update()

        try:
            with sigterm_as_interrupt():
                execute([tasks[k] for k in todo], functools.partial(run_task,
                        simulate_fn=simulate_fn), on_result, chosen, scheduler, n)
        finally:
            prog.close()
        records = [new.get(i) or done.get(i) for i in ids]
        records = [r for r in records if r is not None]
    finally:
        if store is not None:
            store.close()
    return {"records": records, "backend": chosen, "backend_reason": why, "workers": n,
            "resumed": resumed, "ran": len(todo), "pending": len(ids) - len(records),
            "path": None if store is None else str(store.path)}
