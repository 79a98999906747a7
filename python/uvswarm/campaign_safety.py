"""The safety campaign (issue 9): random encounters per family x fault setting x planner, run
resumably, summarised per (fault setting, family, planner) into ``safety.json`` + ``safety.md``.

Per group: encounters run, successes (every cooperative drone arrived, no drone-drone and no
obstacle collision), the *collision rate* = share of encounters with at least one drone-drone or
obstacle collision with its Wilson score 95 % interval, timeouts (some cooperative drone had not
arrived at ``t_max_s`` = 3 x straight-line time + 60 s), percentiles of the per-encounter
minimum gap (surface distance between bodies), and the medians / 90th percentiles of the
makespan and total-path-length ratios to the straight line (:func:`uvswarm.campaign.
straight_line_reference`; ratios only over encounters where every drone arrived). Every failed
encounter is listed by task id so it can be replayed (``uvswarm.encounters.generate``).
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable, Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from .campaign_run import run_campaign
from .campaign_spec import CampaignSpec, safety_tasks
from .campaign_store import atomic_write_text
from .metrics import jsonable

__all__ = ["SIZE_BINS", "render_safety_markdown", "run_safety", "summarize", "wilson_interval"]

#: Drone-count bins of the circle-swap breakdown (inclusive bounds).
SIZE_BINS = ((2, 8), (9, 16), (17, 32), (33, 64), (65, 128), (129, 512))
Z95 = 1.959963984540054
#: Smoothness metrics summarised per family and planner (issue 13: the fair comparison).
SMOOTHNESS_FIELDS = ("turn_rate_rms_radps", "jerk_rms_mps3")


def wilson_interval(k: int, n: int, z: float = Z95) -> tuple[float, float] | None:
    """Wilson score interval of a binomial proportion k/n (None for n = 0)."""
    if n <= 0:
        return None
    if not 0 <= k <= n:
        raise ValueError(f"k must be in [0, n] (got k={k}, n={n})")
    p, z2 = k / n, z * z
    den = 1.0 + z2 / n
    centre = (p + z2 / (2 * n)) / den
    half = z / den * math.sqrt(p * (1 - p) / n + z2 / (4 * n * n))
    return (max(0.0, centre - half), min(1.0, centre + half))


def _pct(x: Sequence[float], q: float) -> float | None:
    a = np.asarray([v for v in x if v is not None and math.isfinite(v)], float)
    return float(np.percentile(a, q)) if a.size else None


def _failure(rec: Mapping[str, Any]) -> dict[str, Any] | None:
    m = rec.get("metrics")
    kinds = []
    if rec.get("error"):
        kinds.append("error")
    if m is not None:
        if m["collisions"]:
            kinds.append(f"{m['collisions']} drone collision(s)")
        if m.get("obstacle_collisions"):
            kinds.append(f"{m['obstacle_collisions']} obstacle collision(s)")
        if not m["all_arrived"]:
            kinds.append(f"timeout ({m['n_arrived']}/{m['n_drones']} arrived)")
    if not kinds:
        return None
    return {"id": rec["id"], "what": ", ".join(kinds), "error": rec.get("error"),
            "min_gap_m": None if m is None else m.get("min_gap_m"),
            "n_drones": rec["tags"].get("n_drones"),
            "collisions": [] if m is None else m.get("collision_encounters", [])[:3]}


def _group_row(key: Mapping[str, Any], recs: Sequence[Mapping[str, Any]]) -> dict[str, Any]:
    ok = [r for r in recs if r.get("metrics") is not None]
    ms = [r["metrics"] for r in ok]
    collided = sum(1 for m in ms if m["collisions"] or m.get("obstacle_collisions"))
    arrived = [m for m in ms if m["all_arrived"]]
    row = {**key, "n": len(ok), "errors": len(recs) - len(ok),
           "success": sum(1 for m in ms if m["success"]),
           "collided": collided,
           "collision_rate": collided / len(ok) if ok else None,
           "collision_ci95": wilson_interval(collided, len(ok)),
           "drone_collisions": sum(int(m["collisions"]) for m in ms),
           "obstacle_collisions": sum(int(m.get("obstacle_collisions", 0)) for m in ms),
           "timeouts": sum(1 for m in ms if not m["all_arrived"])}
    gaps = [m["min_gap_m"] for m in ms]
    row.update({f"min_gap_p{q}_m": _pct(gaps, q) for q in (0, 1, 5, 50)})
    row["min_obstacle_clearance_m"] = _pct([m.get("min_obstacle_clearance_m") for m in ms], 0)
    for f in ("makespan_ratio", "path_ratio"):
        vals = [m.get(f) for m in arrived]
        row[f"{f}_median"], row[f"{f}_p90"] = _pct(vals, 50), _pct(vals, 90)
        row[f"{f}_max"] = _pct(vals, 100)
    for f in SMOOTHNESS_FIELDS:
        vals = [m.get(f) for m in ms]
        vals = [v for v in vals if v is not None and math.isfinite(v)]
        row[f"{f}_mean"] = sum(vals) / len(vals) if vals else None
        row[f"{f}_median"] = _pct(vals, 50)
    row["failures"] = [f for f in map(_failure, recs) if f is not None]
    return row


def _bin(n: int) -> str:
    for lo, hi in SIZE_BINS:
        if lo <= n <= hi:
            return f"{lo}-{hi}"
    return f">{SIZE_BINS[-1][1]}"


def summarize(records: Iterable[Mapping[str, Any]], planners: Sequence[str] = (),
              faults: Sequence[str] = (), families: Sequence[str] = ()
              ) -> dict[str, list[dict[str, Any]]]:
    """{"rows": per (fault, family, planner), "circle_swap_by_size": per (fault, planner,
    drone-count bin)}; faults, families and planners in the given orders (others after, by
    name)."""
    groups: dict[tuple, list] = {}
    swaps: dict[tuple, list] = {}
    for r in records:
        t = r["tags"]
        groups.setdefault((t["fault"], t["family"], r["task"]["planner"]), []).append(r)
        if t["family"] == "circle_swap":
            swaps.setdefault((t["fault"], r["task"]["planner"], _bin(int(t["n_drones"]))),
                             []).append(r)
    order = {p: k for k, p in enumerate(planners)}
    f_ord = {f: k for k, f in enumerate(faults)}
    fam_ord = {f: k for k, f in enumerate(families)}

    def sort_key(k: tuple) -> tuple:
        return (f_ord.get(k[0], len(f_ord)), k[0], fam_ord.get(k[1], len(fam_ord)), k[1],
                order.get(k[2], len(order)), k[2])

    rows = [_group_row({"fault": k[0], "family": k[1], "planner": k[2]}, groups[k])
            for k in sorted(groups, key=sort_key)]

    def swap_key(k: tuple) -> tuple:
        return (f_ord.get(k[0], len(f_ord)), k[0], order.get(k[1], len(order)), k[1],
                int(k[2].split("-")[0].strip(">")))

    by_size = [_group_row({"fault": k[0], "planner": k[1], "n_drones": k[2]}, swaps[k])
               for k in sorted(swaps, key=swap_key)]
    return {"rows": rows, "circle_swap_by_size": by_size}


def _f(v: float | None, nd: int = 2) -> str:
    return "n/a" if v is None or not math.isfinite(v) else f"{v:.{nd}f}"


def _rate(r: Mapping[str, Any]) -> str:
    if not r["n"]:
        return "n/a"
    lo, hi = r["collision_ci95"]
    return f"{100 * r['collision_rate']:.1f} % [{100 * lo:.1f}, {100 * hi:.1f}]"


def _table(rows: Sequence[Mapping[str, Any]], first: str) -> list[str]:
    out = [f"| {first.replace('_', ' ').capitalize()} | Planner | n | Success | Collision rate "
           "[Wilson 95 %] | Drone / obstacle collisions | Timeouts | Min gap p0 / p5 / p50 [m] "
           "| Makespan ratio median (p90) | Path ratio median (p90) |",
           "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        err = f" (+{r['errors']} errors)" if r["errors"] else ""
        out.append(
            f"| {r[first]} | {r['planner']} | {r['n']}{err} | {r['success']}/{r['n']} "
            f"| {_rate(r)} | {r['drone_collisions']} / {r['obstacle_collisions']} "
            f"| {r['timeouts']} | {_f(r['min_gap_p0_m'])} / {_f(r['min_gap_p5_m'])} / "
            f"{_f(r['min_gap_p50_m'])} | {_f(r['makespan_ratio_median'])} "
            f"({_f(r['makespan_ratio_p90'])}) | {_f(r['path_ratio_median'])} "
            f"({_f(r['path_ratio_p90'])}) |")
    return out


def _smooth_table(rows: Sequence[Mapping[str, Any]]) -> list[str]:
    """Family x planner smoothness (issue 13): turn-rate and jerk RMS over the cooperative
    drones of each encounter, mean and median over encounters."""
    out = ["| Family | Planner | n | Turn-rate RMS mean (median) [rad/s] "
           "| Jerk RMS mean (median) [m/s³] |", "|---|---|---|---|---|"]
    for r in rows:
        out.append(f"| {r['family']} | {r['planner']} | {r['n']} "
                   f"| {_f(r['turn_rate_rms_radps_mean'], 3)} "
                   f"({_f(r['turn_rate_rms_radps_median'], 3)}) "
                   f"| {_f(r['jerk_rms_mps3_mean'], 1)} ({_f(r['jerk_rms_mps3_median'], 1)}) |")
    return out


def render_safety_markdown(summary: Mapping[str, Any], meta: Mapping[str, Any],
                           max_failures: int = 40) -> str:
    """safety.md: per fault setting the family x planner table, the circle swaps by size and
    the failed encounters (task ids)."""
    out = [f"# uvswarm safety campaign: {meta.get('name', '')}", "",
           ", ".join(f"{k}: {v}" for k, v in meta.items() if k != "name"), "",
           "Per encounter family and planner, computed from our runs. *Success*: every "
           "cooperative drone arrived, no drone-drone and no obstacle collision. *Collision "
           "rate*: share of encounters with at least one collision, Wilson score 95 % interval. "
           "*Timeout*: some cooperative drone had not arrived at t_max = 3 x straight-line time "
           "+ 60 s. *Min gap*: per encounter the smallest surface distance between two bodies "
           "(negative = overlap), percentiles over encounters. *Ratios*: makespan / (longest "
           "straight line at v_max) and total path / total straight-line length, over "
           "encounters where every drone arrived.", ""]
    faults = list(dict.fromkeys(r["fault"] for r in summary["rows"]))
    for f in faults:
        out += [f"## Fault setting `{f}`", "",
                *_table([r for r in summary["rows"] if r["fault"] == f], "family"), ""]
        out += [f"### Smoothness (`{f}`)", "",
                *_smooth_table([r for r in summary["rows"] if r["fault"] == f]), ""]
        sw = [r for r in summary["circle_swap_by_size"] if r["fault"] == f]
        if sw:
            out += [f"### Circle swaps by swarm size (`{f}`)", "", *_table(sw, "n_drones"), ""]
    fails = [(r, x) for r in summary["rows"] for x in r["failures"]]
    out += ["## Failed encounters", ""]
    if not fails:
        out.append("None.")
    for r, x in fails[:max_failures]:
        out.append(f"- {r['planner']}, `{r['fault']}`, {r['family']} ({x['n_drones']} drones): "
                   f"{x['what']}; min gap {_f(x['min_gap_m'])} m — task `{x['id']}`")
    if len(fails) > max_failures:
        out.append(f"- ... and {len(fails) - max_failures} more (all in safety.json)")
    return "\n".join(out) + "\n"


def run_safety(spec: CampaignSpec, out_dir: str | Path, planners: Sequence[str] | None = None,
               backend: str = "auto", scheduler: str | None = None,
               n_workers: int | None = None, progress: bool = True, fresh: bool = False,
               max_tasks: int | None = None, announce: Callable[[str], None] | None = None,
               simulate_fn: Callable[..., Any] | None = None) -> dict[str, Any]:
    """Runs (or resumes) the spec's campaign into ``out_dir`` and writes the summary."""
    planners = tuple(planners or spec.planners)
    tasks = safety_tasks(spec, planners)
    run = run_campaign(tasks, out_dir, backend, scheduler, n_workers, simulate_fn, progress,
                       fresh, max_tasks, announce, desc=f"safety {spec.name}")
    summary = summarize(run["records"], planners, [f.name for f in spec.faults],
                        list(spec.families))
    meta = {"name": spec.name, "spec": spec.source, "seed": spec.seed,
            "planners": ", ".join(planners),
            "faults": ", ".join(f"{f.name} (loss {f.loss_prob:g}, latency {f.latency_s:g} s)"
                                for f in spec.faults),
            "encounters_per_fault": spec.n_encounters, "tasks": len(tasks),
            "finished": len(run["records"]), "pending": run["pending"],
            "backend": run["backend"], "workers": run["workers"]}
    out = Path(out_dir)
    files = {"json": atomic_write_text(out / "safety.json", json.dumps(
                 jsonable({"meta": meta, **summary}), indent=1, allow_nan=False)),
             "table": atomic_write_text(out / "safety.md",
                                        render_safety_markdown(summary, meta))}
    return {**summary, "meta": meta, "records": run["records"], "files": files}
