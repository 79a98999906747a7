"""Command line: ``uvswarm {run, reproduce, list, plot, replay, campaign}`` (also ``python -m uvswarm``).

Exit codes: 0 success, 2 usage or user error (bad scenario file, unknown planner or scenario,
unreadable result: one message on stderr, no traceback), 1 internal failure (traceback with
``--debug``).
"""

from __future__ import annotations

import argparse
import json
import logging
import os
import sys
import time
import traceback
import warnings
from collections.abc import Sequence
from pathlib import Path

from .optional import have, missing_note
from .scenario_check import ScenarioError, ScenarioWarning, known_planners

log = logging.getLogger("uvswarm")


class UserError(Exception):
    """A mistake in the command line or its inputs (exit code 2)."""


def _planner(name: str) -> str:
    known = known_planners()
    if name not in known:
        raise UserError(f"unknown planner {name!r}; known: {', '.join(known)}")
    return name


def _predictor(name: str | None) -> dict:
    """``{"predictor": name}`` for simulate(), {} for None; UserError for an unknown name."""
    from .scenario_io import PREDICTORS

    if name is None:
        return {}
    if name not in PREDICTORS:
        raise UserError(f"unknown predictor {name!r}; known: {', '.join(PREDICTORS)}")
    return {"predictor": name}


def _plots():
    """The plotting module, or a UserError naming the missing optional dependency."""
    try:
        import matplotlib  # noqa: F401

        from . import plots
    except ImportError as exc:
        raise UserError(f"plots need matplotlib and pillow ({exc}); install them with "
                        "pip install 'uvswarm[plot]'") from None
    return plots


def _plots_or_note(skipped: str):
    """The plotting module, or None after one note on stderr saying what the plot extra adds
    (commands whose job is not plotting still do it without matplotlib)."""
    if have("plot"):
        from . import plots

        return plots
    print(missing_note("plot", skipped), file=sys.stderr)
    return None


def _status(msg: str) -> None:
    print(msg, file=sys.stderr, flush=True)


def _check_backend(backend: str) -> None:
    if backend == "dask" and not have("campaign"):
        raise UserError("--backend dask needs dask.distributed, which is not installed: "
                        "pip install 'uvswarm[campaign]', or use --backend processes")


def _cmd_run(a: argparse.Namespace) -> int:
    from .campaign import resolve_scenario
    from .metrics import compute_metrics
    from .resultio import save_npz

    sc = resolve_scenario(a.scenario)
    _planner(a.planner)
    pred = _predictor(a.predictor)
    plots = _plots_or_note("trajectories.png" + (" and the GIF" if a.gif else ""))
    from .simulate import simulate

    _check_config(a, sc)
    res = simulate(sc, planner=a.planner, seed=a.seed, threads=a.threads, **pred,
                   **_prediction_recording(a, sc))
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    m = compute_metrics(res)
    save_npz(res, out / "result.npz")
    (out / "metrics.json").write_text(json.dumps(m.to_dict(), indent=1, allow_nan=False))
    wrote = [out / "result.npz", out / "metrics.json"]
    if plots is not None:
        wrote.append(plots.plot_trajectories([res], out / "trajectories.png"))
        if a.gif:
            wrote.append(plots.animate_run(res, out / "replay.gif"))
    print(f"{sc.name} / {a.planner} / seed {a.seed}: success={m.success} "
          f"path={m.total_path_length_m:.1f} m makespan={m.makespan_s:.2f} s "
          f"min_gap={m.min_gap_m:.2f} m collisions={m.collisions} "
          f"near_misses={m.near_misses}")
    print("wrote " + ", ".join(str(f) for f in wrote))
    return 0


def _prediction_recording(a: argparse.Namespace, sc) -> dict:
    """simulate() options recording the planners' predictions (for ``uvswarm replay``):
    ``--predictions auto`` records for at most AUTO_MAX_DRONES drones, ``on`` always, ``off``
    never; ``--predictions-every`` sets the period, else the worst-case budget does."""
    from .predictions import AUTO_MAX_DRONES, auto_options

    mode = a.predictions
    if mode == "off" or (mode == "auto" and len(sc.drones) > AUTO_MAX_DRONES):
        if a.predictions_every is not None:
            raise UserError("--predictions-every needs recording on (--predictions on, or auto "
                            f"with at most {AUTO_MAX_DRONES} drones)")
        return {}
    return auto_options(len(sc.drones), sc.t_max_s, sc.dt_s, sc.horizon_s, a.predictions_every)


