"""UV channel and Lambert-W ranging against scipy's lambertw and closed forms."""

from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.special
from hypothesis import given
from hypothesis import strategies as st

import uvswarm as u


def los(**kw) -> u.ChannelParams:
    return u.ChannelParams(**kw)


def nlos(alpha: float = 1.0) -> u.ChannelParams:
    ch = u.ChannelParams(model=u.ChannelModel.NLOS)
    geo = ch.nlos
    geo.alpha = alpha
    ch.nlos = geo
    return ch


def scipy_los_range(ch: u.ChannelParams, pr: np.ndarray) -> np.ndarray:
    """Independent oracle: r = (2/Ke)·W0((Ke/2)·sqrt(K/Pr)), K = Pt·Ar·cosψ/(4π)."""
    ke = ch.atmosphere.Ke_per_m
    k = ch.Pt_W * ch.Ar_m2 * math.cos(ch.psi_rad) / (4 * math.pi)
    arg = (ke / 2) * np.sqrt(k / pr)
    return (2 / ke) * scipy.special.lambertw(arg, 0, tol=1e-15).real


def test_los_power_closed_form():
    ch = los(Pt_W=0.05, psi_rad=0.3)
    r = np.linspace(0.5, 300, 97)
    ke = ch.atmosphere.Ke_per_m
    expected = ch.Pt_W * ch.Ar_m2 * math.cos(0.3) * np.exp(-ke * r) / (4 * math.pi * r**2)
    np.testing.assert_allclose(u.received_power(ch, r), expected, rtol=1e-13)


def test_los_inverse_matches_scipy_lambertw():
    ch = los()
    r = np.geomspace(0.1, 500, 2001)
    pr = u.received_power(ch, r)
    ours = u.range_from_power(ch, pr)
    np.testing.assert_allclose(ours, r, rtol=1e-10)
    np.testing.assert_allclose(ours, scipy_los_range(ch, pr), rtol=1e-10)


def test_nlos_alpha1_matches_scipy_lambertw():
    ch = nlos(1.0)
    r = np.geomspace(0.1, 500, 2001)
    pr = u.received_power(ch, r)
    a, b = ch.amplitude_A, ch.decay_B_per_m
    oracle = scipy.special.lambertw(a * b / pr, 0, tol=1e-15).real / b
    np.testing.assert_allclose(u.range_from_power(ch, pr), oracle, rtol=1e-10)
    np.testing.assert_allclose(oracle, r, rtol=1e-10)


def test_nlos_geometry_terms():
    """A (narrow-beam single scatter, docs/algorithm.md §2; checked against a numerical integral
    in test_bad_inputs_nlos.py) and B of Xu et al.'s model, recomputed here."""
    ch = nlos()
    g, atm = ch.nlos, ch.atmosphere
    ts = g.theta_t_rad + g.theta_r_rad
    p = u.phase_function(atm, ts)
    a = ch.Pt_W * ch.Ar_m2 * atm.Ks_per_m * p * g.phi_r_rad / math.sin(g.theta_t_rad)
    b = atm.Ke_per_m * (math.sin(g.theta_t_rad) + math.sin(g.theta_r_rad)) / math.sin(ts)
    assert ch.amplitude_A == pytest.approx(a, rel=1e-14)
    assert ch.decay_B_per_m == pytest.approx(b, rel=1e-14)


def test_phase_function_integrates_to_one():
    atm = u.Atmosphere()
    th = np.linspace(0, math.pi, 20001)
    vals = np.array([u.phase_function(atm, t) for t in th])
    integral = np.trapezoid(vals * 2 * math.pi * np.sin(th), th)
    # HG with the f-correction term is normalised; the Rayleigh part exactly.
    assert integral == pytest.approx(1.0, rel=2e-3)


@given(st.floats(0.1, 500.0), st.sampled_from([0.4, 1.0, 1.7, 2.4]))
def test_round_trip_property(r, alpha):
    ch = nlos(alpha)
    pr = u.received_power(ch, np.array([r]))
    assert u.range_from_power(ch, pr)[0] == pytest.approx(r, rel=1e-10)
    num = u.range_from_power_numeric(ch.amplitude_A, ch.decay_B_per_m, alpha, pr)[0]
    assert num == pytest.approx(r, rel=1e-10)


@given(st.floats(-300.0, 8.0))
def test_extreme_powers_finite_and_monotone(log10_pr):
    ch = los()
    pr = np.array([10.0**log10_pr, 10.0 ** (log10_pr + 0.01)])
    r = u.range_from_power(ch, pr)
    assert np.all(np.isfinite(r)) and np.all(r > 0)
    assert r[0] > r[1]  # more power, shorter range


