# Type stubs of the deltaseek package (python/deltaseek_module.cpp). Shapes in the
# comments; arrays are numpy.ndarray. tests/python/test_stubs.py checks that every
# public name of the module is here and every name here is in the module.
from typing import ClassVar, overload

import numpy as np
import numpy.typing as npt

__version__: str
ORTHONORMAL_TOLERANCE: float
UNIT_QUATERNION_TOLERANCE: float

_FloatArray = npt.NDArray[np.float64]
_IntArray = npt.NDArray[np.int32]
_BoolArray = npt.NDArray[np.bool_]
_PoseLike = npt.ArrayLike  # (N, 4, 4), (4, 4), (N, 7) or (7,); float or integer dtype
_Frame = str | CameraFrame  # "link" (the default) or "optical", docs/frames.md
_XY = npt.ArrayLike  # (2,) metres

class ArgumentError(ValueError):
    """A bad argument: 'poses[17]: non-finite translation'."""

    argument: str
    index: int | None
    message: str

class InputError(ValueError):
    """Bad input in a file: 'FILE:LINE: message'."""

    file: str
    line: int
    message: str

class PoseLayout:
    MATRIX_4X4: ClassVar[PoseLayout]
    POSITION_QUATERNION: ClassVar[PoseLayout]
    __members__: ClassVar[dict[str, PoseLayout]]
    def __init__(self, value: int) -> None: ...
    def __int__(self) -> int: ...
    def __index__(self) -> int: ...
    @property
    def name(self) -> str: ...
    @property
    def value(self) -> int: ...

class CameraFrame:
    LINK: ClassVar[CameraFrame]
    OPTICAL: ClassVar[CameraFrame]
    __members__: ClassVar[dict[str, CameraFrame]]
    def __init__(self, value: int) -> None: ...
    def __int__(self) -> int: ...
    def __index__(self) -> int: ...
    @property
    def name(self) -> str: ...
    @property
    def value(self) -> int: ...

class Sensor:
    CHASSIS: ClassVar[Sensor]
    WRIST: ClassVar[Sensor]
    __members__: ClassVar[dict[str, Sensor]]
    def __init__(self, value: int) -> None: ...
    def __int__(self) -> int: ...
    def __index__(self) -> int: ...
    @property
    def name(self) -> str: ...
    @property
    def value(self) -> int: ...

class Configuration:
    CHASSIS: ClassVar[Configuration]
    WRIST: ClassVar[Configuration]
    BOTH: ClassVar[Configuration]
    __members__: ClassVar[dict[str, Configuration]]
    def __init__(self, value: int) -> None: ...
    def __int__(self) -> int: ...
    def __index__(self) -> int: ...
    @property
    def name(self) -> str: ...
    @property
    def value(self) -> int: ...

class TravelModel:
    GRID: ClassVar[TravelModel]
    EUCLIDEAN: ClassVar[TravelModel]
    __members__: ClassVar[dict[str, TravelModel]]
    def __init__(self, value: int) -> None: ...
    def __int__(self) -> int: ...
    def __index__(self) -> int: ...
    @property
    def name(self) -> str: ...
    @property
    def value(self) -> int: ...

class PlanStatus:
    PLANNED: ClassVar[PlanStatus]
    START_UNREACHABLE: ClassVar[PlanStatus]
    NOTHING_AFFORDABLE: ClassVar[PlanStatus]
    NOTHING_TO_GAIN: ClassVar[PlanStatus]
    __members__: ClassVar[dict[str, PlanStatus]]
    def __init__(self, value: int) -> None: ...
    def __int__(self) -> int: ...
    def __index__(self) -> int: ...
    @property
    def name(self) -> str: ...
    @property
    def value(self) -> int: ...

class OccupancyGridOptions:
    resolution: float
    margin: float
    inflation: float
    def __init__(
        self, *, resolution: float = 0.06, margin: float = 1.5, inflation: float = ...
    ) -> None: ...

class DrivableDistanceOptions:
    snap_radius: float
    cache_bytes: int
    def __init__(self, *, snap_radius: float = 1.0, cache_bytes: int = 268435456) -> None: ...

class EngineOptions:
    threads: int
    camera: str
    spacing: float
    yaws: int
    grid: OccupancyGridOptions
    distance: DrivableDistanceOptions
    def __init__(
        self,
        *,
        threads: int = 1,
        camera: str = "paper",
        spacing: float = 1.0,
        yaws: int = 4,
        grid: OccupancyGridOptions | None = None,
        distance: DrivableDistanceOptions | None = None,
    ) -> None: ...

