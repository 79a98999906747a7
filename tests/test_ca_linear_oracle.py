"""Issue 10 kernels against independent oracles: the exact linear state-message update equals
filterpy's KalmanFilter (same F, Q, H, R) and the C++ unscented update (CaUkf2D.update_state)
to round-off; the closed-form horizon equals chained one-step predictions; the reachability
bound never exceeds closest_approach's d_min (no false negatives, hypothesis)."""

from __future__ import annotations

import math

import numpy as np
import pytest
import uvswarm
from filterpy.kalman import KalmanFilter
from hypothesis import given, settings
from hypothesis import strategies as st

H = np.hstack([np.eye(4), np.zeros((4, 2))])
Q_JERK = 0.7


def random_spd(rng, n=6, scale=1.0):
    A = rng.standard_normal((n, n))
    return scale * (A @ A.T + 0.1 * np.eye(n))


def filterpy_kf(x, P):
    kf = KalmanFilter(dim_x=6, dim_z=4)
    kf.x = x.copy()
    kf.P = P.copy()
    kf.H = H
    return kf


@pytest.mark.parametrize("seed", range(5))
def test_linear_update_equals_filterpy_and_ukf_over_a_run(seed):
    """200 predict/update cycles with random dt and messages: x and P of the linear form
    (Joseph) stay within 1e-9 (relative to max |P|) of filterpy's KalmanFilter and of the UKF."""
    rng = np.random.default_rng(seed)
    x = rng.standard_normal(6) * 5
    P = random_spd(rng)
    sigma = np.array([0.3, 0.3, 0.1, 0.1]) * rng.uniform(0.5, 2.0)
    R = np.diag(sigma**2)
    kf = filterpy_kf(x, P)
    ukf = uvswarm.CaUkf2D(x, P, Q_JERK, 0.1)
    xl, Pl = x.copy(), P.copy()
    for _ in range(200):
        dt = float(rng.uniform(0.0, 0.3))
        F, Q = uvswarm.ca_phi(dt), uvswarm.ca_Q(dt, Q_JERK)
        kf.predict(F=F, Q=Q)
        kf.P = 0.5 * (kf.P + kf.P.T)
        ukf.predict(dt)
        xl, Pl = uvswarm.ca_linear_predict(xl, Pl, dt, Q_JERK)
        z = H @ xl + sigma * rng.standard_normal(4)
        kf.update(z, R=R)
        ukf.update_state(z, R)
        xl, Pl, nis = uvswarm.ca_linear_update_state(xl, Pl, z, sigma)
        scale = max(1.0, np.abs(kf.P).max())
        np.testing.assert_allclose(xl, kf.x, rtol=0, atol=1e-9 * max(1.0, np.abs(kf.x).max()))
        np.testing.assert_allclose(Pl, kf.P, rtol=0, atol=1e-9 * scale)
        np.testing.assert_allclose(xl, ukf.x, rtol=0, atol=1e-9 * max(1.0, np.abs(kf.x).max()))
        np.testing.assert_allclose(Pl, ukf.P, rtol=0, atol=1e-9 * scale)
        assert nis >= 0.0 and np.allclose(Pl, Pl.T, atol=0)


def test_linear_update_nis_and_bad_covariance():
    rng = np.random.default_rng(7)
    x, P = rng.standard_normal(6), random_spd(rng)
    sigma = np.array([0.5, 0.5, 0.2, 0.2])
    z = H @ x + 1.0
    S = H @ P @ H.T + np.diag(sigma**2)
    nu = z - H @ x
    _, _, nis = uvswarm.ca_linear_update_state(x, P, z, sigma)
    assert nis == pytest.approx(nu @ np.linalg.solve(S, nu), rel=1e-12)
    with pytest.raises(ValueError, match="P must be positive definite"):
        uvswarm.ca_linear_update_state(x, -P, z, sigma)
    with pytest.raises(ValueError, match="sigma"):
        uvswarm.ca_linear_update_state(x, P, z, np.array([0.5, 0.0, 0.2, 0.2]))


@pytest.mark.parametrize("seed", range(3))
def test_closed_form_horizon_equals_chained_predictions(seed):
    rng = np.random.default_rng(seed)
    x, P = rng.standard_normal(6) * 3, random_spd(rng)
    dt, n = 0.1, 31
    mean, cov = uvswarm.ca_position_horizon(x, P, Q_JERK, dt, n)
    xi, Pi = x.copy(), P.copy()
    for k in range(n):
        if k:
            F = uvswarm.ca_phi(dt)
            xi, Pi = F @ xi, F @ Pi @ F.T + uvswarm.ca_Q(dt, Q_JERK)
        np.testing.assert_allclose(mean[k], xi[:2], rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(cov[k], Pi[:2, :2], rtol=1e-10, atol=1e-12)


def trajectory(mean, cov=None, t0=0.0, dt=0.1):
    tr = uvswarm.PredictedTrajectory()
    tr.t0_s, tr.dt_s = t0, dt
    tr.mean_m = [np.asarray(m, dtype=float) for m in mean]
    if cov is not None:
        tr.cov_m2 = [np.asarray(c, dtype=float) for c in cov]
    return tr


finite = st.floats(-50.0, 50.0, allow_nan=False, allow_infinity=False)


@settings(max_examples=300, deadline=None)
@given(p=st.tuples(finite, finite), v=st.tuples(finite, finite), a=st.tuples(finite, finite),
       heading=st.floats(-math.pi, math.pi), speed=st.floats(0.0, 12.0),
       omega=st.floats(-4.0, 4.0), sigma_scale=st.sampled_from([0.0, 1.0, 2.0]),
       seed=st.integers(0, 2**31 - 1), horizon=st.sampled_from([0.0, 0.1, 1.0, 3.0]))
def test_reachability_bound_has_no_false_negatives(p, v, a, heading, speed, omega, sigma_scale,
                                                   seed, horizon):
    """The bound is <= the closest approach of the own arc and a CA track (random covariance,
    including non-PSD ones) for every sampled geometry."""
    rng = np.random.default_rng(seed)
    x = np.array([*p, *v, *a], dtype=float) * np.array([2, 2, 0.3, 0.3, 0.1, 0.1])
    P = random_spd(rng, scale=float(rng.uniform(0.0, 4.0)))
    n = int(round(horizon / 0.1)) + 1
    mean, cov = uvswarm.ca_position_horizon(x, P, Q_JERK, 0.1, n)
    if rng.uniform() < 0.2:  # arbitrary symmetric, possibly indefinite covariances
        cov = [0.5 * (c + c.T) for c in rng.standard_normal((n, 2, 2))]
    other = trajectory(mean, cov)
    own = uvswarm.extrapolate_arc(np.zeros(2), heading, speed, omega, 0.0, horizon, 0.1)
    lb = uvswarm.closest_approach_lower_bound(own, other, sigma_scale)
    ca = uvswarm.closest_approach(own, other, sigma_scale)
    assert 0.0 <= lb <= ca.d_min_m


def test_reachability_bound_is_tight_for_static_points():
    own = trajectory([[0.0, 0.0]] * 31)
    other = trajectory([[40.0, 0.0]] * 31)
    assert uvswarm.closest_approach_lower_bound(own, other) == pytest.approx(40.0, rel=1e-8)
    moving = trajectory([[40.0 - k, 0.0] for k in range(31)])
    assert uvswarm.closest_approach_lower_bound(own, moving) == pytest.approx(10.0, rel=1e-8)
    assert uvswarm.closest_approach(own, moving).d_min_m == pytest.approx(10.0)
