# Types of the module slender (python/*.cpp; docs/python.md). SI throughout: m, rad, N, N·m, kg.
# Frames: W world, D disk, T tool; X_AB the pose of B in A as a 4 × 4 homogeneous matrix.
from typing import Any, Callable, Optional, Sequence

import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]
ArrayLike = npt.ArrayLike

class Error(ValueError): ...
class InvalidArgument(Error): ...
class ParseError(Error): ...

class Robot:
    @property
    def name(self) -> str: ...
    @property
    def path(self) -> str: ...
    @property
    def dof(self) -> int: ...
    @property
    def coordinate_count(self) -> int: ...
    @property
    def coordinate_names(self) -> list[str]: ...  # 's2j7', 's1j3.bend_x', 's1j3.bend_y', 's1j3.twist'
    @property
    def joint_count(self) -> int: ...
    @property
    def section_count(self) -> int: ...
    @property
    def cable_count(self) -> int: ...
    @property
    def disk_count(self) -> int: ...
    @property
    def cable_names(self) -> list[str]: ...
    @property
    def section_names(self) -> list[str]: ...
    @property
    def section_dofs(self) -> list[int]: ...
    @property
    def total_length(self) -> float: ...
    @property
    def outer_diameter(self) -> float: ...
    @property
    def tool_mass(self) -> float: ...
    @property
    def gravity_W(self) -> FloatArray: ...  # (3,) [m/s²]
    @property
    def joint_limits(self) -> FloatArray: ...  # (coordinate_count, 2) [rad]
    @property
    def X_WB(self) -> FloatArray: ...  # (4, 4)
    @property
    def X_LT(self) -> FloatArray: ...  # (4, 4)

def load_robot(path: Optional[str] = None) -> Robot: ...
def parse_robot(yaml_text: str, file_name: str = "<string>") -> Robot: ...
def default_robot_path() -> str: ...
def data_directory() -> str: ...

class ForwardKinematics:
    joint_angles: FloatArray  # (coordinate_count,) [rad]
    X_WD: FloatArray  # (disk_count, 4, 4) [m]
    X_WT: FloatArray  # (4, 4) [m]
    J_T_q: Optional[FloatArray]  # (6, coordinate_count)

def forward(robot: Robot, q: ArrayLike, with_jacobian: bool = False) -> ForwardKinematics: ...
def cable_length_changes(robot: Robot, q: ArrayLike) -> FloatArray: ...  # (cable_count,) [m]
def cable_jacobian(robot: Robot, q: ArrayLike) -> FloatArray: ...  # (cable_count, coordinate_count) [m/rad]
def shape(robot: Robot, name: str = "straight", cc_radius: float = 0.56414) -> FloatArray: ...  # (section_count, 2) [rad]
def joints_from_sections(robot: Robot, sections: ArrayLike, clamp: bool = False) -> FloatArray: ...
def sections_from_joints(robot: Robot, q: ArrayLike) -> FloatArray: ...
def configuration_numbers(robot: Robot, sections: ArrayLike) -> FloatArray: ...  # (dof,) [rad]

class Options:
    residual_tolerance: float  # [N·m]
    constraint_tolerance: float  # [rad]
    max_iterations: int
    max_step: float  # [rad]
    wall_activation_stiffness: float  # [N/m]
    line_search_halvings: int
    armijo: float
    watchdog_steps: int
    watchdog_growth: float
    limit_retries: int
    levenberg_marquardt_tries: int
    stall_window: int
    stall_ratio: float
    pseudo_time_steps: int
    pseudo_time_initial: float
    pseudo_time_growth: float
    pseudo_time_rise: float
    pseudo_time_least_damping: float  # [N·m/rad]
    continuation_first: int
    continuation_most: int
    friction_continuation: bool
    accept_sticking: bool
    pretension_shortfall: float
    fallbacks: bool
    stability: str  # 'none' | 'definiteness' | 'eigenvalue'
    sum_sensitivity: bool
    def __init__(self) -> None: ...
    def validate(self) -> None: ...

