"""Regression cases of UAVF liveness found in issue 9's second pass (each once a UAVF failure:
a timeout without contact)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from uvswarm import builtins
from uvswarm.metrics import compute_metrics
from uvswarm.scenario import DroneSpec, Scenario
from uvswarm.simulate import simulate


def _run(sc, seed=0, **kw):
    return compute_metrics(simulate(sc, "uavf", seed=seed, record_prediction_errors=False, **kw))


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_regression_formation_obstacle_field_arrives(seed):
    """Was: 0-1 of 3 seeds arrived (drone 0 parked at rest 1.2 m in front of the 22 m wide
    polygon across its goal line until t_max; no contact). The time-to-contact selection
    (§5.8) judged static obstacles over the candidate's own 3 s roll-out, so slowing down moved
    the contact beyond the horizon and resting was conflict-free. Fixed by the
    speed-independent obstacle look-ahead (§5.14, obstacle_reach.hpp)."""
    m = _run(builtins.get("formation_obstacle_field"), seed)
    assert m.collisions == 0 and m.obstacle_collisions == 0
    assert m.all_arrived


@pytest.mark.parametrize("y0,heading", [(-19.23, 0.0), (-12.0, 0.3), (-27.0, -0.2)])
def test_regression_drone_at_rest_facing_a_wall_goes_around(y0, heading):
    """One drone at rest 1.2 m in front of a wall that lies across its goal line (the state in
    which drone 0 of formation_obstacle_field froze): it must leave along the wall and arrive.
    With obstacle_reach = 0 it stays there (the regression)."""
    sc = builtins.get("formation_obstacle_field")
    d = DroneSpec(0, (138.77, y0), (200.0, -12.5), heading_rad=heading)
    one = dataclasses.replace(sc, drones=(d,), t_max_s=40.0)
    m = _run(one)
    assert m.obstacle_collisions == 0 and m.all_arrived


def test_obstacle_reach_is_a_checked_parameter():
    from uvswarm import _core
    p = _core.make_planner("uavf")
    assert p.get_param("obstacle_reach") == 1.0
    with pytest.raises(ValueError, match="obstacle_reach"):
        p.set_param("obstacle_reach", 2)


def test_departure_notice_is_authenticated():
    """The leaving flag is inside the MAC: a receiver cannot be told to forget a drone by a
    message whose flag was flipped in transit or signed with another key."""
    from uvswarm import _core
    key = _core.derive_swarm_key(3)
    v = _core.MessageVerifier(key, [1])
    m = _core.StateMessage(sender_id=1, timestamp_s=2.0)
    m.leaving = True
    s = _core.sign_message(key, m, 5)
    s.msg.leaving = False
    assert v.verify(s) == "bad_mac"
    s.msg.leaving = True
    assert v.verify(s) == "ok"
    assert v.verify(_core.sign_message(b"k" * 32, m, 6)) == "bad_mac"


@pytest.mark.parametrize("faults", [{}, {"loss_prob": 0.2, "latency_s": 0.2}])
def test_regression_no_phantom_of_arrived_drones(faults):
    """Was: a drone that arrived left its track coasting in every neighbour's tracker for the
    2 s track timeout (then stale, hard-checked over 8 s), so the drones arriving next to it fled
    their goals in EmergencyStop with no real neighbour within 20 m (circle_swap_32 seed 0:
    25.3 s). Arriving drones now send an authenticated departure notice (docs §5.14)."""
    m = _run(builtins.get("circle_swap_16"), 1, **faults)
    assert m.collisions == 0 and m.all_arrived


def test_regression_no_orbit_around_the_goal():
    """Small safety campaign, crossing_00001_s0 (nominal links): after the merge of the calm cap,
    drone 0 reached its goal's neighbourhood 40° off its bearing at the braking speed
    sqrt(2|a_min|d) ≈ 7 m/s and orbited it 4-5 m away until t_max. The arrival turn rate
    (docs §5.17) caps the preferred speed at arrival_omega_radps x the radius of the arc onto the
    goal; with it off the same encounter times out (on the tree of §5.17: the §5.18 rules and
    the §5.21 speed plans, which change this encounter's approach, off too; the closed-form
    witness below needs none)."""
    from uvswarm.campaign_run import task_id
    from uvswarm.campaign_safety import safety_tasks
    from uvswarm.campaign_spec import load_spec

    task = next(t for t in safety_tasks(load_spec("safety_small"))
                if task_id(t).startswith("crossing_00001_s0|uavf|seed=2813677940|"))
    runs = {}
    for omega in (1.0, 0.0):
        pp = {"arrival_omega_radps": omega}
        if omega == 0.0:
            # §5.18's rules and §5.21's speed plans change this encounter's approach
            pp.update(tube_reach_cap=0, emergency_onset=0, speed_plan=0)
        r = simulate(task.scenario, "uavf", seed=task.seed, **dict(task.options),
                     planner_params=pp)
        runs[omega] = compute_metrics(r)
    assert runs[1.0].all_arrived and runs[1.0].collisions == 0
    assert not runs[0.0].all_arrived


@pytest.mark.parametrize("d_m,e_rad,v_mps", [(5.0, 0.7, 7.0), (6.0, 0.9, 7.5), (3.0, 1.0, 5.0)])
def test_alone_abeam_the_goal_no_orbit(d_m, e_rad, v_mps):
    """The orbit without any encounter: alone, d_m from the goal, e_rad off its bearing, at the
    braking speed. With arrival_omega_radps = 1 the drone arrives within 4 s; with 0 it circles
    the goal for the 30 s of the test."""
    from uvswarm import _core as core

    def fly(omega: float) -> float | None:
        pl = core.make_planner("uavf")
        pl.set_param("arrival_omega_radps", omega)
        mem = core.PlannerMemory()
        s = core.DroneState(p_m=np.zeros(2), heading_rad=0.0, v_mps=v_mps)
        goal = d_m * np.array([np.cos(e_rad), np.sin(e_rad)])
        for k in range(300):
            out = pl.plan(core.PlanInput(t_s=k * 0.1, dt_s=0.1, radius_m=0.5, goal_m=goal,
                                         self_state=s, neighbours=[]), mem)
            if out.status == core.PlanStatus.GoalReached:
                return k * 0.1
            n = core.arc_step(s, out.v_cmd_mps, out.omega_cmd_radps, 0.1)
            s = core.DroneState(p_m=n.p_m, heading_rad=n.heading_rad, v_mps=out.v_cmd_mps,
                                omega_radps=out.omega_cmd_radps)
        return None

    t_on = fly(1.0)
    assert t_on is not None and t_on <= 4.0
    assert fly(0.0) is None
