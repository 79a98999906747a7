"""UAVF smoothness options (docs/algorithm.md §5.10): validation, defaults off, and the
mechanisms measured on closed-loop runs (heading law: a gentler start turn; every option: the
safety outcome unchanged)."""
from __future__ import annotations

import numpy as np
import pytest

import uvswarm as uv
from uvswarm.builtins import get as builtin
from uvswarm.metrics import compute_metrics
from uvswarm.simulate import simulate

NEW = {"w_domega": (0.0, 1e3), "w_daccel": (0.0, 1e3), "jerk_free_mps3": (0.0, 1e4),
       "heading_gain_ps": (0.0, 100.0), "hold_turn_rate": (0.0, 1.0),
       "keep_step_primitives": (0.0, 1.0)}


@pytest.mark.parametrize("name", sorted(NEW))
def test_new_params_ranges_defaults_and_errors(name: str) -> None:
    pl = uv.make_planner("uavf")
    info = {i.name: i for i in pl.params()}[name]
    assert (info.min, info.max) == NEW[name] and info.value == 0.0  # off by default
    for bad in (NEW[name][0] - 1.0, NEW[name][1] + 1.0, float("nan")):
        with pytest.raises(ValueError, match=name):
            pl.set_param(name, bad)
    assert pl.get_param(name) == 0.0  # a rejected value is not committed
    for flag in ("hold_turn_rate", "keep_step_primitives"):
        with pytest.raises(ValueError, match=flag):
            pl.set_param(flag, 0.5)  # integer parameters


def _start_turn(res) -> np.ndarray:
    """Realised turn rate of every drone over the first 3 s (heading differences / dt)."""
    t = np.asarray(res.t_s)
    w = np.diff(np.unwrap(np.asarray(res.heading_rad), axis=0), axis=0) / np.diff(t)[:, None]
    return w[t[:-1] < 3.0]


def test_zero_weights_are_the_seed_planner() -> None:
    sc = builtin("scenario1")
    a = simulate(sc, planner="uavf", seed=1)
    b = simulate(sc, planner="uavf", seed=1,
                 planner_params={"w_domega": 0.0, "w_daccel": 0.0, "heading_gain_ps": 0.0})
    assert np.array_equal(np.asarray(a.p_m), np.asarray(b.p_m))


def test_heading_law_turns_gently_and_stays_safe() -> None:
    # the options of §5.10 act on the seed's candidate set: the smooth set (§5.13) off in both
    sc = builtin("scenario1")
    base = simulate(sc, planner="uavf", seed=0, planner_params={"jerk_max_mps3": 0.0})
    law = simulate(sc, planner="uavf", seed=0,
                   planner_params={"heading_gain_ps": 1.5, "jerk_max_mps3": 0.0})
    mb, ml = compute_metrics(base), compute_metrics(law)
    assert ml.success and ml.collisions == 0 and ml.obstacle_collisions == 0
    wb, wl = _start_turn(base), _start_turn(law)
    # the proportional law starts at k_h·e0 (45° → 1.18 rad/s) and decays, the step primitive
    # holds ≈ 1.44–1.57 rad/s: a smaller peak and a smaller sum of ω² of the alignment turn
    assert np.max(np.abs(wl)) < np.max(np.abs(wb)) - 0.1
    assert np.sum(wl ** 2) < 0.9 * np.sum(wb ** 2)
    # after the first period the law's turn rate changes little from step to step
    assert np.max(np.abs(np.diff(wl[1:], axis=0))) < np.max(np.abs(np.diff(wb[1:], axis=0)))
    assert ml.total_path_length_m < 1.02 * mb.total_path_length_m


@pytest.mark.parametrize("params", [{"w_domega": 40.0, "hold_turn_rate": 1},
                                    {"w_daccel": 5.0, "jerk_free_mps3": 30.0},
                                    {"heading_gain_ps": 1.5, "w_daccel": 5.0,
                                     "jerk_free_mps3": 30.0},
                                    {"heading_gain_ps": 1.0, "keep_step_primitives": 1,
                                     "w_daccel": 5.0, "jerk_free_mps3": 30.0,
                                     "w_domega": 10.0}])
def test_smoothing_options_keep_head_on_safe(params: dict) -> None:
    m = compute_metrics(simulate(builtin("head_on"), planner="uavf", seed=0,
                                 planner_params=params))
    assert m.success and m.collisions == 0 and m.min_gap_m > 0.0
