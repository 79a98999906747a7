"""UAVF's smoothness beyond the seed scenarios (docs/algorithm.md §5.22): the hard check of a
close UV-only track at the estimate's error instead of the predictor's process-noise growth,
and its deferral while an escape stays open. Each rule is a parameter whose 0 restores the
previous planner; the witnesses below fail with it."""

from __future__ import annotations

import math

import numpy as np
import pytest

import uvswarm._core as core
from uvswarm.campaign_spec import encounter_sim_seed, load_spec
from uvswarm.encounters import generate
from uvswarm.metrics import compute_metrics
from uvswarm.simulate import simulate

DT = 0.1
OFF = {"noncoop_estimate_sigma": 0, "noncoop_defer_s": 0.0}


def _planner(**params) -> core.Planner:
    pl = core.make_planner("uavf")
    for k, v in params.items():
        pl.set_param(k, float(v))
    return pl


def test_defaults_and_bad_values():
    pl = core.make_planner("uavf")
    assert pl.get_param("noncoop_estimate_sigma") == 1.0
    assert pl.get_param("noncoop_defer_s") == 2.5
    for name, bad in (("noncoop_estimate_sigma", 2.0), ("noncoop_estimate_sigma", 0.5),
                      ("noncoop_defer_s", -0.1), ("noncoop_defer_s", 61.0),
                      ("noncoop_defer_s", math.nan)):
        with pytest.raises(ValueError, match=name):
            pl.set_param(name, bad)
    assert pl.get_param("noncoop_defer_s") == 2.5  # a rejected value changes nothing


def _intruder_ahead(d_m: float, v_nb: float, sig_p: float, sig_v: float, q: float = 3.0):
    """A UV-only track (never sent a message) d_m ahead on the own line, flying the same way at
    v_nb, its predicted covariance growing like a process-noise model (sigma_p + sigma_v t +
    q t²/2): the overtaking family's geometry."""
    p, v = np.array([d_m, 0.0]), np.array([v_nb, 0.0])
    pred = core.extrapolate_constant_acceleration(p, v, np.zeros(2), 0.0, 3.0, DT)
    t = np.arange(len(pred.mean_m)) * DT
    s = sig_p + sig_v * t + 0.5 * q * t * t
    pred.cov_m2 = np.array([np.eye(2) * x * x for x in s])
    return core.NeighbourTrack(id=1, p_m=p, v_mps=v, a_mps2=np.zeros(2), radius_m=0.5,
                               prediction=pred, threat=core.ThreatState.Emergency,
                               msg_age_s=math.inf, pos_cov_m2=np.eye(2) * sig_p ** 2,
                               vel_cov_m2ps2=np.eye(2) * sig_v ** 2)


def _plan(pl, nb, v0=4.9):
    own = core.DroneState(p_m=np.zeros(2), heading_rad=0.0, v_mps=v0)
    pin = core.PlanInput(t_s=0.0, dt_s=DT, radius_m=0.5, goal_m=np.array([200.0, 0.0]),
                         self_state=own, neighbours=[nb])
    return pl.plan(pin, core.PlannerMemory())


@pytest.mark.parametrize("sig_v", [0.2, 0.5, 1.0])
def test_converged_intruder_track_is_passed_by_a_gentle_turn(sig_v):
    """Overtaking a slow intruder 21 m ahead: with the prediction's covariance (15 m 1-sigma
    at 3 s) every gentle turn conflicts over the 8 s hard look-ahead and the drone swerves at
    omega_max; at the estimate's k(sigma_p + sigma_v t) a turn within the smooth set's ramp
    (< 0.5 rad/s) is free."""
    nb = _intruder_ahead(21.0, 2.0, 0.5, sig_v)
    for new in (_plan(_planner(), nb), _plan(_planner(noncoop_defer_s=0.0), nb)):
        assert abs(new.omega_cmd_radps) < 0.5 and new.status != core.PlanStatus.EmergencyStop
    old = _plan(_planner(**OFF), nb)
    assert abs(old.omega_cmd_radps) > 3.9


