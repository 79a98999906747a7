"""UAVF's fallbacks when every option is already in contact (docs/algorithm.md §5.15).

Was (issue 9, safety campaign, loss20_lat200ms, circle_swap_00001_s0 on the tree of §5.14):
two drones at rest 1.2 m apart in ``EmergencyStop`` until t_max. Each was inside the other's
braking tube, which grows with the velocity error of the estimate; every option of the at-rest
fallback touched it at once, so the tie-break (slowest, then smallest |omega|) kept both at
rest, facing each other, forever. The fallback now prefers, among options in contact, the least
deep one and then the heading that points out of the tubes: the pair turns away in place and
separates. Closed loop of two planners with exact states (independent of the simulator)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from uvswarm import _core as uv

DT = 0.1


def _pair(d0: float, sig_v: float, ang: float, steps: int = 80, sig_p: float = 0.3,
          age: float = 0.3):
    pl = uv.make_planner("uavf")
    lim = uv.KinematicLimits()
    u = np.array([math.cos(ang), math.sin(ang)])
    ps = [-0.5 * d0 * u, 0.5 * d0 * u]
    goals = [ps[0] + 30.0 * u, ps[1] - 30.0 * u]  # each goal lies behind the other drone
    st = [uv.DroneState(p_m=ps[0].copy(), heading_rad=ang),
          uv.DroneState(p_m=ps[1].copy(), heading_rad=ang + math.pi)]
    mem = [uv.PlannerMemory(), uv.PlannerMemory()]
    for i in range(2):
        pl.setup(uv.SetupInput(start_m=ps[i].copy(), goal_m=goals[i]), mem[i])
    seps, first = [], None
    for k in range(steps):
        t = k * DT
        outs = []
        for i in range(2):
            b = st[1 - i]
            pred = uv.extrapolate_constant_acceleration(b.p_m, b.velocity(), np.zeros(2), t,
                                                        3.0, DT)
            nb = uv.NeighbourTrack(id=1 - i, p_m=b.p_m, v_mps=b.velocity(), a_mps2=np.zeros(2),
                                   radius_m=0.5, prediction=pred,
                                   threat=uv.ThreatState.Emergency, msg_age_s=age,
                                   pos_cov_m2=np.eye(2) * sig_p ** 2,
                                   vel_cov_m2ps2=np.eye(2) * sig_v ** 2)
            pin = uv.PlanInput(t_s=t, dt_s=DT, self_state=st[i], radius_m=0.5, goal_m=goals[i],
                               limits=lim, neighbours=[nb])
            outs.append(pl.plan(pin, mem[i]))
        if first is None:
            first = [o.status for o in outs]
        for i in range(2):
            st[i] = uv.arc_step(st[i], outs[i].v_cmd_mps, outs[i].omega_cmd_radps, DT)
        seps.append(float(np.linalg.norm(st[0].p_m - st[1].p_m)))
    return np.array(seps), first


@pytest.mark.parametrize("d0,sig_v,ang", [(1.2, 0.5, 0.0), (1.2, 1.0, 2.0), (1.5, 0.2, -1.0)])
def test_regression_pair_at_rest_inside_each_others_tubes_separates(d0, sig_v, ang):
    seps, first = _pair(d0, sig_v, ang)
    assert first == [uv.PlanStatus.EmergencyStop] * 2  # the frozen state: no option is safe
    assert seps.min() >= d0 - 1e-9                     # never closer than at the start
    assert seps[-1] > 10.0                             # was: exactly d0 for ever
