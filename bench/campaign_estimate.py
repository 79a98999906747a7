"""Expected wall time of a safety campaign, from the runs of a smaller one.

Fits, per planner, log(run wall time) = c_family + b * log(n_drones) over the finished records
of ``RUNS`` (a campaign's runs.jsonl), then sums the prediction over every encounter of the
target spec (generated, not run) and divides by the worker count. Writes JSON.

    python bench/campaign_estimate.py /tmp/campaign_medium/runs.jsonl --spec safety \\
        --workers 2 --out bench/results/campaign_estimate.json

Times are as measured on the machine and load that produced RUNS (state the load with them).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections import defaultdict
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "python"))

from uvswarm.campaign_spec import load_spec  # noqa: E402
from uvswarm.campaign_store import read_finished  # noqa: E402
from uvswarm.encounters import generate  # noqa: E402


def fit(records):
    """planner -> (b, {family: c}, n_records) of log(wall) = c_family + b log(n)."""
    by_pl = defaultdict(list)
    for r in records:
        m = r.get("metrics")
        if m and m.get("wall_time_s"):
            by_pl[r["task"]["planner"]].append((r["tags"]["family"], m["n_drones"],
                                                m["wall_time_s"]))
    out = {}
    for pl, rows in by_pl.items():
        fams = sorted({f for f, _, _ in rows})
        X = np.zeros((len(rows), len(fams) + 1))
        y = np.zeros(len(rows))
        for k, (f, n, w) in enumerate(rows):
            X[k, fams.index(f)] = 1.0
            X[k, -1] = math.log(n)
            y[k] = math.log(max(w, 1e-4))
        coef, *_ = np.linalg.lstsq(X, y, rcond=None)
        out[pl] = (float(coef[-1]), dict(zip(fams, map(float, coef[:-1]))), len(rows))
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", help="runs.jsonl of a finished (or partial) safety campaign")
    ap.add_argument("--spec", default="safety", help="target spec (default: safety)")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--out", default=None, help="JSON output (default: stdout only)")
    a = ap.parse_args()
    records = list(read_finished(a.runs).values())
    models = fit(records)
    spec = load_spec(a.spec)
    sizes = {fam: [len(generate(fam, i, spec.seed, **p).drones) for i in range(c)]
             for fam, (c, p) in spec.families.items()}
    res = {"source_runs": a.runs, "source_records": len(records), "spec": spec.source,
           "workers": a.workers, "faults": len(spec.faults), "planners": {}}
    for pl in spec.planners:
        if pl not in models:
            res["planners"][pl] = {"note": "no runs of this planner in the source"}
            continue
        b, c, n_rec = models[pl]
        per_fam = {}
        for fam, ns in sizes.items():
            if fam not in c:
                per_fam[fam] = None
                continue
            per_fam[fam] = float(sum(math.exp(c[fam] + b * math.log(n)) for n in ns))
        total = sum(v for v in per_fam.values() if v) * len(spec.faults)
        res["planners"][pl] = {"exponent_b": b, "fit_records": n_rec,
                               "cpu_s_per_fault_by_family": per_fam,
                               "cpu_s_total": total, "wall_h": total / a.workers / 3600}
    text = json.dumps(res, indent=1)
    print(text)
    if a.out:
        Path(a.out).parent.mkdir(parents=True, exist_ok=True)
        Path(a.out).write_text(text + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
