"""UAVF liveness in dense swaps and close starts (issue 9, docs/algorithm.md §5.19).

Each case was a UAVF failure before the change it guards:
- the frozen ring of circle_swap_100 (drones at rest around the centre, each waiting for the
  others; reproduced in a closed loop of planners with exact states, independent of the
  simulator): broken by the right-of-way rule (liveness.hpp rule 5);
- drones started 1.1-2 m apart that touched before their links came up (UV-only tracks, every
  evasion in contact at once): fixed by letting the braking fallback's depth order decide."""

from __future__ import annotations

import math
import random

import numpy as np
import pytest
from uvswarm import _core as uv
from uvswarm.metrics import compute_metrics
from uvswarm.scenario import DroneSpec, Scenario
from uvswarm.simulate import simulate

DT = 0.1


def _ring(n: int, params: dict, steps: int = 200, spacing: float = 3.3, beyond: float = 30.0):
    """n drones at rest on a ring, spacing m between neighbours, each goal `beyond` m past the
    centre; exact cooperative tracks with constant-acceleration predictions. Returns the arrival
    times (None = never) and the smallest centre distance."""
    pl = uv.make_planner("uavf")
    for k, v in params.items():
        pl.set_param(k, v)
    lim = uv.KinematicLimits()
    r = spacing / (2.0 * math.sin(math.pi / n))
    st, goals, mem = [], [], []
    for i in range(n):
        a = 2.0 * math.pi * i / n
        u = np.array([math.cos(a), math.sin(a)])
        st.append(uv.DroneState(p_m=r * u, heading_rad=a + math.pi))
        goals.append(-(r + beyond) * u)
        mem.append(uv.PlannerMemory())
        pl.setup(uv.SetupInput(start_m=r * u, goal_m=goals[-1]), mem[-1])
    active, arrived, d_min = [True] * n, [None] * n, math.inf
    for k in range(steps):
        outs = {}
        for i in (i for i in range(n) if active[i]):
            nbs = []
            for j in (j for j in range(n) if j != i and active[j]):
                b = st[j]
                pred = uv.extrapolate_constant_acceleration(b.p_m, b.velocity(), np.zeros(2),
                                                            k * DT, 3.0, DT)
                near = np.linalg.norm(b.p_m - st[i].p_m) < 10.0
                nbs.append(uv.NeighbourTrack(
                    id=j, p_m=b.p_m, v_mps=b.velocity(), a_mps2=np.zeros(2), radius_m=0.5,
                    prediction=pred, msg_age_s=0.1, pos_cov_m2=np.eye(2) * 0.01,
                    vel_cov_m2ps2=np.eye(2) * 0.01,
                    threat=uv.ThreatState.Emergency if near else uv.ThreatState.PotentialDanger))
            outs[i] = pl.plan(uv.PlanInput(t_s=k * DT, dt_s=DT, self_state=st[i], radius_m=0.5,
                                           goal_m=goals[i], limits=lim, neighbours=nbs,
                                           self_id=i), mem[i])
        for i, o in outs.items():
            st[i] = uv.arc_step(st[i], o.v_cmd_mps, o.omega_cmd_radps, DT)
            if np.linalg.norm(st[i].p_m - goals[i]) <= 1.0:
                active[i], arrived[i] = False, (k + 1) * DT
        live = [i for i in range(n) if active[i]]
        for a in live:
            for b in live:
                if a < b:
                    d_min = min(d_min, float(np.linalg.norm(st[a].p_m - st[b].p_m)))
        if not live:
            break
    return arrived, d_min


@pytest.mark.parametrize("n", [4, 6])
def test_regression_frozen_ring_breaks(n):
    """Was (§5.15 found-not-fixed 1): nobody moves in 20 s — resting is the lowest J when
    every moving candidate conflicts with neighbours that rest too. A stuck drone now leaves
    the larger-id neighbours out of its soft terms (right of way): the ring empties, bodies
    (1.0 m) never touch."""
    arrived, d_min = _ring(n, {})
    assert all(a is not None for a in arrived)
    assert d_min > 1.0
    frozen, _ = _ring(n, {"right_of_way": 0}, steps=120)
    assert all(a is None for a in frozen)  # the regression: the rule off, the ring stays


def test_right_of_way_is_a_checked_parameter():
    p = uv.make_planner("uavf")
    assert p.get_param("right_of_way") == 2.0
    for bad in (3, -1, 1.5):
        with pytest.raises(ValueError, match="right_of_way"):
            p.set_param("right_of_way", bad)


def _close_start(k: int) -> Scenario:
    """Random pair (k even) or triple (k odd): each drone 1.1-2 m from an earlier one, random
    headings, goals 20-40 m away in random directions (the generator of the §5.19 check)."""
    rng = random.Random(k)
    n = 2 + k % 2
    while True:
        pts = [(0.0, 0.0)]
        for _ in range(n - 1):
            j, d, a = rng.randrange(len(pts)), rng.uniform(1.1, 2.0), rng.uniform(0, 2 * math.pi)
            pts.append((pts[j][0] + d * math.cos(a), pts[j][1] + d * math.sin(a)))
        if all(math.dist(pts[i], pts[j]) >= 1.1 for i in range(n) for j in range(i)):
            break
    drones = []
    for i, p in enumerate(pts):
        a, length = rng.uniform(0, 2 * math.pi), rng.uniform(20, 40)
        drones.append(DroneSpec(id=i, start_m=p,
                                goal_m=(p[0] + length * math.cos(a), p[1] + length * math.sin(a)),
                                heading_rad=rng.uniform(-math.pi, math.pi)))
    return Scenario(name="close_start", drones=tuple(drones), t_max_s=40.0)


@pytest.mark.parametrize("k,faults", [
    (11, {"loss_prob": 0.2, "latency_s": 0.2}), (13, {"loss_prob": 0.2, "latency_s": 0.2}),
    (16, {"loss_prob": 0.2, "latency_s": 0.2}), (29, {"loss_prob": 0.2, "latency_s": 0.2}),
    (29, {}), (42, {}), (55, {}),
])
def test_regression_close_start_does_not_touch(k, faults):
    """Was: gaps -0.41 to -0.0 m (20 % loss + 200 ms latency: 4 of 30 random close starts;
    nominal: 3 of 60). Before the first state message the neighbour is a UV-only track; every
    evasion touched its hard disc at once, so the tie went to the cheapest — towards the goal,
    often into the other drone. Now the braking fallback's depth / escape order decides."""
    m = compute_metrics(simulate(_close_start(k), "uavf", seed=k,
                                 record_prediction_errors=False, **faults))
    assert m.collisions == 0 and m.min_gap_m > 0.0
    assert m.all_arrived
