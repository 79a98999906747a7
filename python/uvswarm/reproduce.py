"""``uvswarm reproduce``: the seed's two scenarios with UAVF, VFH+, VFH* and ORCA over several
seeds, the comparison table next to the seed's numbers, and the figures.

Writes into ``out_dir``: ``table.md``, ``results.json``, ``scenarios/<name>.toml`` (exactly what
ran), ``<scenario>_trajectories.png``, ``<scenario>_separation.png``, ``<scenario>_ukf.png``
and ``<scenario>_<planner>.gif`` (one replay).
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from . import builtins
from .campaign import Task, run_tasks
from .optional import have
from .report import PLANNER_ORDER, aggregate, render_markdown, write_report
from .scenario_io import save_scenario

log = logging.getLogger(__name__)

SCENARIOS = ("scenario1", "scenario2")


class ReproduceError(RuntimeError):
    """A run failed; the message carries the failing task and its error."""


def _figures(out: Path, results: dict[tuple[str, str], Any], scenarios: Sequence[str],
             planners: Sequence[str], gif: tuple[str, str] | None,
             gif_frames: int, status: Callable[[str], None]) -> list[Path]:
    from . import plots

    files = []
    for sc in scenarios:
        rs = [results[(sc, p)] for p in planners if (sc, p) in results]
        if not rs:
            continue
        status(f"figures: {sc} (trajectories, separation, UKF error)")
        files.append(plots.plot_trajectories(rs, out / f"{sc}_trajectories.png"))
        files.append(plots.plot_separation(rs, out / f"{sc}_separation.png"))
        files.append(plots.plot_prediction_error(rs, out / f"{sc}_ukf.png"))
    if gif is not None and gif in results:
        step = max(1, gif_frames // 4)

        def frame(done: int, total: int) -> None:
            if done % step == 0 or done == total:
                status(f"GIF replay {gif[0]}/{gif[1]}: frame {done}/{total}")

        files.append(plots.animate_run(results[gif], out / f"{gif[0]}_{gif[1]}.gif",
                                       max_frames=gif_frames, progress=frame))
    return files


def reproduce(out_dir: str | Path = "results", seeds: int = 10, quick: bool = False,
              backend: str = "processes", n_workers: int | None = None,
              scheduler: str | None = None, planners: Sequence[str] = PLANNER_ORDER,
              scenarios: Sequence[str] = SCENARIOS, gif: bool = True, gif_frames: int = 80,
              progress: bool = True,
              simulate_fn: Callable[..., Any] | None = None, figures: bool | None = None,
              status: Callable[[str], None] | None = None) -> dict[str, Any]:
    """Runs scenarios x planners x seeds 0..seeds-1 (``quick``: one seed and no GIF), writes
    the report and figures, and returns {"rows", "table_md", "files", "metrics", "meta"}.

    ``figures`` None draws them when matplotlib is installed (the ``plot`` extra); without it
    the tables and JSON are still written. ``status(message)`` receives a line per figure
    step (the GIF per quarter of its frames), so a caller can show progress after the runs.
    The report's meta separates ``simulation_wall_time_s`` (the runs) from
    ``figures_wall_time_s``.

    Raises:
        ReproduceError: any run failed (nothing is averaged over partial results).
    """
    if seeds < 1:
        raise ValueError(f"seeds must be >= 1 (got {seeds})")
    n_seeds = 1 if quick else seeds
    out = Path(out_dir)
    (out / "scenarios").mkdir(parents=True, exist_ok=True)
    for sc in scenarios:
        save_scenario(builtins.get(sc), out / "scenarios" / f"{sc}.toml")
    tasks = [Task(sc, pl, s, keep_result=(s == 0)) for sc in scenarios for pl in planners
             for s in range(n_seeds)]
    t0 = time.perf_counter()
    outs = run_tasks(tasks, backend=backend, scheduler=scheduler, n_workers=n_workers,
                     simulate_fn=simulate_fn, progress=progress, desc="reproduce")
    failed = [o for o in outs if o["error"]]
    if failed:
        f = failed[0]
        raise ReproduceError(f"{len(failed)} of {len(outs)} runs failed; first: {f['task']}: "
                             f"{f['error']}\n{f.get('traceback', '')}")
    metrics = [o["metrics"] for o in outs]
    results = {(o["task"]["scenario"], o["task"]["planner"]): o["result"] for o in outs
               if o["result"] is not None}
    t1 = time.perf_counter()
    if figures is None:
        figures = have("plot")
    files: list[Path] = []
    if figures:
        gif_key = (scenarios[-1], "uavf") if gif and not quick else None
        files += _figures(out, results, scenarios, planners, gif_key, gif_frames,
                          status or (lambda _msg: None))
    meta = {"seeds": n_seeds, "planners": ", ".join(planners),
            "simulation_wall_time_s": round(t1 - t0, 1),
            "figures_wall_time_s": round(time.perf_counter() - t1, 1) if figures else "skipped"}
    files = list(write_report(out, metrics, meta).values()) + files
    rows = aggregate(metrics)
    return {"rows": rows, "table_md": render_markdown(rows, meta), "files": files,
            "metrics": metrics, "meta": meta}
