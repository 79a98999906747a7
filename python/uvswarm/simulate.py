"""Simulation front end: a :class:`~uvswarm.scenario.Scenario` in, a
:class:`~uvswarm.result.Result` out.

The C++ simulator (cpp/src/simulator.cpp) knows nothing of scenario files; this module
translates the Scenario dataclasses into its config dict, runs it with the GIL released and
wraps the arrays. Keyword overrides reach the settings a Scenario does not carry (sensing,
tracking, link and threat parameters, recording options): see :data:`OVERRIDE_KEYS`.
"""

from __future__ import annotations

import dataclasses
import logging
import math
import numbers
import warnings
from typing import Any, Dict, Mapping, Tuple

import numpy as np

from . import _core
from .predictions import OPTION_KEYS as PREDICTION_KEYS
from .predictions import PredictedTrajectories
from .result import Result, events_from_arrays
from .scenario import FaultsSpec, Scenario
from .scenario_io import PREDICTORS as SCENARIO_PREDICTORS

logger = logging.getLogger(__name__)

#: Top-level settings that may be overridden by keyword (value replaces the Scenario's).
_TOP_LEVEL = (
    "dt_s",
    "t_max_s",
    "goal_radius_m",
    "safety_margin_m",
    "horizon_s",
    "threat_sigma_scale",
    "threat_self_turning",
    "record_prediction_errors",
    "pred_err_horizons_s",
    "profile_phases",
    "thin_far_horizons",
    *PREDICTION_KEYS,
)

#: Sections of the C++ config and their keys (``section__key=value`` overrides).
_SECTIONS: Dict[str, Tuple[str, ...]] = {
    "zones": ("R1_m", "R2_m", "R3_m"),
    "threat": ("hysteresis_m",),
    "link": ("setup_time_s", "timeout_s"),
    "limits": ("v_min_mps", "v_max_mps", "a_min_mps2", "a_max_mps2", "omega_max_radps"),
    "comms": ("latency_s", "loss_prob"),
    "sensing": ("ranging_channel", "calibrate_to_zones", "bearing_sigma_rad", "noisy"),
    "tracking": (
        "q_jerk",
        "timeout_s",
        "init_vel_sigma_mps",
        "init_acc_sigma_mps2",
        "msg_pos_sigma_m",
        "msg_vel_sigma_mps",
        "max_msg_age_s",
        "ct_q_jerk",
        "q_omega",
        "init_omega_sigma_radps",
        "sojourn_ca_s",
        "sojourn_ct_s",
        "horizon_tau_acc_s",
        "horizon_tau_omega_s",
        "horizon_tau_uv_s",
        "max_future_s",
        "max_buffered",
        "gate_prob",
        "uv_restart_prob",
        "flag_after_failures",
        "unflag_after_passes",
    ),
    "faults": tuple(f.name for f in dataclasses.fields(FaultsSpec)),
    "intent": ("max_age_s", "pos_sigma_m", "q_dev_m2ps3"),
}

#: Neighbour predictors (docs/algorithm.md section 4.5) and the default: the best one measured
#: by bench/bench_prediction.py within R3 (docs §4.7, bench/results/prediction_issue8b.json:
#: "intent" in Scenario 1, Scenario 2 and the random field, "imm" — intent's fallback — in the
#: circle swap). The C++ SimConfig keeps "ca" as its struct default; every Python entry point
#: (simulate, CLI, reproduce, campaigns) passes this one.
PREDICTORS: Tuple[str, ...] = SCENARIO_PREDICTORS
DEFAULT_PREDICTOR = "intent"


def resolve_predictor(name: Any) -> str:
    """The predictor to run: ``name``, or :data:`DEFAULT_PREDICTOR` for None; ValueError
    naming the field otherwise."""
    if name is None:
        return DEFAULT_PREDICTOR
    if not isinstance(name, str) or name not in PREDICTORS:
        raise ValueError(f"predictor = {name!r} (allowed: {', '.join(PREDICTORS)})")
    return name

