"""Turn-aware models against independent oracles.

- CTRV / CTRA polar UKFs == filterpy's UnscentedKalmanFilter on the same models (the textbook
  closed-form CTRV / CTRA transitions written here, not the C++ rotation-integral form),
  same wrapped-heading hooks, noise and measurements: 300 steps, <= 1e-9 relative.
- The IMM on the common state == filterpy.kalman.IMMEstimator over two filterpy UKFs whose
  coordinated-turn transition is the complex-exponential solution of the CT dynamics (scipy's
  matrix exponential near omega = 0; both checked against each other): 1,000 steps of
  state messages (300 of range + bearing), <= 1e-9 relative at every step.
- CTRV exact at omega = 0 and around a full circle; the CT mode's closed form == expm.

filterpy draws the update's sigma points from the predicted sigmas (fx outputs); the C++ UKF
re-draws them from the predicted (x, P) (ukf.hpp). The oracle subclass below re-draws them
after predict, as tests/test_ukf_oracle.py does, and symmetrises P after predict and update.
"""

from __future__ import annotations

import numpy as np
import pytest
from filterpy.kalman import IMMEstimator, MerweScaledSigmaPoints, UnscentedKalmanFilter
from scipy.linalg import expm

import uvswarm._core as core

DT = 0.1
TOL = 1e-9


def wrap(a):
    return (np.asarray(a) + np.pi) % (2.0 * np.pi) - np.pi


def rel(a, b) -> float:
    return float(np.linalg.norm(np.asarray(a) - np.asarray(b)) / max(np.linalg.norm(b), 1e-300))


class RedrawUKF(UnscentedKalmanFilter):
    """filterpy UKF that re-draws sigma points from the predicted (x, P) and keeps P symmetric."""

    def predict(self, dt=None, UT=None, fx=None, **fx_args):
        super().predict(dt=dt, UT=UT, fx=fx, **fx_args)
        self.P = 0.5 * (self.P + self.P.T)
        self.sigmas_f = self.points_fn.sigma_points(self.x, self.P)

    def update(self, z, R=None, UT=None, hx=None, **hx_args):
        super().update(z, R=R, UT=UT, hx=hx, **hx_args)
        self.P = 0.5 * (self.P + self.P.T)


# ---- textbook polar models (oracle side) -------------------------------------------------

def ctrv_fx_textbook(x, dt):
    px, py, v, th, w = x
    if w == 0.0:
        px, py = px + v * dt * np.cos(th), py + v * dt * np.sin(th)
    else:
        px = px + v / w * (np.sin(th + w * dt) - np.sin(th))
        py = py + v / w * (np.cos(th) - np.cos(th + w * dt))
    return np.array([px, py, v, wrap(th + w * dt), w])


def ctra_fx_textbook(x, dt):
    px, py, v, th, w, a = x
    t1 = th + w * dt
    px = px + ((v * w + a * w * dt) * np.sin(t1) + a * np.cos(t1) - v * w * np.sin(th)
               - a * np.cos(th)) / w**2
    py = py + ((-v * w - a * w * dt) * np.cos(t1) + a * np.sin(t1) + v * w * np.cos(th)
               - a * np.sin(th)) / w**2
    return np.array([px, py, v + a * dt, wrap(t1), w, a])


def polar_Q(x, dt, q_lon, q_yaw, ctra: bool):
    """White longitudinal acceleration (CTRV) / jerk (CTRA) along the heading + white turn
    acceleration on (theta, omega)."""
    e = np.array([np.cos(x[3]), np.sin(x[3])])
    n = 6 if ctra else 5
    if ctra:
        blk = q_lon * np.array([[dt**5 / 20, dt**4 / 8, dt**3 / 6], [dt**4 / 8, dt**3 / 3, dt**2 / 2],
                                [dt**3 / 6, dt**2 / 2, dt]])
        G = np.zeros((n, 3))
        G[0:2, 0] = e
        G[2, 1] = 1.0
        G[5, 2] = 1.0
    else:
        blk = q_lon * np.array([[dt**3 / 3, dt**2 / 2], [dt**2 / 2, dt]])
        G = np.zeros((n, 2))
        G[0:2, 0] = e
        G[2, 1] = 1.0
    Q = G @ blk @ G.T
    Q[3:5, 3:5] += q_yaw * np.array([[dt**3 / 3, dt**2 / 2], [dt**2 / 2, dt]])
    return Q


def heading_mean(sigmas, wm):
    m = wm @ sigmas
    m[3] = np.arctan2(wm @ np.sin(sigmas[:, 3]), wm @ np.cos(sigmas[:, 3]))
    return m


