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
from .prediction_floors import floor_runs
from .prediction_report import (PRED_HORIZONS_S, pair_sets, prediction_rows,
                                render_prediction_table)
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


def _prediction_tasks(scenarios: Sequence[str], planners: Sequence[str], n_seeds: int,
                      pred_seeds: int) -> list[Task]:
    """UAVF (else the first planner) x every predictor x min(n_seeds, pred_seeds) seeds, for
    the horizon-error table."""
    from .scenario_io import PREDICTORS

    pred_planner = "uavf" if "uavf" in planners else planners[0]
    return [Task(sc, pred_planner, s, keep_result=True,
                 options=(("pred_err_horizons_s", PRED_HORIZONS_S), ("predictor", q)))
            for sc in scenarios for q in PREDICTORS for s in range(min(n_seeds, pred_seeds))]


def _raise_failed(group: Sequence[dict[str, Any]], what: str) -> None:
    failed = [o for o in group if o["error"]]
    if failed:
        f = failed[0]
        raise ReproduceError(f"{len(failed)} of {len(group)} {what} failed; first: "
                             f"{f['task']}: {f['error']}\n{f.get('traceback', '')}")


def reproduce(out_dir: str | Path = "results", seeds: int = 10, quick: bool = False,
              backend: str = "processes", n_workers: int | None = None,
              scheduler: str | None = None, planners: Sequence[str] = PLANNER_ORDER,
              scenarios: Sequence[str] = SCENARIOS, gif: bool = True, gif_frames: int = 80,
              progress: bool = True,
              simulate_fn: Callable[..., Any] | None = None, figures: bool | None = None,
              status: Callable[[str], None] | None = None,
              predictor: str | None = None, pred_seeds: int = 3) -> dict[str, Any]:
    """Runs scenarios x planners x seeds 0..seeds-1 (``quick``: one seed and no GIF) with
    ``predictor`` (None: the library default), plus UAVF x every predictor x min(seeds,
    pred_seeds) seeds for the horizon-error table; writes the report and figures, and returns
    {"rows", "table_md", "files", "metrics", "meta", "prediction"}.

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
    opts: tuple = (("pred_err_horizons_s", PRED_HORIZONS_S),)
    if predictor is not None:
        opts += (("predictor", predictor),)
    tasks = [Task(sc, pl, s, keep_result=(s == 0), options=opts) for sc in scenarios
             for pl in planners for s in range(n_seeds)]
    n_main = len(tasks)
    tasks += _prediction_tasks(scenarios, planners, n_seeds, pred_seeds)
    t0 = time.perf_counter()
    outs = run_tasks(tasks, backend=backend, scheduler=scheduler, n_workers=n_workers,
                     simulate_fn=simulate_fn, progress=progress, desc="reproduce")
    pred_outs, outs = outs[n_main:], outs[:n_main]
    _raise_failed(outs, "runs")
    _raise_failed(pred_outs, "prediction runs")
    pred_runs = [
        {"scenario": o["task"]["scenario"], "planner": o["task"]["planner"],
         "predictor": dict(o["task"]["options"])["predictor"], "metrics": o["metrics"],
         **{f"pred_err_horizon{k}": v for k, v in pair_sets(o["result"]).items()}}
        for o in pred_outs]
    for run, o in zip(list(pred_runs), pred_outs):  # oracle floors of the intent runs (§4.8)
        if run["predictor"] == "intent":
            pred_runs += floor_runs(run, o["result"])
    pred_rows = prediction_rows(pred_runs)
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
        from . import plots

        files.append(plots.plot_horizon_error_by_predictor(pred_rows, out / "ukf_horizons.png"))
    meta = {"seeds": n_seeds, "planners": ", ".join(planners),
            "simulation_wall_time_s": round(t1 - t0, 1),
            "figures_wall_time_s": round(time.perf_counter() - t1, 1) if figures else "skipped"}
    if predictor is not None:
        meta["predictor"] = predictor
    report = write_report(out, metrics, meta, extra={"prediction": pred_rows})
    pred_md = "\n".join(render_prediction_table(pred_rows))
    with open(report["table"], "a", encoding="utf-8") as fh:
        fh.write("\n" + pred_md)
    files = list(report.values()) + files
    rows = aggregate(metrics)
    return {"rows": rows, "table_md": render_markdown(rows, meta) + "\n" + pred_md,
            "files": files, "metrics": metrics, "meta": meta, "prediction": pred_rows}
