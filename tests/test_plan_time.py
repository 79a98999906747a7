"""plan_time_us is the planner call's thread CPU time: summed over a run it cannot exceed the
CPU time the process spent in simulate() (wall time could, whenever the machine is loaded and
the thread is preempted: the 4 ms-multiple "outliers" of docs/algorithm.md, "Reporting,
figures and replay")."""

from __future__ import annotations

import time

import numpy as np
import pytest
from uvswarm import builtins, simulate


@pytest.mark.parametrize("planner", ["uavf", "vfh_star"])
def test_plan_time_is_bounded_by_process_cpu_time(planner):
    c0 = time.process_time()
    res = simulate(builtins.get("scenario1"), planner=planner, seed=0, threads=1)
    cpu_s = time.process_time() - c0
    pt = np.asarray(res.plan_time_us, float)
    assert np.isfinite(pt[:-1][np.asarray(res.status)[:-1] >= 0]).all()
    assert np.nanmin(pt) >= 0.0
    assert np.nansum(pt) * 1e-6 <= cpu_s + 1e-3