def test_near_branch_point_of_w0():
    """Arguments of W0 close to 0 (the far end of the branch the inverse uses) and large values
    agree with scipy; the inverse never needs W0 on [-1/e, 0) since its argument is positive."""
    x = np.concatenate([np.geomspace(1e-12, 1e-3, 50), np.geomspace(1, 1e150, 50)])
    ch = los()
    ke = ch.atmosphere.Ke_per_m
    k = ch.Pt_W * ch.Ar_m2 / (4 * math.pi)
    pr = k * (ke / (2 * x)) ** 2  # makes the W0 argument equal x
    ours = u.range_from_power(ch, pr)
    oracle = (2 / ke) * scipy.special.lambertw(x, 0, tol=1e-15).real
    np.testing.assert_allclose(ours, oracle, rtol=1e-9)


@pytest.mark.parametrize("bad", [0.0, -1e-9, float("nan"), float("inf")])
def test_bad_power_raises(bad):
    with pytest.raises(ValueError, match="Pr_W"):
        u.range_from_power(los(), np.array([1e-9, bad]))


@pytest.mark.parametrize(
    "field,value",
    [("Pt_W", -1.0), ("Ar_m2", 0.0), ("Ar_m2", float("nan")), ("eta", 1.5),
     ("T_int_s", -1e-3), ("wavelength_nm", 400.0), ("psi_rad", 2.0),
     ("threshold_counts", 0.0), ("dark_rate_cps", -1.0)],
)
def test_bad_channel_params_name_the_field(field, value):
    ch = los(**{field: value})
    with pytest.raises(ValueError, match=field):
        ch.validate()
    with pytest.raises(ValueError, match=field):
        u.range_from_power(ch, np.array([1e-9]))


def test_bad_extinction_names_field():
    ch = los()
    atm = ch.atmosphere
    atm.Ka_per_m = -0.1
    ch.atmosphere = atm
    with pytest.raises(ValueError, match="Ka_per_m"):
        ch.validate()


def test_unknown_channel_name_and_field():
    with pytest.raises(ValueError, match="lambda1, lambda2, lambda3"):
        u.ChannelSet.defaults().by_name("lambda4")
    with pytest.raises(ValueError, match="unknown field 'Pt'"):
        u.ChannelParams(Pt=1.0)


def test_seed_form_units_do_not_close():
    """The seed's sqrt(X W(X)) disagrees with the physical inverse and changes with the unit of
    Ke (per m vs per km), which a dimensionally consistent formula cannot do."""
    ch = los()
    r = np.array([20.0])
    pr = u.received_power(ch, r)
    ke = ch.atmosphere.Ke_per_m
    per_m = u.seed_form_range(ch.Pt_W, ch.Ar_m2, ke, pr)[0]
    per_km = u.seed_form_range(ch.Pt_W, ch.Ar_m2, ke * 1e3, pr)[0]
    assert abs(per_m - 20.0) > 1.0
    assert per_km / per_m > 10.0


def test_fence_radii_from_channel_sensitivity():
    cs = u.ChannelSet.defaults()
    z = u.zone_radii_from_channels(cs)
    assert (z.R1_m, z.R2_m, z.R3_m) == pytest.approx((10.0, 30.0, 60.0), rel=1e-9)
    for ch, R in ((cs.lambda1, 10.0), (cs.lambda2, 30.0), (cs.lambda3, 60.0)):
        counts = u.expected_signal_counts(ch, u.received_power(ch, np.array([R]))[0])
        assert counts == pytest.approx(ch.threshold_counts, rel=1e-9)


def test_noisy_ranging_statistics():
    ch = u.ChannelSet.defaults().lambda3
    r_true = 40.0
    out = u.measure_range(ch, np.full(20000, r_true), seed=7)
    assert out["detected"].all()
    err = out["range_m"] - r_true
    assert abs(err.mean()) < 0.05 * r_true
    # the delta-method sigma matches the empirical spread within 10 %
    assert err.std() == pytest.approx(np.nanmean(out["sigma_m"]), rel=0.10)
    # Poisson: count variance ≈ mean (jitter adds a little)
    assert out["counts"].var() >= out["counts"].mean() * 0.9


def test_noisy_ranging_is_seeded_and_sigma_grows_with_range():
    ch = u.ChannelSet.defaults().lambda3
    a = u.measure_range(ch, np.array([10.0, 30.0, 50.0]), seed=3)
    b = u.measure_range(ch, np.array([10.0, 30.0, 50.0]), seed=3)
    np.testing.assert_array_equal(a["range_m"], b["range_m"])
    s = u.measure_range(ch, np.repeat([10.0, 30.0, 50.0], 2000), seed=1)["sigma_m"].reshape(3, -1)
    m = np.nanmean(s, axis=1)
    assert m[0] < m[1] < m[2]


def test_beyond_detection_range_mostly_undetected():
    ch = u.ChannelSet.defaults().lambda3
    out = u.measure_range(ch, np.full(2000, 100.0), seed=2)
    assert out["detected"].mean() < 0.02
    assert np.isnan(out["range_m"][~out["detected"]]).all()