def test_estimate_sigma_never_exceeds_the_prediction():
    """The rule takes the smaller of the two radii: a track whose prediction has no covariance
    growth (q = 0, sigma_v = 0) is checked exactly as before."""
    nb = _intruder_ahead(21.0, 2.0, 0.5, 0.0, q=0.0)
    a, b = _plan(_planner(), nb), _plan(_planner(noncoop_estimate_sigma=0), nb)
    assert (a.v_cmd_mps, a.omega_cmd_radps, a.status) == (b.v_cmd_mps, b.omega_cmd_radps, b.status)


def test_deferral_needs_a_late_conflict():
    """A young track (sigma_v 2 m/s): the conflict is deferred (soft, status
    NoFeasibleCandidate) at a gentle turn; with noncoop_defer_s 0 the check stays hard. A close
    intruder closing fast (contact before noncoop_defer_s) is never deferred: the drone acts."""
    nb = _intruder_ahead(21.0, 2.0, 0.5, 2.0)
    new, old = _plan(_planner(), nb), _plan(_planner(noncoop_defer_s=0.0), nb)
    assert new.status == core.PlanStatus.NoFeasibleCandidate and abs(new.omega_cmd_radps) < 0.5
    assert old.status == core.PlanStatus.Ok and abs(old.omega_cmd_radps) > 2.0
    close = _intruder_ahead(9.0, -8.0, 0.3, 0.3)  # head-on, 17 m/s closing: contact < 0.5 s
    out = _plan(_planner(), close, v0=8.0)
    assert abs(out.omega_cmd_radps) > 1.0 or out.v_cmd_mps < 7.5


def _fair_run(family: str, index: int, params: dict | None = None):
    spec = load_spec("fair")
    sc = generate(family, index, spec.seed, **spec.families[family][1])
    res = simulate(sc, "uavf", seed=encounter_sim_seed(family, index, spec.seed),
                   record_prediction_errors=False, planner_params=params or {})
    return compute_metrics(res)


def test_fair_overtaking_turns_less_and_stays_safe():
    """Four encounters of the fair campaign's overtaking family (a slow non-cooperative drone
    ahead): turn-rate RMS mean below 0.40 rad/s with the rules (measured 0.28), above 0.45
    without them (0.52: the weave at R2, §5.21); every run arrives without contact and keeps
    more than 3 m from the intruder."""
    new = [_fair_run("overtaking", i) for i in range(4)]
    old = [_fair_run("overtaking", i, OFF) for i in range(4)]
    assert all(m.success for m in new + old)
    assert min(m.min_separation_m for m in new) > 3.0
    assert np.mean([m.turn_rate_rms_radps for m in new]) < 0.40
    assert np.mean([m.turn_rate_rms_radps for m in old]) > 0.45


def test_clearance_term_bad_values_and_default_off():
    pl = core.make_planner("uavf")
    assert pl.get_param("w_clearance") == 0.0 and pl.get_param("clearance_m") == 3.0
    for name, bad in (("w_clearance", -1.0), ("w_clearance", 1e4), ("clearance_m", 0.0),
                      ("clearance_m", 101.0), ("clearance_m", math.nan)):
        with pytest.raises(ValueError, match=name):
            pl.set_param(name, bad)


def test_clearance_term_keeps_head_on_pairs_off_the_contact_radius():
    """Two fair head-on encounters: with w_clearance 3 the pair passes wider (the cheapest
    conflict-free plan no longer grazes the inflated contact radius, where track noise flipped
    it into conflict and back) and with less jerk; both arrive without contact. Measured with
    the pass-side rule of §5.25 off (it too keeps the pair off the contact radius)."""
    base = {"w_pass_side": 0.0}
    for i in (0, 2):
        off, on = _fair_run("head_on", i, base), _fair_run("head_on", i, {**base, "w_clearance": 3.0})
        assert off.success and on.success
        assert on.min_separation_m > off.min_separation_m + 1.0
        assert on.jerk_rms_mps3 < off.jerk_rms_mps3
