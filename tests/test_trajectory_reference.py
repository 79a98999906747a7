"""Issue 10: the performance work changes no result. Every reference run of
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