def heading_residual(a, b):
    r = a - b
    r[3] = wrap(r[3])
    return r


def polar_state_hx(x, obs=None):
    return np.array([x[0], x[1], x[2] * np.cos(x[3]), x[2] * np.sin(x[3])])


def rb_hx(x, obs):
    d = x[:2] - obs
    return np.array([np.hypot(*d), np.arctan2(d[1], d[0])])


def rb_mean(sigmas, wm):
    return np.array([wm @ sigmas[:, 0],
                     np.arctan2(wm @ np.sin(sigmas[:, 1]), wm @ np.cos(sigmas[:, 1]))])


def rb_residual(a, b):
    r = a - b
    r[1] = wrap(r[1])
    return r


def unicycle_truth(steps, rng, v0=6.0, a_s=0.0):
    """True (p, v, heading, omega, a) of a turning unicycle: piecewise turn rates in
    [0.3, 0.9] rad/s (away from 0 so the textbook formulas stay well conditioned)."""
    p, th, v = np.zeros(2), 0.3, v0
    out = []
    w = 0.5
    for k in range(steps):
        if k % 80 == 0:
            w = rng.uniform(0.3, 0.9) * rng.choice([-1.0, 1.0])
        v = max(1.0, v + a_s * DT)
        th += w * DT
        p = p + v * DT * np.array([np.cos(th), np.sin(th)])
        out.append((p.copy(), v, wrap(th), w))
    return out


@pytest.mark.parametrize("ctra", [False, True], ids=["ctrv", "ctra"])
def test_polar_turn_ukf_matches_filterpy(ctra):
    rng = np.random.default_rng(3)
    n = 6 if ctra else 5
    q_lon, q_yaw = (0.5, 0.3) if ctra else (1.0, 0.3)
    x0 = np.array([0.0, 0.0, 6.0, 0.3, 0.5] + ([0.1] if ctra else []))
    P0 = np.diag([1.0, 1.0, 1.0, 0.05, 0.05] + ([0.1] if ctra else []))
    cpp = (core.CtraUkf if ctra else core.CtrvUkf)(x0, P0, q_lon, q_yaw)
    pts = MerweScaledSigmaPoints(n, alpha=1.0, beta=2.0, kappa=0.0)
    fx = ctra_fx_textbook if ctra else ctrv_fx_textbook
    kf = RedrawUKF(dim_x=n, dim_z=4, dt=DT, hx=polar_state_hx, fx=fx, points=pts,
                   x_mean_fn=heading_mean, residual_x=heading_residual)
    kf.x, kf.P = x0.copy(), P0.copy()
    R_state = np.diag([0.3**2, 0.3**2, 0.1**2, 0.1**2])
    R_rb = np.diag([0.5**2, 0.01**2])
    obs = np.array([-20.0, 15.0])
    worst = 0.0
    for k, (p, v, th, w) in enumerate(unicycle_truth(300, rng)):
        kf.Q = polar_Q(kf.x, DT, q_lon, q_yaw, ctra)
        np.testing.assert_allclose(cpp.Q(DT), kf.Q, rtol=1e-12, atol=1e-15)
        kf.predict()
        cpp.predict(DT)
        if k % 2 == 0:
            z = np.r_[p, v * np.cos(th), v * np.sin(th)] + rng.normal(0, [0.3, 0.3, 0.1, 0.1])
            kf.update(z, R=R_state, hx=polar_state_hx)
            cpp.update_state(z, R_state)
        else:
            z = rb_hx(p, obs) + rng.normal(0, [0.5, 0.01])
            kf.residual_z, kf.z_mean = rb_residual, rb_mean
            kf.update(z, R=R_rb, hx=rb_hx, obs=obs)
            kf.residual_z, kf.z_mean = np.subtract, None
            cpp.update_range_bearing(z, R_rb, obs)
        kf.x[3] = wrap(kf.x[3])
        worst = max(worst, rel(cpp.x, kf.x), rel(cpp.P, kf.P))
    assert worst <= TOL, worst
    assert np.linalg.norm(cpp.x[:2] - p) < 3.0  # and it tracks


# ---- common state: CT mode vs expm, IMM vs filterpy --------------------------------------

def ct_expm_fx(x, dt):
    """[p, v, a](T) = expm(A(omega) T) [p, v, a]: v' = omega J v + a, a' = omega J a."""
    w = x[6]
    J = np.array([[0.0, -1.0], [1.0, 0.0]])
    A = np.zeros((6, 6))
    A[0:2, 2:4] = np.eye(2)
    A[2:4, 2:4] = w * J
    A[2:4, 4:6] = np.eye(2)
    A[4:6, 4:6] = w * J
    return np.r_[expm(A * dt) @ x[:6], w]