#: Short aliases for the most used section keys.
_ALIASES: Dict[str, Tuple[str, str]] = {
    "bearing_sigma_rad": ("sensing", "bearing_sigma_rad"),
    "noisy": ("sensing", "noisy"),
    "ranging_channel": ("sensing", "ranging_channel"),
    "latency_s": ("comms", "latency_s"),
    "loss_prob": ("comms", "loss_prob"),
    "hysteresis_m": ("threat", "hysteresis_m"),
    "link_setup_time_s": ("link", "setup_time_s"),
    "q_jerk": ("tracking", "q_jerk"),
}

#: Every keyword accepted by :func:`simulate` besides scenario/planner/seed/threads.
OVERRIDE_KEYS: Tuple[str, ...] = tuple(
    list(_TOP_LEVEL)
    + ["bounds_m", "planner_params", "predictor"]
    + sorted(_ALIASES)
    + [f"{s}__{k}" for s, keys in _SECTIONS.items() for k in keys]
)


def auto_bounds(scenario: Scenario) -> Tuple[float, float, float, float]:
    """Workspace (xmin, ymin, xmax, ymax) around starts, goals and obstacles, padded by
    max(10 m, 25 % of the larger span)."""
    pts = [d.start_m for d in scenario.drones] + [d.goal_m for d in scenario.drones]
    for c in scenario.circles:
        x, y = c.center_m
        pts += [(x - c.radius_m, y - c.radius_m), (x + c.radius_m, y + c.radius_m)]
    for p in scenario.polygons:
        pts += list(p.vertices_m)
    a = np.asarray(pts, dtype=float)
    lo, hi = a.min(axis=0), a.max(axis=0)
    pad = max(10.0, 0.25 * float(np.max(hi - lo)))
    return (float(lo[0] - pad), float(lo[1] - pad), float(hi[0] + pad), float(hi[1] + pad))


#: Overrides that change a Scenario field (applied to the Scenario stored in the Result).
_SCENARIO_TOP = ("dt_s", "t_max_s", "goal_radius_m", "safety_margin_m", "horizon_s", "bounds_m",
                 "predictor")
_SCENARIO_NESTED: Dict[str, Tuple[str, str]] = {
    "latency_s": ("comms", "latency_s"),
    "loss_prob": ("comms", "loss_prob"),
    "comms__latency_s": ("comms", "latency_s"),
    "comms__loss_prob": ("comms", "loss_prob"),
    **{f"zones__{k}": ("fence", k) for k in _SECTIONS["zones"]},
    **{f"limits__{k}": ("limits", k) for k in _SECTIONS["limits"]},
    **{f"faults__{k}": ("faults", k) for k in _SECTIONS["faults"]},
}


def effective_scenario(
    scenario: Scenario, planner: str, overrides: Mapping[str, Any]
) -> Tuple[Scenario, Dict[str, Any]]:
    """Splits the overrides: those naming a Scenario field (timing, bounds, comms, fence,
    limits, ``planner_params``) are applied to a copy of the scenario, so the Result records
    what actually ran; the rest (sensing, tracking, link, threat, recording) is returned."""
    if not isinstance(scenario, Scenario):
        raise TypeError(f"scenario must be a uvswarm.scenario.Scenario, got {type(scenario)!r}")
    unknown = sorted(set(overrides) - set(OVERRIDE_KEYS))
    if unknown:
        raise ValueError(
            f"unknown simulate() override(s) {unknown} (allowed: {', '.join(OVERRIDE_KEYS)})"
        )
    rest = dict(overrides)
    top = {k: rest.pop(k) for k in _SCENARIO_TOP if k in rest}
    nested: Dict[str, Dict[str, Any]] = {}
    for key in [k for k in rest if k in _SCENARIO_NESTED]:
        spec, name = _SCENARIO_NESTED[key]
        nested.setdefault(spec, {})[name] = rest.pop(key)
    replaced: Dict[str, Any] = {
        spec: dataclasses.replace(getattr(scenario, spec), **kv) for spec, kv in nested.items()
    }
    extra = rest.pop("planner_params", None)
    if extra is not None:
        if not isinstance(extra, Mapping):
            raise ValueError(f"planner_params must be a mapping name -> value, got {extra!r}")
        params = {k: dict(v) for k, v in scenario.planner_params.items()}
        params.setdefault(planner, {}).update(extra)
        replaced["planner_params"] = params
    if top.get("bounds_m") is not None:
        top["bounds_m"] = tuple(top["bounds_m"])
    if "predictor" in top:
        resolve_predictor(top["predictor"])
    return dataclasses.replace(scenario, **top, **replaced), rest