def _check_config(a: argparse.Namespace, sc) -> None:
    """Anything the C++ config check rejects is the user's input (exit 2), not an internal
    error: the scenario checks mirror the core's bounds, this is the net behind them."""
    import importlib

    from . import _core

    config = getattr(importlib.import_module("uvswarm.simulate"), "scenario_config", None)
    if config is None or not hasattr(_core, "validate_sim_config"):
        return
    try:
        _core.validate_sim_config(config(sc, a.planner, a.seed, a.threads))
    except ValueError as exc:
        raise UserError(f"{a.scenario}: {exc}") from None


def _cmd_reproduce(a: argparse.Namespace) -> int:
    from .reproduce import reproduce

    _check_backend(a.backend)
    pred = _predictor(a.predictor)
    t0 = time.perf_counter()
    figures = _plots_or_note("figures") is not None
    rep = reproduce(out_dir=a.out, seeds=a.seeds, quick=a.quick, backend=a.backend,
                    n_workers=a.workers, gif=not a.no_gif, progress=not a.no_progress,
                    figures=figures, status=None if a.no_progress else _status,
                    predictor=pred.get("predictor"))
    print(rep["table_md"])
    meta = rep["meta"]
    print(f"wrote {len(rep['files'])} files to {a.out}/ in {time.perf_counter() - t0:.1f} s "
          f"(simulation {meta['simulation_wall_time_s']} s, figures "
          f"{meta['figures_wall_time_s']}{' s' if figures else ''})")
    return 0


def _cmd_list(a: argparse.Namespace) -> int:
    from . import _core, builtins

    print("Built-in scenarios (uvswarm run NAME):")
    for name in builtins.names():
        sc = builtins.get(name)
        print(f"  {name:26s} {len(sc.drones):3d} drones  {sc.description}")
    lo, hi = builtins.CIRCLE_SWAP_N_RANGE
    print(f"  (circle_swap_<N> takes any N in {lo}..{hi})")
    print("\nPlanners (uvswarm run ... --planner NAME):")
    make = getattr(_core, "make_planner", None)
    if make is None or not hasattr(_core, "planner_names"):
        print(f"  {', '.join(known_planners())}  (parameters unavailable: this build of "
              "uvswarm._core has no planner bindings yet)")
        return 0
    for name in _core.planner_names():
        print(f"  {name}")
        for p in make(name).params():
            doc = f"  {p.doc}" if getattr(p, "doc", "") else ""
            print(f"      {p.name:22s} = {p.value:<10g} range [{p.min:g}, {p.max:g}]{doc}")
    return 0


def _load_result(arg: str):
    """A result.npz path, or a run directory holding one; UserError when unreadable."""
    from .resultio import load_npz

    src = Path(arg)
    if src.is_dir():
        src = src / "result.npz"
    if not src.is_file():
        raise UserError(f"{src}: no such result file")
    try:
        return src, load_npz(src)
    except ValueError as exc:
        raise UserError(str(exc)) from None


def _out_name(src: Path, kind: str) -> str:
    """File names of derived outputs: ``<kind>`` next to a ``result.npz`` (the names ``uvswarm
    run`` writes, so ``plot`` regenerates them instead of writing identical copies), else
    ``<stem>_<kind>``."""
    return kind if src.stem == "result" else f"{src.stem}_{kind}"


def _cmd_plot(a: argparse.Namespace) -> int:
    plots = _plots()
    src, res = _load_result(a.result)
    out = Path(a.out) if a.out else src.parent
    files = [plots.plot_trajectories([res], out / _out_name(src, "trajectories.png")),
             plots.plot_separation([res], out / _out_name(src, "separation.png")),
             plots.plot_prediction_error([res], out / _out_name(src, "ukf.png"))]
    if a.gif:
        files.append(plots.animate_run(res, out / _out_name(src, "replay.gif")))
    print("wrote " + ", ".join(str(f) for f in files))
    return 0


def _announce(line: str) -> None:
    print(f"uvswarm campaign: {line}", file=sys.stderr, flush=True)


