"""Oracle floors of the horizon prediction error (docs/algorithm.md §4.8).

Two lower bounds, computed offline from a run's true trajectories, on the same
``pred_err_horizon`` rows (so the same pairs and pair sets, :mod:`uvswarm.prediction_report`):

* **perfect-knowledge extrapolation**: the target's *true* state at the prediction time —
  position, heading, speed, world-frame acceleration, longitudinal acceleration and turn rate
  (the quantities a tracker estimates) — extrapolated over the horizon by a model class: CA
  (constant world-frame acceleration), CTRV (constant speed and turn rate), CTRA (constant
  longitudinal acceleration and turn rate), the same two with the library's horizon decay
  (acceleration and turn rate fading as e^(−t/τ), τ = 0.5 s, §4.7: "ca_decay", "ctra_decay"),
  and ``best`` = per row the smallest of those (an ideal mixture that knows in hindsight which
  model fits). No tracker of these model classes, however well tuned, can do better on average
  than the model's floor (its state estimate can only be worse than the truth);
* **perfect intent**: the intent the target flies from the prediction time (decided at that
  time, no loss, no latency, no one-period staleness; ``Result.intent_log``), predicted with
  ``predict_along_intent``. What remains is what the sender does differently from its
  announcement within the horizon: its later re-plans.

True state at sample k (Result conventions): p, heading θ, speed v and turn rate ω of the step
ending at t_k; world acceleration (v_k u(θ_k) − v_{k−1} u(θ_{k−1}))/dt (the state message's a);
longitudinal acceleration (v_k − v_{k−1})/dt. Extrapolated speeds are clamped at 0.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from . import _core as core

#: Extrapolation models of the perfect-knowledge floor.
EXTRAPOLATION_MODELS = ("ca", "ca_decay", "ctrv", "ctra", "ctra_decay")
#: Every floor :func:`floor_rows` knows ("best": per-row minimum of EXTRAPOLATION_MODELS).
FLOORS = EXTRAPOLATION_MODELS + ("best", "intent_perfect")
#: Horizon decay time of the *_decay models [s] (TrackManagerParams.horizon_tau_*_s default).
TAU_S = 0.5
_SUBSTEPS = 10  # midpoint-rule substeps per period of the extrapolation integral


def _true_state(result: Any) -> dict[str, np.ndarray]:
    P = np.asarray(result.p_m, float)
    th = np.asarray(result.heading_rad, float)
    v = np.asarray(result.v_mps, float)
    w = np.asarray(result.omega_radps, float)
    dt = float(result.dt_s)
    vel = v[..., None] * np.stack([np.cos(th), np.sin(th)], axis=-1)
    acc = np.zeros_like(vel)
    acc[1:] = (vel[1:] - vel[:-1]) / dt
    a_long = np.zeros_like(v)
    a_long[1:] = (v[1:] - v[:-1]) / dt
    return {"p": P, "th": th, "v": v, "w": w, "vel": vel, "acc": acc, "a": a_long, "dt": dt}


def _fade(s: np.ndarray, tau: float | None) -> np.ndarray:
    """∫₀ˢ e^(−r/τ) dr (= s without decay)."""
    return s if tau is None else tau * (1.0 - np.exp(-s / tau))


def extrapolate(result: Any, model: str, n_periods: int) -> np.ndarray:
    """(T, N, n_periods, 2): the true state at each sample extrapolated 1..n_periods periods."""
    st = _true_state(result)
    dt = st["dt"]
    s_end = dt * np.arange(1, n_periods + 1)
    if model in ("ca", "ca_decay"):
        tau = TAU_S if model == "ca_decay" else None
        # p + v t + ∫₀ᵗ∫₀ˢ a e^(−r/τ) dr ds: t²/2 without decay, τ²(t/τ − 1 + e^(−t/τ)) with
        g = 0.5 * s_end ** 2 if tau is None else tau ** 2 * (s_end / tau - 1.0 + np.exp(-s_end / tau))
        return (st["p"][:, :, None, :] + st["vel"][:, :, None, :] * s_end[None, None, :, None]
                + st["acc"][:, :, None, :] * g[None, None, :, None])
    if model not in ("ctrv", "ctra", "ctra_decay"):
        raise ValueError(f"model = {model!r} (allowed: {', '.join(EXTRAPOLATION_MODELS)})")
    tau = TAU_S if model == "ctra_decay" else None
    h = dt / _SUBSTEPS
    s_mid = h * (np.arange(n_periods * _SUBSTEPS) + 0.5)
    f = _fade(s_mid, tau)
    a = np.zeros_like(st["a"]) if model == "ctrv" else st["a"]
    th = st["th"][..., None] + st["w"][..., None] * f
    v = np.maximum(0.0, st["v"][..., None] + a[..., None] * f)
    dp = h * v[..., None] * np.stack([np.cos(th), np.sin(th)], axis=-1)
    cum = np.cumsum(dp, axis=2)[:, :, _SUBSTEPS - 1::_SUBSTEPS, :]
    return st["p"][:, :, None, :] + cum


def perfect_intent(result: Any, n_periods: int) -> np.ndarray:
    """(T, N, n_periods, 2): each sample's flown intent predicted 1..n_periods periods from the
    true position and heading (NaN where the drone flies no intent)."""
    log = getattr(result, "intent_log", None)
    if log is None:
        raise ValueError("result.intent_log is None: run simulate() with pred_err_horizons_s")
    log = np.asarray(log, float)
    P, th = np.asarray(result.p_m, float), np.asarray(result.heading_rad, float)
    T, N = th.shape
    dt = float(result.dt_s)
    out = np.full((T, N, n_periods, 2), np.nan)
    names = ("t_s", "v_mps", "omega_radps", "turn_s", "t_v_s", "v_target_mps", "accel_mps2",
             "omega0_radps", "turn_accel_radps2")
    t = np.asarray(result.t_s, float)
    for k in range(T):
        for j in range(N):
            row = log[k, j]
            if not np.isfinite(row[9]):
                continue
            it = core.Intent(**{n: float(x) for n, x in zip(names, row[:9])})
            tr = core.predict_along_intent(P[k, j], float(th[k, j]), float(t[k]), it,
                                           float(t[k]), n_periods * dt, dt)
            out[k, j] = np.asarray(tr.mean_m)[1:n_periods + 1]
    return out


def floor_rows(result: Any, rows: np.ndarray, floors: tuple[str, ...] = FLOORS
               ) -> dict[str, np.ndarray]:
    """{floor: rows} — ``rows`` (pred_err_horizon layout: t, observer, target, horizon, error)
    with the error column replaced by that floor's error for the same target, prediction time
    and horizon; rows the floor cannot price (no intent, horizon off the grid) are dropped."""
    rows = np.asarray(rows, float).reshape(-1, 5)
    out: dict[str, np.ndarray] = {}
    if not len(rows):
        return {f: rows for f in floors}
    dt = float(result.dt_s)
    P = np.asarray(result.p_m, float)
    T = P.shape[0]
    ix = {int(d): j for j, d in enumerate(np.asarray(result.ids))}
    m = np.rint(rows[:, 3] / dt).astype(int)
    k0 = np.rint((rows[:, 0] - rows[:, 3]) / dt).astype(int)
    ok = (m >= 1) & (k0 >= 0) & (k0 + m < T) & np.isclose(m * dt, rows[:, 3])
    rows, m, k0 = rows[ok], m[ok], k0[ok]
    j = np.array([ix[int(x)] for x in rows[:, 2]], dtype=int)
    n_periods = int(m.max()) if len(m) else 1
    truth = P[k0 + m, j]
    need = set(floors) - {"best"} | (set(EXTRAPOLATION_MODELS) if "best" in floors else set())
    errs: dict[str, np.ndarray] = {}
    for f in sorted(need):
        pred = perfect_intent(result, n_periods) if f == "intent_perfect" else \
            extrapolate(result, f, n_periods)
        errs[f] = np.linalg.norm(pred[k0, j, m - 1] - truth, axis=1)
    if "best" in floors:
        errs["best"] = np.min(np.stack([errs[x] for x in EXTRAPOLATION_MODELS]), axis=0)
    for f in floors:
        e = errs[f]
        keep = np.isfinite(e)
        r = rows[keep].copy()
        r[:, 4] = e[keep]
        out[f] = r
    return out


#: Floors shown in the ``uvswarm reproduce`` table (label suffix of the predictor column).
TABLE_FLOORS = (("best", "floor: best extrapolation"), ("intent_perfect", "floor: perfect intent"))


def floor_runs(run: dict[str, Any], result: Any) -> list[dict[str, Any]]:
    """Pseudo-runs for :func:`uvswarm.prediction_report.prediction_rows`: the TABLE_FLOORS of
    ``result`` over its pair sets, labelled "<predictor> run, <floor label>" (no outcome).
    Empty when the result carries no intent log (e.g. read back from a file)."""
    from .prediction_report import PAIR_SETS, rows_within

    if result is None or getattr(result, "intent_log", None) is None:
        return []
    fr = floor_rows(result, result.pred_err_horizon, tuple(f for f, _ in TABLE_FLOORS))
    out = []
    for f, label in TABLE_FLOORS:
        r = {"scenario": run["scenario"], "planner": run["planner"],
             "predictor": f"{run['predictor']} run, {label}"}
        for key, _, attr in PAIR_SETS:
            r[f"pred_err_horizon{key}"] = fr[f] if attr is None else rows_within(
                result, fr[f], float(getattr(result.scenario.fence, attr)))
        out.append(r)
    return out
