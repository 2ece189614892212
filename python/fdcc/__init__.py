"""Forward Dynamics Compliance Control (Scherzinger et al., IROS 2017).

The Rust engine of the ``fdcc`` repository: a virtual model of the arm
(exact kinematics, nearly massless links, a chosen end-effector inertia, no
gravity) turns the sum of impedance, admittance and force-control wrenches
into joint position commands through forward dynamics.

    model = fdcc.Model.from_urdf_file("robots/ur10.urdf", base="base_link", tip="tcp")
    ctrl = fdcc.Controller(model, compliance_link="tcp", sensor_link="sensor_link")
    ctrl.reset(q)
    q_cmd, qd_cmd = ctrl.update(q_measured, wrench, 0.008)

Units are SI (m, rad, N, N m, s); wrenches are ``[fx, fy, fz, tx, ty, tz]``,
quaternions ``[x, y, z, w]``. Errors are ``fdcc.Error`` subclasses, one per
status of the C ABI (``err.status``).
"""

from ._fdcc import (
    ChainError,
    Controller,
    Error,
    InvalidParamError,
    InvalidPeriodError,
    MeasurementError,
    Model,
    NoCommandError,
    NonFiniteError,
    NumericalError,
    PanicError,
    Params,
    PoisonedError,
    PosesError,
    SizeError,
    State,
    UnknownLinkError,
    UnknownParamError,
    UnsupportedJointError,
    UrdfError,
    __version__,
    identify_tool,
)

__all__ = [
    "ChainError",
    "Controller",
    "Error",
    "InvalidParamError",
    "InvalidPeriodError",
    "MeasurementError",
    "Model",
    "NoCommandError",
    "NonFiniteError",
    "NumericalError",
    "PanicError",
    "Params",
    "PoisonedError",
    "PosesError",
    "SizeError",
    "State",
    "UnknownLinkError",
    "UnknownParamError",
    "UnsupportedJointError",
    "UrdfError",
    "__version__",
    "identify_tool",
]
