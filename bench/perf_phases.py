"""CPU time per simulator phase and the top functions from a `perf` call-graph profile of
bench_step (issue 10). Sampling profiles count CPU time only, so unlike the steady_clock phase
timers (SimConfig.profile_phases) they are not inflated by preemption on a shared machine.

    cmake -S . -B build/dev -DUVSWARM_BUILD_BENCH=ON ... && cmake --build build/dev --target bench_step
    perf record -F 120 --call-graph dwarf,32768 -o step.data build/dev/bench_step 1000 30 400 1
    perf script -i step.data | c++filt > step.txt
    python bench/perf_phases.py step.txt --hz 120 --drone-steps 30000 [--by-phase 15] [--out phases.json]

A sample's phase is that of its innermost frame naming a phase entry point (the prediction and
planning entry points win over what they call: the estimate inside a horizon prediction is
prediction). Functions inlined into Simulator::Impl::phase1 (sense, assess_and_plan) cannot be
told apart from it: their own code lands in "phase1 (sensing + threat bookkeeping)".
"""

from __future__ import annotations

import argparse
import collections
import json
import re
from pathlib import Path
from typing import Dict, Iterator, List

# (substring of a frame, phase); checked from the root towards the leaf
PHASE_KEYS = (
    ("Broadcaster::build", "broadcast"),
    ("Impl::phase2", "motion"),
    ("record_sample", "recording"),
    ("ContactMonitor", "contacts"),
    ("Impl::phase1", "phase1 (sensing + threat bookkeeping)"),
    ("UvSensor::measure", "sensing"),
    ("Impl::deliver", "tracking"),
    ("TrackManager::update_range_bearing", "tracking"),
    ("TrackManager::drop_stale", "tracking"),
    ("TrackManager::estimate", "tracking"),
    ("closest_approach", "threat"),
    ("extrapolate_arc", "threat"),
    ("predict_trajectory_into", "prediction"),
    ("predict_along_intent", "prediction"),
    ("turn_track_trajectory", "prediction"),
    ("imm_prediction_envelope", "prediction"),
    ("envelope_impl", "prediction"),
    ("Planner::plan", "planning"),
)
STICKY = ("prediction", "planning")


def stacks(path: Path) -> Iterator[List[str]]:
    """Frames of every sample, leaf first, arguments and offsets stripped."""
    st: List[str] = []
    for line in path.open(errors="replace"):
        line = line.rstrip("\n")
        if not line.strip():
            if st:
                yield st
            st = []
            continue
        if line[0] not in " \t":
            st = []
            continue
        parts = line.strip().split(" ", 1)
        if len(parts) == 2:
            st.append(re.sub(r"\+0x[0-9a-f]+ \(.*\)$|\s\(.*\)$", "", parts[1]))
    if st:
        yield st


def phase_of(stack: List[str]) -> str:
    phase = "other (setup)"
    for frame in reversed(stack):  # root first
        if phase in STICKY:
            break
        for key, ph in PHASE_KEYS:
            if key in frame:
                phase = ph
    return phase


def short(frame: str) -> str:
    name = frame.replace("(anonymous namespace)", "anon")
    depth, out = 0, ""
    for ch in name:
        if ch == "(" and depth == 0 and out and not out.endswith("operator"):
            break
        depth += ch == "<"
        depth -= ch == ">"
        out += ch
    return out.strip()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("script", type=Path, help="perf script output (demangled)")
    ap.add_argument("--hz", type=float, required=True, help="perf record -F")
    ap.add_argument("--drone-steps", type=float, required=True, help="N x steps of the run")
    ap.add_argument("--top", type=int, default=25)
    ap.add_argument("--by-phase", type=int, default=0,
                    help="also the top N self-time functions of every phase")
    ap.add_argument("--out", type=Path, default=None)
    args = ap.parse_args()
    us = 1e6 / args.hz / args.drone_steps  # µs per drone-step of one sample
    phases: Dict[str, int] = collections.Counter()
    incl: Dict[str, int] = collections.Counter()
    leaf: Dict[str, int] = collections.Counter()
    leaf_by_phase: Dict[str, collections.Counter] = collections.defaultdict(collections.Counter)
    total = 0
    for st in stacks(args.script):
        total += 1
        ph = phase_of(st)
        phases[ph] += 1
        leaf_by_phase[ph][short(st[0])] += 1
        for f in {short(x) for x in st}:
            incl[f] += 1
        leaf[short(st[0])] += 1
    out = {
        "samples": total,
        "us_per_drone_step_total": total * us,
        "phase_us_per_drone_step": {k: v * us for k, v in phases.most_common()},
        "top_self_us_per_drone_step": {k: v * us for k, v in leaf.most_common(args.top)},
        "top_inclusive_us_per_drone_step": {k: v * us for k, v in incl.most_common(args.top + 10)},
    }
    if args.by_phase > 0:
        out["top_self_by_phase_us_per_drone_step"] = {
            ph: {k: v * us for k, v in c.most_common(args.by_phase)}
            for ph, c in sorted(leaf_by_phase.items(), key=lambda kv: -phases[kv[0]])
        }
    text = json.dumps(out, indent=1)
    if args.out:
        args.out.write_text(text)
    print(text)  # noqa: T201 (a script)


if __name__ == "__main__":
    main()
