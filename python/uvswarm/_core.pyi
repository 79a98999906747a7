"""
uvswarm C++ core: UV channel and ranging, virtual fence, UKF, planners, simulator
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import typing
__all__: list[str] = ['Atmosphere', 'AuthCounts', 'BoundingCircle', 'CaUkf2D', 'CaUkf3D', 'ChannelModel', 'ChannelParams', 'ChannelSet', 'CircleObstacle', 'ClosestApproach', 'CtraUkf', 'CtrvUkf', 'DroneState', 'EVENT_KINDS', 'GlobalPathParams', 'Imm', 'Intent', 'KinematicLimits', 'LinkParams', 'LinkState', 'LinkStateMachine', 'MessageVerifier', 'NeighbourTrack', 'NlosGeometry', 'Obstacles', 'PAYLOAD_BYTES', 'PREDICTORS', 'ParamInfo', 'PlanDiagnostics', 'PlanInput', 'PlanOutput', 'PlanStatus', 'Planner', 'PlannerMemory', 'PolygonObstacle', 'PredictedTrajectory', 'RangeBearingMeasurement', 'RangeEstimate', 'RejectionCounts', 'SampledPath', 'SetupInput', 'SignedStateMessage', 'SpatialGrid', 'StateMessage', 'SweepBackend', 'ThreatParams', 'ThreatState', 'TrackEstimate', 'TrackEventCounts', 'TrackManager', 'TrackManagerParams', 'WIRE_BYTES', 'Zone', 'ZoneRadii', 'arc_step', 'arc_step_exact', 'assess_threat', 'bounding_circle', 'ca_Q', 'ca_linear_predict', 'ca_linear_update_state', 'ca_phi', 'ca_position_horizon', 'canonical_payload', 'classify_zone', 'closest_approach', 'closest_approach_lower_bound', 'compute_mac', 'ctra_Q', 'ctra_fx', 'ctrv_Q', 'ctrv_fx', 'derive_swarm_key', 'detection_range_m', 'envelope_closest_approach_lower_bound', 'expected_signal_counts', 'extrapolate_arc', 'extrapolate_constant_acceleration', 'first_contact_time', 'first_obstacle_contact_time', 'imm_prediction_envelope', 'make_planner', 'may_overlap', 'measure_range', 'mode_Q', 'mode_fx', 'mode_transition', 'orca_velocity', 'path_is_clear', 'phase_function', 'plan_global_path', 'planner_names', 'predict_along_intent', 'pt_for_detection_range_W', 'range_from_counts', 'range_from_power', 'range_from_power_numeric', 'received_power', 'run_simulation', 'saturate_command', 'seed_form_range', 'sign_message', 'to_sampled_path', 'turn_duration_s', 'turn_track_trajectory', 'validate_sim_config', 'wrap_angle', 'zone_radii_from_channels']
class DroneState:
    """
    Planar drone state in the inertial frame {E}.
    """
    def __init__(self, **kwargs) -> None:
        """
        Construct from keyword arguments (unknown keywords raise ValueError).
        """
    def __repr__(self) -> str:
        ...
    def velocity(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @property
    def heading_rad(self) -> float:
        ...
    @heading_rad.setter
    def heading_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def omega_radps(self) -> float:
        ...
    @omega_radps.setter
    def omega_radps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def p_m(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @p_m.setter
    def p_m(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def v_mps(self) -> float:
        ...
    @v_mps.setter
    def v_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class KinematicLimits:
    """
    Seed limits: v (0, 10) m/s, a (-6, 6) m/s², |omega| <= 4 rad/s.
    """
    def __init__(self, **kwargs) -> None:
        """
        Construct from keyword arguments (unknown keywords raise ValueError).
        """
    def validate(self) -> None:
        ...
    @property
    def a_max_mps2(self) -> float:
        ...
    @a_max_mps2.setter
    def a_max_mps2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def a_min_mps2(self) -> float:
        ...
    @a_min_mps2.setter
    def a_min_mps2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def omega_max_radps(self) -> float:
        ...
    @omega_max_radps.setter
    def omega_max_radps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_max_mps(self) -> float:
        ...
    @v_max_mps.setter
    def v_max_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_min_mps(self) -> float:
        ...
    @v_min_mps.setter
    def v_min_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class CircleObstacle:
    @typing.overload
    def __init__(self, **kwargs) -> None:
        """
        Construct from keyword arguments (unknown keywords raise ValueError).
        """
    @typing.overload
    def __init__(self, center_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], radius_m: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def center_m(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @center_m.setter
    def center_m(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def radius_m(self) -> float:
        ...
    @radius_m.setter
    def radius_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class PolygonObstacle:
    def __init__(self, vertices_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> None:
        ...
    @property
    def vertices_m(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @vertices_m.setter
    def vertices_m(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> None:
        ...
class Obstacles:
    """
    Static obstacles: circles and simple polygons.
    """
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, circles: collections.abc.Sequence[CircleObstacle] = [], polygons: collections.abc.Sequence[PolygonObstacle] = []) -> None:
        ...
    def closest_point(self, p_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    def empty(self) -> bool:
        ...
    def signed_distance(self, p_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> float:
        ...
    def validate(self) -> None:
        ...
    @property
    def circles(self) -> list[CircleObstacle]:
        ...
    @circles.setter
    def circles(self, arg0: collections.abc.Sequence[CircleObstacle]) -> None:
        ...
    @property
    def polygons(self) -> list[PolygonObstacle]:
        ...
    @polygons.setter
    def polygons(self, arg0: collections.abc.Sequence[PolygonObstacle]) -> None:
        ...
class PredictedTrajectory:
    """
    Predicted means (n, 2) and covariances (n, 2, 2) at t0 + k·dt.
    """
    def __init__(self) -> None:
        ...
    def __len__(self) -> int:
        ...
    def horizon_s(self) -> float:
        ...
    def position_at(self, t_s: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    def sigma_radius_m(self, k: typing.SupportsInt | typing.SupportsIndex) -> float:
        ...
    @property
    def cov_m2(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @cov_m2.setter
    def cov_m2(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> None:
        ...
    @property
    def dt_s(self) -> float:
        ...
    @dt_s.setter
    def dt_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mean_m(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @mean_m.setter
    def mean_m(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> None:
        ...
    @property
    def t0_s(self) -> float:
        ...
    @t0_s.setter
    def t0_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class ChannelModel:
    """
    Members:
    
      LOS
    
      NLOS
    """
    LOS: typing.ClassVar[ChannelModel]
    NLOS: typing.ClassVar[ChannelModel]
    __members__: typing.ClassVar[dict[str, ChannelModel]]
    @typing.overload
    def __eq__(self, other: ChannelModel) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: ChannelModel) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class Atmosphere:
    """
    Extinction Ke = Ka + Kr + Km [1/m] and phase-function parameters.
    """
    def __init__(self, **kwargs) -> None:
        """
        Construct from keyword arguments (unknown keywords raise ValueError).
        """
    def validate(self) -> None:
        ...
    @property
    def Ka_per_m(self) -> float:
        ...
    @Ka_per_m.setter
    def Ka_per_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def Ke_per_m(self) -> float:
        ...
    @property
    def Km_per_m(self) -> float:
        ...
    @Km_per_m.setter
    def Km_per_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def Kr_per_m(self) -> float:
        ...
    @Kr_per_m.setter
    def Kr_per_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def Ks_per_m(self) -> float:
        ...
    @property
    def f(self) -> float:
        ...
    @f.setter
    def f(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def g(self) -> float:
        ...
    @g.setter
    def g(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gamma(self) -> float:
        ...
    @gamma.setter
    def gamma(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class NlosGeometry:
    """
    Single-scatter NLOS geometry (elevations, beam, FOV, exponent).
    """
    def __init__(self, **kwargs) -> None:
        """
        Construct from keyword arguments (unknown keywords raise ValueError).
        """
    def validate(self) -> None:
        ...
    @property
    def alpha(self) -> float:
        ...
    @alpha.setter
    def alpha(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def phi_r_rad(self) -> float:
        ...
    @phi_r_rad.setter
    def phi_r_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def phi_t_rad(self) -> float:
        ...
    @phi_t_rad.setter
    def phi_t_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def theta_r_rad(self) -> float:
        ...
    @theta_r_rad.setter
    def theta_r_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def theta_t_rad(self) -> float:
        ...
    @theta_t_rad.setter
    def theta_t_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class ChannelParams:
    """
    One UV wavelength channel: transmitter, atmosphere, detector.
    """
    atmosphere: Atmosphere
    model: ChannelModel
    name: str
    nlos: NlosGeometry
    def __init__(self, **kwargs) -> None:
        """
        Construct from keyword arguments (unknown keywords raise ValueError).
        """
    def validate(self) -> None:
        ...
    @property
    def Ar_m2(self) -> float:
        ...
    @Ar_m2.setter
    def Ar_m2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def Pt_W(self) -> float:
        ...
    @Pt_W.setter
    def Pt_W(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def T_int_s(self) -> float:
        ...
    @T_int_s.setter
    def T_int_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def amplitude_A(self) -> float:
        ...
    @property
    def dark_rate_cps(self) -> float:
        ...
    @dark_rate_cps.setter
    def dark_rate_cps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def decay_B_per_m(self) -> float:
        ...
    @property
    def eta(self) -> float:
        ...
    @eta.setter
    def eta(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def exponent_alpha(self) -> float:
        ...
    @property
    def photon_energy_J(self) -> float:
        ...
    @property
    def power_jitter_rel(self) -> float:
        ...
    @power_jitter_rel.setter
    def power_jitter_rel(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def psi_rad(self) -> float:
        ...
    @psi_rad.setter
    def psi_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def threshold_counts(self) -> float:
        ...
    @threshold_counts.setter
    def threshold_counts(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def wavelength_nm(self) -> float:
        ...
    @wavelength_nm.setter
    def wavelength_nm(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class ChannelSet:
    """
    The fence's channels lambda1 (R1), lambda2 (R2), lambda3 (R3).
    """
    lambda1: ChannelParams
    lambda2: ChannelParams
    lambda3: ChannelParams
    @staticmethod
    def defaults() -> ChannelSet:
        ...
    def __init__(self) -> None:
        ...
    def by_name(self, name: str) -> ChannelParams:
        ...
    def validate(self) -> None:
        ...
class RangeEstimate:
    def __init__(self) -> None:
        ...
    @property
    def counts(self) -> float:
        ...
    @property
    def detected(self) -> bool:
        ...
    @property
    def range_m(self) -> float:
        ...
    @property
    def sigma_m(self) -> float:
        ...
class ZoneRadii:
    """
    Fence radii R1 < R2 < R3 [m].
    """
    def __init__(self, **kwargs) -> None:
        """
        Construct from keyword arguments (unknown keywords raise ValueError).
        """
    def validate(self) -> None:
        ...
    @property
    def R1_m(self) -> float:
        ...
    @R1_m.setter
    def R1_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def R2_m(self) -> float:
        ...
    @R2_m.setter
    def R2_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def R3_m(self) -> float:
        ...
    @R3_m.setter
    def R3_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Zone:
    """
    Members:
    
      Critical
    
      Communication
    
      Warning
    
      OutOfRange
    """
    Communication: typing.ClassVar[Zone]
    Critical: typing.ClassVar[Zone]
    OutOfRange: typing.ClassVar[Zone]
    Warning: typing.ClassVar[Zone]
    __members__: typing.ClassVar[dict[str, Zone]]
    @typing.overload
    def __eq__(self, other: Zone) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: Zone) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class ThreatState:
    """
    Members:
    
      Safe
    
      PotentialDanger
    
      Emergency
    """
    Emergency: typing.ClassVar[ThreatState]
    PotentialDanger: typing.ClassVar[ThreatState]
    Safe: typing.ClassVar[ThreatState]
    __members__: typing.ClassVar[dict[str, ThreatState]]
    @typing.overload
    def __eq__(self, other: ThreatState) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: ThreatState) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class ClosestApproach:
    diverging: bool
    def __init__(self) -> None:
        ...
    @property
    def d_min_m(self) -> float:
        ...
    @d_min_m.setter
    def d_min_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def d_now_m(self) -> float:
        ...
    @d_now_m.setter
    def d_now_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def range_rate_mps(self) -> float:
        ...
    @range_rate_mps.setter
    def range_rate_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def t_min_s(self) -> float:
        ...
    @t_min_s.setter
    def t_min_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class ThreatParams:
    def __init__(self, **kwargs) -> None:
        """
        Construct from keyword arguments (unknown keywords raise ValueError).
        """
    def validate(self) -> None:
        ...
    @property
    def hysteresis_m(self) -> float:
        ...
    @hysteresis_m.setter
    def hysteresis_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_opening_rate_mps(self) -> float:
        ...
    @min_opening_rate_mps.setter
    def min_opening_rate_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class LinkState:
    """
    Members:
    
      None_
    
      Detected
    
      LinkSetup
    
      Connected
    """
    Connected: typing.ClassVar[LinkState]
    Detected: typing.ClassVar[LinkState]
    LinkSetup: typing.ClassVar[LinkState]
    None_: typing.ClassVar[LinkState]
    __members__: typing.ClassVar[dict[str, LinkState]]
    @typing.overload
    def __eq__(self, other: LinkState) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: LinkState) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class LinkParams:
    def __init__(self, **kwargs) -> None:
        """
        Construct from keyword arguments (unknown keywords raise ValueError).
        """
    def validate(self) -> None:
        ...
    @property
    def setup_time_s(self) -> float:
        ...
    @setup_time_s.setter
    def setup_time_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def timeout_s(self) -> float:
        ...
    @timeout_s.setter
    def timeout_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class LinkStateMachine:
    def __init__(self) -> None:
        ...
    def can_exchange(self, zone: Zone) -> bool:
        ...
    def update(self, zone: Zone, t_s: typing.SupportsFloat | typing.SupportsIndex, params: LinkParams) -> LinkState:
        ...
    @property
    def since_s(self) -> float:
        ...
    @property
    def state(self) -> LinkState:
        ...
class Intent:
    """
    Announced plan: turn rate omega for turn_s from t_s, then straight; speed v in the period from t_v_s, then towards v_target by accel*dt per period (accel 0: v held); a ramped turn (turn_accel > 0) moves the turn rate from omega0 towards omega and back to 0 by turn_accel*dt per period.
    """
    def __init__(self, **kwargs) -> None:
        """
        Construct from keyword arguments (unknown keywords raise ValueError).
        """
    def speed_at_period(self, j: typing.SupportsInt | typing.SupportsIndex, dt_s: typing.SupportsFloat | typing.SupportsIndex) -> float:
        ...
    def omega_at_period(self, k: typing.SupportsInt | typing.SupportsIndex, dt_s: typing.SupportsFloat | typing.SupportsIndex) -> float:
        ...
    def validate(self) -> None:
        ...
    @property
    def accel_mps2(self) -> float:
        ...
    @accel_mps2.setter
    def accel_mps2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def omega0_radps(self) -> float:
        ...
    @omega0_radps.setter
    def omega0_radps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def omega_radps(self) -> float:
        ...
    @omega_radps.setter
    def omega_radps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def t_s(self) -> float:
        ...
    @t_s.setter
    def t_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def t_v_s(self) -> float:
        ...
    @t_v_s.setter
    def t_v_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def turn_accel_radps2(self) -> float:
        ...
    @turn_accel_radps2.setter
    def turn_accel_radps2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def turn_s(self) -> float:
        ...
    @turn_s.setter
    def turn_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_mps(self) -> float:
        ...
    @v_mps.setter
    def v_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_target_mps(self) -> float:
        ...
    @v_target_mps.setter
    def v_target_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class StateMessage:
    """
    Timestamped motion state broadcast over lambda2.
    """
    has_intent: bool
    intent: Intent
    def __init__(self, **kwargs) -> None:
        """
        Construct from keyword arguments (unknown keywords raise ValueError).
        """
    @property
    def a_mps2(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @a_mps2.setter
    def a_mps2(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def heading_rad(self) -> float:
        ...
    @heading_rad.setter
    def heading_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def p_m(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @p_m.setter
    def p_m(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def sender_id(self) -> int:
        ...
    @sender_id.setter
    def sender_id(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def timestamp_s(self) -> float:
        ...
    @timestamp_s.setter
    def timestamp_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_mps(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @v_mps.setter
    def v_mps(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
class CaUkf2D:
    """
    Constant-acceleration UKF (state [p, v, a], white-jerk Q of spectral density q) with Van der Merwe scaled sigma points. See docs/algorithm.md section 4.
    """
    def __init__(self, x0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], P0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], q: typing.SupportsFloat | typing.SupportsIndex, dt: typing.SupportsFloat | typing.SupportsIndex, alpha: typing.SupportsFloat | typing.SupportsIndex = 1.0, beta: typing.SupportsFloat | typing.SupportsIndex = 2.0, kappa: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def predict(self, dt: typing.Any = None) -> None:
        """
        Predict by dt [s] (default: the constructor's dt).
        """
    def run_filter(self, z: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], R: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], kind: str = 'position', observers: typing.Any = None, dt: typing.SupportsFloat | typing.SupportsIndex = 0.1, history: bool = True) -> tuple:
        """
        predict(dt) + update for each row of z, in C++ without the GIL. kind: 'position', 'range_bearing', 'state' or 'range'. Returns (xs, Ps) per step, or the final (x, P) when history=False. All-or-nothing: on an error the filter is unchanged.
        """
    def set_state(self, x: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], P: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> None:
        ...
    def update_position(self, z: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], R: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> float:
        """
        Position update; returns the NIS.
        """
    def update_range(self, range_m: typing.SupportsFloat | typing.SupportsIndex, var_m2: typing.SupportsFloat | typing.SupportsIndex, observer: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> float:
        ...
    def update_range_bearing(self, z: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], R: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], observer: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> float:
        """
        Range + bearing (2D) / range + azimuth + elevation (3D) update; returns the NIS.
        """
    def update_state(self, z: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], R: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> float:
        """
        Position + velocity update; returns the NIS.
        """
    @property
    def P(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def Wc(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def Wm(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def dt(self) -> float:
        ...
    @property
    def jitter_count(self) -> int:
        ...
    @property
    def q(self) -> float:
        ...
    @property
    def x(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
class CaUkf3D:
    """
    Constant-acceleration UKF (state [p, v, a], white-jerk Q of spectral density q) with Van der Merwe scaled sigma points. See docs/algorithm.md section 4.
    """
    def __init__(self, x0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], P0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], q: typing.SupportsFloat | typing.SupportsIndex, dt: typing.SupportsFloat | typing.SupportsIndex, alpha: typing.SupportsFloat | typing.SupportsIndex = 1.0, beta: typing.SupportsFloat | typing.SupportsIndex = 2.0, kappa: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def predict(self, dt: typing.Any = None) -> None:
        """
        Predict by dt [s] (default: the constructor's dt).
        """
    def run_filter(self, z: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], R: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], kind: str = 'position', observers: typing.Any = None, dt: typing.SupportsFloat | typing.SupportsIndex = 0.1, history: bool = True) -> tuple:
        """
        predict(dt) + update for each row of z, in C++ without the GIL. kind: 'position', 'range_bearing', 'state' or 'range'. Returns (xs, Ps) per step, or the final (x, P) when history=False. All-or-nothing: on an error the filter is unchanged.
        """
    def set_state(self, x: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], P: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> None:
        ...
    def update_position(self, z: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], R: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> float:
        """
        Position update; returns the NIS.
        """
    def update_range(self, range_m: typing.SupportsFloat | typing.SupportsIndex, var_m2: typing.SupportsFloat | typing.SupportsIndex, observer: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> float:
        ...
    def update_range_bearing(self, z: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], R: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], observer: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> float:
        """
        Range + bearing (2D) / range + azimuth + elevation (3D) update; returns the NIS.
        """
    def update_state(self, z: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], R: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> float:
        """
        Position + velocity update; returns the NIS.
        """
    @property
    def P(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def Wc(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def Wm(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def dt(self) -> float:
        ...
    @property
    def jitter_count(self) -> int:
        ...
    @property
    def q(self) -> float:
        ...
    @property
    def x(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
class TrackManagerParams:
    """
    TrackManager parameters (validated).
    """
    def __init__(self, q_jerk: typing.SupportsFloat | typing.SupportsIndex = 1.0, timeout_s: typing.SupportsFloat | typing.SupportsIndex = 2.0, init_vel_sigma_mps: typing.SupportsFloat | typing.SupportsIndex = 5.0, init_acc_sigma_mps2: typing.SupportsFloat | typing.SupportsIndex = 3.0, msg_pos_sigma_m: typing.SupportsFloat | typing.SupportsIndex = 0.3, msg_vel_sigma_mps: typing.SupportsFloat | typing.SupportsIndex = 0.1, max_msg_age_s: typing.SupportsFloat | typing.SupportsIndex = 0.5, max_future_s: typing.SupportsFloat | typing.SupportsIndex = 0.1, max_buffered: typing.SupportsInt | typing.SupportsIndex = 256, gate_prob: typing.SupportsFloat | typing.SupportsIndex = 0.999, uv_restart_prob: typing.SupportsFloat | typing.SupportsIndex = 0.99999, flag_after_failures: typing.SupportsInt | typing.SupportsIndex = 3, unflag_after_passes: typing.SupportsInt | typing.SupportsIndex = 10) -> None:
        ...
    def validate(self) -> None:
        ...
    @property
    def ct_q_jerk(self) -> float:
        ...
    @ct_q_jerk.setter
    def ct_q_jerk(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def flag_after_failures(self) -> int:
        ...
    @flag_after_failures.setter
    def flag_after_failures(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def gate_prob(self) -> float:
        ...
    @gate_prob.setter
    def gate_prob(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def horizon_tau_acc_s(self) -> float:
        ...
    @horizon_tau_acc_s.setter
    def horizon_tau_acc_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def horizon_tau_omega_s(self) -> float:
        ...
    @horizon_tau_omega_s.setter
    def horizon_tau_omega_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def horizon_tau_uv_s(self) -> float:
        ...
    @horizon_tau_uv_s.setter
    def horizon_tau_uv_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def init_acc_sigma_mps2(self) -> float:
        ...
    @init_acc_sigma_mps2.setter
    def init_acc_sigma_mps2(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def init_omega_sigma_radps(self) -> float:
        ...
    @init_omega_sigma_radps.setter
    def init_omega_sigma_radps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def init_vel_sigma_mps(self) -> float:
        ...
    @init_vel_sigma_mps.setter
    def init_vel_sigma_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_buffered(self) -> int:
        ...
    @max_buffered.setter
    def max_buffered(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_future_s(self) -> float:
        ...
    @max_future_s.setter
    def max_future_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_msg_age_s(self) -> float:
        ...
    @max_msg_age_s.setter
    def max_msg_age_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def model(self) -> str:
        """
        track model: 'ca' (default), 'ct' or 'imm' (CA + CT)
        """
    @model.setter
    def model(self, arg1: str) -> None:
        ...
    @property
    def msg_pos_sigma_m(self) -> float:
        ...
    @msg_pos_sigma_m.setter
    def msg_pos_sigma_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def msg_vel_sigma_mps(self) -> float:
        ...
    @msg_vel_sigma_mps.setter
    def msg_vel_sigma_mps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def q_jerk(self) -> float:
        ...
    @q_jerk.setter
    def q_jerk(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def q_omega(self) -> float:
        ...
    @q_omega.setter
    def q_omega(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sojourn_ca_s(self) -> float:
        ...
    @sojourn_ca_s.setter
    def sojourn_ca_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sojourn_ct_s(self) -> float:
        ...
    @sojourn_ct_s.setter
    def sojourn_ct_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def timeout_s(self) -> float:
        ...
    @timeout_s.setter
    def timeout_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def unflag_after_passes(self) -> int:
        ...
    @unflag_after_passes.setter
    def unflag_after_passes(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def uv_restart_prob(self) -> float:
        ...
    @uv_restart_prob.setter
    def uv_restart_prob(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class RejectionCounts:
    """
    Measurements not applied, by reason.
    """
    def total(self) -> int:
        ...
    @property
    def duplicate(self) -> int:
        ...
    @property
    def flagged(self) -> int:
        ...
    @property
    def future(self) -> int:
        ...
    @property
    def gate_track(self) -> int:
        ...
    @property
    def gate_uv(self) -> int:
        ...
    @property
    def no_track(self) -> int:
        ...
    @property
    def stale(self) -> int:
        ...
class TrackEventCounts:
    """
    Track restarts and flag changes.
    """
    @property
    def flags_cleared(self) -> int:
        ...
    @property
    def flags_raised(self) -> int:
        ...
    @property
    def restart_gap(self) -> int:
        ...
    @property
    def restart_numeric(self) -> int:
        ...
    @property
    def restart_uv(self) -> int:
        ...
class RangeBearingMeasurement:
    """
    UV range + world-frame bearing from an observer.
    """
    def __init__(self, id: typing.SupportsInt | typing.SupportsIndex = -1, t_s: typing.SupportsFloat | typing.SupportsIndex = 0.0, range_m: typing.SupportsFloat | typing.SupportsIndex = 0.0, range_sigma_m: typing.SupportsFloat | typing.SupportsIndex = 1.0, bearing_rad: typing.SupportsFloat | typing.SupportsIndex = 0.0, bearing_sigma_rad: typing.SupportsFloat | typing.SupportsIndex = 0.02, observer_p_m: typing.Any = None) -> None:
        ...
    @property
    def bearing_rad(self) -> float:
        ...
    @bearing_rad.setter
    def bearing_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def bearing_sigma_rad(self) -> float:
        ...
    @bearing_sigma_rad.setter
    def bearing_sigma_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def id(self) -> int:
        ...
    @id.setter
    def id(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def observer_p_m(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @observer_p_m.setter
    def observer_p_m(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> None:
        ...
    @property
    def range_m(self) -> float:
        ...
    @range_m.setter
    def range_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def range_sigma_m(self) -> float:
        ...
    @range_sigma_m.setter
    def range_sigma_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def t_s(self) -> float:
        ...
    @t_s.setter
    def t_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class TrackEstimate:
    """
    A track's state [px, py, vx, vy, ax, ay] at t_s.
    """
    @property
    def P(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def a_mps2(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def id(self) -> int:
        ...
    @property
    def p_m(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def t_s(self) -> float:
        ...
    @property
    def v_mps(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def x(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
class TrackManager:
    """
    One constant-acceleration UKF per neighbour id.
    """
    def __init__(self, params: TrackManagerParams = ...) -> None:
        ...
    def __len__(self) -> int:
        ...
    def drop_stale(self, t_s: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def estimate(self, id: typing.SupportsInt | typing.SupportsIndex, t_s: typing.SupportsFloat | typing.SupportsIndex) -> TrackEstimate:
        ...
    def flagged_ids(self) -> list[int]:
        ...
    def has(self, id: typing.SupportsInt | typing.SupportsIndex) -> bool:
        ...
    def ids(self) -> list[int]:
        ...
    def intent(self, id: typing.SupportsInt | typing.SupportsIndex) -> typing.Any:
        """
        The latest accepted intent of id (dict) or None.
        """
    def is_flagged(self, id: typing.SupportsInt | typing.SupportsIndex) -> bool:
        ...
    def last_message_s(self, id: typing.SupportsInt | typing.SupportsIndex) -> float:
        ...
    def mode_probabilities(self, id: typing.SupportsInt | typing.SupportsIndex) -> list[float]:
        """
        IMM mode probabilities [CA, CT] of a track ([1.0] for CT, [] for CA).
        """
    def predict_all(self, t_s: typing.SupportsFloat | typing.SupportsIndex, horizon_s: typing.SupportsFloat | typing.SupportsIndex, dt_s: typing.SupportsFloat | typing.SupportsIndex) -> list[PredictedTrajectory]:
        """
        predict_trajectory for every track (in ids() order), without the GIL.
        """
    def predict_trajectory(self, id: typing.SupportsInt | typing.SupportsIndex, t_s: typing.SupportsFloat | typing.SupportsIndex, horizon_s: typing.SupportsFloat | typing.SupportsIndex, dt_s: typing.SupportsFloat | typing.SupportsIndex) -> PredictedTrajectory:
        ...
    def update_many(self, measurements: collections.abc.Sequence[RangeBearingMeasurement], messages: collections.abc.Sequence[StateMessage] = []) -> None:
        """
        Apply range-bearing measurements then state messages, in order, without the GIL. On an error (ValueError) the items before the bad one stay applied.
        """
    def update_range_bearing(self, z: RangeBearingMeasurement) -> None:
        ...
    def update_range_only(self, id: typing.SupportsInt | typing.SupportsIndex, t_s: typing.SupportsFloat | typing.SupportsIndex, range_m: typing.SupportsFloat | typing.SupportsIndex, range_sigma_m: typing.SupportsFloat | typing.SupportsIndex, observer_p_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> None:
        ...
    def update_state_message(self, msg: StateMessage, receiver_t_s: typing.Any = None) -> None:
        """
        Apply a broadcast state after the integrity checks (future stamp, replay, chi-square gates, flagged sender); receiver_t_s advances the receiver's clock first.
        """
    @property
    def clock_s(self) -> float:
        ...
    @property
    def params(self) -> TrackManagerParams:
        ...
    @property
    def rejected_count(self) -> int:
        ...
    @property
    def rejections(self) -> RejectionCounts:
        ...
    @property
    def reprocessed_count(self) -> int:
        ...
    @property
    def track_events(self) -> TrackEventCounts:
        ...
class SampledPath:
    """
    Positions p_m (n, 2) sampled at t0_s + k·dt_s; linear in between.
    """
    def __init__(self, p_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], t0_s: typing.SupportsFloat | typing.SupportsIndex = 0.0, dt_s: typing.SupportsFloat | typing.SupportsIndex = 0.1) -> None:
        ...
    def __len__(self) -> int:
        ...
    def position_at(self, t_s: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    def t_end_s(self) -> float:
        ...
    def validate(self, name: str = 'path') -> None:
        ...
    @property
    def dt_s(self) -> float:
        ...
    @dt_s.setter
    def dt_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def p_m(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @p_m.setter
    def p_m(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> None:
        ...
    @property
    def t0_s(self) -> float:
        ...
    @t0_s.setter
    def t0_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class SweepBackend:
    """
    Members:
    
      Analytic
    
      FCL
    """
    Analytic: typing.ClassVar[SweepBackend]
    FCL: typing.ClassVar[SweepBackend]
    __members__: typing.ClassVar[dict[str, SweepBackend]]
    @typing.overload
    def __eq__(self, other: SweepBackend) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: SweepBackend) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class BoundingCircle:
    @property
    def center_m(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @property
    def radius_m(self) -> float:
        ...
class GlobalPathParams:
    """
    OMPL PRM* global path parameters (see global_path.hpp).
    """
    simplify: bool
    def __init__(self, **kwargs) -> None:
        """
        Construct from keyword arguments (unknown keywords raise ValueError).
        """
    def validate(self) -> None:
        ...
    @property
    def clearance_m(self) -> float:
        ...
    @clearance_m.setter
    def clearance_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_samples(self) -> int:
        ...
    @max_samples.setter
    def max_samples(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def resolution_m(self) -> float:
        ...
    @resolution_m.setter
    def resolution_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def solve_time_s(self) -> float:
        ...
    @solve_time_s.setter
    def solve_time_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class PlanStatus:
    """
    Members:
    
      Ok
    
      NoFeasibleCandidate
    
      EmergencyStop
    
      GoalReached
    """
    EmergencyStop: typing.ClassVar[PlanStatus]
    GoalReached: typing.ClassVar[PlanStatus]
    NoFeasibleCandidate: typing.ClassVar[PlanStatus]
    Ok: typing.ClassVar[PlanStatus]
    __members__: typing.ClassVar[dict[str, PlanStatus]]
    @typing.overload
    def __eq__(self, other: PlanStatus) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: PlanStatus) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class ParamInfo:
    """
    A named planner parameter with its inclusive range.
    """
    def __repr__(self) -> str:
        ...
    @property
    def doc(self) -> str:
        ...
    @property
    def max(self) -> float:
        ...
    @property
    def min(self) -> float:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> float:
        ...
class NeighbourTrack:
    """
    What the own drone knows of a neighbour.
    """
    prediction: PredictedTrajectory
    threat: ThreatState
    def __init__(self, **kwargs) -> None:
        """
        Construct from keyword arguments (unknown keywords raise ValueError).
        """
    @property
    def a_mps2(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @a_mps2.setter
    def a_mps2(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def id(self) -> int:
        ...
    @id.setter
    def id(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def msg_age_s(self) -> float:
        ...
    @msg_age_s.setter
    def msg_age_s(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def p_m(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @p_m.setter
    def p_m(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def pos_cov_m2(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 2]"]:
        ...
    @pos_cov_m2.setter
    def pos_cov_m2(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 2]"]) -> None:
        ...
    @property
    def radius_m(self) -> float:
        ...
    @radius_m.setter
    def radius_m(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_mps(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @v_mps.setter
    def v_mps(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def vel_cov_m2ps2(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 2]"]:
        ...
    @vel_cov_m2ps2.setter
    def vel_cov_m2ps2(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 2]"]) -> None:
        ...
class PlanDiagnostics:
    @property
    def blocked(self) -> numpy.typing.NDArray[numpy.uint8]:
        ...
    @property
    def candidates_evaluated(self) -> int:
        ...
    @property
    def candidates_feasible(self) -> int:
        ...
    @property
    def chosen_direction_rad(self) -> float:
        ...
    @property
    def cost(self) -> float:
        ...
    @property
    def cost_terms(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def histogram(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def lookahead_nodes(self) -> int:
        ...
    @property
    def continued(self) -> bool:
        """UAVF: the committed primitive was kept (docs §5.9)."""
    @property
    def replanned(self) -> bool:
        ...
    @property
    def plan_accel_mps2(self) -> float:
        ...
    @property
    def plan_v_target_mps(self) -> float:
        ...
class PlanOutput:
    @property
    def diag(self) -> PlanDiagnostics:
        ...
    @property
    def omega_cmd_radps(self) -> float:
        ...
    @property
    def status(self) -> PlanStatus:
        ...
    @property
    def v_cmd_mps(self) -> float:
        ...
class PlannerMemory:
    """
    Per-drone planner memory (one per drone).
    """
    initialised: bool
    def __init__(self) -> None:
        ...
    def copy(self) -> PlannerMemory:
        ...
    @property
    def global_path_m(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @global_path_m.setter
    def global_path_m(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> None:
        ...
    @property
    def commit_valid(self) -> bool:
        """UAVF: a committed primitive is remembered (docs §5.9)."""
    @property
    def commit_t_s(self) -> float:
        """UAVF: start time of the committed primitive [s] (the announced intent's t_s)."""
    @property
    def commit_omega_radps(self) -> float:
        """UAVF: turn rate of the committed primitive's turn [rad/s]."""
    @property
    def commit_turn_s(self) -> float:
        """UAVF: turn duration of the committed primitive from its start [s]."""
    @property
    def commit_omega0_radps(self) -> float:
        """UAVF: turn rate at the committed primitive's start, where its ramp starts [rad/s]."""
    @property
    def commit_d_omega_step(self) -> float:
        """turn-rate change per decision of the committed ramp [rad/s]"""
    @property
    def next_waypoint(self) -> int:
        ...
    @next_waypoint.setter
    def next_waypoint(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def prev_binary(self) -> numpy.typing.NDArray[numpy.uint8]:
        ...
    @property
    def prev_direction_rad(self) -> float:
        ...
    @prev_direction_rad.setter
    def prev_direction_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def prev_heading_rad(self) -> float:
        ...
    @prev_heading_rad.setter
    def prev_heading_rad(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class PlanInput:
    """
    Input of one planning decision (owns its lists).
    """
    limits: KinematicLimits
    obstacles: Obstacles | None
    self_state: DroneState
    def __init__(self, **kwargs) -> None:
        """
        Construct from keyword arguments (unknown keywords raise ValueError).
        """
    def set_neighbours_from_arrays(self, p_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], v_mps: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], a_mps2: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], radius_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], threat: typing.Annotated[numpy.typing.ArrayLike, numpy.int32], horizon_s: typing.SupportsFloat | typing.SupportsIndex = 3.0, dt_s: typing.SupportsFloat | typing.SupportsIndex = 0.1) -> None:
        """
        Neighbours from (n, 2) arrays p, v, a and (n,) radius / threat (0 Safe, 1 PotentialDanger, 2 Emergency), with constant-acceleration predictions from t_s.
        """
    @property
    def dt_s(self) -> float:
        ...
    @dt_s.setter
    def dt_s(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def goal_m(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @goal_m.setter
    def goal_m(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def neighbours(self) -> list[NeighbourTrack]:
        ...
    @neighbours.setter
    def neighbours(self, arg0: collections.abc.Sequence[NeighbourTrack]) -> None:
        ...
    @property
    def radius_m(self) -> float:
        ...
    @radius_m.setter
    def radius_m(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def t_s(self) -> float:
        ...
    @t_s.setter
    def t_s(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class SetupInput:
    """
    Once-per-drone planner setup input.
    """
    obstacles: Obstacles | None
    def __init__(self, **kwargs) -> None:
        """
        Construct from keyword arguments (unknown keywords raise ValueError).
        """
    @property
    def bounds_max_m(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @bounds_max_m.setter
    def bounds_max_m(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def bounds_min_m(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @bounds_min_m.setter
    def bounds_min_m(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def goal_m(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @goal_m.setter
    def goal_m(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def radius_m(self) -> float:
        ...
    @radius_m.setter
    def radius_m(self, arg1: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def seed(self) -> int:
        ...
    @seed.setter
    def seed(self, arg1: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def start_m(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @start_m.setter
    def start_m(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
class Planner:
    """
    A planner (make_planner): const, thread-safe, state in PlannerMemory.
    """
    def bench_plan(self, plan_input: PlanInput, memory: PlannerMemory, n_iter: typing.SupportsInt | typing.SupportsIndex) -> dict:
        """
        Mean microseconds per plan() call timed in a C++ loop (memory evolves as in use): {'wall_us': steady clock, 'cpu_us': this thread's CPU time}.
        """
    def get_param(self, name: str) -> float:
        ...
    def param_dict(self) -> dict:
        ...
    def params(self) -> list[ParamInfo]:
        """
        Named parameters with their documented ranges.
        """
    def plan(self, plan_input: PlanInput, memory: PlannerMemory) -> PlanOutput:
        """
        One decision; updates `memory` in place.
        """
    def set_param(self, name: str, value: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def setup(self, setup_input: SetupInput, memory: PlannerMemory) -> None:
        ...
    @property
    def name(self) -> str:
        ...
class SpatialGrid:
    """
    Uniform-grid spatial hash for fixed-radius neighbour queries.
    """
    def __init__(self, cell_m: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def __len__(self) -> int:
        ...
    def build(self, points_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> None:
        ...
    def query(self, q_m: tuple[typing.SupportsFloat | typing.SupportsIndex, typing.SupportsFloat | typing.SupportsIndex], radius_m: typing.SupportsFloat | typing.SupportsIndex, exclude: typing.SupportsInt | typing.SupportsIndex = -1) -> list[int]:
        """
        Indices of points within radius_m (<= cell_m) of q_m, ascending.
        """
    @property
    def cell_m(self) -> float:
        ...
class CtrvUkf:
    """
    Polar CTRV UKF, x = [px, py, v, theta, omega].
    """
    def Q(self, dt: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 5]"]:
        """
        Process noise of predict(dt) at the current heading.
        """
    def __init__(self, x0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"], P0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 5]"], q_acc: typing.SupportsFloat | typing.SupportsIndex, q_yaw: typing.SupportsFloat | typing.SupportsIndex, alpha: typing.SupportsFloat | typing.SupportsIndex = 1.0, beta: typing.SupportsFloat | typing.SupportsIndex = 2.0, kappa: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def predict(self, dt: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def run_filter(self, z: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], R: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], kind: str, dt: typing.SupportsFloat | typing.SupportsIndex, observers: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"] = ...) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"]:
        """
        predict(dt) + update per row; final x.
        """
    def set_state(self, x: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"], P: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 5]"]) -> None:
        ...
    def update_position(self, z: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], R: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 2]"]) -> float:
        ...
    def update_range_bearing(self, z: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], R: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 2]"], observer_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> float:
        ...
    def update_state(self, z: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"], R: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 4]"]) -> float:
        ...
    @property
    def P(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 5]"]:
        ...
    @property
    def x(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"]:
        ...
class CtraUkf:
    """
    Polar CTRA UKF, x = [px, py, v, theta, omega, a].
    """
    def Q(self, dt: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 6]"]:
        """
        Process noise of predict(dt) at the current heading.
        """
    def __init__(self, x0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"], P0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 6]"], q_acc: typing.SupportsFloat | typing.SupportsIndex, q_yaw: typing.SupportsFloat | typing.SupportsIndex, alpha: typing.SupportsFloat | typing.SupportsIndex = 1.0, beta: typing.SupportsFloat | typing.SupportsIndex = 2.0, kappa: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def predict(self, dt: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def run_filter(self, z: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], R: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], kind: str, dt: typing.SupportsFloat | typing.SupportsIndex, observers: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"] = ...) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        """
        predict(dt) + update per row; final x.
        """
    def set_state(self, x: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"], P: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 6]"]) -> None:
        ...
    def update_position(self, z: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], R: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 2]"]) -> float:
        ...
    def update_range_bearing(self, z: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], R: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 2]"], observer_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> float:
        ...
    def update_state(self, z: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"], R: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 4]"]) -> float:
        ...
    @property
    def P(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 6]"]:
        ...
    @property
    def x(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        ...
class Imm:
    """
    IMM over unscented filters on the common state [px, py, vx, vy, ax, ay, omega]; modes = [(kind 'ca'|'ct', q_jerk, q_omega), ...].
    """
    def __init__(self, x0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 1]"], P0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 7]"], mu0: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], modes: collections.abc.Sequence[tuple[str, typing.SupportsFloat | typing.SupportsIndex, typing.SupportsFloat | typing.SupportsIndex]], alpha: typing.SupportsFloat | typing.SupportsIndex = 1.0, beta: typing.SupportsFloat | typing.SupportsIndex = 2.0, kappa: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def mode_P(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 7]"]:
        ...
    def mode_x(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        ...
    def predict(self, dt: typing.SupportsFloat | typing.SupportsIndex, Pi: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> None:
        """
        Mixing with transition matrix Pi (M, M), then each mode's UKF predict(dt).
        """
    def run_filter(self, z: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], R: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], kind: str, dt: typing.SupportsFloat | typing.SupportsIndex, Pi: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"], observers: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"] = ...) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        ...
    def update_position(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 2]"]) -> float:
        ...
    def update_range_bearing(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 2]"], arg2: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> float:
        ...
    def update_state(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"], arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 4]"]) -> float:
        ...
    @property
    def P(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 7]"]:
        ...
    @property
    def mu(self) -> list[float]:
        ...
    @property
    def x(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        ...
class SignedStateMessage:
    """
    A state message + seq + HMAC tag.
    """
    mac: bytes
    msg: StateMessage
    def __init__(self, msg: StateMessage, seq: typing.SupportsInt | typing.SupportsIndex, mac: bytes) -> None:
        ...
    @property
    def seq(self) -> int:
        ...
    @seq.setter
    def seq(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class AuthCounts:
    """
    Verifier outcomes by reason.
    """
    def rejected(self) -> int:
        ...
    @property
    def accepted(self) -> int:
        ...
    @property
    def bad_mac(self) -> int:
        ...
    @property
    def reused_seq(self) -> int:
        ...
    @property
    def unknown_sender(self) -> int:
        ...
class MessageVerifier:
    """
    Receiver-side check: roster, HMAC tag, anti-replay window.
    """
    def __init__(self, key: bytes, roster: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex]) -> None:
        ...
    def verify(self, m: SignedStateMessage) -> str:
        """
        'ok', 'unknown_sender', 'bad_mac' or 'reused_seq' (counted).
        """
    @property
    def counts(self) -> AuthCounts:
        ...
def arc_step(state: DroneState, v_mps: typing.SupportsFloat | typing.SupportsIndex, omega_radps: typing.SupportsFloat | typing.SupportsIndex, dt_s: typing.SupportsFloat | typing.SupportsIndex) -> DroneState:
    """
    Seed G_B arc motion over dt at constant (v, omega).
    """
def arc_step_exact(state: DroneState, v_mps: typing.SupportsFloat | typing.SupportsIndex, omega_radps: typing.SupportsFloat | typing.SupportsIndex, dt_s: typing.SupportsFloat | typing.SupportsIndex) -> DroneState:
    """
    Exact circular-arc endpoint (oracle).
    """
def assess_threat(closest: ClosestApproach, radii: ZoneRadii, params: ThreatParams, previous: ThreatState) -> ThreatState:
    ...
def bounding_circle(path: SampledPath, body_radius_m: typing.SupportsFloat | typing.SupportsIndex) -> BoundingCircle:
    """
    Circle containing the disc swept along the path (cheap pre-check).
    """
def ca_Q(dt: typing.SupportsFloat | typing.SupportsIndex, q: typing.SupportsFloat | typing.SupportsIndex, dim: typing.SupportsInt | typing.SupportsIndex = 2) -> numpy.typing.NDArray[numpy.float64]:
    """
    White-jerk process noise Q(dt; q).
    """
def ca_linear_predict(x: numpy.typing.ArrayLike, P: numpy.typing.ArrayLike, dt_s: typing.SupportsFloat | typing.SupportsIndex, q_jerk: typing.SupportsFloat | typing.SupportsIndex) -> tuple:
    """
    Exact CA prediction (x, P) -> (Phi x, Phi P Phi^T + Q) of the 2D track.
    """
def ca_linear_update_state(x: numpy.typing.ArrayLike, P: numpy.typing.ArrayLike, z: numpy.typing.ArrayLike, sigma: numpy.typing.ArrayLike) -> tuple:
    """
    Joseph-form Kalman update of the 2D CA track by a state message z = [p, v] with noise sigma; returns (x, P, NIS).
    """
def ca_position_horizon(x: numpy.typing.ArrayLike, P: numpy.typing.ArrayLike, q_jerk: typing.SupportsFloat | typing.SupportsIndex, dt_s: typing.SupportsFloat | typing.SupportsIndex, n: typing.SupportsInt | typing.SupportsIndex) -> tuple:
    """
    Closed-form position means and covariances of a CA track at k dt, k = 0..n-1.
    """
def ca_phi(dt: typing.SupportsFloat | typing.SupportsIndex, dim: typing.SupportsInt | typing.SupportsIndex = 2) -> numpy.typing.NDArray[numpy.float64]:
    """
    Constant-acceleration transition matrix Phi(dt).
    """
def canonical_payload(msg: StateMessage, seq: typing.SupportsInt | typing.SupportsIndex) -> bytes:
    """
    The 69 bytes the HMAC-SHA256 tag covers.
    """
def classify_zone(range_m: typing.SupportsFloat | typing.SupportsIndex, radii: ZoneRadii) -> Zone:
    ...
def closest_approach(self_traj: PredictedTrajectory, other_traj: PredictedTrajectory, sigma_scale: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> ClosestApproach:
    ...
def closest_approach_lower_bound(self_traj: PredictedTrajectory, other_traj: PredictedTrajectory, sigma_scale: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> float:
    """
    Conservative lower bound on closest_approach(...).d_min_m (reachability.hpp).
    """
def compute_mac(key: bytes, msg: StateMessage, seq: typing.SupportsInt | typing.SupportsIndex) -> bytes:
    """
    HMAC-SHA256(key, canonical payload).
    """
def ctra_Q(x: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"], T: typing.SupportsFloat | typing.SupportsIndex, q_acc: typing.SupportsFloat | typing.SupportsIndex, q_yaw: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 6]"]:
    ...
def ctra_fx(x: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"], T: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
    """
    Exact arc transition over T.
    """
def ctrv_Q(x: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"], T: typing.SupportsFloat | typing.SupportsIndex, q_acc: typing.SupportsFloat | typing.SupportsIndex, q_yaw: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 5]"]:
    ...
def ctrv_fx(x: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"], T: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"]:
    """
    Exact arc transition over T.
    """
def derive_swarm_key(seed: typing.SupportsInt | typing.SupportsIndex) -> bytes:
    """
    The simulator's deterministic per-swarm key for a run seed.
    """
def detection_range_m(channel: ChannelParams) -> float:
    ...
def expected_signal_counts(channel: ChannelParams, power_W: typing.SupportsFloat | typing.SupportsIndex) -> float:
    ...
def extrapolate_arc(p_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], heading_rad: typing.SupportsFloat | typing.SupportsIndex, v_mps: typing.SupportsFloat | typing.SupportsIndex, omega_radps: typing.SupportsFloat | typing.SupportsIndex, t0_s: typing.SupportsFloat | typing.SupportsIndex, horizon_s: typing.SupportsFloat | typing.SupportsIndex, dt_s: typing.SupportsFloat | typing.SupportsIndex) -> PredictedTrajectory:
    """
    Constant-turn (seed G_B) rollout over the horizon.
    """
def extrapolate_constant_acceleration(p_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], v_mps: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], a_mps2: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], t0_s: typing.SupportsFloat | typing.SupportsIndex, horizon_s: typing.SupportsFloat | typing.SupportsIndex, dt_s: typing.SupportsFloat | typing.SupportsIndex) -> PredictedTrajectory:
    """
    Seed CA kinematics rho + T·V + ½T²·a over the horizon.
    """
def first_contact_time(a: SampledPath, ra_m: typing.SupportsFloat | typing.SupportsIndex, b: SampledPath, rb_m: typing.SupportsFloat | typing.SupportsIndex, rb_extra_m: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] = [], backend: SweepBackend = ...) -> float | None:
    """
    First time [s] the discs touch (None if never); exact for piecewise-linear motion.
    """
def first_obstacle_contact_time(a: SampledPath, r_m: typing.SupportsFloat | typing.SupportsIndex, obstacles: Obstacles, backend: SweepBackend = ...) -> float | None:
    """
    First time [s] the disc along `a` touches a static obstacle (None if never).
    """
def make_planner(name: str) -> Planner:
    """
    Planner by name: uavf, vfh_plus, vfh_star, orca.
    """
def may_overlap(a: BoundingCircle, b: BoundingCircle) -> bool:
    ...
def measure_range(channel: ChannelParams, true_range_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], seed: typing.SupportsInt | typing.SupportsIndex = 0) -> dict:
    """
    Noisy ranging (lognormal jitter + Poisson counts) at each true range; returns a dict of arrays range_m, sigma_m (NaN where undetected), counts, detected.
    """
def mode_Q(kind: str, T: typing.SupportsFloat | typing.SupportsIndex, q_jerk: typing.SupportsFloat | typing.SupportsIndex, q_omega: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 7]"]:
    ...
def mode_fx(kind: str, x: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 1]"], T: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
    """
    Common-state mode transition over T.
    """
def mode_transition(sojourn_s: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], dt: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
    """
    Pi(dt) from mean sojourn times.
    """
def orca_velocity(p_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], v_mps: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], radius_m: typing.SupportsFloat | typing.SupportsIndex, v_pref_mps: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], agents_p_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], agents_v_mps: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], agents_radius_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], neighbor_dist_m: typing.SupportsFloat | typing.SupportsIndex = 60.0, max_neighbors: typing.SupportsInt | typing.SupportsIndex = 10, time_horizon_s: typing.SupportsFloat | typing.SupportsIndex = 5.0, time_horizon_obst_s: typing.SupportsFloat | typing.SupportsIndex = 3.0, max_speed_mps: typing.SupportsFloat | typing.SupportsIndex = 10.0, dt_s: typing.SupportsFloat | typing.SupportsIndex = 0.1, discs_p_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64] = ..., discs_radius_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64] = ...) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
    """
    New holonomic ORCA velocity of one agent (van den Berg et al. 2011): agents' half-planes
    (reciprocal, the max_neighbors nearest within neighbor_dist_m), static discs' (full
    responsibility), 2D linear program towards v_pref, 3D fallback when infeasible.
    """
def path_is_clear(path_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], obstacles: Obstacles, clearance_m: typing.SupportsFloat | typing.SupportsIndex, step_m: typing.SupportsFloat | typing.SupportsIndex = 0.05) -> bool:
    ...
def phase_function(atmosphere: Atmosphere, theta_s_rad: typing.SupportsFloat | typing.SupportsIndex) -> float:
    ...
def plan_global_path(start_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], goal_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], obstacles: Obstacles, bounds_min_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], bounds_max_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], params: GlobalPathParams = ..., seed: typing.SupportsInt | typing.SupportsIndex = 0) -> numpy.typing.NDArray[numpy.float64]:
    """
    Waypoints (n, 2) from start to goal keeping clearance_m; ValueError when start/goal are blocked, no path is found, or an argument is bad.
    """
def planner_names() -> list[str]:
    ...
def predict_along_intent(p_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], heading_rad: typing.SupportsFloat | typing.SupportsIndex, t_msg_s: typing.SupportsFloat | typing.SupportsIndex, intent: Intent, t0_s: typing.SupportsFloat | typing.SupportsIndex, horizon_s: typing.SupportsFloat | typing.SupportsIndex, dt_s: typing.SupportsFloat | typing.SupportsIndex, pos_sigma_m: typing.SupportsFloat | typing.SupportsIndex = 0.3, q_dev_m2ps3: typing.SupportsFloat | typing.SupportsIndex = 0.2) -> PredictedTrajectory:
    ...
def pt_for_detection_range_W(channel: ChannelParams, R_m: typing.SupportsFloat | typing.SupportsIndex) -> float:
    ...
def range_from_counts(channel: ChannelParams, counts: typing.SupportsFloat | typing.SupportsIndex) -> RangeEstimate:
    ...
def range_from_power(channel: ChannelParams, power_W: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> numpy.typing.NDArray[numpy.float64]:
    """
    Range [m] from received power via the Lambert-W inverse, elementwise (GIL released).
    """
def range_from_power_numeric(A: typing.SupportsFloat | typing.SupportsIndex, B_per_m: typing.SupportsFloat | typing.SupportsIndex, alpha: typing.SupportsFloat | typing.SupportsIndex, power_W: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> numpy.typing.NDArray[numpy.float64]:
    """
    Independent log-domain Newton inverse of Pr = A e^{-Br}/r^alpha.
    """
def received_power(channel: ChannelParams, range_m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> numpy.typing.NDArray[numpy.float64]:
    """
    Received power Pr(r) [W], elementwise.
    """
def run_simulation(config: dict) -> dict:
    """
    Runs one simulation (GIL released) and returns a dict of numpy arrays: ids, radius_m, goal_m, t_s, p_m (T,N,2), heading_rad, v_mps, omega_radps, threat, status, plan_time_us, active (T,N), arrived_s (N), event_* (E), pred_err (K,6), pred_err_horizon (K2,5), wall_time_s, t_end_s, all_arrived; with record_predictions_every > 0 also predictions: a dict (every_steps, offset_s (S), t_s, observer, target (R), mean_m (R,S,2), cov_m2 (R,S,2,2), truncated_at_s).
    """
def saturate_command(limits: KinematicLimits, v_now_mps: typing.SupportsFloat | typing.SupportsIndex, dt_s: typing.SupportsFloat | typing.SupportsIndex, v_cmd_mps: typing.SupportsFloat | typing.SupportsIndex, omega_cmd_radps: typing.SupportsFloat | typing.SupportsIndex) -> tuple[float, float]:
    """
    Feasible (v, omega) nearest to the command under the limits.
    """
def seed_form_range(Pt_W: typing.SupportsFloat | typing.SupportsIndex, Ar_m2: typing.SupportsFloat | typing.SupportsIndex, Ke_per_m: typing.SupportsFloat | typing.SupportsIndex, power_W: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> numpy.typing.NDArray[numpy.float64]:
    """
    The seed's printed sqrt(X·W(X)), X = Pt·Ar·Ke/Pr (units do not close; comparison only).
    """
def sign_message(key: bytes, msg: StateMessage, seq: typing.SupportsInt | typing.SupportsIndex) -> SignedStateMessage:
    ...
def to_sampled_path(traj: PredictedTrajectory) -> SampledPath:
    ...
def turn_duration_s(direction_rad: typing.SupportsFloat | typing.SupportsIndex, heading_rad: typing.SupportsFloat | typing.SupportsIndex, omega_radps: typing.SupportsFloat | typing.SupportsIndex, max_s: typing.SupportsFloat | typing.SupportsIndex) -> float:
    ...
def validate_sim_config(config: dict) -> None:
    """
    Parses and validates a simulator config dict; raises ValueError naming the bad field.
    """
def wrap_angle(angle_rad: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    Wrap to (-pi, pi].
    """
def zone_radii_from_channels(channels: ChannelSet) -> ...:
    ...
EVENT_KINDS: list = ['threat', 'replan', 'near_miss', 'collision', 'obstacle_collision', 'arrived']
PAYLOAD_BYTES: int = 69
PREDICTORS: list = ['ca', 'ct', 'imm', 'intent']
WIRE_BYTES: int = 101
__version__: str = '0.1.0'
def envelope_closest_approach_lower_bound(self_traj: PredictedTrajectory, ref_m: collections.abc.Sequence[typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]], e_m: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], lambda_m2: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], t0_s: typing.SupportsFloat | typing.SupportsIndex, dt_s: typing.SupportsFloat | typing.SupportsIndex, sigma_scale: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> float:
    """
    Lower bound on the closest approach of self_traj and any trajectory in the envelope.
    """
def imm_prediction_envelope(xs: collections.abc.Sequence[typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 1]"]], Ps: collections.abc.Sequence[typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 7]"]], mu: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], params: TrackManagerParams, t0_s: typing.SupportsFloat | typing.SupportsIndex, dt_s: typing.SupportsFloat | typing.SupportsIndex, n: typing.SupportsInt | typing.SupportsIndex, method: str = 'pairs') -> typing.Any:
    """
    Envelope (ref_m, e_m, lambda_m2) of turn_track_trajectory's first n samples, or None (no claim); method 'pairs' (fifth pass, ct_reach.hpp) or 'linear' (fourth pass); imm_reach.hpp.
    """
def turn_track_trajectory(xs: collections.abc.Sequence[typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 1]"]], Ps: collections.abc.Sequence[typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 7]"]], mu: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], params: TrackManagerParams, t0_s: typing.SupportsFloat | typing.SupportsIndex, horizon_s: typing.SupportsFloat | typing.SupportsIndex, dt_s: typing.SupportsFloat | typing.SupportsIndex) -> PredictedTrajectory:
    """
    Horizon prediction of a CT (one mode) / IMM (CA, CT) track state (imm_tracker.hpp).
    """