def scenario_config(
    scenario: Scenario, planner: str = "uavf", seed: int = 0, threads: int = 1, **overrides: Any
) -> Dict[str, Any]:
    """The C++ config dict for one run (validated by the C++ side when run)."""
    scenario, overrides = effective_scenario(scenario, planner, overrides)
    if not isinstance(planner, str):
        raise ValueError(f"planner must be a string, got {planner!r}")
    if isinstance(seed, bool) or not isinstance(seed, numbers.Integral) or not 0 <= seed < 2**64:
        raise ValueError(f"seed = {seed!r} (allowed: an integer in [0, 2**64))")
    if isinstance(threads, bool) or not isinstance(threads, numbers.Integral) or threads < 1:
        raise ValueError(f"threads = {threads!r} (allowed: an integer >= 1)")
    s = scenario
    cfg: Dict[str, Any] = {
        "drones": [
            {
                "id": int(d.id),
                "start_m": tuple(map(float, d.start_m)),
                "goal_m": tuple(map(float, d.goal_m)),
                "heading0_rad": float(d.heading_rad),
                "v0_mps": float(d.speed_mps),
                "radius_m": float(d.radius_m),
                "cooperative": bool(d.cooperative),
                "transceiver_fault": str(d.transceiver_fault),
                "adversary": str(d.adversary),
            }
            for d in s.drones
        ],
        "circles": [
            {"center_m": tuple(map(float, c.center_m)), "radius_m": float(c.radius_m)}
            for c in s.circles
        ],
        "polygons": [[tuple(map(float, v)) for v in p.vertices_m] for p in s.polygons],
        "dt_s": float(s.dt_s),
        "t_max_s": float(s.t_max_s),
        "goal_radius_m": float(s.goal_radius_m),
        "safety_margin_m": float(s.safety_margin_m),
        "horizon_s": float(s.horizon_s),
        "zones": {"R1_m": s.fence.R1_m, "R2_m": s.fence.R2_m, "R3_m": s.fence.R3_m},
        "limits": {k: float(getattr(s.limits, k)) for k in _SECTIONS["limits"]},
        "comms": {"latency_s": float(s.comms.latency_s), "loss_prob": float(s.comms.loss_prob)},
        "faults": {f.name: getattr(s.faults, f.name) for f in dataclasses.fields(s.faults)},
        "planner": planner,
        "predictor": resolve_predictor(s.predictor),
        "planner_params": {k: float(v) for k, v in dict(s.planner_params.get(planner, {})).items()},
        "seed": int(seed),
        "threads": int(threads),
    }
    bounds = auto_bounds(s) if s.bounds_m is None else tuple(float(b) for b in s.bounds_m)
    if len(bounds) != 4:
        raise ValueError(f"bounds_m = {bounds!r} (allowed: (xmin, ymin, xmax, ymax))")
    cfg["bounds_min_m"], cfg["bounds_max_m"] = bounds[:2], bounds[2:]
    for key, value in overrides.items():
        if key in _TOP_LEVEL:
            cfg[key] = value
            continue
        section, name = _ALIASES[key] if key in _ALIASES else key.split("__", 1)
        cfg.setdefault(section, {})[name] = value
    return cfg


