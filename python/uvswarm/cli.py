"""Command line: ``uvswarm {run, reproduce, list, plot, campaign}`` (also ``python -m uvswarm``).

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
import traceback
from collections.abc import Sequence
from pathlib import Path

from .scenario_check import ScenarioError, known_planners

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


def _cmd_run(a: argparse.Namespace) -> int:
    from .campaign import resolve_scenario
    from .metrics import compute_metrics
    from .resultio import save_npz

    sc = resolve_scenario(a.scenario)
    _planner(a.planner)
    pred = _predictor(a.predictor)
    plots = _plots()
    from .simulate import simulate

    res = simulate(sc, planner=a.planner, seed=a.seed, threads=a.threads, **pred)
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    m = compute_metrics(res)
    save_npz(res, out / "result.npz")
    (out / "metrics.json").write_text(json.dumps(m.to_dict(), indent=1, allow_nan=False))
    plots.plot_trajectories([res], out / "trajectories.png")
    if a.gif:
        plots.animate_run(res, out / "replay.gif")
    print(f"{sc.name} / {a.planner} / seed {a.seed}: success={m.success} "
          f"path={m.total_path_length_m:.1f} m makespan={m.makespan_s:.2f} s "
          f"min_gap={m.min_gap_m:.2f} m collisions={m.collisions} "
          f"near_misses={m.near_misses}")
    print(f"wrote {out / 'result.npz'}, {out / 'metrics.json'}, {out / 'trajectories.png'}")
    return 0


def _cmd_reproduce(a: argparse.Namespace) -> int:
    from .reproduce import reproduce

    pred = _predictor(a.predictor)
    rep = reproduce(out_dir=a.out, seeds=a.seeds, quick=a.quick, backend=a.backend,
                    n_workers=a.workers, gif=not a.no_gif, progress=not a.no_progress,
                    predictor=pred.get("predictor"))
    print(rep["table_md"])
    print(f"wrote {len(rep['files'])} files to {a.out}/")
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


def _cmd_plot(a: argparse.Namespace) -> int:
    from .resultio import load_npz

    plots = _plots()
    src = Path(a.result)
    if not src.is_file():
        raise UserError(f"{src}: no such result file")
    try:
        res = load_npz(src)
    except ValueError as exc:
        raise UserError(str(exc)) from None
    out = Path(a.out) if a.out else src.parent
    files = [plots.plot_trajectories([res], out / f"{src.stem}_trajectories.png"),
             plots.plot_separation([res], out / f"{src.stem}_separation.png"),
             plots.plot_prediction_error([res], out / f"{src.stem}_ukf.png")]
    if a.gif:
        files.append(plots.animate_run(res, out / f"{src.stem}.gif"))
    print("wrote " + ", ".join(str(f) for f in files))
    return 0


def _cmd_campaign(a: argparse.Namespace) -> int:
    from .campaign import campaign
    from .report import render_markdown

    for p in a.planners:
        _planner(p)
    if a.perturb_m < 0:
        raise UserError(f"--perturb-m must be >= 0 (got {a.perturb_m:g})")
    rep = campaign(a.scenarios, a.planners, range(a.seed0, a.seed0 + a.seeds), out_dir=a.out,
                   perturb_m=a.perturb_m, backend=a.backend, scheduler=a.scheduler,
                   n_workers=a.workers, progress=not a.no_progress)
    print(render_markdown(rep["rows"], rep["meta"]))
    for e in rep["errors"]:
        print(f"failed: {e['task']}: {e['error']}", file=sys.stderr)
    print(f"wrote {a.out}/table.md and {a.out}/results.json")
    return 1 if rep["errors"] else 0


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
    r.add_argument("--planner", default="uavf", help="uavf | vfh_plus | vfh_star")
    r.add_argument("--seed", type=int, default=0)
    r.add_argument("--threads", type=_positive_int, default=1)
    r.add_argument("--predictor", default=None,
                   help="ca | ct | imm | intent (default: the scenario's, else the library's)")
    r.add_argument("--out", default="run", help="output directory (default: run)")
    r.add_argument("--gif", action="store_true", help="also write an animated replay")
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
    pl.add_argument("result", help="a result.npz written by 'uvswarm run'")
    pl.add_argument("--out", default=None, help="output directory (default: next to it)")
    pl.add_argument("--gif", action="store_true")
    pl.set_defaults(func=_cmd_plot)
    c = sub.add_parser("campaign", help="Monte Carlo over scenarios x planners x seeds")
    c.add_argument("--scenarios", nargs="+", default=["scenario1", "scenario2"])
    c.add_argument("--planners", nargs="+", default=["uavf", "vfh_plus", "vfh_star"])
    c.add_argument("--seeds", type=_positive_int, default=20, help="number of seeds")
    c.add_argument("--seed0", type=int, default=0, help="first seed")
    c.add_argument("--perturb-m", type=float, default=0.0,
                   help="random start perturbation radius [m] (default 0)")
    c.add_argument("--out", default="campaign")
    c.add_argument("--backend", default="auto", choices=("auto", "dask", "processes", "serial"))
    c.add_argument("--scheduler", default=None, help="address of an existing Dask scheduler")
    c.add_argument("--workers", type=_positive_int, default=None)
    c.add_argument("--no-progress", action="store_true")
    c.set_defaults(func=_cmd_campaign)
    return ap


def main(argv: Sequence[str] | None = None) -> int:
    ap = build_parser()
    a = ap.parse_args(argv)
    logging.basicConfig(level=logging.INFO if a.verbose else logging.WARNING,
                        format="%(levelname)s %(name)s: %(message)s")
    try:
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