class RouteOptions:
    budget: float
    min_gain: float
    min_step: float
    prior: float
    v_min: float
    v_span: float
    def __init__(
        self,
        *,
        budget: float = 25.0,
        min_gain: float = 0.001,
        min_step: float = 0.25,
        prior: float = 0.15,
        v_min: float = 0.05,
        v_span: float = 0.3,
    ) -> None: ...

class PlanOptions:
    planner: str
    configuration: Configuration
    distance: TravelModel
    parameters: dict[str, float]
    start: _FloatArray | None
    budget: float | None
    route: RouteOptions
    def __init__(
        self,
        *,
        planner: str = "deviation-seeking",
        configuration: Configuration = Configuration.CHASSIS,
        distance: TravelModel = TravelModel.GRID,
        start: _XY | None = None,
        budget: float | None = None,
        route: RouteOptions | None = None,
        parameters: dict[str, float] = {},
    ) -> None: ...

class EvidenceCounts:
    @property
    def visible(self) -> _IntArray: ...  # (changes, poses), read-only
    @property
    def total(self) -> _IntArray: ...  # (changes, poses), read-only
    @property
    def changes(self) -> int: ...
    @property
    def poses(self) -> int: ...
    @overload
    def visibility(self) -> _FloatArray: ...  # (changes, poses)
    @overload
    def visibility(self, change: int, pose: int) -> float: ...
    @overload
    def admissible(self) -> _BoolArray: ...  # (changes, poses)
    @overload
    def admissible(self, change: int, pose: int) -> bool: ...

class PoseSet:
    @property
    def chassis(self) -> _FloatArray: ...  # (B, 4, 4)
    @property
    def wrist(self) -> _FloatArray: ...  # (W, 4, 4)
    @property
    def chassis_base_pose(self) -> _IntArray: ...  # (B,)
    @property
    def wrist_base_pose(self) -> _IntArray: ...  # (W,)
    @property
    def wrist_posture(self) -> _IntArray: ...  # (W,)
    @property
    def positions(self) -> _FloatArray: ...  # (P, 2)
    @property
    def base_poses(self) -> _FloatArray: ...  # (B, 3): x y yaw
    @property
    def viewpoints(self) -> _IntArray: ...  # (V, 2): base pose, posture
    @property
    def viewpoint_xy(self) -> _FloatArray: ...  # (V, 2)
    @property
    def wrist_column(self) -> _IntArray: ...  # (V,)
    @property
    def start_position(self) -> int: ...
    @property
    def start(self) -> _FloatArray | None: ...  # (2,)
    def poses(self, sensor: Sensor, frame: _Frame = "link") -> _FloatArray: ...  # (N, 4, 4)
    def column(self, sensor: Sensor, viewpoint: int) -> int: ...

class CameraIntrinsics:
    @property
    def hfov(self) -> float: ...
    @property
    def aspect(self) -> float: ...
    @property
    def near(self) -> float: ...
    @property
    def far(self) -> float: ...
    def tan_half_hfov(self) -> float: ...
    def tan_half_vfov(self) -> float: ...

class CameraEnvelope:
    @property
    def name(self) -> str: ...
    @property
    def height(self) -> float: ...
    @property
    def pitch(self) -> float: ...
    @property
    def tan_half(self) -> float: ...
    @property
    def reach(self) -> float: ...
    @property
    def numeric_reach(self) -> float: ...

class HeightChange:
    @property
    def id(self) -> str: ...
    @property
    def bottom(self) -> float: ...
    @property
    def above_chassis(self) -> float: ...

class EnvelopeReport:
    @property
    def far(self) -> float: ...
    @property
    def ceiling(self) -> float | None: ...
    @property
    def chassis(self) -> CameraEnvelope: ...
    @property
    def wrist(self) -> list[CameraEnvelope]: ...
    @property
    def wrist_reach(self) -> float: ...
    @property
    def band(self) -> float | None: ...
    @property
    def numeric_max_error(self) -> float: ...
    @property
    def height_changes(self) -> list[HeightChange]: ...

class DistanceField:
    @property
    def origin(self) -> _FloatArray: ...  # (2,)
    @property
    def resolution(self) -> float: ...
    @property
    def rows(self) -> int: ...
    @property
    def cols(self) -> int: ...
    @property
    def source(self) -> _FloatArray: ...  # (2,)
    @property
    def snap(self) -> float: ...
    @property
    def metres(self) -> _FloatArray: ...  # (rows, cols), +inf: no path

class DrivenPath:
    @property
    def points(self) -> _FloatArray: ...  # (N, 2)
    @property
    def charged(self) -> _FloatArray: ...  # (N,)
    @property
    def length(self) -> float: ...
    @property
    def unpaid_offsets(self) -> float: ...
    def geometric_length(self) -> float: ...

class RouteStation:
    @property
    def viewpoint(self) -> int: ...
    @property
    def step(self) -> float: ...
    @property
    def cumulative(self) -> float: ...
    @property
    def gain(self) -> float: ...