def _replay_predictions(a: argparse.Namespace, res):
    """The run with the predictions to draw: as saved; or, when it has none, re-simulated
    with recording (auto: for at most AUTO_MAX_DRONES drones; on: always); off: none drawn."""
    import dataclasses

    from .predictions import AUTO_MAX_DRONES, rerecord

    if a.predictions == "off":
        if getattr(res, "predictions", None) is not None and dataclasses.is_dataclass(res):
            res = dataclasses.replace(res, predictions=None)
        return res
    if getattr(res, "predictions", None) is not None:
        return res
    if a.predictions == "auto" and len(res.scenario.drones) > AUTO_MAX_DRONES:
        _status(f"replay: {len(res.scenario.drones)} drones > {AUTO_MAX_DRONES}: predictions "
                "not re-simulated (--predictions on does)")
        return res
    _status("replay: the saved run has no predictions; re-simulating it to record them")
    res, note = rerecord(res, a.predictions_every)
    _status(f"replay: {note}")
    return res


def _cmd_replay(a: argparse.Namespace) -> int:
    from .replay_html import write_replay

    src, res = _load_result(a.run)
    res = _replay_predictions(a, res)
    out = Path(a.out) if a.out else src.parent / _out_name(src, "replay.html")
    print(f"wrote {write_replay(res, out)} (self-contained; open it in a browser)")
    return 0


def _cmd_campaign(a: argparse.Namespace) -> int:
    from .campaign_exec import resolve_backend
    from .campaign_run import CampaignError
    from .encounters import EncounterError

    for p in a.planners or ():
        _planner(p)
    try:  # a missing optional package is the user's to install, not an internal error
        resolve_backend(a.backend, a.scheduler)
    except ValueError as exc:
        raise UserError(str(exc)) from None
    try:
        return _cmd_safety(a) if a.spec else _cmd_factorial(a)
    except (CampaignError, EncounterError) as exc:
        raise UserError(str(exc)) from None
    except KeyboardInterrupt as exc:
        code = 128 + getattr(exc, "signum", 2)
        print(f"uvswarm campaign: interrupted; every finished run is kept in "
              f"{Path(a.out) / 'runs.jsonl'}: rerun the same command to resume",
              file=sys.stderr)
        return code


def _cmd_factorial(a: argparse.Namespace) -> int:
    from .campaign import campaign
    from .report import render_markdown

    perturb = 0.0 if a.perturb_m is None else a.perturb_m
    if perturb < 0:
        raise UserError(f"--perturb-m must be >= 0 (got {perturb:g})")
    seed0, seeds = (a.seed0 or 0), (a.seeds or 20)
    rep = campaign(a.scenarios or ["scenario1", "scenario2"], a.planners or known_planners(),
                   range(seed0, seed0 + seeds), out_dir=a.out, perturb_m=perturb,
                   backend=a.backend, scheduler=a.scheduler, n_workers=a.workers,
                   progress=not a.no_progress, fresh=a.fresh,
                   max_tasks=_max_tasks(a), announce=_announce)
    print(render_markdown(rep["rows"], rep["meta"], title="uvswarm campaign"))
    for e in rep["errors"]:
        print(f"failed: {e['task']}: {e['error']}", file=sys.stderr)
    _pending(rep["meta"]["pending"])
    print(f"wrote {a.out}/table.md, {a.out}/results.json and {a.out}/runs.jsonl")
    return 1 if rep["errors"] else 0


def _max_tasks(a: argparse.Namespace) -> int | None:
    if a.summary_only and (a.fresh or a.max_tasks):
        raise UserError("--summary-only cannot be combined with --fresh or --max-tasks")
    return 0 if a.summary_only else a.max_tasks


def _pending(n: int) -> None:
    if n:
        print(f"uvswarm campaign: {n} task(s) still pending: rerun the same command "
              "(without --summary-only) to continue", file=sys.stderr)


