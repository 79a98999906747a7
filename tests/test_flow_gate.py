"""The flow rule's roundabout gate (issue 9 sixth pass, docs/algorithm.md §5.23; flow_gate.hpp).

``flow_centre_min = n > 0`` applies the flow rule only when n cooperative paths cross the own
goal line at one centre, then keeps that roundabout until the goal line clears its disc. These
tests check its parameters, that ``flow_centre_min = 0`` is the §5.20 rule bit for bit, that
where no n paths meet (a 90° crossing, a random field of 16) the gated rule flies exactly
like the rule off — which the ungated rule does not (it rotates for every crossing conflict) —
that it acts in a swap, and that swaps flown with it keep zero contacts and every drone arrives,
nominal and under 20 % loss + 200 ms latency. Closed forms and the brute-force window oracle are
in cpp/tests/test_flow_gate.cpp."""

from __future__ import annotations

import numpy as np
import pytest
from uvswarm import _core as uv
from uvswarm import builtins
from uvswarm.metrics import compute_metrics
from uvswarm.simulate import simulate

GATE = {"flow_rule": 1.0, "flow_centre_min": 6.0, "flow_max_rad": 1.2}


def _run(case, params=None, seed=0, **kw):
    kw.setdefault("record_prediction_errors", False)
    if params:
        kw["planner_params"] = params
    return simulate(builtins.get(case), planner="uavf", seed=seed, **kw)


@pytest.mark.parametrize("name,value", [
    ("flow_centre_min", -1.0), ("flow_centre_min", 1001.0), ("flow_centre_min", float("nan")),
    ("flow_centre_window_m", 0.0), ("flow_centre_window_m", 2e4),
    ("flow_hold_max_s", 0.0), ("flow_hold_max_s", float("inf"))])
def test_bad_parameters_name_the_field(name, value):
    pl = uv.make_planner("uavf")
    with pytest.raises(ValueError, match=name):
        pl.set_param(name, value)


def test_gate_off_by_default_is_the_ungated_rule():
    pl = uv.make_planner("uavf")
    assert pl.get_param("flow_centre_min") == 0.0
    a = _run("circle_swap_16", {"flow_rule": 1.0}, seed=2, t_max_s=6.0)
    b = _run("circle_swap_16", {"flow_rule": 1.0, "flow_centre_min": 0.0}, seed=2, t_max_s=6.0)
    np.testing.assert_array_equal(a.p_m, b.p_m)


@pytest.mark.parametrize("case", ["crossing_90", "random_field_16_s0"])
def test_gate_keeps_spread_conflicts_identical_to_rule_off(case):
    """No 6 paths meet at one point (a crossing of 2; a random field of 16, measured): the gate
    never opens, so the gated rule is the planner without the flow rule, bit for bit; the
    ungated rule flies these encounters differently (§5.20: it rotates for every conflict)."""
    off = _run(case, {"flow_rule": 0.0}, t_max_s=12.0)
    gated = _run(case, GATE, t_max_s=12.0)
    ungated = _run(case, {"flow_rule": 1.0}, t_max_s=12.0)
    np.testing.assert_array_equal(off.p_m, gated.p_m)
    n = min(len(off.p_m), len(ungated.p_m))
    assert np.abs(off.p_m[:n] - ungated.p_m[:n]).max() > 0.1


def test_gate_acts_in_a_swap():
    a = _run("circle_swap_16", {"flow_rule": 0.0}, t_max_s=6.0)
    b = _run("circle_swap_16", GATE, t_max_s=6.0)
    assert np.abs(a.p_m - b.p_m).max() > 0.5


@pytest.mark.parametrize("faults", [{}, {"loss_prob": 0.2, "latency_s": 0.2}])
def test_swap_with_the_gate_arrives_without_contact(faults):
    m = compute_metrics(_run("circle_swap_16", GATE, seed=1, **faults))
    assert m.collisions == 0 and m.obstacle_collisions == 0
    assert m.all_arrived
