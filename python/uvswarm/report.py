"""Aggregated results: tables side by side with the seed's numbers, claim checks, JSON.

Every number in "ours" columns is computed from runs; the only typed-in numbers are the seed's
reference values below (``SEED_*``), labelled as such wherever they appear.
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from .campaign_store import atomic_write_text
from .metrics import RunMetrics, jsonable

PLANNER_ORDER = ("vfh_plus", "vfh_star", "orca", "uavf")
PLANNER_LABELS = {"uavf": "UAVF", "vfh_plus": "VFH+", "vfh_star": "VFH*", "orca": "ORCA"}

#: Seed table "Path Length (m) / Travel Time (s)" (reference only, never used as results).
SEED_RESULTS: dict[tuple[str, str], tuple[float, float]] = {
    ("scenario1", "vfh_plus"): (529.0, 31.45),
    ("scenario1", "vfh_star"): (570.0, 36.01),
    ("scenario1", "uavf"): (398.0, 29.23),
    ("scenario2", "vfh_plus"): (860.0, 42.97),
    ("scenario2", "vfh_star"): (794.0, 47.48),
    ("scenario2", "uavf"): (763.0, 38.43),
}
#: Seed's stated UAVF improvement over VFH* in percent (length, time).
SEED_IMPROVEMENT: dict[str, tuple[float, float]] = {
    "scenario1": (-3.02, -18.82),
    "scenario2": (-3.90, -19.06),
}
#: Seed's UKF average prediction errors (distance m, velocity m/s, acceleration m/s²).
SEED_UKF: dict[str, tuple[float, float, float]] = {
    "scenario1": (3.07, 0.61, 0.050),
    "scenario2": (2.71, 0.57, 0.069),
}

#: Notes printed under a scenario's table (where a comparison needs context from docs/bench).
SENSITIVITY_NOTE: dict[str, str] = {
    "scenario1": ("Note: in this encounter VFH+ and VFH* lock side by side after the crossing for "
                  "every active window (18–68 m) and threshold pair tried, 48 of 48 "
                  "configurations (docs/algorithm.md §6.1, `python bench/bench_fair.py "
                  "sensitivity`): the percentages against VFH* measure that lock."),
}

#: Printed under the seed claims: where they are checked beyond the seed's two scenarios.
BEYOND_SEED_NOTE = ("Beyond the seed scenarios: `uvswarm campaign --spec fair --out runs/fair` runs "
                    "every planner on the same 500 random encounters of 2-16 drones (head-on, "
                    "crossing, overtaking, circle swaps, four-way, dense fields, obstacles); its "
                    "safety.md gives success, contacts, timeouts, min gaps, makespan and path "
                    "ratios and turn-rate / jerk RMS per family and planner (docs/algorithm.md "
                    "§6.5). A smoothness gain here that is lost there is not a general claim.")

#: Column definitions printed under the table header (table.md is read without the code).
DEFINITIONS = (
    "*Min gap* = smallest surface gap between two flying drones (centre distance minus both "
    "radii). An *encounter* is a contiguous interval during which a pair's gap stays below the "
    "scenario's safety margin (0.5 m in the seed scenarios); it is a *collision* when its "
    "smallest gap is below 0, else a *near miss* (columns count encounters over all runs). "
    "*Plan time* = thread CPU time of one planner call (preemption by other processes not "
    "counted): mean and p95 over each run's calls, averaged over runs; max over all runs.")

#: Relative difference below which two means count as equal in claim checks (float noise).
REL_TOL = 1e-6

_MEAN_FIELDS = ("total_path_length_m", "min_obstacle_clearance_m", "makespan_s", "mean_travel_time_s", "min_gap_m",
                "min_separation_m", "heading_change_rad", "turn_rate_rms_radps", "jerk_rms_mps3",
                "plan_time_mean_us", "plan_time_p95_us", "pred_err_dist_m", "pred_err_vel_mps",
                "pred_err_acc_mps2", "wall_time_s")


def _as_dict(m: RunMetrics | Mapping[str, Any]) -> dict[str, Any]:
    return m.to_dict() if isinstance(m, RunMetrics) else dict(m)


def _num(v: Any) -> float:
    return math.nan if v is None else float(v)


def _stats(values: Sequence[float]) -> dict[str, Any]:
    x = np.array([v for v in values if math.isfinite(v)], float)
    if x.size == 0:
        return {"mean": None, "std": None, "min": None, "max": None, "n": 0}
    return {"mean": float(x.mean()), "std": float(x.std(ddof=1)) if x.size > 1 else 0.0,
            "min": float(x.min()), "max": float(x.max()), "n": int(x.size)}


def aggregate(metrics: Iterable[RunMetrics | Mapping[str, Any]]) -> list[dict[str, Any]]:
    """One row per (scenario, planner): run counts, success rate, collision and near-miss
    totals, and mean/std/min/max/n of every numeric metric over the runs (NaN skipped)."""
    groups: dict[tuple[str, str], list[dict[str, Any]]] = {}
    for m in metrics:
        d = _as_dict(m)
        groups.setdefault((d["scenario"], d["planner"]), []).append(d)
    rows = []
    for (sc, pl), runs in groups.items():
        row: dict[str, Any] = {
            "scenario": sc, "planner": pl, "n_runs": len(runs),
            "seeds": sorted(int(r["seed"]) for r in runs),
            "n_success": sum(bool(r["success"]) for r in runs),
            "success_rate": sum(bool(r["success"]) for r in runs) / len(runs),
            "collisions": sum(int(r["collisions"]) for r in runs),
            "near_misses": sum(int(r["near_misses"]) for r in runs),
            "obstacle_collisions": sum(int(r.get("obstacle_collisions", 0)) for r in runs),
            "plan_time_max_us": _stats([_num(r["plan_time_max_us"]) for r in runs])["max"],
        }
        for f in _MEAN_FIELDS:
            row[f] = _stats([_num(r[f]) for r in runs])
        rows.append(row)
    order = {p: k for k, p in enumerate(PLANNER_ORDER)}
    rows.sort(key=lambda r: (r["scenario"], order.get(r["planner"], 99), r["planner"]))
    return rows


def _row(rows: Sequence[dict[str, Any]], sc: str, pl: str) -> dict[str, Any] | None:
    return next((r for r in rows if r["scenario"] == sc and r["planner"] == pl), None)


def _mean(row: dict[str, Any] | None, f: str) -> float:
    if row is None or row[f]["mean"] is None:
        return math.nan
    return float(row[f]["mean"])


def pct(new: float, base: float) -> float:
    """Relative change in percent, 100·(new − base)/base."""
    return 100.0 * (new - base) / base if base and math.isfinite(new + base) else math.nan


def improvements(rows: Sequence[dict[str, Any]]) -> dict[str, dict[str, float]]:
    """UAVF vs VFH* per scenario from OUR runs, next to the seed's stated and implied values."""
    out = {}
    for sc in sorted({r["scenario"] for r in rows}):
        u, s = _row(rows, sc, "uavf"), _row(rows, sc, "vfh_star")
        if u is None or s is None:
            continue  # nothing to compare (one of the two did not run)
        entry = {"length_pct": pct(_mean(u, "total_path_length_m"),
                                   _mean(s, "total_path_length_m")),
                 "time_pct": pct(_mean(u, "makespan_s"), _mean(s, "makespan_s"))}
        if sc in SEED_IMPROVEMENT:
            (lu, tu), (ls, ts) = SEED_RESULTS[(sc, "uavf")], SEED_RESULTS[(sc, "vfh_star")]
            entry.update(seed_stated_length_pct=SEED_IMPROVEMENT[sc][0],
                         seed_stated_time_pct=SEED_IMPROVEMENT[sc][1],
                         seed_implied_length_pct=pct(lu, ls), seed_implied_time_pct=pct(tu, ts))
        out[sc] = entry
    return out


