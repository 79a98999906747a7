"""Markdown table of the 'fair' random-encounter campaign (issue 13) for docs/algorithm.md §6.5.

    uvswarm campaign --spec fair --out runs/fair
    python bench/fair_random_table.py runs/fair/safety.json

One row per family and planner: success, encounters with contact, timeouts, median min gap,
median makespan and path ratios to the straight line, mean turn-rate and jerk RMS.
"""

from __future__ import annotations

import json
import sys

PLANNERS = {"uavf": "UAVF", "orca": "ORCA", "vfh_star": "VFH*", "vfh_plus": "VFH+"}


def _f(v: float | None, nd: int) -> str:
    return "n/a" if v is None else f"{v:.{nd}f}"


def table(rows: list[dict]) -> str:
    out = ["| family | planner | success | encounters with contact | timeouts | min gap p50 [m] "
           "| makespan ratio median | path ratio median | turn-rate RMS mean [rad/s] "
           "| jerk RMS mean [m/s³] |", "|---|---|---|---|---|---|---|---|---|---|"]
    for fam in dict.fromkeys(r["family"] for r in rows):
        for p, name in PLANNERS.items():
            for r in (x for x in rows if x["family"] == fam and x["planner"] == p):
                out.append(
                    f"| {fam} | {name} | {r['success']}/{r['n']} | {r['collided']} "
                    f"| {r['timeouts']} | {_f(r['min_gap_p50_m'], 2)} "
                    f"| {_f(r['makespan_ratio_median'], 2)} | {_f(r['path_ratio_median'], 2)} "
                    f"| {_f(r['turn_rate_rms_radps_mean'], 3)} | {_f(r['jerk_rms_mps3_mean'], 1)} |")
    return "\n".join(out)


if __name__ == "__main__":
    print(table(json.load(open(sys.argv[1], encoding="utf-8"))["rows"]))