class Summary:
    warm_start: bool
    cold_restart: bool
    min_map_restart: bool
    kinematic_start: bool
    continuation_steps: int
    friction_continuation_steps: int
    solves: int
    newton_steps: int
    line_search_backtracks: int
    levenberg_marquardt_steps: int
    watchdog_steps: int
    pseudo_time_steps: int
    pseudo_time_rejections: int
    final_pseudo_time: float
    stall_reasons: list[str]
    attempts: list[str]

class WallForce:
    disk: int
    force_W: FloatArray  # (3,) [N]

class WallContact:
    wall: int
    wall_name: str
    disk: int
    force: float  # [N]
    gap: float  # [m]
    force_W: FloatArray  # (3,) [N]

class StaticsResult:
    @property
    def status(self) -> str: ...  # 'converged', 'not converged (iteration limit)', 'infeasible', ...
    @property
    def converged(self) -> bool: ...
    message: str
    iterations: int
    residual: float  # [N·m]
    joint_angles: FloatArray  # (coordinate_count,) [rad]
    tensions: FloatArray  # (cable_count,) [N]
    displacements: FloatArray  # (cable_count,) [m]
    length_changes: FloatArray  # (cable_count,) [m]
    stretches: FloatArray  # (cable_count,) [m]
    contact_moments: FloatArray  # (coordinate_count,) [N·m]
    at_limit: list[bool]
    slack_cables: list[str]
    @property
    def X_WT(self) -> FloatArray: ...  # (4, 4)
    wall_forces: list[WallForce]
    wall_contacts: list[WallContact]
    min_wall_gap: float  # [m]
    friction_fraction: float
    stability_checked: bool
    stable: bool
    min_stiffness_eigenvalue: float  # [N·m/rad]
    control_mode: str
    sum_sensitivity: FloatArray  # (coordinate_count, dof)
    summary: Summary
    friction_state: list[CableFrictionState]  # a hold's; empty for the sliding solves
    def brief_report(self) -> str: ...
    def full_report(self) -> str: ...

class Workspace:
    def __init__(self) -> None: ...

def inverse(robot: Robot, sections: Optional[ArrayLike] = None, *, q: Optional[ArrayLike] = None,
            payload_kg: float = 0.0, tool_force_W: Optional[ArrayLike] = None,
            tool_moment_W: Optional[ArrayLike] = None, friction: str = "pull",
            options: Optional[Options] = None, warm_start: Optional[StaticsResult] = None,
            workspace: Optional[Workspace] = None) -> StaticsResult: ...
def forward_tension(robot: Robot, tensions: ArrayLike, *, q_start: Optional[ArrayLike] = None,
                    payload_kg: float = 0.0, tool_force_W: Optional[ArrayLike] = None,
                    tool_moment_W: Optional[ArrayLike] = None, friction: str = "pull",
                    options: Optional[Options] = None, workspace: Optional[Workspace] = None) -> StaticsResult: ...
def forward_displacement(robot: Robot, displacements: ArrayLike, *, q_start: Optional[ArrayLike] = None,
                         start: Optional[StaticsResult] = None, payload_kg: float = 0.0,
                         tool_force_W: Optional[ArrayLike] = None, tool_moment_W: Optional[ArrayLike] = None,
                         friction: str = "pull", options: Optional[Options] = None,
                         workspace: Optional[Workspace] = None) -> StaticsResult: ...

class CableFrictionState:
    rest_lengths: FloatArray  # (pieces + 1,) [m]: outside the arm, then each piece from the base
    slips: FloatArray  # (pieces,) [m], + towards the anchor

def hold(robot: Robot, start: StaticsResult, *, displacements: Optional[ArrayLike] = None, payload_kg: float = 0.0,
         tool_force_W: Optional[ArrayLike] = None, tool_moment_W: Optional[ArrayLike] = None,
         friction: str = "stick", options: Optional[Options] = None,
         workspace: Optional[Workspace] = None) -> StaticsResult: ...

