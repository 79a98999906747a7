"""Bad input to the model kernels the bindings expose for oracles and notebooks: a non-finite
state, a negative or non-finite time step or a negative noise density used to return NaN, a
negative "covariance" or a silent 0 (found by fuzzing every free function of the core with
NaN, ±inf and negative values). Each must now raise ValueError naming the argument."""

from __future__ import annotations

import math

import numpy as np
import pytest

import uvswarm as u

NAN, INF = math.nan, math.inf
X5, X6, X7 = np.full(5, 0.5), np.full(6, 0.5), np.full(7, 0.5)


def _with_nan(x: np.ndarray) -> np.ndarray:
    y = x.copy()
    y[1] = NAN
    return y


CASES = [
    # (callable, field named in the message)
    (lambda: u.ctrv_fx(_with_nan(X5), 1.0), "x"),
    (lambda: u.ctrv_fx(X5, -1.0), "T"),
    (lambda: u.ctrv_fx(X5, INF), "T"),
    (lambda: u.ctra_fx(X6, NAN), "T"),
    (lambda: u.ctrv_Q(X5, -1.0, 1.0, 1.0), "T"),
    (lambda: u.ctrv_Q(X5, 1.0, -1.0, 1.0), "q_acc"),
    (lambda: u.ctra_Q(X6, 1.0, 1.0, -1.0), "q_yaw"),
    (lambda: u.ctra_Q(X6, 1.0, INF, 1.0), "q_acc"),
    (lambda: u.mode_fx("ct", X7, -1.0), "T"),
    (lambda: u.mode_fx("ca", _with_nan(X7), 1.0), "x"),
    (lambda: u.mode_Q("ca", NAN, 1.0, 1.0), "T"),
    (lambda: u.mode_Q("ct", -1.0, 1.0, 1.0), "T"),
    (lambda: u.ca_linear_predict(_with_nan(X6), np.eye(6), 0.1, 1.0), "x"),
    (lambda: u.ca_linear_predict(X6, np.full((6, 6), NAN), 0.1, 1.0), "P"),
    (lambda: u.ca_position_horizon(X6, np.full((6, 6), INF), 1.0, 0.1, 5), "P"),
    (lambda: u.ca_linear_update_state(X6, np.eye(6), np.array([0, NAN, 0, 0.0]),
                                      np.ones(4)), "z"),
    (lambda: u.turn_duration_s(NAN, 0.0, 1.0, 3.0), "direction_rad"),
    (lambda: u.turn_duration_s(1.0, 0.0, INF, 3.0), "omega_radps"),
    (lambda: u.turn_duration_s(1.0, 0.0, 1.0, -3.0), "max_s"),
    (lambda: u.wrap_angle(NAN), "angle_rad"),
    (lambda: u.wrap_angle(-INF), "angle_rad"),
]


@pytest.mark.parametrize("call, field", CASES, ids=[f"{i}-{f}" for i, (_, f) in enumerate(CASES)])
def test_kernel_rejects_bad_input_naming_the_field(call, field):
    with pytest.raises(ValueError, match=rf"\b{field}\b"):
        call()


def test_valid_kernel_calls_still_return_finite_values():
    """The checks reject only what is invalid: the boundary values (T = 0, zero noise
    density of the polar models) are accepted and give finite results."""
    assert np.all(np.isfinite(u.ctrv_fx(X5, 0.0)))
    assert np.all(np.isfinite(u.ctra_Q(X6, 0.0, 0.0, 0.0)))
    assert np.all(np.isfinite(u.mode_Q("ct", 0.0, 1.0, 1.0)))
    assert u.turn_duration_s(1.0, 0.0, 1.0, 3.0) == pytest.approx(1.0)
    assert u.turn_duration_s(1.0, 0.0, 1.0, 0.0) == 0.0
    assert u.wrap_angle(3 * math.pi) == pytest.approx(math.pi)
