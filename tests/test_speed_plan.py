"""UAVF speed plans (docs/algorithm.md §5.21): in a crossing the drone that reaches the
crossing later lets the other pass by changing its speed, so neither needs the swerve that
UAVF flew before (the seed's histogram prunes the heading the neighbour's predicted path
crosses, and constant-speed primitives cannot express "slow down for seconds"); the effect is
measured against the same run with ``speed_plan = 0``; bad parameters raise ValueError."""

from __future__ import annotations

import math

import numpy as np
import pytest

import uvswarm._core as core
from uvswarm.metrics import compute_metrics, smoothness
from uvswarm.scenario import DroneSpec, Scenario
from uvswarm.simulate import simulate


def _crossing(y1: float) -> Scenario:
    """90° crossing at (100, 0): drone 0 along +x, drone 1 along +y starting |y1| m before the
    crossing point (100 m for drone 0), so drone 1 reaches it later."""
    return Scenario(name=f"cross_{-y1:.0f}", t_max_s=60.0, drones=(
        DroneSpec(0, (0.0, 0.0), (200.0, 0.0), heading_rad=0.0, speed_mps=8.0),
        DroneSpec(1, (100.0, y1), (100.0, 100.0), heading_rad=math.pi / 2, speed_mps=8.0)))


def _turn_rms(r) -> float:
    m = smoothness(r.t_s, r.p_m, r.heading_rad, r.active)
    return float(np.sqrt(m["sq_turn"].sum() / m["n_turn"].sum()))


@pytest.mark.parametrize("y1", [-100.0, -110.0, -120.0])
@pytest.mark.parametrize("seed", [0, 1])
def test_crossing_is_resolved_by_speed_not_by_a_swerve(y1, seed):
    sc = _crossing(y1)
    on = simulate(sc, "uavf", seed)
    off = simulate(sc, "uavf", seed, planner_params={"speed_plan": 0})
    for r in (on, off):
        met = compute_metrics(r)
        assert r.all_arrived and met.collisions == 0
    # the bound: a crossing passed (almost) straight; without the speed plans UAVF turned
    # 0.05-0.13 rad/s RMS in the same runs (measured when this was written)
    assert _turn_rms(on) <= 0.08
    assert _turn_rms(on) <= 0.75 * _turn_rms(off)


def test_far_crossing_needs_no_turn_at_all():
    # 14 m apart at the closest approach: the histogram blocked drone 0's heading and it
    # swerved at 0.75 rad/s; the conflict-free speed plan (here: holding the speed) pays no
    # w_prune, so nobody turns
    r = simulate(_crossing(-120.0), "uavf", 0)
    w = np.where(r.active, np.abs(r.omega_radps), 0.0).max(axis=0)
    assert r.all_arrived and float(w.max()) <= 0.05
    r0 = simulate(_crossing(-120.0), "uavf", 0, planner_params={"speed_plan": 0})
    assert float(np.where(r0.active, np.abs(r0.omega_radps), 0.0).max()) > 0.3


@pytest.mark.parametrize("name,value", [("speed_plan", 2), ("speed_plan", -1),
                                        ("speed_plan_accel_mps2", 0.0),
                                        ("speed_plan_accel_mps2", math.nan),
                                        ("speed_plan_levels", 1), ("speed_plan_levels", 2.5),
                                        ("speed_plan_lookahead_s", 61.0),
                                        ("speed_plan_waive_prune", 3),
                                        ("speed_plan_max_msg_age_s", -0.1)])
def test_bad_speed_plan_parameters_name_the_field(name, value):
    pl = core.make_planner("uavf")
    with pytest.raises(ValueError, match=name):
        pl.set_param(name, float(value))


def test_defaults_are_documented():
    pl = core.make_planner("uavf")
    assert pl.get_param("speed_plan") == 1.0
    assert pl.get_param("speed_plan_accel_mps2") == 3.0
    assert pl.get_param("speed_plan_levels") == 5.0
    assert pl.get_param("speed_plan_lookahead_s") == 6.0
    assert pl.get_param("speed_plan_waive_prune") == 1.0
    assert pl.get_param("speed_plan_max_msg_age_s") == 0.5