class DeflectionPoint:
    payload_mass: float  # [kg]
    deflection: float  # [m]
    displacement_W: FloatArray  # (3,) [m]
    max_tension: float  # [N]
    result: StaticsResult
    start: str

class StiffnessSweep:
    unloaded: StaticsResult
    points: list[DeflectionPoint]
    ok: bool  # status == "complete"
    status: str  # "complete", "unloaded failed" or "point failed"
    message: str

def stiffness(robot: Robot, sections: ArrayLike, payloads_kg: Sequence[float], hold: str = "displacement",
              friction: str = "pull", options: Optional[Options] = None) -> StiffnessSweep: ...

def forward_mixed(robot: Robot, hold: str, *, displacements: Optional[ArrayLike] = None,
                  tensions: Optional[ArrayLike] = None, q_start: Optional[ArrayLike] = None,
                  start: Optional[StaticsResult] = None, payload_kg: float = 0.0,
                  tool_force_W: Optional[ArrayLike] = None, tool_moment_W: Optional[ArrayLike] = None,
                  friction: str = "pull", options: Optional[Options] = None,
                  workspace: Optional[Workspace] = None) -> StaticsResult: ...

class Reversal:
    cable: int  # index into robot.cable_names; -1: every cable
    status: str
    converged: bool
    message: str
    tension_before: float  # [N]
    tension_after: float  # [N]
    tool_displacement: float  # [m]
    tool_rotation: float  # [rad]
    largest_disk_displacement: float  # [m]
    largest_disk: int

class ReversalReport:
    base: StaticsResult
    cables: list[Reversal]
    all: Reversal
    largest: int  # index into cables, -1 when none converged

def friction_reversals(robot: Robot, sections: Optional[ArrayLike] = None, *, q: Optional[ArrayLike] = None,
                       payload_kg: float = 0.0, tool_force_W: Optional[ArrayLike] = None,
                       tool_moment_W: Optional[ArrayLike] = None, friction: str = "pull",
                       options: Optional[Options] = None) -> ReversalReport: ...

# --- scenes, navigation, reach (planning_bindings.cpp) ---------------------------------------

class Combustor:
    axis_point_W: FloatArray  # (3,) [m]
    axis_direction_W: FloatArray  # (3,)
    midline_radius: float  # [m]
    annulus_height: float  # [m]
    axial_depth: float  # [m]
    inner_radius: float  # [m]
    outer_radius: float  # [m]

class Port:
    entry_W: FloatArray  # (3,) [m]
    direction_W: FloatArray  # (3,)
    diameter: float  # [m]
    length: float  # [m]
    inner_end_W: FloatArray  # (3,) [m]

class FeedStage:
    tube_diameter: float  # [m]
    travel: float  # [m]

class ToolGeometry:
    nozzle_offset: float  # [m]
    stand_off: float  # [m]
    mass: float  # [kg]

class CPath:
    offset: float  # [m]
    start: float  # [m]
    ramp: float  # [m]

class Obstacle:
    name: str
    kind: str  # 'cylinder', 'plane' or 'box'
    point_W: FloatArray
    point2_W: FloatArray
    radius: float
    normal_W: FloatArray
    half_extents: FloatArray
    R_WB: FloatArray  # (3, 3)

class Scene:
    name: str
    combustor: Combustor
    port: Port
    feed: FeedStage
    tool: ToolGeometry
    c_path: CPath
    obstacles: list[Obstacle]
    repair_patch_offset: float  # [m]
    port_offset: float  # [m]

def load_scene(path: Optional[str] = None) -> Scene: ...
def parse_scene(yaml_text: str, file_name: str = "<string>") -> Scene: ...
def default_scene_path() -> str: ...

