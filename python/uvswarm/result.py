"""The record of one simulation run: numpy arrays per step and drone, events, prediction errors.

:class:`Result` is the contract between the simulator front end (:func:`uvswarm.simulate`) and
the metrics, reports and plots. Arrays are indexed ``[step, drone]`` with drones in scenario
order (``ids[i]`` is the stable id of column ``i``). Row ``k`` holds the true state at
``t_s[k] = k·dt`` and the decision taken at that instant; the last row is the final state with
no decision (``status`` -1, ``plan_time_us`` NaN). See docs/algorithm.md, section 7.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Dict, List, Optional, Union

import numpy as np

from .predictions import PredictedTrajectories
from .scenario import (
    CircleSpec,
    CommsSpec,
    DroneSpec,
    FaultsSpec,
    FenceSpec,
    LimitsSpec,
    PolygonSpec,
    Scenario,
)

#: Event kinds in the order of the C++ enum uvswarm::EventKind.
EVENT_KINDS = ("threat", "replan", "near_miss", "collision", "obstacle_collision", "arrived")

#: Columns of ``Result.pred_err`` and ``Result.pred_err_horizon``.
PRED_ERR_COLUMNS = ("t_s", "observer", "target", "err_dist_m", "err_vel_mps", "err_acc_mps2")
PRED_ERR_HORIZON_COLUMNS = ("t_s", "observer", "target", "horizon_s", "err_dist_m")

_ARRAYS = (
    "t_s",
    "p_m",
    "heading_rad",
    "v_mps",
    "omega_radps",
    "threat",
    "status",
    "plan_time_us",
    "active",
    "arrived_s",
    "radius_m",
    "goal_m",
    "ids",
    "pred_err",
    "pred_err_horizon",
)


@dataclass
class Result:
    """One run. Shapes: T samples, N drones, K / K2 error rows.

    Attributes:
        scenario: the Scenario that was simulated.
        planner: planner name ("uavf", "vfh_plus", "vfh_star").
        seed: run seed.
        t_s: (T,) sample times [s], t_s[k] = k·dt.
        p_m: (T, N, 2) true positions [m].
        heading_rad: (T, N) headings [rad].
        v_mps: (T, N) speed at t (held over the step ending at t) [m/s].
        omega_radps: (T, N) turn rate at t (same convention) [rad/s].
        threat: (T, N) int8, maximum threat state over the drone's neighbours at t
            (0 safe, 1 potential danger, 2 emergency).
        status: (T, N) int8 PlanStatus of the decision at t (0 ok, 1 no feasible candidate,
            2 emergency stop, 3 goal reached), -1 when no decision (arrived, non-cooperative,
            final sample).
        plan_time_us: (T, N) thread CPU time of the planner call [µs] (not wall time, so
            preemption by other processes does not count), NaN when not planning.
        active: (T, N) bool, True until the drone has arrived (arrived drones land and leave
            the sensing picture).
        arrived_s: (N,) arrival time [s], NaN = never.
        radius_m: (N,) body radii [m].
        goal_m: (N, 2) goals [m].
        ids: (N,) stable drone ids.
        events: list of dicts with keys t_s, drone, other, kind, value (kind in EVENT_KINDS;
            value: new threat state / 1 / centre distance / signed distance / travel time).
        pred_err: (K, 6) [t_s, observer, target, err_dist_m, err_vel_mps, err_acc_mps2]:
            each observer's UKF estimate of each tracked neighbour at t vs the truth at t.
        pred_err_horizon: (K2, 5) [t_s, observer, target, horizon_s, err_dist_m]: the
            position predicted horizon_s ago for time t vs the truth at t.
        wall_time_s: wall time of the C++ run [s].
        predictions: the neighbour trajectories the planners used
            (:class:`uvswarm.predictions.PredictedTrajectories`), None unless recorded
            (``simulate(..., record_predictions_every=k)``).
        intent_log: (T, N, 10) the intent each cooperative drone flies from t — t_s, v_mps,
            omega_radps, turn_s, t_v_s, v_target_mps, accel_mps2, omega0_radps,
            turn_accel_radps2, 1 — NaN rows when none; only with ``pred_err_horizons_s``
            (the perfect-intent floor, docs/algorithm.md §4.8); else None.
        options: the simulate() overrides that are not Scenario fields (sensing, tracking,
            link, threat, recording), so the run can be replayed exactly.
    """

    scenario: Scenario
    planner: str
    seed: int
    t_s: np.ndarray
    p_m: np.ndarray
    heading_rad: np.ndarray
    v_mps: np.ndarray
    omega_radps: np.ndarray
    threat: np.ndarray
    status: np.ndarray
    plan_time_us: np.ndarray
    active: np.ndarray
    arrived_s: np.ndarray
    radius_m: np.ndarray
    goal_m: np.ndarray
    ids: np.ndarray
    events: List[Dict[str, Any]] = field(default_factory=list)
    pred_err: np.ndarray = field(default_factory=lambda: np.zeros((0, 6)))
    pred_err_horizon: np.ndarray = field(default_factory=lambda: np.zeros((0, 5)))
    wall_time_s: float = 0.0
    options: Dict[str, Any] = field(default_factory=dict)
    predictions: Optional[PredictedTrajectories] = None
    intent_log: Optional[np.ndarray] = None

    # ------------------------------------------------------------------ derived
    @property
    def n_drones(self) -> int:
        return int(self.ids.shape[0])

    @property
    def n_samples(self) -> int:
        return int(self.t_s.shape[0])

    @property
    def dt_s(self) -> float:
        return float(self.scenario.dt_s)

    @property
    def all_arrived(self) -> bool:
        return bool(np.all(np.isfinite(self.arrived_s)))

    def events_of(self, kind: str) -> List[Dict[str, Any]]:
        """Events of one kind (ValueError for an unknown kind)."""
        if kind not in EVENT_KINDS:
            raise ValueError(f"kind = {kind!r} (allowed: {', '.join(EVENT_KINDS)})")
        return [e for e in self.events if e["kind"] == kind]

    def index_of(self, drone_id: int) -> int:
        """Column of drone `drone_id` (ValueError if absent)."""
        hits = np.flatnonzero(self.ids == drone_id)
        if hits.size != 1:
            raise ValueError(f"drone id {drone_id} is not in this result")
        return int(hits[0])

    # ------------------------------------------------------------------ io
    def to_npz(self, path: Union[str, Path]) -> None:
        """Writes every field to a compressed .npz (scenario and events as JSON)."""
        arrays = {name: getattr(self, name) for name in _ARRAYS}
        ev = self.events
        arrays["event_t_s"] = np.array([e["t_s"] for e in ev], dtype=float)
        arrays["event_drone"] = np.array([e["drone"] for e in ev], dtype=np.int64)
        arrays["event_other"] = np.array([e["other"] for e in ev], dtype=np.int64)
        arrays["event_kind"] = np.array([EVENT_KINDS.index(e["kind"]) for e in ev], dtype=np.int8)
        arrays["event_value"] = np.array([e["value"] for e in ev], dtype=float)
        meta = {
            "planner": self.planner,
            "seed": int(self.seed),
            "wall_time_s": float(self.wall_time_s),
            "options": self.options,
            "scenario": scenario_to_dict(self.scenario),
        }
        arrays["meta_json"] = np.array(json.dumps(meta, default=_json_default))
        if self.predictions is not None:
            arrays.update(self.predictions.to_arrays())
        if self.intent_log is not None:
            arrays["intent_log"] = self.intent_log
        np.savez_compressed(path, **arrays)

    @classmethod
    def from_npz(cls, path: Union[str, Path]) -> "Result":
        """Reads a file written by :meth:`to_npz`."""
        with np.load(path, allow_pickle=False) as z:
            meta = json.loads(str(z["meta_json"]))
            arrays = {name: z[name] for name in _ARRAYS}
            events = events_from_arrays(
                z["event_t_s"], z["event_drone"], z["event_other"], z["event_kind"],
                z["event_value"],
            )
            predictions = PredictedTrajectories.from_arrays(z)  # None in older files
            intent_log = z["intent_log"] if "intent_log" in z.files else None
        return cls(
            scenario=scenario_from_dict(meta["scenario"]),
            planner=meta["planner"],
            seed=int(meta["seed"]),
            events=events,
            wall_time_s=float(meta["wall_time_s"]),
            options=dict(meta.get("options", {})),
            predictions=predictions,
            intent_log=intent_log,
            **arrays,
        )


def _json_default(o: Any) -> Any:
    """numpy scalars and arrays in options -> plain JSON values."""
    if hasattr(o, "tolist"):
        return o.tolist()
    raise TypeError(f"cannot store {type(o).__name__} in a result file")


def events_from_arrays(t_s, drone, other, kind, value) -> List[Dict[str, Any]]:
    """Event dicts from parallel arrays (kind as index into EVENT_KINDS)."""
    return [
        {
            "t_s": float(t),
            "drone": int(d),
            "other": int(o),
            "kind": EVENT_KINDS[int(k)],
            "value": float(v),
        }
        for t, d, o, k, v in zip(t_s, drone, other, kind, value)
    ]


# ---------------------------------------------------------------------- scenario <-> JSON
def scenario_to_dict(s: Scenario) -> Dict[str, Any]:
    """A JSON-ready dict of a Scenario (inverse: :func:`scenario_from_dict`)."""
    d = asdict(s)
    d["planner_params"] = {k: dict(v) for k, v in s.planner_params.items()}
    return d


def _pt(p) -> tuple:
    return (float(p[0]), float(p[1]))


def scenario_from_dict(d: Dict[str, Any]) -> Scenario:
    """Rebuilds the frozen Scenario dataclasses from :func:`scenario_to_dict` output."""
    drones = tuple(
        DroneSpec(**{**x, "start_m": _pt(x["start_m"]), "goal_m": _pt(x["goal_m"])})
        for x in d["drones"]
    )
    circles = tuple(
        CircleSpec(center_m=_pt(c["center_m"]), radius_m=c["radius_m"]) for c in d["circles"]
    )
    polygons = tuple(
        PolygonSpec(vertices_m=tuple(_pt(v) for v in p["vertices_m"])) for p in d["polygons"]
    )
    bounds = d.get("bounds_m")
    rest = {
        k: v
        for k, v in d.items()
        if k not in ("drones", "circles", "polygons", "fence", "limits", "comms", "faults",
                     "bounds_m")
    }
    return Scenario(
        **rest,
        drones=drones,
        circles=circles,
        polygons=polygons,
        fence=FenceSpec(**d["fence"]),
        limits=LimitsSpec(**d["limits"]),
        comms=CommsSpec(**d["comms"]),
        faults=FaultsSpec(**d.get("faults", {})),  # absent in files written before faults
        bounds_m=None if bounds is None else tuple(float(b) for b in bounds),
    )