def ct_complex_fx(x, dt):
    """The CT flow with 2D vectors as complex numbers (v' = i omega v + a, a' = i omega a):
    V = (v0 + t a0) e^{i w t}, A = a0 e^{i w t}, P = p0 + v0 (e^{i w t} - 1)/(i w)
    + a0 (t e^{i w t}/(i w) + (e^{i w t} - 1)/w^2); expm below |w t| = 1e-2 (cancellation)."""
    w = x[6]
    if abs(w * dt) < 1e-2:
        return ct_expm_fx(x, dt)
    p0, v0, a0 = complex(x[0], x[1]), complex(x[2], x[3]), complex(x[4], x[5])
    e = np.exp(1j * w * dt)
    p = p0 + v0 * (e - 1) / (1j * w) + a0 * (dt * e / (1j * w) + (e - 1) / w**2)
    v, a = (v0 + dt * a0) * e, a0 * e
    return np.array([p.real, p.imag, v.real, v.imag, a.real, a.imag, w])


def ca_fx7(x, dt):
    y = x.copy()
    y[0:2] += dt * x[2:4] + 0.5 * dt * dt * x[4:6]
    y[2:4] += dt * x[4:6]
    return y


def q7(dt, q_jerk, q_omega):
    Q = np.zeros((7, 7))
    blk = np.array([[dt**5 / 20, dt**4 / 8, dt**3 / 6], [dt**4 / 8, dt**3 / 3, dt**2 / 2],
                    [dt**3 / 6, dt**2 / 2, dt]])
    for i in range(3):
        for j in range(3):
            for a in range(2):
                Q[2 * i + a, 2 * j + a] = q_jerk * blk[i, j]
    Q[6, 6] = q_omega * dt
    return Q


@pytest.mark.parametrize("w", [0.0, 1e-7, 1e-4, 0.3, -2.5, 4.0])
def test_ct_mode_closed_form_equals_expm(w):
    rng = np.random.default_rng(7)
    for _ in range(5):
        x = np.r_[rng.normal(0, 10, 2), rng.normal(0, 5, 2), rng.normal(0, 2, 2), w]
        for T in (0.1, 1.0, 3.0):
            np.testing.assert_allclose(core.mode_fx("ct", x, T), ct_expm_fx(x, T),
                                       rtol=1e-11, atol=1e-11)
            if abs(w * T) >= 1e-2:
                np.testing.assert_allclose(ct_complex_fx(x, T), ct_expm_fx(x, T),
                                           rtol=1e-11, atol=1e-11)
    np.testing.assert_allclose(core.mode_fx("ct", np.r_[x[:6], 0.0], 2.0),
                               core.mode_fx("ca", np.r_[x[:6], 0.0], 2.0), rtol=1e-14, atol=1e-13)


def test_ctrv_exact_at_zero_turn_rate_and_full_circle():
    x = np.array([1.0, -2.0, 5.0, 0.7, 0.0])
    y = core.ctrv_fx(x, 2.0)
    np.testing.assert_allclose(y[:2], [1.0 + 10.0 * np.cos(0.7), -2.0 + 10.0 * np.sin(0.7)],
                               rtol=0, atol=1e-14)
    # tiny omega: continuous with omega = 0 (no 0/0)
    y_small = core.ctrv_fx(np.r_[x[:4], 1e-12], 2.0)
    np.testing.assert_allclose(y_small[:2], y[:2], rtol=0, atol=1e-10)
    # full circle in one step and in 100 steps: back at the start, heading unchanged
    w = 2.0 * np.pi / 4.0
    xc = np.array([3.0, 4.0, 5.0, -2.9, w])
    np.testing.assert_allclose(core.ctrv_fx(xc, 4.0)[:2], xc[:2], rtol=0, atol=1e-12)
    z = xc.copy()
    for _ in range(100):
        z = core.ctrv_fx(z, 0.04)
    np.testing.assert_allclose(z[:2], xc[:2], rtol=0, atol=1e-11)
    assert abs(wrap(z[3] - xc[3])) < 1e-12
    # half circle: diameter 2 v / omega across
    h = core.ctrv_fx(np.array([0.0, 0.0, 5.0, 0.0, w]), 2.0)
    np.testing.assert_allclose(h[:2], [0.0, 2 * 5.0 / w], rtol=0, atol=1e-12)
    # CTRA with a = 0 is CTRV
    np.testing.assert_allclose(core.ctra_fx(np.r_[xc, 0.0], 1.3)[:5], core.ctrv_fx(xc, 1.3),
                               rtol=1e-14, atol=1e-13)