class Clearance:
    distance: float  # [m], negative: penetration
    surface: str
    disk: int  # 0 the base disk, -1 the feed tube
    is_backbone: bool
    section: int  # 0-based, -1 the feed tube
    robot_part: str

class StagePeak:
    stage: str
    tension: float  # [N]
    rated_load: float  # [N]
    cable: str
    step: int

class PlanSummary:
    feed_travel: float
    worst_deviation: float
    worst_deviation_step: int
    worst_deviation_disk: int
    worst_deviation_section: int
    least_clearance: Optional[float]  # None without steps
    least_clearance_step: int
    least_clearance_where: Clearance
    least_loaded_clearance: Optional[float]  # None without statics
    least_loaded_clearance_step: int
    least_loaded_clearance_where: Clearance
    loaded_collision_steps: int
    worst_loaded_deviation: float
    worst_loaded_deviation_step: int
    peak_wall_force: float
    peak_wall_force_step: int
    wall_steps: int
    sticking_steps: int
    least_friction_fraction: float
    below_pretension_steps: int
    least_tension: float
    least_tension_cable: str
    peaks: list[StagePeak]

class Plan:
    status: str
    message: str
    complete: bool
    check_message: str
    partial: bool
    retraction: bool
    full_feed: float  # [m]
    summary: PlanSummary
    def __len__(self) -> int: ...
    feed: FloatArray  # (n,) [m]
    X_WB: FloatArray  # (n, 4, 4)
    configurations: FloatArray  # (n, section_count, 2) [rad]
    joint_angles: FloatArray  # (n, coordinate_count) [rad]
    max_deviation: FloatArray  # (n,) [m]
    deviation_disk: npt.NDArray[np.int32]  # (n,)
    clearance: FloatArray  # (n,) [m]
    clearances: list[Clearance]
    p_WT: FloatArray  # (n, 3) [m]
    shapes: list[str]
    has_statics: list[bool]
    statics_steps: npt.NDArray[np.int32]  # (m,)
    tensions: FloatArray  # (m, cable_count) [N]
    displacements: FloatArray  # (m, cable_count) [m]
    statics_joint_angles: FloatArray  # (m, coordinate_count) [rad]
    loaded_clearance: FloatArray  # (m,) [m]
    friction_fraction: FloatArray  # (m,)
    wall_force: FloatArray  # (m,) [N]
    friction: list[list[str]]
    def summary_json(self) -> dict[str, Any]: ...
    def to_json(self) -> dict[str, Any]: ...

class WorkSite:
    feed: float  # [m]
    configuration: FloatArray  # (section_count, 2) [rad]
    p_WT: FloatArray  # (3,) [m]
    heading_W: FloatArray  # (3,)

class ReachTarget:
    def __init__(self, point_W: ArrayLike, normal_W: ArrayLike) -> None: ...
    point_W: FloatArray  # (3,) [m]
    normal_W: FloatArray  # (3,)

class ReachResult:
    status: str
    success: bool
    reached: bool
    held: bool
    clear: bool
    position_error: float  # [m]
    angle_error: float  # [rad]
    statics_offset: float  # [m]
    configuration: FloatArray  # (section_count, 2) [rad]
    X_WT: FloatArray  # (4, 4)
    p_nozzle_W: FloatArray  # (3,) [m]
    clearance: Optional[Clearance]  # None when not checked
    peak_tension: float  # [N]
    peak_cable: str
    statics: StaticsResult
    has_statics: bool
    starts: int
    iterations: int
    statics_solves: int
    message: str
    def to_json(self) -> dict[str, Any]: ...

class PatchPoint:
    target: ReachTarget
    result: ReachResult
    axial: float  # [m]
    circumferential: float  # [m]

class PatchMap:
    points: list[PatchPoint]
    reachable: int
    size: float  # [m]
    offset: float  # [m]
    def to_json(self) -> dict[str, Any]: ...

