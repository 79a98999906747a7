"""CPU time of two commands run alternately (A B A B ...), with the load average beside each
run (issue 10: compare builds in one machine state). Each command's argv is given after
--a / --b as one shell-quoted string; the figure is the child's user + system CPU time.

    python bench/ab_cpu.py --a "/tmp/main/bench_step 1000 10 400 1" \
        --b "build/dev/bench_step 1000 10 400 1" --repeat 3 --per 10000 --out x.json
"""
from __future__ import annotations

import argparse
import json
import os
import resource
import shlex
import subprocess
import time
from pathlib import Path


def cpu_of(cmd: str) -> float:
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run(shlex.split(cmd), check=True, stdout=subprocess.DEVNULL)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--a", required=True)
    ap.add_argument("--b", required=True)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--per", type=float, default=1.0, help="divide CPU seconds by this (x 1e6)")
    ap.add_argument("--out", type=Path)
    args = ap.parse_args()
    runs = []
    for r in range(args.repeat):
        for name, cmd in (("a", args.a), ("b", args.b)):
            load0 = os.getloadavg()[0]
            t = cpu_of(cmd)
            runs.append({"cmd": name, "repeat": r, "cpu_s": t, "us_per_unit": 1e6 * t / args.per,
                         "load1_before": load0, "load1_after": os.getloadavg()[0],
                         "utc": time.strftime("%H:%M:%S", time.gmtime())})
    summary = {}
    for name in ("a", "b"):
        v = sorted(x["us_per_unit"] for x in runs if x["cmd"] == name)
        summary[name] = {"min": v[0], "median": v[len(v) // 2], "all": v}
    summary["b_over_a_min"] = summary["b"]["min"] / summary["a"]["min"]
    summary["b_over_a_median"] = summary["b"]["median"] / summary["a"]["median"]
    out = {"a": args.a, "b": args.b, "per": args.per, "runs": runs, "summary": summary}
    text = json.dumps(out, indent=1)
    if args.out:
        args.out.write_text(text)
    print(text)  # noqa: T201 (a script)


if __name__ == "__main__":
    main()
