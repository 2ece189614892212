"""Type stubs of the native module (rust/fdcc-py). Units are SI: m, rad,
N, N m, s; wrenches ``[fx, fy, fz, tx, ty, tz]``; quaternions
``[x, y, z, w]``. Array arguments take any array-like of numbers; float64
arrays are read in place."""

from os import PathLike
from typing import Dict, Iterator, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

ArrayLike = Union[npt.ArrayLike, Sequence[float]]
Vector = npt.NDArray[np.float64]

__version__: str

class Error(Exception):
    """Base class of every fdcc error; ``status`` is the C ABI's code."""

    status: int

class SizeError(Error):
    """An array has the wrong length or shape (FDCC_ERR_SIZE)."""

class NonFiniteError(Error):
    """NaN or infinity, or a quaternion far from unit length (FDCC_ERR_NON_FINITE)."""

class UrdfError(Error):
    """The URDF is malformed or physically invalid (FDCC_ERR_URDF)."""

class UnknownLinkError(Error):
    """A link name is not in the URDF (FDCC_ERR_UNKNOWN_LINK)."""

class ChainError(Error):
    """The links do not form the required chain (FDCC_ERR_CHAIN)."""

class UnsupportedJointError(Error):
    """A floating or planar joint on the chain (FDCC_ERR_UNSUPPORTED_JOINT)."""

class InvalidParamError(Error):
    """A parameter out of range, or a YAML key that is not one (FDCC_ERR_INVALID_PARAM)."""

class InvalidPeriodError(Error):
    """The period is not finite and positive, or exceeds max_period (FDCC_ERR_INVALID_PERIOD)."""

class NumericalError(Error):
    """The dynamics produced a non-finite result; rolled back (FDCC_ERR_NUMERICAL)."""

class PanicError(Error):
    """A panic inside the library (a bug); the controller is poisoned until reset() (FDCC_ERR_PANIC)."""

class PoisonedError(Error):
    """The controller is poisoned by an earlier panic until reset() (FDCC_ERR_POISONED)."""

class MeasurementError(Error):
    """A joint state that cannot be true; the last command holds (FDCC_ERR_MEASUREMENT)."""

class NoCommandError(Error):
    """No command yet: reset the controller first (FDCC_ERR_NO_COMMAND)."""

class UnknownParamError(Error):
    """A path that is not in the parameter table (FDCC_ERR_UNKNOWN_PARAM)."""

class PosesError(Error):
    """Tool identification: too few or too alike orientations, or a negative mass (FDCC_ERR_POSES)."""

def identify_tool(orientations: ArrayLike, wrenches: ArrayLike, gravity: Optional[ArrayLike] = None) -> Dict[str, object]:
    """Mass, centre of mass and sensor offsets from readings at rest: orientations (n, 4) xyzw of the
    sensor in the base, wrenches (n, 6) untared in the sensor frame, gravity (default (0, 0, -9.81)).
    Returns mass, com, force_bias, torque_bias, residual_force, residual_torque, condition."""

class Model:
    """A kinematic chain from a URDF, base link to tip link."""

    @staticmethod
    def from_urdf(xml: str, base: str = "base_link", tip: str = "tcp") -> "Model":
        """The chain of a URDF document given as text."""
    @staticmethod
    def from_urdf_file(path: Union[str, PathLike], base: str = "base_link", tip: str = "tcp") -> "Model":
        """The chain of a URDF file."""
    @property
    def dof(self) -> int:
        """Number of moving joints."""
    @property
    def joint_names(self) -> List[str]:
        """The moving joints, base to tip."""
    @property
    def base(self) -> str: ...
    @property
    def tip(self) -> str: ...
    def joint_limits(self) -> Tuple[Vector, Vector, Vector, Vector]:
        """(lower, upper, velocity, acceleration): rad or m, per s, per s^2; +-inf where none."""
    def forward_kinematics(self, q: ArrayLike, link: Optional[str] = None) -> Tuple[Vector, Vector]:
        """Pose of the tip (or ``link``) in the base frame: (position [m], quaternion xyzw)."""
    def jacobian(self, q: ArrayLike, link: Optional[str] = None) -> Vector:
        """(6, n): rows [v; w], base axes, reference point at the frame's origin."""
    def mass_matrix(self, q: ArrayLike) -> Vector:
        """(n, n) joint-space inertia from the URDF inertias (CRBA)."""
    def inverse_dynamics(self, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike, gravity: Optional[ArrayLike] = None) -> Vector:
        """Joint torques [N m or N] (RNEA); gravity in the base frame, default (0, 0, -9.81) m/s^2."""
    def forward_dynamics(self, q: ArrayLike, qd: ArrayLike, tau: ArrayLike, gravity: Optional[ArrayLike] = None) -> Vector:
        """Joint accelerations [rad/s^2 or m/s^2] (ABA) under torques ``tau``."""

