"""The degraded mode of issue 12 (docs/algorithm.md §7b): a drone that tracks a neighbour by one
source only (here: the neighbour's UV beacon is dead, "unrangeable", so only its messages are
left) caps its speed at degraded_speed_factor × v_max while that neighbour is within R2. Oracle:
the plant's own speed law — once the cap is on, v(t + dt) <= max(cap, v(t) + a_min dt)."""

from __future__ import annotations

import dataclasses

import numpy as np
from uvswarm import _core, builtins
from uvswarm.simulate import scenario_config


def _speed_violations(factor: float) -> tuple[int, int]:
    """(samples above the 0.7 v_max cap's bound, samples near drone 0) with the given factor."""
    sc = builtins.get("circle_swap_8")
    drones = list(sc.drones)
    drones[0] = dataclasses.replace(drones[0], transceiver_fault="unrangeable")
    sc = dataclasses.replace(sc, drones=tuple(drones), t_max_s=20.0)
    raw = _core.run_simulation(scenario_config(sc, "uavf", 1, faults__degraded_speed_factor=factor))
    p, v, act = raw["p_m"], raw["v_mps"], raw["active"]
    cap = 0.7 * sc.limits.v_max_mps
    # true distance well inside R2 (the planner uses its estimate, within ~1 m of the truth)
    near = np.linalg.norm(p[:, 1:] - p[:, :1], axis=2) <= sc.fence.R2_m - 2.0
    near &= (act[:, 1:] == 1) & (act[:, :1] == 1)
    bound = np.maximum(cap, v[:-1, 1:] + sc.limits.a_min_mps2 * sc.dt_s) + 1e-9
    over = near[:-1] & (v[1:, 1:] > bound)
    return int(over.sum()), int(near.sum())


def test_speed_capped_near_a_neighbour_tracked_by_messages_only() -> None:
    over, near = _speed_violations(0.7)
    assert near > 100 and over == 0


def test_without_the_cap_the_speed_bound_is_exceeded() -> None:
    """The oracle can fail: factor 1 (no cap) lets the drones cruise at 8 m/s > 0.7 v_max there."""
    over, near = _speed_violations(1.0)
    assert near > 100 and over > 0