class RouteResult:
    @property
    def stations(self) -> list[RouteStation]: ...
    @property
    def budget_used(self) -> float: ...
    @property
    def unreachable_viewpoints(self) -> list[int]: ...

class PlannedRoute:
    @property
    def planner(self) -> str: ...
    @property
    def configuration(self) -> Configuration: ...
    @property
    def distance(self) -> TravelModel: ...
    @property
    def status(self) -> PlanStatus: ...
    @property
    def info(self) -> dict[str, float]: ...
    @property
    def route(self) -> RouteResult: ...
    @property
    def legs(self) -> list[DrivenPath]: ...
    @property
    def station_xy(self) -> _FloatArray: ...  # (K, 2)

class TravelCosts:
    @property
    def model(self) -> TravelModel: ...
    @property
    def sites(self) -> _FloatArray: ...  # (S, 2)
    @property
    def size(self) -> int: ...
    def from_site(self, from_site: int) -> _FloatArray: ...  # (S,)
    def from_point(self, from_xy: _XY) -> _FloatArray: ...  # (S,)
    def precompute(self, threads: int = 1) -> None: ...

class OccupancyGrid:
    @property
    def rows(self) -> int: ...
    @property
    def cols(self) -> int: ...
    @property
    def resolution(self) -> float: ...
    @property
    def inflation(self) -> float: ...
    @property
    def origin(self) -> _FloatArray: ...  # (2,)
    @property
    def occupied(self) -> _BoolArray: ...  # (rows, cols)
    def occupied_count(self) -> int: ...
    def cell_centre(self, row: int, col: int) -> _FloatArray: ...
    def nearest_cell(self, xy: _XY) -> tuple[int, int]: ...
    def is_occupied(self, row: int, col: int) -> bool: ...

class Engine:
    @staticmethod
    def from_scene_folder(
        dir: str, robot: str = "", options: EngineOptions = ...
    ) -> Engine: ...
    @staticmethod
    def from_files(
        manifest: str, scenario: str = "", robot: str = "", options: EngineOptions = ...
    ) -> Engine: ...
    @property
    def options(self) -> EngineOptions: ...
    @property
    def camera(self) -> CameraIntrinsics: ...
    @property
    def change_ids(self) -> list[str]: ...
    @property
    def element_ids(self) -> list[str]: ...
    @property
    def scene_name(self) -> str: ...
    @property
    def start(self) -> _FloatArray | None: ...
    @property
    def budget(self) -> float: ...
    @property
    def robot_name(self) -> str: ...
    @property
    def postures(self) -> list[str]: ...
    def score_changes(
        self, poses: _PoseLike, layout: PoseLayout | None = None, frame: _Frame = "link"
    ) -> EvidenceCounts: ...
    def score_elements(
        self,
        elements: list[str],
        poses: _PoseLike,
        layout: PoseLayout | None = None,
        frame: _Frame = "link",
    ) -> EvidenceCounts: ...
    def candidate_poses(self) -> PoseSet: ...
    def envelope(self) -> EnvelopeReport: ...
    def distance(self, from_xy: _XY, to_xy: _XY) -> float | None: ...
    def distances(self, from_xy: _XY, to_xy: npt.ArrayLike) -> _FloatArray: ...
    def distance_field(self, from_xy: _XY) -> DistanceField | None: ...
    def driven_path(self, from_xy: _XY, to_xy: _XY) -> DrivenPath | None: ...
    @property
    def grid(self) -> OccupancyGrid: ...
    @overload
    def plan_route(self, options: PlanOptions = ...) -> PlannedRoute: ...
    @overload
    def plan_route(
        self,
        visibility: npt.ArrayLike,
        viewpoint_xy: npt.ArrayLike,
        options: PlanOptions = ...,
    ) -> PlannedRoute: ...
    def planner_visibility(self, configuration: Configuration) -> _FloatArray: ...
    def travel_costs(self, model: TravelModel) -> TravelCosts: ...
    @staticmethod
    def planners() -> list[str]: ...

def values_per_pose(layout: PoseLayout) -> int: ...
def read_poses(
    poses: _PoseLike,
    layout: PoseLayout | None = None,
    argument: str = "poses",
    frame: _Frame = "link",
) -> _FloatArray: ...  # (N, 4, 4) world_from_link
def link_from_optical() -> _FloatArray: ...  # (4, 4)
def to_optical(poses: _PoseLike, layout: PoseLayout | None = None) -> _FloatArray: ...
def to_link(poses: _PoseLike, layout: PoseLayout | None = None) -> _FloatArray: ...
def shipped_scenes_dir() -> str: ...
def default_scene_dir() -> str: ...
def default_robot_path() -> str: ...