def simulate(
    scenario: Scenario, planner: str = "uavf", seed: int = 0, threads: int = 1, **overrides: Any
) -> Result:
    """Runs one encounter and returns its :class:`Result`.

    Args:
        scenario: drones, obstacles and run settings.
        planner: "uavf" (default), "vfh_plus", "vfh_star" or "orca"; the scenario's
            ``planner_params[planner]`` are applied, then ``planner_params=`` overrides.
        seed: run seed; every random draw comes from (seed, drone id, step), so a run replays
            exactly and does not depend on drone order or ``threads``.
        threads: worker threads over drones inside a step.
        **overrides: see :data:`OVERRIDE_KEYS`, e.g. ``bearing_sigma_rad=0.02``,
            ``latency_s=0.2``, ``tracking__q_jerk=2.0``, ``record_prediction_errors=False``,
            ``record_predictions_every=5`` (keep the planners' neighbour predictions every 5th
            step in ``Result.predictions``; ``record_predictions_samples``,
            ``record_predictions_max_mb``: see :mod:`uvswarm.predictions`).

    Raises:
        ValueError: for any bad value (the message names the field), TypeError for a
            scenario that is not a Scenario.
    """
    ran, options = effective_scenario(scenario, planner, overrides)
    cfg = scenario_config(ran, planner, seed, threads, **options)
    raw = _core.run_simulation(cfg)
    t_end = float(raw["t_end_s"])
    logger.info(
        "simulated %s with %s (seed %d): %d drones, %.1f s simulated in %.3f s wall",
        ran.name, planner, seed, len(ran.drones), t_end, raw["wall_time_s"],
    )
    if not math.isfinite(t_end):
        raise RuntimeError("simulator returned a non-finite end time")
    predictions = None
    if "predictions" in raw:
        predictions = PredictedTrajectories.from_raw(raw["predictions"])
    if predictions is not None and predictions.truncated:
        warnings.warn(
            f"record_predictions_max_mb = {options.get('record_predictions_max_mb', 256.0)} MiB "
            f"reached: predictions recorded only before t = {predictions.truncated_at_s:g} s "
            "(Result.predictions.truncated_at_s)", RuntimeWarning, stacklevel=2)
    return Result(
        scenario=ran,
        options=options,
        planner=planner,
        seed=int(seed),
        t_s=np.asarray(raw["t_s"], dtype=float),
        p_m=np.asarray(raw["p_m"], dtype=float),
        heading_rad=np.asarray(raw["heading_rad"], dtype=float),
        v_mps=np.asarray(raw["v_mps"], dtype=float),
        omega_radps=np.asarray(raw["omega_radps"], dtype=float),
        threat=np.asarray(raw["threat"], dtype=np.int8),
        status=np.asarray(raw["status"], dtype=np.int8),
        plan_time_us=np.asarray(raw["plan_time_us"], dtype=float),
        active=np.asarray(raw["active"]).astype(bool),
        arrived_s=np.asarray(raw["arrived_s"], dtype=float),
        radius_m=np.asarray(raw["radius_m"], dtype=float),
        goal_m=np.asarray(raw["goal_m"], dtype=float),
        ids=np.asarray(raw["ids"], dtype=np.int64),
        events=events_from_arrays(
            raw["event_t_s"], raw["event_drone"], raw["event_other"], raw["event_kind"],
            raw["event_value"],
        ),
        pred_err=np.asarray(raw["pred_err"], dtype=float),
        pred_err_horizon=np.asarray(raw["pred_err_horizon"], dtype=float),
        wall_time_s=float(raw["wall_time_s"]),
        predictions=predictions,
        intent_log=np.asarray(raw["intent_log"], dtype=float) if "intent_log" in raw else None,
    )
