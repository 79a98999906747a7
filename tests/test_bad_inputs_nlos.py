"""Issue 12: the NLOS closed form against a direct numerical single-scatter integral of the same
coplanar geometry (independent oracle: numpy Gauss-Legendre over the transmitter cone, scipy's
Simpson rule along each ray).

Single scatter (Luettgen et al. 1991; Xu et al. 2008): a transmitter at the origin emits Pt
uniformly into the cone of full divergence φt around elevation θt (Ωt = 2π(1 − cos(φt/2))); a
volume element dV = r1² dΩ dr1 at distance r1 receives Pt·e^{−Ke r1}/(Ωt r1²), scatters a
fraction Ks·P(θs) per sr towards the receiver at (r, 0, 0), which collects Ar·cosζ/r2² of it
after e^{−Ke r2} if the element lies in its field of view (full angle φr around elevation θr):

    Pr = (Pt/Ωt) ∫_Ωt dΩ ∫ dr1 Ks·P(θs)·e^{−Ke(r1+r2)}·Ar·cosζ/r2² · 1[ζ <= φr/2].

The closed form with Xu et al.'s printed prefactor was 139–148x below this integral (a constant
ratio in r: B and the 1/r law were right); uvswarm's narrow-beam prefactor agrees within a few %.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import simpson

import uvswarm as u


def nlos_channel(theta_t, theta_r, phi_t, phi_r) -> u.ChannelParams:
    ch = u.ChannelParams(model=u.ChannelModel.NLOS)
    geo = ch.nlos
    geo.theta_t_rad, geo.theta_r_rad = theta_t, theta_r
    geo.phi_t_rad, geo.phi_r_rad = phi_t, phi_r
    ch.nlos = geo
    return ch


def single_scatter_integral(ch: u.ChannelParams, r: float, n_psi=20, n_chi=64, n_r=601) -> float:
    g, atm = ch.nlos, ch.atmosphere
    tt, tr, pt, pr = g.theta_t_rad, g.theta_r_rad, g.phi_t_rad, g.phi_r_rad
    ks, ke = atm.Ks_per_m, atm.Ke_per_m
    omega_t = 2 * math.pi * (1 - math.cos(pt / 2))
    x, w = np.polynomial.legendre.leggauss(n_psi)
    psi, w_psi = (x + 1) * pt / 4, w * pt / 4
    chi = np.linspace(0, 2 * math.pi, n_chi, endpoint=False)
    axis = np.array([math.cos(tt), 0.0, math.sin(tt)])
    e1, e2 = np.array([-math.sin(tt), 0.0, math.cos(tt)]), np.array([0.0, 1.0, 0.0])
    PS, CH = np.meshgrid(psi, chi, indexing="ij")
    U = (np.cos(PS)[..., None] * axis
         + np.sin(PS)[..., None] * (np.cos(CH)[..., None] * e1 + np.sin(CH)[..., None] * e2))
    w_dir = np.sin(PS) * w_psi[:, None] * (2 * math.pi / n_chi)  # dΩ = sinψ dψ dχ
    rx, rx_axis = np.array([r, 0.0, 0.0]), np.array([-math.cos(tr), 0.0, math.sin(tr)])
    # The common volume lies around the axes' crossing at r1c (law of sines); the Rx cone
    # cuts each ray within [0.2, 5]·r1c for the beam widths used here.
    r1c = r * math.sin(tr) / math.sin(tt + tr)
    r1 = np.linspace(0.2 * r1c, 5.0 * r1c, n_r)
    X = r1[None, None, :, None] * U[:, :, None, :]
    V = X - rx
    r2 = np.linalg.norm(V, axis=-1)
    cos_zeta = (V @ rx_axis) / r2
    cos_s = -np.einsum("ijkl,ijl->ijk", V, U) / r2  # angle between U and the way to Rx
    phase = np.vectorize(lambda c: u.phase_function(atm, math.acos(max(-1.0, min(1.0, c)))))
    # P(θs) varies slowly across the volume: tabulate it on a fine grid of cos θs.
    c_tab = np.linspace(-1, 1, 4001)
    p_tab = phase(c_tab)
    P = np.interp(cos_s, c_tab, p_tab)
    f = ks * P * np.exp(-ke * (r1[None, None, :] + r2)) * ch.Ar_m2 * cos_zeta / r2**2
    f = np.where(cos_zeta >= math.cos(pr / 2), f, 0.0)
    radial = simpson(f, x=r1, axis=-1)
    return ch.Pt_W / omega_t * float(np.sum(radial * w_dir))


GEOMETRIES = [
    (math.radians(30), math.radians(30), math.radians(15), math.radians(30)),  # defaults
    (math.radians(45), math.radians(45), math.radians(10), math.radians(20)),
    (math.radians(20), math.radians(40), math.radians(3), math.radians(12)),
]


@pytest.mark.parametrize("geometry", GEOMETRIES)
def test_closed_form_matches_single_scatter_integral(geometry):
    ch = nlos_channel(*geometry)
    for r in (10.0, 40.0, 120.0):
        numeric = single_scatter_integral(ch, r)
        closed = float(u.received_power(ch, np.array([r]))[0])
        assert closed == pytest.approx(numeric, rel=0.08), (geometry, r, numeric / closed)


def test_xu_printed_prefactor_is_the_documented_factor_below():
    """docs/algorithm.md §2: Xu et al.'s printed A is φt²·sinθs/(32π³(1−cos(φt/2))) of ours,
    ≈ sinθs/(4π³): 1/143 at the defaults."""
    ch = nlos_channel(*GEOMETRIES[0])
    g = ch.nlos
    ts = g.theta_t_rad + g.theta_r_rad
    ratio = g.phi_t_rad**2 * math.sin(ts) / (32 * math.pi**3 * (1 - math.cos(g.phi_t_rad / 2)))
    p = u.phase_function(ch.atmosphere, ts)
    xu = (ch.Pt_W * ch.Ar_m2 * ch.atmosphere.Ks_per_m * p * g.phi_r_rad * g.phi_t_rad**2
          * math.sin(ts) / (32 * math.pi**3 * math.sin(g.theta_t_rad)
                            * (1 - math.cos(g.phi_t_rad / 2))))
    assert xu / ch.amplitude_A == pytest.approx(ratio, rel=1e-12)
    assert 1 / ratio == pytest.approx(143.0, rel=0.01)
    numeric = single_scatter_integral(ch, 30.0)
    assert numeric / (xu * math.exp(-ch.decay_B_per_m * 30.0) / 30.0) > 100  # the old gap
