"""Scenario description: the drones, static obstacles and run settings of one encounter.

Plain frozen dataclasses (the contract between scenario files, the simulator front end and the
reports). Loading and strict validation of TOML files live in :mod:`uvswarm.scenario_io`;
built-in scenarios in :mod:`uvswarm.builtins`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Mapping, Tuple

Point = Tuple[float, float]


@dataclass(frozen=True)
class DroneSpec:
    """One drone: stable id, start and goal [m], initial heading [rad] and speed [m/s]."""

    id: int
    start_m: Point
    goal_m: Point
    heading_rad: float = math.pi / 2  # seed: initial heading pi/2
    speed_mps: float = 0.0
    radius_m: float = 0.5
    cooperative: bool = True  # False: a non-cooperative intruder (no broadcast, flies straight)
    # failed transceiver: "none" | "no_broadcast" | "no_ranging" | "unrangeable"
    transceiver_fault: str = "none"
    # adversarial broadcasts: "none" | "forge" | "replay" | "future" | "outsider"
    adversary: str = "none"


@dataclass(frozen=True)
class CircleSpec:
    center_m: Point
    radius_m: float


@dataclass(frozen=True)
class PolygonSpec:
    vertices_m: Tuple[Point, ...]


@dataclass(frozen=True)
class FenceSpec:
    """Virtual-fence radii R1 < R2 < R3 [m] (seed: link establishment, communication, warning)."""

    R1_m: float = 10.0
    R2_m: float = 30.0
    R3_m: float = 60.0


@dataclass(frozen=True)
class LimitsSpec:
    """Kinematic limits (seed table): v in (0, 10) m/s, a in (-6, 6) m/s², |omega| <= 4 rad/s."""

    v_min_mps: float = 0.0
    v_max_mps: float = 10.0
    a_min_mps2: float = -6.0
    a_max_mps2: float = 6.0
    omega_max_radps: float = 4.0


@dataclass(frozen=True)
class CommsSpec:
    """State-message link over lambda2: latency [s] and independent loss probability."""

    latency_s: float = 0.0
    loss_prob: float = 0.0


TRANSCEIVER_FAULTS = ("none", "no_broadcast", "no_ranging", "unrangeable")
ADVERSARIES = ("none", "forge", "replay", "future", "outsider")
BLIND_POLICIES = ("hold", "messages")


@dataclass(frozen=True)
class FaultsSpec:
    """Fault / attack injection and the degraded mode (docs/threat-model.md): message
    authentication, seeded link drop-outs, UV ranging bias, margins and speed when degraded,
    and the adversaries' parameters."""

    authenticate: bool = True
    dropout_prob: float = 0.0  # per link and slot of dropout_duration_s
    dropout_duration_s: float = 1.0
    range_bias_m: float = 0.0
    range_bias_sigma_m: float = 0.0  # per observer, drawn once from the run seed
    uv_only_margin_m: float = 0.5
    degraded_speed_factor: float = 0.7
    # own ranging failed: "hold" (brake to rest) or "messages" (closed airspace only; docs 7b)
    blind_policy: str = "hold"
    forge_offset_m: float = 15.0
    replay_lag_s: float = 2.0
    future_offset_s: float = 1000.0


@dataclass(frozen=True)
class Scenario:
    name: str
    drones: Tuple[DroneSpec, ...]
    description: str = ""
    circles: Tuple[CircleSpec, ...] = ()
    polygons: Tuple[PolygonSpec, ...] = ()
    dt_s: float = 0.1
    t_max_s: float = 120.0
    goal_radius_m: float = 1.0
    safety_margin_m: float = 0.5  # r_{r+s} = r_i + r_j + margin
    horizon_s: float = 3.0  # prediction / planning horizon
    fence: FenceSpec = field(default_factory=FenceSpec)
    limits: LimitsSpec = field(default_factory=LimitsSpec)
    comms: CommsSpec = field(default_factory=CommsSpec)
    faults: FaultsSpec = field(default_factory=FaultsSpec)
    # per-planner parameter overrides, e.g. {"uavf": {"mu1": 6.0}}
    planner_params: Mapping[str, Mapping[str, float]] = field(default_factory=dict)
    # workspace bounds (xmin, ymin, xmax, ymax) for the global planner; None = from geometry
    bounds_m: Tuple[float, float, float, float] | None = None
    # neighbour predictor "ca" | "ct" | "imm" | "intent"; None = uvswarm.simulate.DEFAULT_PREDICTOR
    predictor: str | None = None
