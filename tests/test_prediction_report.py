"""The prediction table of ``uvswarm reproduce``: the pair sets (all pairs, within R3, within
R2 at the prediction time), the statistics per horizon and the planner outcome per predictor,
checked on a hand-built run whose distances and errors are known."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest
from uvswarm.prediction_report import pair_sets, prediction_rows, render_prediction_table
from uvswarm.scenario import DroneSpec, Scenario


def _run() -> SimpleNamespace:
    """Three drones on the x axis: 0 at x = 0, 1 at x = 20 (within R2 = 30 m), 2 at x = 50
    (within R3 = 60 m of 0, within R2 of 1), for 5 s at dt = 0.1."""
    drones = tuple(DroneSpec(id=i, start_m=(x, 0.0), goal_m=(x, 100.0))
                   for i, x in enumerate((0.0, 20.0, 50.0)))
    sc = Scenario(name="line", drones=drones, t_max_s=5.0)
    t = np.round(np.arange(51) * 0.1, 9)
    p = np.zeros((51, 3, 2))
    p[:, :, 0] = [0.0, 20.0, 50.0]
    # (t, observer, target, horizon, error): predictions made at t - h = 1.0 s
    rows = np.array([[2.0, 0, 1, 1.0, 1.0], [2.0, 0, 2, 1.0, 10.0], [2.0, 1, 2, 1.0, 4.0],
                     [4.0, 0, 1, 3.0, 2.0], [4.0, 0, 2, 3.0, 20.0], [4.0, 2, 1, 3.0, 6.0]])
    return SimpleNamespace(scenario=sc, t_s=t, p_m=p, pred_err_horizon=rows)


def test_pair_sets_filter_by_the_distance_at_prediction_time():
    ps = pair_sets(_run())
    assert len(ps[""]) == 6
    assert sorted(ps["_within_R3"][:, 4]) == [1.0, 2.0, 4.0, 6.0, 10.0, 20.0]  # 50 m < R3
    assert sorted(ps["_within_R2"][:, 4]) == [1.0, 2.0, 4.0, 6.0]  # 0-2 (50 m) is beyond R2


def test_rows_table_and_outcome():
    ps = pair_sets(_run())
    m = {"success": True, "total_path_length_m": 100.0, "makespan_s": 10.0, "min_gap_m": 3.0}
    runs = [{"scenario": "line", "planner": "uavf", "predictor": "intent", "metrics": m,
             **{f"pred_err_horizon{k}": v for k, v in ps.items()}}]
    (row,) = prediction_rows(runs)
    assert row["horizons_within_R2"]["1.0"]["mean_m"] == pytest.approx(2.5)
    assert row["horizons"]["3.0"]["mean_m"] == pytest.approx(28.0 / 3.0)
    assert row["outcome"]["success_rate"] == 1.0 and row["outcome"]["min_gap_m"] == 3.0
    md = "\n".join(render_prediction_table([row]))
    assert "| line | uavf | intent | within R2 | 2.50 /" in md
    assert "| line | uavf | intent | within R3 |" in md and "| all pairs |" in md
    assert "| line | uavf | intent | 1 | 100% | 100 | 10.0 | 3.00 |" in md
