# Types of the module slender (python/*.cpp; docs/python.md). SI throughout: m, rad, N, N·m, kg.
# Frames: W world, D disk, T tool; X_AB the pose of B in A as a 4 × 4 homogeneous matrix.
from typing import Optional, Sequence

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
    ok: bool
    message: str

def stiffness(robot: Robot, sections: ArrayLike, payloads_kg: Sequence[float], hold: str = "displacement",
              friction: str = "pull", options: Optional[Options] = None) -> StiffnessSweep: ...
