"""A position-controlled arm in MuJoCo, driven by fdcc: the project's second
simulator (the first is the `fdcc` program's own cell, rust/fdcc-cli).

What it models, as industrial joints behave:

- one joint position servo per joint: a MuJoCo position actuator with a
  stiff loop (``kp`` 1e6 N m/rad by default), critically damped on the
  joint's inertia, on joints with a geared motor's reflected inertia
  (``armature``); the physics steps 20 times per period of the fastest
  joint loop;
- the drives compensate the arm's own weight (MuJoCo's ``gravcomp`` on the
  links up to the flange), not the tool's: a servo deflects under the
  tool's weight and under every press, by the torque over its stiffness;
- the physics settles for ``settle`` seconds with the first command held
  before the controller starts, as a robot that has stood still;
- the command of each control cycle is held for the whole cycle and
  applied after a dead time of ``delay`` cycles;
- a force-torque sensor between the flange and the tool (the URDF's
  ``sensor_link`` and ``tcp``, 0.8 kg on the UR10), read every physics
  step and averaged over the control cycle, as an anti-aliasing filter
  does; the cell sets the controller's ``tool/mass`` and ``tool/com`` from
  the MuJoCo model;
- optionally a stiff table below the tool point (``Table``), either as a
  penalty spring and damper the cell applies (``contact="penalty"``) or as
  MuJoCo's own soft contact between a small sphere at the tool point and a
  plane (``contact="mujoco"``), matched to the same static stiffness;
- optionally a heavy tool (``CellOptions.tool_mass``, its centre of mass at
  the tool point).

The wrench handed to the controller is the environment's on the tool plus
the tool's weight and inertial force, as a real sensor measures it; the
controller removes the weight (``tool/mass``, ``tool/com``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import List, Optional

import mujoco
import numpy as np

import fdcc


def full_inertia(m: "mujoco.MjModel", d: "mujoco.MjData") -> np.ndarray:
    """The joint-space inertia (MuJoCo 3 and 4 spell mj_fullM differently)."""
    out = np.zeros((m.nv, m.nv))
    try:
        mujoco.mj_fullM(m, d, out)
    except TypeError:
        mujoco.mj_fullM(m, out, d.qM)
    return out


@dataclass
class Table:
    """A flat surface at height ``z`` (base frame, m) under the tool point.

    ``contact="penalty"``: a spring and damper on the tool point's depth
    below it, with Coulomb friction (regularised below 1 mm/s), applied
    every physics step.

    ``contact="mujoco"``: MuJoCo's own frictionless soft contact (a sphere
    of radius ``SPHERE`` at the tool point on a plane). Its solref is not in
    N/m: with the impedance ``d`` (solimp) MuJoCo solves ``a1 + d (b v + k
    r) = (1 - d) a0`` in the contact's direction (``k``, ``b`` its reference
    acceleration's gains, ``a0`` the acceleration without the contact), a
    spring of static stiffness ``m d k / (1 - d)`` on the apparent mass ``m
    / (1 - d)``, ``m`` the effective mass at the contact: a share ``d`` of
    any push is cancelled at once. The cell sets the solref so that the
    static stiffness and damping are ``stiffness`` and ``damping`` (see
    ``Cell``); the apparent mass during contact is then ``1 / (1 - d)``
    times the arm's (the two contact models differ, and both must be
    calm)."""

    z: float
    stiffness: float = 1e5  # N/m
    damping: float = 300.0  # N s/m
    friction: float = 0.2
    contact: str = "penalty"  # or "mujoco"
    impedance: float = 0.95  # MuJoCo's solimp d (its default dmax); contact_grid uses 0.5


SPHERE = 0.002  # m, the radius of the tool point's contact sphere


@dataclass
class CellOptions:
    rate: float = 125.0  # control rate, Hz
    kp: float = 1e6  # joint loop stiffness, N m/rad
    damping_ratio: float = 1.0  # of each joint loop on its inertia
    # The sensor: the mean of the cycle's physics steps (an anti-aliasing
    # filter), or False: the last step's reading (a sample).
    sensor_mean: bool = True
    armature: float = 0.1  # reflected motor inertia, kg m^2
    delay: int = 1  # dead time, control cycles
    steps_per_loop_period: int = 20
    table: Optional[Table] = None
    # A heavy tool: the tool body's (tcp) mass with its centre of mass at the
    # tool point; None keeps the URDF's.
    tool_mass: Optional[float] = None
    settle: float = 0.5  # s


@dataclass
class Log:
    t: List[float] = field(default_factory=list)
    tool: List[np.ndarray] = field(default_factory=list)  # tool point, base frame
    command: List[np.ndarray] = field(default_factory=list)  # commanded tool point
    contact: List[float] = field(default_factory=list)  # table's normal force, N (last physics step)
    contact_mean: List[float] = field(default_factory=list)  # its mean over the cycle
    contact_min: List[float] = field(default_factory=list)  # and its least and most
    contact_max: List[float] = field(default_factory=list)
    sensor: List[np.ndarray] = field(default_factory=list)  # the averaged reading


class Cell:
    """The arm of ``urdf`` (base ``base_link``, sensor ``sensor_link``, tool
    point ``tcp``) in MuJoCo, at ``q0``, under an fdcc controller with
    ``params``."""

    def __init__(self, urdf: str, q0, params: fdcc.Params, options: CellOptions = CellOptions()):
        self.o = options
        spec = mujoco.MjSpec.from_file(urdf)
        # Keep the URDF's fixed links as bodies: the sensor sits between
        # tool0 and sensor_link, the tool point is tcp.
        spec.compiler.fusestatic = False
        self.model_fdcc = fdcc.Model.from_urdf_file(urdf, base="base_link", tip="tcp")
        names = self.model_fdcc.joint_names
        for j in spec.joints:
            j.armature = options.armature
        if options.tool_mass is not None:
            tcp = spec.body("tcp")
            tcp.explicitinertial = True
            tcp.mass = options.tool_mass
            tcp.ipos = [0.0, 0.0, 0.0]
            # A compact block: a 0.1 m cube's inertia for its mass.
            tcp.fullinertia = [options.tool_mass * 0.01 / 6.0] * 3 + [0.0] * 3
        table = options.table
        mujoco_contact = table is not None and table.contact == "mujoco"
        if table is not None and table.contact not in ("penalty", "mujoco"):
            raise ValueError(f"unknown contact model {table.contact!r}")
        for g in spec.geoms:
            g.contype, g.conaffinity = 0, 0
        tool_bodies = {"sensor_link", "tcp"}
        for b in spec.bodies:
            if b.name not in tool_bodies and b.name != "world":
                b.gravcomp = 1.0
        spec.body("sensor_link").add_site(name="ft", pos=[0, 0, 0])
        tool = spec.body("tcp")
        tool.add_site(name="tool_point", pos=[0, 0, 0])
        if mujoco_contact:
            # Frictionless (condim 1); only the sphere and the plane collide.
            tool.add_geom(name="tool_sphere", type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[SPHERE, 0, 0],
                          pos=[0, 0, 0], contype=1, conaffinity=0, condim=1, mass=0.0, density=0.0)
            spec.worldbody.add_geom(name="table", type=mujoco.mjtGeom.mjGEOM_PLANE, size=[2, 2, 0.01],
                                    pos=[0, 0, table.z - SPHERE], contype=0, conaffinity=1, condim=1)
        spec.add_sensor(name="force", type=mujoco.mjtSensor.mjSENS_FORCE,
                        objtype=mujoco.mjtObj.mjOBJ_SITE, objname="ft")
        spec.add_sensor(name="torque", type=mujoco.mjtSensor.mjSENS_TORQUE,
                        objtype=mujoco.mjtObj.mjOBJ_SITE, objname="ft")
        for name in names:
            spec.add_actuator(
                name=name,
                target=name,
                trntype=mujoco.mjtTrn.mjTRN_JOINT,
                gaintype=mujoco.mjtGain.mjGAIN_FIXED,
                biastype=mujoco.mjtBias.mjBIAS_AFFINE,
                gainprm=[options.kp] + [0] * 9,
                biasprm=[0, -options.kp, 0] + [0] * 7,
            )
        spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
        m = spec.compile()
        d = mujoco.MjData(m)
        d.qpos[:] = q0
        mujoco.mj_forward(m, d)
        # Critical damping of each joint loop on its inertia; the step from
        # the fastest loop.
        inertia = np.diag(full_inertia(m, d))
        kv = 2.0 * options.damping_ratio * np.sqrt(options.kp * inertia)
        for i in range(m.nu):
            m.actuator_biasprm[i, 2] = -kv[i]
        period = 1.0 / options.rate
        fastest = math.sqrt(options.kp / inertia.min())
        # The table's own frequency on the tool point's effective mass
        # (along z, base frame) may be the fastest.
        self.effective_mass = effective_mass(m, d, m.site("tool_point").id)
        if table is not None:
            fastest = max(fastest, math.sqrt(table.stiffness / self.effective_mass))
        if mujoco_contact:
            # MuJoCo's regulariser is R = (1 - d) / d * A, A its estimate of
            # the contact's inverse effective mass. A negative solref
            # (-k_s, -b_s) comes out as the static stiffness k_s / (d R) and
            # damping b_s / (d R) (MuJoCo divides it by dmax^2 and scales it
            # by the impedance; test_contact_grid.py checks the stiffness to
            # 1 %): read R with the plane raised into the tool for one
            # forward pass, then k_s = d R stiffness, b_s = d R damping.
            dd = table.impedance
            plane = m.geom("table").id
            for name in ("tool_sphere", "table"):
                m.geom(name).solimp[:] = [dd, dd, 0.001, 0.5, 2.0]
            m.geom_pos[plane, 2] = d.site("tool_point").xpos[2]
            mujoco.mj_forward(m, d)
            rows = np.nonzero(d.efc_type == mujoco.mjtConstraint.mjCNSTR_CONTACT_FRICTIONLESS)[0]
            regulariser = float(d.efc_R[rows[0]])
            m.geom_pos[plane, 2] = table.z - SPHERE
            mujoco.mj_forward(m, d)
            for name in ("tool_sphere", "table"):
                m.geom(name).solref[:] = [-table.stiffness * regulariser * dd, -table.damping * regulariser * dd]
        loop_period = 2 * math.pi / fastest
        self.substeps = max(1, math.ceil(period / (loop_period / options.steps_per_loop_period)))
        m.opt.timestep = period / self.substeps
        d.ctrl[:] = q0
        self.m, self.d = m, d
        self.period = period
        for _ in range(round(options.settle / m.opt.timestep)):
            mujoco.mj_step(m, d)
        # The tool below the sensor (sensor_link and tcp of the URDF), for
        # the controller's gravity compensation.
        sensor = m.body("sensor_link").id
        site = d.site("ft")
        params = params.copy()
        params["tool/mass"] = float(m.body_subtreemass[sensor])
        com = site.xmat.reshape(3, 3).T @ (d.subtree_com[sensor] - site.xpos)
        for axis, v in zip("xyz", com):
            params[f"tool/com_{axis}"] = float(v)
        params["gravity/z"] = float(m.opt.gravity[2])
        self.tool_mass, self.tool_com = params["tool/mass"], com
        self.ctrl = fdcc.Controller(self.model_fdcc, "tcp", "sensor_link", params)
        self.ctrl.reset(np.array(q0, dtype=float))
        self.pending = [np.array(q0, dtype=float)] * options.delay
        self.t = 0.0
        self.log = Log()
        self._force = m.sensor("force").adr[0]
        self._torque = m.sensor("torque").adr[0]
        # What the sensor reads at rest (the tool's weight), as it would
        # before the first cycle.
        self.reading = self._sensor_sample()
        self._tcp = m.body("tcp").id
        self._contact = 0.0
        self._mujoco_contact = mujoco_contact
        self._table_geom = m.geom("table").id if mujoco_contact else -1

    def q(self) -> np.ndarray:
        return self.d.qpos[: self.m.nu].copy()

    def tool_point(self) -> np.ndarray:
        return self.d.site("tool_point").xpos.copy()

    def contact_force(self) -> float:
        """The table's normal force on the tool at the last physics step, N."""
        return self._contact

    def _table_force(self) -> None:
        """The table's force on the tool point, into ``xfrc_applied`` (at the
        tcp body's centre of mass: the force and its moment)."""
        t = self.o.table
        self.d.xfrc_applied[self._tcp] = 0.0
        self._contact = 0.0
        if t is None or self._mujoco_contact:
            return
        site = self.d.site("tool_point")
        p = site.xpos
        depth = t.z - p[2]
        if depth <= 0.0:
            return
        v = np.zeros(6)
        mujoco.mj_objectVelocity(self.m, self.d, mujoco.mjtObj.mjOBJ_SITE, site.id, v, 0)
        vel = v[3:]
        normal = max(0.0, t.stiffness * depth - t.damping * vel[2])
        tangential = np.array([vel[0], vel[1], 0.0])
        speed = np.linalg.norm(tangential)
        friction = -t.friction * normal * tangential / max(speed, 1e-3)
        f = friction + np.array([0.0, 0.0, normal])
        com = self.d.xipos[self._tcp]
        self.d.xfrc_applied[self._tcp, :3] = f
        self.d.xfrc_applied[self._tcp, 3:] = np.cross(p - com, f)
        self._contact = normal

    def _sensor_sample(self) -> np.ndarray:
        # MuJoCo's force and torque sensors give what the parent (tool0)
        # exerts on sensor_link's subtree, in the site's frame; a sensor
        # reads what the tool exerts on the flange: the opposite.
        s = self.d.sensordata
        return -np.concatenate([s[self._force:self._force + 3], s[self._torque:self._torque + 3]])

    def _mujoco_contact_force(self) -> float:
        """The normal force of MuJoCo's contacts with the table in the
        physics step just made."""
        total = 0.0
        f = np.zeros(6)
        for i in range(self.d.ncon):
            c = self.d.contact[i]
            if self._table_geom in (c.geom1, c.geom2):
                mujoco.mj_contactForce(self.m, self.d, i, f)
                total += f[0]
        return total

    def step(self, frozen: bool = False) -> None:
        """One control cycle: the controller's update on the measured joints
        and the last cycle's mean reading, then the physics over the cycle
        with the command of ``delay`` cycles ago held. ``frozen``: no
        update, the last command holds (the physics alone)."""
        if frozen:
            q_cmd = self.pending[-1] if self.pending else self.d.ctrl.copy()
        else:
            q_cmd, _ = self.ctrl.update(self.q(), self.reading, self.period)
        self.pending.append(q_cmd)
        self.d.ctrl[:] = self.pending.pop(0)
        acc = np.zeros(6)
        forces = np.zeros(self.substeps)
        for k in range(self.substeps):
            self._table_force()
            mujoco.mj_step(self.m, self.d)
            if self._mujoco_contact:
                self._contact = self._mujoco_contact_force()
            forces[k] = self._contact
            acc += self._sensor_sample()
        self.reading = acc / self.substeps if self.o.sensor_mean else self._sensor_sample()
        self.log.contact_mean.append(float(forces.mean()))
        self.log.contact_min.append(float(forces.min()))
        self.log.contact_max.append(float(forces.max()))
        self.t += self.period
        pos, _ = self.model_fdcc.forward_kinematics(q_cmd)
        self.log.t.append(self.t)
        self.log.tool.append(self.tool_point())
        self.log.command.append(pos)
        self.log.contact.append(self.contact_force())
        self.log.sensor.append(self.reading.copy())


def effective_mass(m: "mujoco.MjModel", d: "mujoco.MjData", site: int) -> float:
    """The mass the site meets along the base z axis: ``1 / (J M^-1 J^T)``
    of its translational Jacobian's z row."""
    jac = np.zeros((3, m.nv))
    mujoco.mj_jacSite(m, d, jac, None, site)
    row = jac[2:3].copy()
    x = np.zeros((1, m.nv))
    mujoco.mj_solveM(m, d, x, row)
    return float(1.0 / (row @ x.T)[0, 0])


UR10 = str(__import__("pathlib").Path(__file__).resolve().parents[2] / "robots" / "ur10.urdf")

# The UR10 with its tool pointing down (the paper's Fig. 8 posture).
UR10_TOOL_DOWN = [0.0, -1.9, 1.9, -math.pi / 2, -math.pi / 2, 0.0]


def pyplot():
    """matplotlib's pyplot without a display."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def save(fig, out, name: str) -> None:
    """Writes ``fig`` as ``out/name`` and closes it."""
    from pathlib import Path

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    fig.tight_layout()
    fig.savefig(out / name, dpi=110)
    pyplot().close(fig)
