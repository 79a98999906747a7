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
