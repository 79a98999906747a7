"""ORCA (own implementation, cpp/src/orca.cpp) against RVO2 2.0.3 through its binding pyrvo on
the same inputs, plus the paper's guarantees as properties.

RVO2 computes in single precision, so the inputs are rounded to float32 (both sides see the
same numbers) and the agreement is bounded by RVO2's float32 rounding (≈ 1e-6 relative, more
where two half-planes are nearly parallel), not by our double-precision code: hence a tolerance
of 1e-4 m/s on velocities of up to 10 m/s instead of 1e-9.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import uvswarm._core as core

import pyrvo  # test extra, installed with --no-deps (see Makefile); no skip: it must be there

TOL_MPS = 1e-4


def f32(x) -> np.ndarray:
    return np.asarray(x, np.float32).astype(np.float64)


def random_config(rng: np.random.Generator, n: int, box_m: float, overlap: bool) -> dict:
    p = f32(rng.uniform(-box_m, box_m, (n, 2)))
    if overlap:  # put some pairs in contact (the colliding branch: cut-off of one step)
        for i in range(0, n - 1, 3):
            p[i + 1] = f32(p[i] + rng.uniform(-0.6, 0.6, 2))
    return {"p": p, "v": f32(rng.uniform(-6, 6, (n, 2))), "pref": f32(rng.uniform(-9, 9, (n, 2))),
            "r": f32(rng.uniform(0.3, 1.0, n)), "vmax": f32(rng.uniform(4.0, 10.0, n))}


def rvo2_velocities(c: dict, nd: float, mn: int, tau: float, dt: float,
                    violated: list | None = None) -> np.ndarray:
    """RVO2's new velocities; `violated` receives, per agent, whether RVO2's own result breaks
    one of its ORCA lines by more than 1e-4 m/s (its LP was infeasible: the 3D fallback ran)."""
    sim = pyrvo.RVOSimulator()
    sim.set_time_step(dt)
    sim.set_agent_defaults(nd, mn, tau, tau, 0.5, 10.0, [0.0, 0.0])
    for i in range(len(c["r"])):
        k = sim.add_agent([float(c["p"][i, 0]), float(c["p"][i, 1])])
        sim.set_agent_radius(k, float(c["r"][i]))
        sim.set_agent_max_speed(k, float(c["vmax"][i]))
        sim.set_agent_velocity(k, [float(c["v"][i, 0]), float(c["v"][i, 1])])
        sim.set_agent_pref_velocity(k, [float(c["pref"][i, 0]), float(c["pref"][i, 1])])
    sim.do_step()
    out = []
    for i in range(len(c["r"])):
        w = sim.get_agent_velocity(i)
        out.append((w.x, w.y))
        if violated is not None:
            worst = 0.0
            for j in range(sim.get_agent_num_orca_lines(i)):
                (dx, dy), (qx, qy) = sim.get_agent_orca_line(i, j)  # (direction, point)
                worst = max(worst, dx * (qy - w.y) - dy * (qx - w.x))
            violated.append(worst > 1e-4)
    return np.array(out)


def ours(c: dict, i: int, nd: float, mn: int, tau: float, dt: float) -> np.ndarray:
    others = [j for j in range(len(c["r"])) if j != i]
    return np.asarray(core.orca_velocity(
        c["p"][i], c["v"][i], float(c["r"][i]), c["pref"][i], c["p"][others], c["v"][others],
        c["r"][others], neighbor_dist_m=nd, max_neighbors=mn, time_horizon_s=tau,
        time_horizon_obst_s=tau, max_speed_mps=float(c["vmax"][i]), dt_s=dt))


def oracle_case(case: int) -> tuple[dict, float, int, float, float]:
    """Random configuration `case`: 2-13 agents in a 3 m (dense: infeasible LPs), 8 m or 25 m
    box, every fourth case with touching pairs; random neighbour range, count, horizon, step."""
    rng = np.random.default_rng(1000 + case)
    n = int(rng.integers(2, 14))
    box = float(rng.choice([3.0, 8.0, 25.0]))
    nd = float(rng.choice([5.0, 15.0, 60.0]))
    mn = int(rng.integers(1, 12))                     # also fewer neighbours than agents
    tau = float(rng.choice([1.0, 3.0, 5.0, 10.0]))
    dt = float(rng.choice([0.05, 0.1, 0.25]))
    return random_config(rng, n, box, overlap=case % 4 == 3), nd, mn, tau, dt


def rvo2_lines_violation(c: dict, nd: float, mn: int, tau: float, dt: float, i: int,
                         v: np.ndarray) -> float:
    """Largest violation of agent i's own RVO2 half-planes by velocity v [m/s]."""
    sim = pyrvo.RVOSimulator()
    sim.set_time_step(dt)
    sim.set_agent_defaults(nd, mn, tau, tau, 0.5, 10.0, [0.0, 0.0])
    for k in range(len(c["r"])):
        sim.add_agent([float(c["p"][k, 0]), float(c["p"][k, 1])])
        sim.set_agent_radius(k, float(c["r"][k]))
        sim.set_agent_max_speed(k, float(c["vmax"][k]))
        sim.set_agent_velocity(k, [float(c["v"][k, 0]), float(c["v"][k, 1])])
        sim.set_agent_pref_velocity(k, [float(c["pref"][k, 0]), float(c["pref"][k, 1])])
    sim.do_step()
    worst = -math.inf
    for j in range(sim.get_agent_num_orca_lines(i)):
        (dx, dy), (qx, qy) = sim.get_agent_orca_line(i, j)
        worst = max(worst, dx * (qy - v[1]) - dy * (qx - v[0]))
    return worst


