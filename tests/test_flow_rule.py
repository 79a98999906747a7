"""UAVF roundabout flow rule (issue 9 fifth pass, docs/algorithm.md §5.20; flow_rule.hpp).

The rule is an option (``flow_rule = 1``; off by default: measured slower in random fields and
multi-lane crossings). These tests check its parameters, that it stays off by default (the
planner of §5.19, bit for bit), that it changes the soft reference only, and that circle swaps and
a dense random field flown with it keep zero contacts and every drone arrives, nominal and under
20 % loss + 200 ms latency. The closed forms and the brute-force conflict oracle are in
cpp/tests/test_flow_rule.cpp."""

from __future__ import annotations

import numpy as np
import pytest
from uvswarm import _core as uv
from uvswarm import builtins
from uvswarm.encounters import generate
from uvswarm.metrics import compute_metrics
from uvswarm.simulate import simulate

FLOW = {"flow_rule": 1.0}


@pytest.mark.parametrize("name,value", [
    ("flow_rule", 2), ("flow_rule", 0.5), ("flow_lookahead_s", 0.0), ("flow_max_rad", 4.0),
    ("flow_cos_max", 1.5), ("flow_clearance_m", -1.0), ("flow_radius_m", float("nan")),
    ("flow_spacing_m", 101.0), ("flow_radius_max_m", -1.0), ("flow_free_cruise_mps", 101.0)])
def test_bad_parameters_name_the_field(name, value):
    pl = uv.make_planner("uavf")
    with pytest.raises(ValueError, match=name):
        pl.set_param(name, value)


def test_off_by_default_and_identical_to_explicit_off():
    pl = uv.make_planner("uavf")
    assert pl.get_param("flow_rule") == 0.0
    sc = builtins.get("circle_swap_16")
    a = simulate(sc, planner="uavf", seed=3, record_prediction_errors=False, t_max_s=6.0)
    b = simulate(sc, planner="uavf", seed=3, record_prediction_errors=False, t_max_s=6.0,
                 planner_params={"flow_rule": 0.0})
    np.testing.assert_array_equal(a.p_m, b.p_m)


def test_the_rule_changes_the_swap():
    """On: the swarm flies differently (the rotation acts) — guards against a dead hook."""
    sc = builtins.get("circle_swap_16")
    a = simulate(sc, planner="uavf", seed=0, record_prediction_errors=False, t_max_s=6.0)
    b = simulate(sc, planner="uavf", seed=0, record_prediction_errors=False, t_max_s=6.0,
                 planner_params=FLOW)
    assert np.abs(a.p_m - b.p_m).max() > 0.5


@pytest.mark.parametrize("faults", [{}, {"loss_prob": 0.2, "latency_s": 0.2}])
@pytest.mark.parametrize("case", ["circle_swap_16", "four_way_4"])
def test_builtins_with_the_rule_arrive_without_contact(case, faults):
    sc = builtins.get(case)
    m = compute_metrics(simulate(sc, planner="uavf", seed=1, record_prediction_errors=False,
                                 planner_params=FLOW, **faults))
    assert m.collisions == 0 and m.obstacle_collisions == 0
    assert m.all_arrived


@pytest.mark.parametrize("index", [0, 1])
def test_dense_random_with_the_rule_arrives_without_contact(index):
    sc = generate("dense_random", index, 0, n_drones=[8, 16])
    m = compute_metrics(simulate(sc, planner="uavf", seed=index,
                                 record_prediction_errors=False, planner_params=FLOW))
    assert m.collisions == 0 and m.obstacle_collisions == 0
    assert m.all_arrived
