"""A drone that starts inside the safety margin of a static obstacle (docs/algorithm.md §5.25).

Was (issue 9, safety campaign on cb1ac39, loss20_lat200ms, ``random_obstacles_00021_s0``): a
drone pushed to 0.60 m from an obstacle wall (inside radius + safety margin = 1.0 m) while
evading a neighbour stayed at rest, facing the wall, until t_max — every roll-out counted as
"in contact at t = 0", so the soft check could not tell moving out from moving in, and every
roll-out that moved forward hit the braking check. At 0.598 m (inside radius + braking margin =
0.6 m) the braking check ignored the obstacle altogether and the drone flew through it at 8 m/s.
Now the contact radius of a roll-out is just under the present clearance while the drone is
inside the margin: going deeper is a contact, moving out is free. Closed loop of one planner
with exact states, no neighbours (independent of the simulator)."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from uvswarm import _core as uv

DT = 0.1
RADIUS = 0.5


def _fly(obs, p0, heading, goal, steps):
    pl = uv.make_planner("uavf")
    mem = uv.PlannerMemory()
    pl.setup(uv.SetupInput(start_m=p0.copy(), goal_m=goal, obstacles=obs), mem)
    s = uv.DroneState(p_m=p0.copy(), heading_rad=heading)
    sd = []
    for k in range(steps):
        pin = uv.PlanInput(t_s=k * DT, dt_s=DT, self_state=s, radius_m=RADIUS, goal_m=goal,
                           limits=uv.KinematicLimits(), neighbours=[], obstacles=obs)
        o = pl.plan(pin, mem)
        s = uv.arc_step(s, o.v_cmd_mps, o.omega_cmd_radps, DT)
        sd.append(obs.signed_distance(s.p_m))
    return np.array(sd), s


def _campaign_wall():
    """The campaign's obstacle, the drone's state at rest and its goal behind the wall."""
    obs = uv.Obstacles(circles=[uv.CircleObstacle(np.array([-22.61897109353813, -129.59401090621893]),
                                                  7.810486643156548)])
    return obs, np.array([-21.676672774840323, -183.57094224872955])


def _at_clearance(obs, centre, r, sd0, bearing):
    u = np.array([math.cos(bearing), math.sin(bearing)])
    return centre + (r + sd0) * u


def test_regression_campaign_wall_at_rest_leaves_the_margin():
    obs, goal = _campaign_wall()
    c = np.array([-22.61897109353813, -129.59401090621893])
    for sd0 in (0.601, 0.598):  # outside / inside radius + braking margin
        p0 = _at_clearance(obs, c, 7.810486643156548, sd0, math.atan2(8.27, 1.5))
        sd, s = _fly(obs, p0, -1.544, goal, 60)
        assert sd.min() >= RADIUS, (sd0, sd.min())  # never touches the wall
        assert sd[-1] >= 1.0, (sd0, sd[-1])  # left the margin within 6 s
        assert np.linalg.norm(s.p_m - p0) > 5.0


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(r=st.floats(2.0, 12.0), sd0=st.floats(0.505, 0.995), bearing=st.floats(-math.pi, math.pi),
       dh=st.floats(-1.2, 1.2), goal_side=st.floats(-0.6, 0.6), square=st.booleans())
def test_inside_the_margin_never_touches_and_leaves(r, sd0, bearing, dh, goal_side, square):
    c = np.zeros(2)
    if square:  # a square of half-width r: the drone faces one of its sides
        obs = uv.Obstacles(polygons=[uv.PolygonObstacle(np.array([[-r, -r], [r, -r], [r, r], [-r, r]]))])
        face = round(bearing / (0.5 * math.pi))  # the side nearest the bearing, at an offset
        n = np.array([math.cos(0.5 * math.pi * face), math.sin(0.5 * math.pi * face)])
        off = 0.9 * r * math.sin(bearing - 0.5 * math.pi * face) / math.sin(0.25 * math.pi)
        p0 = (r + sd0) * n + off * np.array([-n[1], n[0]])
        c = p0 - (r + sd0) * n  # "inward" = the side's normal
    else:
        obs = uv.Obstacles(circles=[uv.CircleObstacle(c, r)])
        p0 = _at_clearance(obs, c, r, sd0, bearing)
    assert abs(obs.signed_distance(p0) - sd0) < 1e-9
    inward = math.atan2(c[1] - p0[1], c[0] - p0[0])
    goal_dir = inward + goal_side  # the goal lies behind the obstacle
    goal = p0 + (2.0 * r + 40.0) * np.array([math.cos(goal_dir), math.sin(goal_dir)])
    sd, s = _fly(obs, p0, inward + dh, goal, 150)
    assert sd.min() >= RADIUS - 1e-9, sd.min()  # never touches
    assert sd.max() >= 1.0, sd.max()  # leaves the margin (the liveness recovery may help)
    d0 = np.linalg.norm(goal - p0)
    assert np.linalg.norm(goal - s.p_m) < d0 - 20.0  # and is on its way round