def test_new_velocities_match_rvo2() -> None:
    """Every agent of 60 random configurations (477 decisions, 82 with an infeasible LP).
    Feasible LP (unique optimum): ours within TOL_MPS of RVO2. Infeasible (3D fallback): within
    TOL_MPS too, except at most 2 ill-conditioned cases where RVO2's single-precision fallback
    is measurably suboptimal; there ours must stay in its speed disc and minimise the largest
    violation of RVO2's own half-planes at least as well (up to 1e-3 m/s)."""
    errs, exceptions = [], []
    for case in range(60):
        c, nd, mn, tau, dt = oracle_case(case)
        violated: list[bool] = []
        ref = rvo2_velocities(c, nd, mn, tau, dt, violated)
        for i in range(len(c["r"])):
            got = ours(c, i, nd, mn, tau, dt)
            err = float(np.abs(got - ref[i]).max())
            if err <= TOL_MPS:
                errs.append(err)
                continue
            assert violated[i], f"case {case} agent {i}: feasible LP differs by {err:.3g} m/s"
            assert np.linalg.norm(got) <= c["vmax"][i] + 1e-8  # on the disc up to rounding
            ours_w = rvo2_lines_violation(c, nd, mn, tau, dt, i, got)
            ref_w = rvo2_lines_violation(c, nd, mn, tau, dt, i, ref[i])
            assert ours_w <= ref_w + 1e-3, f"case {case} agent {i}: {ours_w} vs RVO2 {ref_w}"
            exceptions.append((case, i, err))
    assert len(errs) >= 470 and len(exceptions) <= 2, exceptions
    assert max(errs) <= TOL_MPS


def test_oracle_cases_cover_the_3d_fallback() -> None:
    """The cases above include enough infeasible LPs (RVO2's own result violates a half-plane,
    so its 3D fallback ran) for the comparison to test our orca_lp3 too."""
    violated: list[bool] = []
    for case in range(60):
        c, nd, mn, tau, dt = oracle_case(case)
        rvo2_velocities(c, nd, mn, tau, dt, violated)
    assert sum(violated) >= 20, f"only {sum(violated)} agents with an infeasible LP"


def _no_contact_within(p: np.ndarray, v: np.ndarray, R: float, tau: float) -> bool:
    """|p + v t| >= R for t in [0, tau] (p relative position of the other, v relative velocity
    of the other w.r.t. us), up to 1e-6 m."""
    a = v @ v
    t = 0.0 if a == 0 else min(max(-(p @ v) / a, 0.0), tau)
    return float(np.linalg.norm(p + v * t)) >= R - 1e-6


@pytest.mark.parametrize("seed", range(40))
def test_static_disc_never_entered_within_horizon(seed: int) -> None:
    """Full responsibility for a static disc: a feasible new velocity cannot reach it within
    time_horizon_obst (its half-plane is tangent to the convex VO)."""
    rng = np.random.default_rng(seed)
    c = rng.uniform(-20, 20, 2)
    r = float(rng.uniform(0.5, 4.0))
    d = rng.normal(size=2)
    p = c + d / np.linalg.norm(d) * (r + 0.5 + rng.uniform(0.5, 15.0))
    pref = rng.uniform(-10, 10, 2)
    v = np.asarray(core.orca_velocity(p, rng.uniform(-5, 5, 2), 0.5, pref, np.zeros((0, 2)),
                                      np.zeros((0, 2)), np.zeros(0), time_horizon_obst_s=3.0,
                                      discs_p_m=c[None, :], discs_radius_m=np.array([r])))
    assert np.linalg.norm(v) <= 10.0 + 1e-9
    assert _no_contact_within(c - p, -v, r + 0.5, 3.0)


@pytest.mark.parametrize("seed", range(40))
def test_reciprocal_pair_is_collision_free_within_tau(seed: int) -> None:
    """The paper's guarantee for two agents both running ORCA (half the effort each): the new
    velocities do not collide within tau when both LPs are feasible (speed disc large enough)."""
    rng = np.random.default_rng(500 + seed)
    pa = rng.uniform(-10, 10, 2)
    d = rng.normal(size=2)
    pb = pa + d / np.linalg.norm(d) * rng.uniform(1.2, 20.0)
    va, vb = rng.uniform(-4, 4, 2), rng.uniform(-4, 4, 2)
    tau = 4.0

    def vel(p, v, q, w, pref):
        return np.asarray(core.orca_velocity(p, v, 0.5, pref, q[None, :], w[None, :],
                                             np.array([0.5]), time_horizon_s=tau,
                                             max_speed_mps=50.0))

    na = vel(pa, va, pb, vb, rng.uniform(-6, 6, 2))
    nb = vel(pb, vb, pa, va, rng.uniform(-6, 6, 2))
    assert _no_contact_within(pb - pa, nb - na, 1.0, tau)


def test_bad_input_names_the_field() -> None:
    z = np.zeros((0, 2))
    with pytest.raises(ValueError, match="max_neighbors"):
        core.orca_velocity([0, 0], [0, 0], 0.5, [1, 0], z, z, np.zeros(0), max_neighbors=0)
    with pytest.raises(ValueError, match="time_horizon_s"):
        core.orca_velocity([0, 0], [0, 0], 0.5, [1, 0], z, z, np.zeros(0), time_horizon_s=0.0)
    with pytest.raises(ValueError, match="v_pref"):
        core.orca_velocity([0, 0], [0, 0], 0.5, [math.nan, 0], z, z, np.zeros(0))
    with pytest.raises(ValueError, match="agents"):
        core.orca_velocity([0, 0], [0, 0], 0.5, [1, 0], np.zeros((2, 2)), z, np.zeros(2))