class Planner:
    def __init__(self, robot: Robot, scene: Optional[Scene] = None, *, waypoints_W: Optional[ArrayLike] = None,
                 path_csv: Optional[str] = None, step: float = 0.001, payload_kg: Optional[float] = None,
                 with_statics: bool = True, statics_every: int = 1, port_contact: bool = False,
                 port_wall: Optional[str] = None, follow: str = "even", final_feed: Optional[float] = None, midline_c: bool = False,
                 progress: Optional[Callable[[int, int], None]] = None) -> None: ...
    robot: Robot  # mounted on the feed at feed 0
    scene: Scene
    full_feed: float  # [m]
    path_length: float  # [m]
    def path_point(self, sigma: float) -> FloatArray: ...
    def X_WB(self, feed: float) -> FloatArray: ...
    def disk_frames(self, feed: float, q: ArrayLike) -> FloatArray: ...  # (disk_count, 4, 4)
    def clearance(self, X_WD: ArrayLike) -> Clearance: ...
    def insert(self) -> Plan: ...
    def retract(self, insertion: Plan) -> Plan: ...
    def work_site(self, plan: Optional[Plan] = None) -> WorkSite: ...
    def liner_target(self, point_W: ArrayLike, tolerance: float = 0.001) -> ReachTarget: ...
    def reach(self, target: Optional[ReachTarget] = None, *, site: Optional[WorkSite] = None,
              patch_offset: Optional[float] = None) -> ReachResult: ...
    def patch_targets(self, site: WorkSite, size: float = 0.040, points: int = 5,
                      offset: Optional[float] = None) -> list[ReachTarget]: ...
    def map_patch(self, site: Optional[WorkSite] = None, *, size: float = 0.040, points: int = 5,
                  offset: Optional[float] = None,
                  progress: Optional[Callable[[int, int], None]] = None) -> PatchMap: ...

# --- experiments and fits (experiment_bindings.cpp) --------------------------------------------

class FrictionData:
    cable_angle: FloatArray  # (n,) [rad]
    weight_force: FloatArray  # (n,) [N]
    load_cell_force: FloatArray  # (n,) [N]
    rows: list[int]
    comments: list[str]
    source: str

def load_friction_data(path: Optional[str] = None) -> FrictionData: ...

class AngleFit:
    cable_angle: float  # [rad]
    sample_count: int
    mu: float
    mu_standard_error: float
    r_squared: float
    rows: list[int]
    normal_forces: list[float]  # [N]
    friction_forces: list[float]  # [N]
    residuals: list[float]  # [N]

class FrictionFit:
    angles: list[AngleFit]
    coefficients: list[float]  # (c0, c1, c2), ψ in rad
    standard_errors: list[float]
    covariance: FloatArray  # (3, 3)
    coefficients_per_degree: list[float]
    standard_errors_per_degree: list[float]
    is_exact_fit: bool
    chi_square: float
    degrees_of_freedom: int
    quadratic_residuals: list[float]
    sample_count: int
    def mu(self, psi: float) -> float: ...
    def mu_standard_error(self, psi: float) -> float: ...

def fit_friction(cable_angle: ArrayLike, weight_force: ArrayLike, load_cell_force: ArrayLike, *,
                 rows: Optional[Sequence[int]] = None, source: str = "",
                 angle_tolerance: float = 1e-6) -> FrictionFit: ...

class ExperimentReport:
    name: str
    title: str
    headline: str
    text: str
    json: dict[str, Any]
    plots: list[tuple[str, str]]
    status: str  # 'complete', 'solve failed', 'refused'
    ok: bool  # status == 'complete' (read-only)
    message: str
    written: list[str]
    def write_plots(self, dir: str) -> list[str]: ...

def experiment_friction(data: Optional[str] = None, *, robot: Optional[str] = None,
                        write_robot: Optional[str] = None, out_dir: str = "out/experiments") -> ExperimentReport: ...