def _fp_ukf(fx, q, R, x0, P0, hx, **hooks):
    pts = MerweScaledSigmaPoints(7, alpha=1.0, beta=2.0, kappa=0.0)
    f = RedrawUKF(dim_x=7, dim_z=R.shape[0], dt=DT, hx=hx, fx=fx, points=pts, **hooks)
    f.x, f.P, f.Q, f.R = x0.copy(), P0.copy(), q, R
    return f


@pytest.mark.parametrize("kind", ["state", "range_bearing"])
def test_imm_matches_filterpy_imm_estimator(kind):
    rng = np.random.default_rng(11)
    q_ca, q_ct, q_w = 1.0, 0.3, 0.5
    x0 = np.array([0.0, 0.0, 6.0 * np.cos(0.3), 6.0 * np.sin(0.3), 0.0, 0.0, 0.2])
    P0 = np.diag([1.0, 1.0, 1.0, 1.0, 0.5, 0.5, 0.3])
    Pi = np.array([[0.96, 0.04], [0.05, 0.95]])
    mu0 = [0.4, 0.6]
    obs = np.array([-30.0, 10.0])
    if kind == "state":
        R = np.diag([0.3**2, 0.3**2, 0.1**2, 0.1**2])
        hx, hooks = (lambda x: x[:4]), {}
    else:
        R = np.diag([0.5**2, 0.01**2])
        hx = lambda x: rb_hx(x, obs)  # noqa: E731
        hooks = {"residual_z": rb_residual, "z_mean_fn": rb_mean}
    filters = [_fp_ukf(ca_fx7, q7(DT, q_ca, q_w), R, x0, P0, hx, **hooks),
               _fp_ukf(ct_complex_fx, q7(DT, q_ct, q_w), R, x0, P0, hx, **hooks)]
    imm = IMMEstimator(filters, np.array(mu0), Pi)
    cpp = core.Imm(x0, P0, mu0, [("ca", q_ca, q_w), ("ct", q_ct, q_w)])
    worst = 0.0
    for p, v, th, w in unicycle_truth(1000 if kind == "state" else 300, rng):
        imm.predict()
        cpp.predict(DT, Pi)
        if kind == "state":
            z = np.r_[p, v * np.cos(th), v * np.sin(th)] + rng.normal(0, [0.3, 0.3, 0.1, 0.1])
            cpp.update_state(z, R)
        else:
            z = rb_hx(p, obs) + rng.normal(0, [0.5, 0.01])
            cpp.update_range_bearing(z, R, obs)
        imm.update(z)
        worst = max(worst, rel(cpp.x, imm.x), rel(cpp.P, imm.P), rel(cpp.mu, imm.mu))
    assert worst <= TOL, worst
    assert np.linalg.norm(cpp.x[:2] - p) < 3.0
    assert 0.0 < cpp.mu[1] < 1.0


def test_imm_update_survives_underflow_of_every_weighted_likelihood():
    """A mode with zero weight that explains the measurement far better than the weighted one:
    every product mu_j L_j / L_max underflows (the likelihood ratio is e^-(>709)). Bayes' rule
    still gives the weighted mode probability 1; the update used to raise "every mode has zero
    probability" and abort the run (found with two drones started 1.2 m apart under loss and
    latency, docs §5.15)."""
    x0 = np.array([0.0, 0.0, 10.0, 0.0, 0.0, 0.0, 1.0])
    P0 = np.eye(7) * 1e-6
    cpp = core.Imm(x0, P0, [1.0, 0.0], [("ca", 1e-6, 1e-6), ("ct", 1e-6, 1e-6)])
    cpp.predict(2.0, np.eye(2))  # no mixing: the CT mode keeps weight 0 and turns away
    ct_pos = cpp.mode_x(1)[:2]
    assert np.linalg.norm(ct_pos - cpp.mode_x(0)[:2]) > 3.0
    cpp.update_position(ct_pos, np.eye(2) * 1e-6)  # NIS ~1e6: exactly where the zero-weight mode is
    assert list(cpp.mu) == [1.0, 0.0]
    assert np.all(np.isfinite(cpp.x)) and np.all(np.isfinite(cpp.P))
    with pytest.raises(ValueError):  # NaN is still a failed filter, never silently absorbed
        cpp.update_position(np.array([np.nan, 0.0]), np.eye(2))