class Params:
    """Controller parameters by the parameter table's paths (docs/parameters.md)."""

    def __init__(self, values: Optional[Mapping[str, float]] = None) -> None:
        """The defaults, then ``values`` by path."""
    @staticmethod
    def from_yaml(path_or_text: Union[str, PathLike], controller: Optional[str] = None) -> "Params":
        """The ROS controllers' YAML (a file or its text); controller names
        the namespace to read in a file of several."""
    @staticmethod
    def paths() -> List[str]:
        """Every path of the table."""
    @staticmethod
    def info(path: str) -> Dict[str, object]:
        """unit, doc, min, max, default and live of a path."""
    @property
    def links(self) -> Dict[str, Optional[str]]:
        """The links a YAML named: base, tip, compliance, sensor."""
    def __getitem__(self, path: str) -> float: ...
    def __setitem__(self, path: str, value: float) -> None: ...
    def __contains__(self, path: str) -> bool: ...
    def __iter__(self) -> Iterator[str]: ...
    def __len__(self) -> int: ...
    def to_dict(self) -> Dict[str, float]: ...
    def copy(self) -> "Params": ...
    def force_control(self) -> "Params":
        """A copy without a spring (a force controller's), the rest kept."""

class State:
    """The compliance frame after an update (base frame, [linear; angular])."""

    @property
    def position(self) -> Vector:
        """m"""
    @property
    def orientation(self) -> Vector:
        """quaternion [x, y, z, w]"""
    @property
    def twist(self) -> Vector:
        """m/s, rad/s"""
    @property
    def acceleration(self) -> Vector:
        """m/s^2, rad/s^2"""
    @property
    def net_wrench(self) -> Vector:
        """N, N m (eq. 8)"""
    @property
    def sensor_wrench(self) -> Vector:
        """N, N m, at the compliance point"""
    @property
    def spring_wrench(self) -> Vector:
        """N, N m (eq. 2)"""
    @property
    def control_wrench(self) -> Vector:
        """N, N m (eq. 13)"""

class Controller:
    """FDCC on one chain. reset(q), then update(q_measured, wrench, period) each cycle."""

    def __init__(
        self,
        model: Model,
        compliance_link: Optional[str] = None,
        sensor_link: Optional[str] = None,
        params: Optional[Params] = None,
    ) -> None: ...
    @property
    def dof(self) -> int: ...
    def reset(self, q: ArrayLike) -> None:
        """Start at the measured joints, at rest; the target is where the frame is."""
    def set_state(self, q: ArrayLike, qd: ArrayLike) -> None:
        """Set the virtual joints and velocities (the command)."""
    def update(self, q_measured: ArrayLike, wrench: ArrayLike, period: float) -> Tuple[Vector, Vector]:
        """One cycle: measured joints, sensor wrench (sensor frame, N and N m), period (s) -> (q_cmd, qd_cmd)."""
    def resynced(self) -> bool:
        """Whether the last accepted update re-synced to the measured joints (command = measured, at rest)."""
    def command(self) -> Tuple[Vector, Vector]:
        """The last good command; NoCommandError before the first one."""
    def set_target_pose(self, position: ArrayLike, quaternion_xyzw: ArrayLike) -> None:
        """Target of the compliance frame, base frame (m, unit quaternion xyzw)."""
    def target_pose(self) -> Tuple[Vector, Vector]: ...
    def set_target_wrench(self, wrench: ArrayLike) -> None:
        """N, N m; base frame (compliance frame with hand_frame_control)."""
    def set_sensor_valid(self, valid: bool) -> None:
        """False: the sensor is lost, the controller holds (see holding); True: it is back."""
    @property
    def holding(self) -> bool:
        """Holding because of a lost sensor, until a target is set with the sensor valid."""
    def set_target_twist(self, twist: ArrayLike, in_compliance_frame: object = False) -> None:
        """m/s, rad/s; moves the target pose."""
    def set_posture(self, q_rest: Optional[ArrayLike]) -> None:
        """The posture spring's rest posture; None: the posture at each reset."""
    @property
    def posture(self) -> Vector: ...
    def tare(self) -> None:
        """The sensor's current reading becomes its bias."""
    def state(self) -> State: ...
    @property
    def params(self) -> Params: ...
    def set_params(self, params: Params) -> None: ...
    def set_param(self, path: str, value: float) -> None: ...
    def get_param(self, path: str) -> float: ...
    def _panic_next_update(self) -> None:
        """Test hook: the next update panics inside the library."""
    def stabilizer(self) -> Tuple[Vector, float]:
        """(damping_scale[6], oscillation_index)."""
