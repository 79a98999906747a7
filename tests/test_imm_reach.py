"""Issue 10, fourth pass: the envelope of a CT / IMM horizon (imm_reach.hpp) holds the horizon
turn_track_trajectory computes (every sample's mean within e_k of ref_k, its covariance's
largest eigenvalue at most lambda_k), so the closest-approach bound built on it has no false
negatives; and skipping the horizons it proves irrelevant (SimConfig.thin_far_horizons)
changes no simulation result, bit for bit."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import uvswarm
from uvswarm import builtins, generators
from uvswarm.simulate import scenario_config

core = uvswarm._core


def random_spd(rng: np.random.Generator, scale: float) -> np.ndarray:
    A = rng.standard_normal((7, 7)) * rng.uniform(0.01, 1.0, size=7)
    return scale * (A @ A.T) + 1e-6 * np.eye(7)


def params(model: str, tau_acc: float, tau_omega: float):
    p = core.TrackManagerParams()
    p.model = model
    p.horizon_tau_acc_s = tau_acc
    p.horizon_tau_omega_s = tau_omega
    return p


def state(rng: np.random.Generator, model: str):
    """Per-mode means, covariances, probabilities: speeds to 12 m/s, turn rates to 3 rad/s,
    covariances from tiny to 50 m^2 scale (far UV-only tracks)."""
    M = 1 if model == "ct" else 2
    xs, Ps = [], []
    for _ in range(M):
        x = np.concatenate([rng.uniform(-80, 80, 2), rng.uniform(-12, 12, 2),
                            rng.uniform(-5, 5, 2), rng.uniform(-3, 3, 1)])
        xs.append(x)
        Ps.append(random_spd(rng, float(10 ** rng.uniform(-4, 1.7))))
    mu = rng.dirichlet(np.ones(M)).tolist() if M == 2 else [1.0]
    return xs, Ps, mu


@settings(max_examples=200, deadline=None)
@given(seed=st.integers(0, 2**31 - 1), model=st.sampled_from(["imm", "ct"]),
       tau_acc=st.sampled_from([0.0, 0.5, 3.0]), tau_omega=st.sampled_from([0.0, 0.5, 3.0]),
       dt=st.sampled_from([0.05, 0.1, 0.25]), horizon=st.sampled_from([0.1, 1.0, 3.0, 6.0]),
       sigma_scale=st.sampled_from([0.0, 1.0, 2.0]), speed=st.floats(0.0, 12.0),
       omega=st.floats(-2.0, 2.0), heading=st.floats(-math.pi, math.pi),
       method=st.sampled_from(["pairs", "linear"]))
def test_envelope_holds_the_horizon_and_bound_has_no_false_negatives(
        seed, model, tau_acc, tau_omega, dt, horizon, sigma_scale, speed, omega, heading, method):
    rng = np.random.default_rng(seed)
    xs, Ps, mu = state(rng, model)
    p = params(model, tau_acc, tau_omega)
    t0 = float(rng.uniform(0.0, 100.0))
    tr = core.turn_track_trajectory(xs, Ps, mu, p, t0, horizon, dt)
    n = len(tr.mean_m)
    env = core.imm_prediction_envelope(xs, Ps, mu, p, t0, dt, n, method)
    assert env is not None  # finite, SPD, non-negative weights: a claim is expected
    ref, e, lam = (np.asarray(v) for v in env)
    mean = np.asarray(tr.mean_m)
    cov = np.asarray(tr.cov_m2)
    assert np.all(np.linalg.norm(mean - ref, axis=1) <= e)
    assert np.all(np.linalg.eigvalsh(0.5 * (cov + np.transpose(cov, (0, 2, 1))))[:, -1] <= lam)
    own = uvswarm.extrapolate_arc(rng.uniform(-80, 80, 2), heading, speed, omega, t0, horizon, dt)
    lb = core.envelope_closest_approach_lower_bound(own, list(ref), list(e), list(lam), t0, dt,
                                                    sigma_scale)
    ca = uvswarm.closest_approach(own, tr, sigma_scale)
    assert 0.0 <= lb <= ca.d_min_m


def test_envelope_is_tight_for_a_quiet_straight_track():
    """A track flying straight with small uncertainty: the bound is within a metre of the
    exact closest approach (the shortcut is not vacuous)."""
    x = np.array([50.0, 0.0, 0.0, 3.0, 0.0, 0.0, 0.0])
    P = np.diag([0.05, 0.05, 0.01, 0.01, 0.01, 0.01, 0.001])
    p = params("imm", 0.5, 0.5)
    tr = core.turn_track_trajectory([x, x], [P, P], [0.5, 0.5], p, 0.0, 3.0, 0.1)
    ref, e, lam = core.imm_prediction_envelope([x, x], [P, P], [0.5, 0.5], p, 0.0, 0.1, 31)
    own = uvswarm.extrapolate_arc(np.zeros(2), 0.0, 3.0, 0.0, 0.0, 3.0, 0.1)
    lb = core.envelope_closest_approach_lower_bound(own, ref, e, lam, 0.0, 0.1, 1.0)
    ca = uvswarm.closest_approach(own, tr, 1.0)
    assert ca.d_min_m - 1.0 < lb <= ca.d_min_m


def test_pairs_envelope_is_tight_for_a_far_uv_only_turning_track():
    """The fifth pass: a far UV-only track as the simulator holds them (turn rate known to about
    1 rad/s, weakly correlated, metres of position and velocity uncertainty, turning at
    0.3 rad/s). The pairs' bound on sigma is within 10 % of the exact one at every sample and
    clearly tighter than the linear (fourth pass) bound; both still hold."""
    rng = np.random.default_rng(5)
    x = np.array([40.0, -20.0, -2.5, 1.5, 0.3, -0.2, 0.3])
    A = np.diag([2.0, 2.0, 1.2, 1.2, 0.8, 0.8, 1.0]) + 0.05 * rng.standard_normal((7, 7))
    P = A @ A.T
    p = params("imm", 0.5, 0.5)
    tr = core.turn_track_trajectory([x, x], [P, P], [0.3, 0.7], p, 0.0, 3.0, 0.1)
    exact = np.sqrt(np.linalg.eigvalsh(np.asarray(tr.cov_m2))[:, -1])
    sig = {}
    for method in ("pairs", "linear"):
        ref, e, lam = core.imm_prediction_envelope([x, x], [P, P], [0.3, 0.7], p, 0.0, 0.1, 31,
                                                   method)
        assert np.all(np.linalg.norm(np.asarray(tr.mean_m) - np.asarray(ref), axis=1) <= e)
        sig[method] = np.sqrt(np.asarray(lam))
        assert np.all(sig[method] >= exact)
    assert np.all(sig["pairs"] <= 1.1 * exact)
    assert sig["linear"][-1] > 1.2 * sig["pairs"][-1]
    with pytest.raises(ValueError, match="method"):
        core.imm_prediction_envelope([x, x], [P, P], [0.3, 0.7], p, 0.0, 0.1, 31, "exact")


def test_envelope_makes_no_claim_on_bad_states():
    p = params("imm", 0.5, 0.5)
    x = np.zeros(7)
    bad = -np.eye(7)  # not positive definite: the horizon throws, the envelope makes no claim
    for method in ("pairs", "linear"):
        assert core.imm_prediction_envelope([x, x], [np.eye(7), bad], [0.5, 0.5], p, 0, 0.1, 31,
                                            method) is None
    nan = x.copy()
    nan[0] = np.nan
    assert core.imm_prediction_envelope([nan, x], [np.eye(7)] * 2, [0.5, 0.5], p, 0, 0.1, 31) is None
    assert core.imm_prediction_envelope([x], [np.eye(7)], [1.0], p, 0, 0.1, 31) is None  # 1 != 2 modes
    with pytest.raises(ValueError, match="same length"):
        core.imm_prediction_envelope([x, x], [np.eye(7)], [0.5, 0.5], p, 0, 0.1, 31)


def run(sc, planner: str, thin: bool, **kw):
    return core.run_simulation(scenario_config(sc, planner, 5, record_prediction_errors=False,
                                               thin_far_horizons=thin, **kw))


FIELDS = ("p_m", "v_mps", "heading_rad", "omega_radps", "threat", "status", "active",
          "event_kind", "event_t_s", "event_drone", "event_other", "event_value")


@pytest.mark.parametrize("predictor,planner,extra", [
    ("intent", "uavf", {}),
    ("imm", "uavf", {}),
    ("ct", "uavf", {}),
    ("intent", "uavf", {"planner_params": {"sweep_all_neighbours": 0}}),
    ("imm", "vfh_plus", {}),
])
def test_thinning_changes_nothing_bitwise(predictor, planner, extra):
    """A dense random field and a built-in, with and without the skipped horizons: every
    recorded array equal bit for bit, and the shortcut did fire."""
    scs = [dataclasses.replace(generators.random_field(30, seed=1, area_per_drone_m2=300.0),
                               t_max_s=3.0),
           dataclasses.replace(builtins.get("formations_crossing"), t_max_s=4.0)]
    skipped = 0
    for sc in scs:
        a = run(sc, planner, True, predictor=predictor, **extra)
        b = run(sc, planner, False, predictor=predictor, **extra)
        for name in FIELDS:
            if name in a:
                np.testing.assert_array_equal(np.asarray(a[name]), np.asarray(b[name]),
                                              err_msg=name)
        skipped += a["counters"]["horizons_skipped"]
        assert b["counters"]["horizons_skipped"] == 0
    assert skipped > 0


def test_thinning_is_thread_count_independent():
    """The envelopes' per-thread scratch (ct_reach.cpp, imm_reach.cpp): 1 and 2 threads give the
    same arrays bit for bit with the thinning on, and the same number of skipped horizons."""
    sc = dataclasses.replace(generators.random_field(40, seed=3, area_per_drone_m2=300.0),
                             t_max_s=2.0)
    a = run(sc, "uavf", True, predictor="intent", threads=1)
    b = run(sc, "uavf", True, predictor="intent", threads=2)
    for name in FIELDS:
        if name in a:
            np.testing.assert_array_equal(np.asarray(a[name]), np.asarray(b[name]), err_msg=name)
    assert a["counters"]["horizons_skipped"] == b["counters"]["horizons_skipped"] > 0


def test_no_thinning_while_errors_or_predictions_are_recorded():
    sc = dataclasses.replace(generators.random_field(30, seed=2), t_max_s=2.0)
    with_errors = core.run_simulation(scenario_config(sc, "uavf", 5, record_prediction_errors=True))
    assert with_errors["counters"]["horizons_skipped"] == 0
    logged = core.run_simulation(scenario_config(sc, "uavf", 5, record_prediction_errors=False,
                                                 record_predictions_every=1))
    assert logged["counters"]["horizons_skipped"] == 0
