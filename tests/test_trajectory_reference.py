"""Issue 10: the performance work changes no result (and no thread count changes it). Every reference run of
tests/trajectory_reference.py (built-ins, their first seconds; generated from main before the
optimisations) is re-run and compared with the stored trajectories: discrete outputs (threat,
status) exactly, positions and speeds to ATOL_M (see the module docstring of
trajectory_reference.py and docs/algorithm.md, "Performance: exact linear update")."""

from __future__ import annotations

import numpy as np
import pytest

from trajectory_reference import DATA, cases, key, run

#: Absolute tolerance on positions [m] and speeds [m/s].
ATOL_M = 1e-12

REF = np.load(DATA)


@pytest.mark.parametrize("case", list(cases()), ids=lambda c: key(*c[:3]))
def test_trajectory_matches_reference(case):
    name, planner, pred, t_max_s = case
    got = run(name, planner, pred, t_max_s)
    k = key(name, planner, pred)
    for field in ("threat", "status"):
        np.testing.assert_array_equal(got[field], REF[f"{k}|{field}"], err_msg=field)
    for field in ("p_m", "v_mps"):
        np.testing.assert_allclose(got[field], REF[f"{k}|{field}"], rtol=0, atol=ATOL_M,
                                   err_msg=field)


@pytest.mark.parametrize("threads", [2, 3])
def test_thread_count_changes_nothing_bitwise(threads):
    """The same runs on 2 and 3 worker threads equal the 1-thread run bit for bit."""
    for case in [("random_field_16_s0", "uavf", "ca", 6.0), ("formations_crossing", "uavf", "imm", 6.0)]:
        one, many = run(*case), run(*case, threads=threads)
        for field, arr in one.items():
            np.testing.assert_array_equal(many[field], arr, err_msg=f"{case} {field}")