def check_claims(rows: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
    """The seed's qualitative claims, checked per scenario against our runs."""
    claims = []
    for sc in sorted({r["scenario"] for r in rows}):
        mine = [r for r in rows if r["scenario"] == sc]
        coll = sum(r["collisions"] for r in mine)
        obs = sum(r["obstacle_collisions"] for r in mine)
        claims.append({"scenario": sc, "claim": "every planner is collision-free",
                       "holds": coll == 0 and obs == 0,
                       "detail": f"{coll} drone-drone and {obs} obstacle collision(s) in total"})
        fails = [f"{_label(r['planner'])} {r['n_success']}/{r['n_runs']}" for r in mine]
        claims.append({"scenario": sc, "claim": "every run succeeds (all drones arrive, no collision)",
                       "holds": all(r["n_success"] == r["n_runs"] for r in mine),
                       "detail": "successful runs: " + ", ".join(fails)})
        u, s, p = (_row(rows, sc, k) for k in ("uavf", "vfh_star", "vfh_plus"))
        if u is not None and s is not None:
            for f, what in (("total_path_length_m", "total path length"),
                            ("makespan_s", "makespan (total travel time)")):
                a, b = _mean(u, f), _mean(s, f)
                claims.append({"scenario": sc, "claim": f"UAVF {what} below VFH*'s",
                               "holds": bool(a < b * (1.0 - REL_TOL)),
                               "detail": f"UAVF {a:.2f} vs VFH* {b:.2f}"})
        if p is not None and len(mine) > 1:
            hc = {r["planner"]: _mean(r, "heading_change_rad") for r in mine}
            top = max(hc, key=lambda k: hc[k] if math.isfinite(hc[k]) else -math.inf)
            claims.append({"scenario": sc,
                           "claim": "VFH+ least smooth (largest heading-change integral)",
                           "holds": top == "vfh_plus",
                           "detail": ", ".join(f"{PLANNER_LABELS.get(k, k)} {v:.2f} rad"
                                               for k, v in hc.items())})
        if u is not None and len(mine) > 1:
            for f, what, unit in (("jerk_rms_mps3", "jerk RMS", "m/s³"),
                                  ("turn_rate_rms_radps", "turn-rate RMS", "rad/s")):
                val = {r["planner"]: _mean(r, f) for r in mine}
                fin = {k: v for k, v in val.items() if math.isfinite(v)}
                claims.append({"scenario": sc, "claim": f"UAVF smoothest: lowest {what} of all "
                               "planners", "holds": bool(fin) and min(fin, key=fin.get) == "uavf",
                               "detail": ", ".join(f"{_label(k)} {v:.3g} {unit}"
                                                   for k, v in val.items())})
    return claims


def _fmt(st: dict[str, Any] | None, nd: int = 1) -> str:
    if st is None or st.get("mean") is None:
        return "n/a"
    if st["n"] > 1:
        return f"{st['mean']:.{nd}f} ± {st['std']:.{nd}f}"
    return f"{st['mean']:.{nd}f}"


def _f(v: float, nd: int = 2, sign: bool = False) -> str:
    if v is None or not math.isfinite(v):
        return "n/a"
    return f"{v:+.{nd}f}" if sign else f"{v:.{nd}f}"


def _label(planner: str) -> str:
    return PLANNER_LABELS.get(planner, planner)


def is_seed_scenario(sc: str) -> bool:
    """True for the seed paper's own scenarios (the only ones with *seed* reference numbers)."""
    return sc in SEED_IMPROVEMENT


def _seed_table(sc: str, mine: Sequence[dict[str, Any]]) -> list[str]:
    seed = is_seed_scenario(sc)
    s_col = " *seed* |" if seed else ""
    out = [(f"| Planner | Path length [m] |{s_col} Travel time [s] |{s_col} Success | "
            "Collisions | Near misses | Min gap [m] | Obstacle hits | Min obstacle gap [m] |"),
           "|---|---|---|" + "---|---|" * seed + "---|---|---|---|---|---|"]
    for r in mine:
        ref = SEED_RESULTS.get((sc, r["planner"]))
        ref_len = f" {_f(ref[0], 0) if ref else '—'} |" if seed else ""
        ref_time = f" {_f(ref[1], 2) if ref else '—'} |" if seed else ""
        out.append(
            f"| {_label(r['planner'])} "
            f"| {_fmt(r['total_path_length_m'])} |{ref_len}"
            f" {_fmt(r['makespan_s'], 2)} |{ref_time}"
            f" {r['n_success']}/{r['n_runs']} | {r['collisions']} | {r['near_misses']} "
            f"| {_f(r['min_gap_m']['min'])} | {r['obstacle_collisions']} "
            f"| {_f(r['min_obstacle_clearance_m']['min'])} |")
    return out


def _improvement_line(sc: str, e: Mapping[str, float]) -> str:
    line = (f"UAVF vs VFH* (ours): length {_f(e['length_pct'], 2, True)} %, time "
            f"{_f(e['time_pct'], 2, True)} %.")
    if "seed_stated_length_pct" not in e:
        return line
    line += (f" Seed states {e['seed_stated_length_pct']:+.2f} % / "
             f"{e['seed_stated_time_pct']:+.2f} %; its own table implies "
             f"{e['seed_implied_length_pct']:+.2f} % / {e['seed_implied_time_pct']:+.2f} %.")
    if abs(e["seed_implied_length_pct"] - e["seed_stated_length_pct"]) > 1.0:
        base = SEED_RESULTS[(sc, "vfh_star")][0]
        implied = base * (1 + e["seed_stated_length_pct"] / 100)
        line += (" (The seed's UAVF length contradicts its own percentage: "
                 f"{e['seed_stated_length_pct']:+.2f} % of {base:.0f} m is {implied:.0f} m.)")
    return line


def _extended_table(sc: str, mine: Sequence[dict[str, Any]]) -> list[str]:
    out = [("| Planner | Heading change [rad] | Turn-rate RMS [rad/s] | Jerk RMS [m/s³] "
            "| Plan time mean / p95 / max [µs] | UKF err dist [m] | vel [m/s] | acc [m/s²] |"),
           "|---|---|---|---|---|---|---|---|"]
    for r in mine:
        out.append(
            f"| {_label(r['planner'])} "
            f"| {_fmt(r['heading_change_rad'], 2)} | {_fmt(r['turn_rate_rms_radps'], 3)} "
            f"| {_fmt(r['jerk_rms_mps3'], 1)} | {_f(r['plan_time_mean_us']['mean'], 0)} / "
            f"{_f(r['plan_time_p95_us']['mean'], 0)} / {_f(r['plan_time_max_us'], 0)} "
            f"| {_fmt(r['pred_err_dist_m'], 2)} | {_fmt(r['pred_err_vel_mps'], 2)} "
            f"| {_fmt(r['pred_err_acc_mps2'], 3)} |")
    if sc in SEED_UKF:
        d, v, a = SEED_UKF[sc]
        out.append(f"| *seed* UKF | | | | | *{d:.2f}* | *{v:.2f}* | *{a:.3f}* |")
    return out


def _ukf_table(rows: Sequence[dict[str, Any]], planner: str = "uavf") -> list[str]:
    """The seed's UKF table (metric x scenario): ours (``planner`` runs) next to the seed."""
    scs = sorted({r["scenario"] for r in rows if r["planner"] == planner})
    if not scs:
        return []
    head = "| Predicted metric | " + " | ".join(
        f"{sc} ours | *{sc} seed*" if sc in SEED_UKF else f"{sc} ours" for sc in scs) + " |"
    out = [f"## UKF average prediction errors ({_label(planner)} runs)", "", head,
           "|---|" + "".join("---|---|" if sc in SEED_UKF else "---|" for sc in scs)]
    for k, (name, f, nd) in enumerate((("Relative distance [m]", "pred_err_dist_m", 2),
                                       ("Relative velocity [m/s]", "pred_err_vel_mps", 2),
                                       ("Relative acceleration [m/s²]", "pred_err_acc_mps2", 3))):
        cells = []
        for sc in scs:
            ref = SEED_UKF.get(sc)
            cells += [_fmt(_row(rows, sc, planner)[f], nd)]
            cells += [f"*{ref[k]:.{nd}f}*"] if ref else []
        out.append(f"| {name} | " + " | ".join(cells) + " |")
    return [*out, ""]


REPRODUCTION_TITLE = "uvswarm reproduction of the seed's simulation results"
_GENERIC_CLAIMS = ("every planner is collision-free",
                   "every run succeeds (all drones arrive, no collision)")


def render_markdown(rows: Sequence[dict[str, Any]], meta: Mapping[str, Any] | None = None,
                    title: str | None = None) -> str:
    """table.md: per scenario the results (with the seed's numbers beside ours only for the
    seed's own scenarios), the UAVF-vs-VFH* percentages when both ran, extended metrics with
    UKF errors; then the seed's claims (seed scenarios) and the safety checks (others)."""
    scs = sorted({r["scenario"] for r in rows})
    any_seed = any(is_seed_scenario(sc) for sc in scs)
    out = [f"# {title or REPRODUCTION_TITLE}", ""]
    if meta:
        out += [", ".join(f"{k}: {v}" for k, v in dict(meta).items()), ""]
    note = ("Columns marked *seed* are the paper's printed numbers, typed in for reference; "
            "all other numbers" if any_seed else "All numbers")
    out += [(f"{note} are computed from our runs (mean ± sample std over seeds). Path "
             "length = sum over drones; travel time = makespan (last arrival)."), ""]
    out += [DEFINITIONS, ""]
    imp = improvements(rows)
    for sc in scs:
        mine = [r for r in rows if r["scenario"] == sc]
        out += [f"## {sc}", "", *_seed_table(sc, mine)]
        if sc in imp:
            out += ["", _improvement_line(sc, imp[sc])]
        if sc in SENSITIVITY_NOTE:
            out += ["", SENSITIVITY_NOTE[sc]]
        out += ["", *_extended_table(sc, mine), ""]
    out += _ukf_table(rows)
    claims = check_claims(rows)
    for head, keep in (("Seed claims checked against our runs", is_seed_scenario),
                       ("Safety checks", lambda sc: not is_seed_scenario(sc))):
        mine = [c for c in claims if keep(c["scenario"])
                and (is_seed_scenario(c["scenario"]) or c["claim"] in _GENERIC_CLAIMS)]
        if not mine:
            continue
        out += [f"## {head}", ""]
        for c in mine:
            mark = "holds" if c["holds"] else "**does not hold**"
            out.append(f"- {c['scenario']}: {c['claim']} — {mark} ({c['detail']})")
        out.append("")
        if head.startswith("Seed claims"):
            out += [BEYOND_SEED_NOTE, ""]
    return "\n".join(out).rstrip("\n") + "\n"


def write_report(out_dir: str | Path, metrics: Sequence[RunMetrics | Mapping[str, Any]],
                 meta: Mapping[str, Any] | None = None,
                 extra: Mapping[str, Any] | None = None,
                 title: str | None = None) -> dict[str, Path]:
    """Writes ``table.md`` and ``results.json`` (rows, improvements, claims, every run's
    metrics, the seed's reference numbers, and ``extra`` entries) into out_dir, each through a
    temp file + rename (a reader never sees a half-written file)."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    rows = aggregate(metrics)
    table = out / "table.md"
    atomic_write_text(table, render_markdown(rows, meta, title))
    doc = {"meta": dict(meta or {}), "rows": rows, "improvements": improvements(rows),
           "claims": check_claims(rows), "runs": [_as_dict(m) for m in metrics],
           "seed_reference": {
               "results": [{"scenario": s, "planner": p, "path_length_m": v[0],
                            "travel_time_s": v[1]} for (s, p), v in SEED_RESULTS.items()],
               "improvement_pct": {k: {"length": v[0], "time": v[1]}
                                   for k, v in SEED_IMPROVEMENT.items()},
               "ukf_errors": {k: {"dist_m": v[0], "vel_mps": v[1], "acc_mps2": v[2]}
                              for k, v in SEED_UKF.items()}}}
    doc.update(dict(extra or {}))
    js = out / "results.json"
    atomic_write_text(js, json.dumps(jsonable(doc), indent=1, allow_nan=False))
    return {"table": table, "json": js}