def experiment_section(measured: Optional[str] = None, *, steps: Optional[int] = None, payload_kg: float = 0.0908,
                       robot: Optional[str] = None, rig: str = "vertical",
                       out_dir: str = "out/experiments") -> ExperimentReport: ...
def experiment_cc(measured: Optional[str] = None, *, radius: float = 0.56414, payload_kg: float = 0.0,
                  robot: Optional[str] = None, rig: str = "vertical",
                  out_dir: str = "out/experiments") -> ExperimentReport: ...
def experiment_stiffness(measured: Optional[str] = None, *, radius: float = 0.56414,
                         payloads_kg: Optional[Sequence[float]] = None, robot: Optional[str] = None,
                         rig: str = "vertical", out_dir: str = "out/experiments") -> ExperimentReport: ...
def fit(measured: Sequence[str], *, params: str = "cable_EA,mu,E_backbone", radius: float = 0.56414,
        max_iterations: int = 30, write_robot: Optional[str] = None, robot: Optional[str] = None,
        rig: str = "vertical") -> ExperimentReport: ...

# --- the simulated closed loop (control_bindings.cpp) ------------------------------------------

class TrackingResult:
    status: str  # 'met', 'not met', 'plant failed'
    met: bool  # status == 'met' (read-only)
    plant_failed: bool  # status == 'plant failed' (read-only)
    message: str
    cycles: int
    first_error: float  # [m]
    error: float  # [m]
    error_marker: int
    errors: list[float]  # [m]
    saturated: bool
    tension_guarded: bool
    commanded: FloatArray  # [rad]

class HoldResult:
    met: bool
    configuration: FloatArray  # (section_count, 2) [rad]
    open_loop: StaticsResult
    tracking: TrackingResult
    arm: StaticsResult
    motors: FloatArray  # (cable_count,) [m]
    targets: FloatArray  # (markers, 3) [m]
    reversals: int
    def to_json(self) -> dict[str, Any]: ...

def hold_shape(robot: Robot, sections: Optional[ArrayLike] = None, *, q: Optional[ArrayLike] = None,
               payload_kg: float = 0.0, tool_force_W: Optional[ArrayLike] = None,
               tool_moment_W: Optional[ArrayLike] = None, friction: str = "pull", measure: str = "tool",
               correct: str = "all", cycles: int = 30, tolerance: float = 0.5e-3, gain: float = 0.8,
               posture_gain: float = 0.2, tension_floor: float = 0.5) -> HoldResult: ...

class ClosedLoopSummary:
    steps: int
    worst_tracking_error: float  # [m]
    worst_tracking_step: int
    worst_first_move_error: float  # [m]
    steps_not_met: int
    cycles: int
    reversals: int
    worst_deviation: float  # [m]
    least_clearance: Optional[float]  # [m]; None without steps
    peak_tension: float  # [N]
    peak_tension_cable: str

class ClosedLoopResult:
    status: str
    message: str
    complete: bool
    summary: ClosedLoopSummary
    def __len__(self) -> int: ...
    feed: FloatArray  # (n,) [m]
    tracking_error: FloatArray  # (n,) [m]
    displacements: FloatArray  # (n, cable_count) [m]
    tensions: FloatArray  # (n, cable_count) [N]
    joint_angles: FloatArray  # (n, coordinate_count) [rad]
    deviation: FloatArray  # (n,) [m]
    clearance: FloatArray  # (n,) [m]
    p_WT: FloatArray  # (n, 3) [m]
    def to_json(self) -> dict[str, Any]: ...

def run_closed_loop(plan: Plan, *, measure: str = "tool", correct: str = "all", cycles: int = 8,
                    tolerance: float = 0.5e-3, gain: float = 0.8, posture_gain: float = 0.2,
                    tension_floor: float = 0.5, from_feed: float = 0.0,
                    progress: Optional[Callable[[int, int], None]] = None) -> ClosedLoopResult: ...
