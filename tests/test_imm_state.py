"""Issue 10: the fixed-capacity IMM state (imm_state.hpp ModeArray, at most two modes: the
track models' CA + CT) rejects more modes by name, bounds-checks mode access and keeps the
per-mode values and probabilities through predict/update exactly as before."""

from __future__ import annotations

import numpy as np
import pytest

from uvswarm import _core as core

X0 = np.array([1.0, 2.0, 3.0, -1.0, 0.2, 0.1, 0.3])
P0 = np.diag([1.0, 1.0, 0.5, 0.5, 0.2, 0.2, 0.1])


def test_more_modes_than_capacity_rejected_by_name():
    with pytest.raises(ValueError, match="mu0"):
        core.Imm(X0, P0, [0.3, 0.3, 0.4], [("ca", 1.0, 0.1), ("ct", 1.0, 0.1), ("ct", 2.0, 0.1)])


def test_mode_access_bounds_checked():
    f = core.Imm(X0, P0, [0.5, 0.5], [("ca", 1.0, 0.1), ("ct", 1.0, 0.1)])
    np.testing.assert_array_equal(f.mode_x(1), X0)
    with pytest.raises(IndexError):
        f.mode_x(2)
    with pytest.raises(IndexError):
        f.mode_P(5)


def test_one_mode_state_and_probabilities():
    f = core.Imm(X0, P0, [1.0], [("ct", 1.0, 0.1)])
    f.predict(0.1, np.eye(1))
    f.update_position(np.array([1.3, 1.9]), np.eye(2) * 0.01)
    assert f.mu == [1.0]
    assert np.all(np.isfinite(f.P))
    # the combined state of one mode is that mode
    np.testing.assert_array_equal(f.x, f.mode_x(0))


def test_packed_covariance_round_trip_through_updates():
    """Per-mode covariances are stored as their lower triangle (SymMat7): every one read back
    is exactly symmetric and the filter still matches its own combined moments."""
    rng = np.random.default_rng(3)
    f = core.Imm(X0, P0, [0.5, 0.5], [("ca", 1.0, 0.1), ("ct", 0.3, 2.0)])
    pi = np.array([[0.95, 0.05], [0.05, 0.95]])
    for k in range(20):
        f.predict(0.1, pi)
        z = X0[:2] + 0.1 * k * X0[2:4] + rng.normal(0, 0.2, 2)
        f.update_range_bearing(np.array([np.hypot(*z), np.arctan2(z[1], z[0])]),
                               np.diag([0.04, 1e-4]), np.zeros(2))
    x = sum(m * f.mode_x(j) for j, m in enumerate(f.mu))
    np.testing.assert_allclose(f.x, x, rtol=0, atol=1e-12 * (1 + np.abs(x).max()))
    for j in range(2):
        P = f.mode_P(j)
        np.testing.assert_array_equal(P, P.T)
        assert np.all(np.linalg.eigvalsh(P) > 0)