def _cmd_safety(a: argparse.Namespace) -> int:
    from .campaign_safety import run_safety
    from .campaign_spec import load_spec

    given = [f for f, v in (("--scenarios", a.scenarios), ("--seeds", a.seeds),
                            ("--seed0", a.seed0), ("--perturb-m", a.perturb_m)) if v is not None]
    if given:
        raise UserError(f"{', '.join(given)} cannot be combined with --spec (the spec file "
                        "defines the encounters)")
    spec = load_spec(a.spec)
    rep = run_safety(spec, a.out, planners=a.planners, backend=a.backend,
                     scheduler=a.scheduler, n_workers=a.workers, progress=not a.no_progress,
                     fresh=a.fresh, max_tasks=_max_tasks(a), announce=_announce)
    print(Path(rep["files"]["table"]).read_text(encoding="utf-8"))
    errors = sum(r["errors"] for r in rep["rows"])
    if errors:
        print(f"uvswarm campaign: {errors} run(s) failed with an error (see safety.json)",
              file=sys.stderr)
    _pending(rep["meta"]["pending"])
    print(f"wrote {a.out}/safety.md, {a.out}/safety.json and {a.out}/runs.jsonl")
    return 1 if errors else 0


def _positive_int(text: str) -> int:
    v = int(text)
    if v < 1:
        raise argparse.ArgumentTypeError(f"must be an integer >= 1 (got {v})")
    return v


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(
        prog="uvswarm", description="Collision-free dense drone swarms over wireless UV links: "
        "simulate encounters, reproduce the seed paper's results, run campaigns.")
    ap.add_argument("-v", "--verbose", action="store_true", help="log progress (INFO)")
    ap.add_argument("--debug", action="store_true", help="show tracebacks of internal errors")
    sub = ap.add_subparsers(dest="command", required=True, metavar="COMMAND")
    r = sub.add_parser("run", help="simulate one encounter")
    r.add_argument("scenario", help="built-in name (see 'uvswarm list') or a .toml file")
    r.add_argument("--planner", default="uavf", help="uavf | vfh_plus | vfh_star | orca")
    r.add_argument("--seed", type=int, default=0)
    r.add_argument("--threads", type=_positive_int, default=1)
    r.add_argument("--predictor", default=None,
                   help="ca | ct | imm | intent (default: the scenario's, else the library's)")
    r.add_argument("--out", default="run", help="output directory (default: run)")
    r.add_argument("--gif", action="store_true", help="also write an animated replay")
    r.add_argument("--predictions", default="auto", choices=("auto", "on", "off"),
                   help="record the neighbour trajectories each planner predicted, drawn by "
                   "'uvswarm replay' (default auto: on for at most 50 drones)")
    r.add_argument("--predictions-every", type=_positive_int, default=None, metavar="STEPS",
                   help="recording period in control steps (default: the smallest keeping the "
                   "worst case, every drone tracking every other, within 200,000 rows ~ 70 MiB)")
    r.set_defaults(func=_cmd_run)
    p = sub.add_parser("reproduce", help="the seed's Scenarios 1 and 2 with all planners")
    p.add_argument("--out", default="results", help="output directory (default: results)")
    p.add_argument("--seeds", type=_positive_int, default=10, help="seeds per cell (default 10)")
    p.add_argument("--quick", action="store_true", help="one seed, no GIF")
    p.add_argument("--workers", type=_positive_int, default=None)
    p.add_argument("--backend", default="processes", choices=("processes", "dask", "serial"))
    p.add_argument("--no-gif", action="store_true")
    p.add_argument("--no-progress", action="store_true")
    p.add_argument("--predictor", default=None,
                   help="predictor of the main table: ca | ct | imm | intent (default: library's)")
    p.set_defaults(func=_cmd_reproduce)
    li = sub.add_parser("list", help="built-in scenarios and planners with their parameters")
    li.set_defaults(func=_cmd_list)
    pl = sub.add_parser("plot", help="figures of a saved result.npz")
    pl.add_argument("result", help="a result.npz written by 'uvswarm run' (or its directory)")
    pl.add_argument("--out", default=None, help="output directory (default: next to it)")
    pl.add_argument("--gif", action="store_true")
    pl.set_defaults(func=_cmd_plot)
    rp = sub.add_parser("replay", help="interactive HTML replay of a saved run (one file, "
                        "no network needed)")
    rp.add_argument("run", help="a run directory of 'uvswarm run' or its result.npz")
    rp.add_argument("--out", default=None,
                    help="output .html (default: replay.html next to the result)")
    rp.add_argument("--predictions", default="auto", choices=("auto", "on", "off"),
                    help="draw the planners' predicted trajectories; a run saved without them "
                    "is re-simulated (deterministic, checked against the saved trajectories) "
                    "to record them: auto for at most 50 drones, on always, off never")
    rp.add_argument("--predictions-every", type=_positive_int, default=None, metavar="STEPS",
                    help="recording period of that re-simulation (default: as 'uvswarm run')")
    rp.set_defaults(func=_cmd_replay)
    c = sub.add_parser(
        "campaign", help="Monte Carlo over scenarios x planners x seeds, or a safety campaign",
        description="Monte Carlo campaign, resumable: every finished run is appended to "
        "OUT/runs.jsonl at once, and rerunning the same command after an interruption (Ctrl-C, "
        "kill, crash) runs only what is missing. Either the factorial --scenarios x --planners "
        "x --seeds (writes OUT/table.md, OUT/results.json) or a safety campaign of random "
        "encounters from --spec (writes OUT/safety.md, OUT/safety.json).")
    c.add_argument("--spec", default=None, metavar="SPEC",
                   help="safety-campaign spec: a TOML file or a built-in name (safety, "
                   "safety_medium, safety_small, fair); replaces --scenarios/--seeds/--seed0/"
                   "--perturb-m (default: none, run the factorial campaign)")
    c.add_argument("--scenarios", nargs="+", default=None, metavar="SCENARIO",
                   help="built-in names or .toml files (default: scenario1 scenario2)")
    c.add_argument("--planners", nargs="+", default=None, metavar="PLANNER",
                   help="planners to run (default: every planner of the core, see "
                   "'uvswarm list'; with --spec: the spec's list)")
    c.add_argument("--seeds", type=_positive_int, default=None,
                   help="number of seeds per scenario and planner (default: 20)")
    c.add_argument("--seed0", type=int, default=None, help="first seed (default: 0)")
    c.add_argument("--perturb-m", type=float, default=None,
                   help="radius of a random start perturbation [m] (default: 0)")
    c.add_argument("--out", default="campaign",
                   help="output directory; holds runs.jsonl for resuming (default: campaign)")
    c.add_argument("--fresh", action="store_true",
                   help="discard the results already in OUT/runs.jsonl (default: resume)")
    c.add_argument("--max-tasks", type=_positive_int, default=None, metavar="N",
                   help="run at most N of the pending tasks, then summarise (a campaign in "
                   "parts; default: all)")
    c.add_argument("--summary-only", action="store_true",
                   help="run nothing: rewrite the summary from OUT/runs.jsonl (read-only, safe "
                   "while the campaign is still running elsewhere)")
    c.add_argument("--backend", default="auto", choices=("auto", "dask", "processes", "serial"),
                   help="where runs execute; auto = dask when dask.distributed is installed "
                   "(the 'campaign' extra), else processes; the choice is printed "
                   "(default: auto)")
    c.add_argument("--scheduler", default=None, metavar="ADDRESS",
                   help="address of an existing Dask scheduler (default: start a "
                   "LocalCluster)")
    c.add_argument("--workers", type=_positive_int, default=None,
                   help="worker processes (default: min(tasks, CPUs))")
    c.add_argument("--no-progress", action="store_true",
                   help="no progress bar (default: shown when tqdm is installed)")
    c.set_defaults(func=_cmd_campaign)
    return ap


def main(argv: Sequence[str] | None = None) -> int:
    ap = build_parser()
    a = ap.parse_args(argv)
    logging.basicConfig(level=logging.INFO if a.verbose else logging.WARNING,
                        format="%(levelname)s %(name)s: %(message)s")
    def show_warning(message, category, *args, **kwargs) -> None:  # noqa: ANN001
        text = str(message) if issubclass(category, ScenarioWarning) else \
            f"{category.__name__}: {message}"
        print(f"uvswarm {a.command}: warning: {text}", file=sys.stderr)

    try:
        with warnings.catch_warnings():
            warnings.showwarning = show_warning
            return int(a.func(a))
    except (UserError, ScenarioError) as exc:
        print(f"uvswarm {a.command}: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("uvswarm: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        # stdout closed early (e.g. `uvswarm list | head`): not an error; silence the flush.
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0
    except Exception as exc:  # noqa: BLE001 - the CLI's last line of defence
        print(f"uvswarm {a.command}: internal error: {type(exc).__name__}: {exc}",
              file=sys.stderr)
        if a.debug:
            traceback.print_exc()
        else:
            print("(rerun with --debug for the traceback)", file=sys.stderr)
        return 1


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
