"""The Python API: models, parameters and errors, checked against closed
forms and the repository's own descriptions (the URDF text, the parameter
table in docs/parameters.md)."""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET

import numpy as np
import pytest

import fdcc
from conftest import arm


def test_a_model_has_the_urdfs_joints_and_limits(root):
    urdf, base, tip, _, _ = arm("ur10")
    model = fdcc.Model.from_urdf(urdf, base=base, tip=tip)
    same = fdcc.Model.from_urdf_file(root / "robots" / "ur10.urdf", base=base, tip=tip)
    assert model.dof == same.dof == 6
    joints = [j for j in ET.fromstring(urdf).iter("joint") if j.get("type") != "fixed"]
    assert model.joint_names == [j.get("name") for j in joints]
    lower, upper, velocity, acceleration = model.joint_limits()
    for i, j in enumerate(joints):
        lim = j.find("limit")
        assert lower[i] == float(lim.get("lower")) and upper[i] == float(lim.get("upper"))
        assert velocity[i] == float(lim.get("velocity"))
    assert all(a == np.inf for a in acceleration)
    assert isinstance(lower, np.ndarray) and lower.dtype == np.float64


def test_the_jacobian_is_the_derivative_of_forward_kinematics():
    urdf, base, tip, _, q0 = arm("arm7")
    model = fdcc.Model.from_urdf(urdf, base=base, tip=tip)
    q = np.array(q0)
    j = model.jacobian(q)
    assert j.shape == (6, 7)
    h = 1e-6
    for i in range(7):
        dq = np.zeros(7)
        dq[i] = h
        p1, _ = model.forward_kinematics(q + dq)
        p0, _ = model.forward_kinematics(q - dq)
        np.testing.assert_allclose((p1 - p0) / (2 * h), j[:3, i], atol=1e-7)
    # Angular rows: the quaternion's rate (q_dot = 0.5 [w; 0] * q).
    _, quat = model.forward_kinematics(q)
    x, y, z, w = quat
    for i in range(7):
        dq = np.zeros(7)
        dq[i] = h
        _, q1 = model.forward_kinematics(q + dq)
        _, q0_ = model.forward_kinematics(q - dq)
        if q1 @ quat < 0:
            q1 = -q1
        if q0_ @ quat < 0:
            q0_ = -q0_
        dx, dy, dz, dw = (q1 - q0_) / (2 * h)
        # omega = 2 * dq * conj(q), vector part
        omega = 2 * np.array([
            dx * w - dw * x - dy * z + dz * y,
            dy * w - dw * y - dz * x + dx * z,
            dz * w - dw * z - dx * y + dy * x,
        ])
        np.testing.assert_allclose(omega, j[3:, i], atol=1e-6)


def test_inverse_and_forward_dynamics_undo_each_other_and_the_mass_matrix_is_symmetric():
    urdf, base, tip, _, q0 = arm("ur10")
    model = fdcc.Model.from_urdf(urdf, base=base, tip=tip)
    rng = np.random.default_rng(1)
    q, qd, qdd = np.array(q0), rng.normal(size=6), rng.normal(size=6)
    tau = model.inverse_dynamics(q, qd, qdd)
    np.testing.assert_allclose(model.forward_dynamics(q, qd, tau), qdd, atol=1e-9)
    h = model.mass_matrix(q)
    np.testing.assert_allclose(h, h.T, atol=1e-12)
    # tau(qdd) - tau(0) = H qdd at the same (q, qd).
    np.testing.assert_allclose(tau - model.inverse_dynamics(q, qd, np.zeros(6)), h @ qdd, atol=1e-9)
    # No gravity, at rest, no acceleration: no torque.
    assert np.all(model.inverse_dynamics(q, np.zeros(6), np.zeros(6), gravity=[0, 0, 0]) == 0)


@pytest.mark.parametrize(
    "make, error, status",
    [
        (lambda u: fdcc.Model.from_urdf("<robot name='x'><link", "base_link", "tcp"), fdcc.UrdfError, 4),
        (lambda u: fdcc.Model.from_urdf(u, "base_link", "no_such_link"), fdcc.UnknownLinkError, 5),
        (lambda u: fdcc.Model.from_urdf(u, "tcp", "base_link"), fdcc.ChainError, 6),
        (lambda u: fdcc.Model.from_urdf_file("/no/such/file.urdf"), fdcc.UrdfError, 4),
    ],
)
def test_bad_models_raise_the_status_of_the_c_abi(make, error, status):
    urdf, *_ = arm("ur10")
    with pytest.raises(error) as e:
        make(urdf)
    assert e.value.status == status
    assert isinstance(e.value, fdcc.Error) and str(e.value)


def test_the_parameter_paths_are_the_documented_table(root):
    text = (root / "docs" / "parameters.md").read_text()
    # The engine's table (the adapter keys have a table of their own).
    table = text[text.index("<!-- parameter table:") : text.index("<!-- end of the parameter table -->")]
    documented = re.findall(r"^\| `([^`]+)`", table, re.M)
    assert fdcc.Params.paths() == documented
    p = fdcc.Params()
    assert len(p) == len(documented) and list(p) == documented
    info = fdcc.Params.info("stiffness/trans_x")
    assert info["unit"] == "N/m" and info["default"] == p["stiffness/trans_x"]


def test_params_by_path_check_their_values():
    p = fdcc.Params({"stiffness/trans_x": 800.0})
    assert p["stiffness/trans_x"] == 800.0
    p["exact_force_control"] = 1.0
    assert p["exact_force_control"] == 1.0
    with pytest.raises(fdcc.InvalidParamError) as e:
        p["stiffness/trans_x"] = -5.0
    assert e.value.status == 8
    assert p["stiffness/trans_x"] == 800.0, "a rejected value changes nothing"
    with pytest.raises(fdcc.UnknownParamError) as e:
        p["stiffness/trans_w"] = 1.0
    assert "stiffness/trans_w" in str(e.value) and e.value.status == 17
    assert "did you mean `stiffness/trans_" in str(e.value), str(e.value)
    with pytest.raises(fdcc.UnknownParamError) as e:
        p["stifness/trans_x"]
    assert "did you mean `stiffness/trans_x`" in str(e.value), str(e.value)
    with pytest.raises(fdcc.UnknownParamError):
        p["no/such"]
    assert "stiffness/trans_x" in p and "nope" not in p
    q = p.copy()
    q["stiffness/trans_y"] = 1.0
    assert p != q and p["stiffness/trans_y"] != 1.0


YAML = """
my_fdcc:
  type: fdcc_controllers/CartesianComplianceController
  end_effector_link: tcp
  robot_base_link: base_link
  ft_sensor_ref_link: sensor_link
  compliance_ref_link: tcp
  stiffness: {trans_x: 600, trans_y: 600, trans_z: 400, rot_x: 20, rot_y: 20, rot_z: 20}
  solver:
    error_scale: 0.5
"""


def test_params_from_the_ros_yaml(tmp_path, root):
    p = fdcc.Params.from_yaml(YAML)
    assert p["stiffness/trans_z"] == 400.0 and p["solver/error_scale"] == 0.5
    assert p.links == {"base": "base_link", "tip": "tcp", "compliance": "tcp", "sensor": "sensor_link"}
    f = tmp_path / "c.yaml"
    f.write_text(YAML)
    assert fdcc.Params.from_yaml(f) == p and fdcc.Params.from_yaml(str(f)) == p
    with pytest.raises(fdcc.InvalidParamError) as e:
        fdcc.Params.from_yaml("stiffnes:\n  trans_x: 1\n")
    assert "stiffnes" in str(e.value)
    with pytest.raises(fdcc.InvalidParamError):
        fdcc.Params.from_yaml("stiffness: {trans_x: -3}\n")
    # A mistyped path is a missing file, not YAML.
    with pytest.raises(fdcc.InvalidParamError, match="no such file"):
        fdcc.Params.from_yaml(str(tmp_path / "missing.yaml"))
    with pytest.raises(fdcc.InvalidParamError, match="no such file"):
        fdcc.Params.from_yaml(tmp_path / "missing.txt")
    # A file of several controllers: one is named, or the error lists them.
    shipped = root / "cpp" / "fdcc_controllers" / "config" / "ur10_controllers.yaml"
    with pytest.raises(fdcc.InvalidParamError, match="cartesian_compliance_controller, cartesian_motion_controller"):
        fdcc.Params.from_yaml(shipped)
    motion = fdcc.Params.from_yaml(shipped, controller="cartesian_motion_controller")
    compliance = fdcc.Params.from_yaml(shipped, controller="cartesian_compliance_controller")
    assert motion.links["sensor"] is None and compliance.links["sensor"] == "sensor_link"
    assert compliance["limits/linear_velocity"] == 0.1
    with pytest.raises(fdcc.InvalidParamError, match="no controller `nope`"):
        fdcc.Params.from_yaml(shipped, controller="nope")
    # The controller takes the YAML's links when none are given.
    urdf, base, tip, _, q0 = arm("ur10")
    c = fdcc.Controller(fdcc.Model.from_urdf(urdf, base=base, tip=tip), params=p)
    c.reset(q0)
    assert c.get_param("stiffness/trans_z") == 400.0


def test_controller_inputs_are_checked():
    urdf, base, tip, sensor, q0 = arm("ur10")
    model = fdcc.Model.from_urdf(urdf, base=base, tip=tip)
    c = fdcc.Controller(model, tip, sensor)
    with pytest.raises(fdcc.NoCommandError) as e:
        c.command()
    assert e.value.status == 16
    c.reset(q0)
    good = c.command()[0].copy()
    cases = [
        (lambda: c.update(np.array(q0)[None, :], np.zeros(6), 0.008), fdcc.SizeError),  # (1, 6)
        (lambda: c.update(q0, np.zeros(5), 0.008), fdcc.SizeError),
        (lambda: c.update("not numbers", np.zeros(6), 0.008), fdcc.SizeError),
        (lambda: c.update(q0, [np.nan] * 6, 0.008), fdcc.NonFiniteError),
        (lambda: c.update(q0, np.zeros(6), 0.0), fdcc.InvalidPeriodError),
        (lambda: c.update(np.array(q0) + [10, 0, 0, 0, 0, 0], np.zeros(6), 0.008), fdcc.MeasurementError),
        (lambda: c.set_target_pose([0, 0, np.nan], [0, 0, 0, 1]), fdcc.NonFiniteError),
        (lambda: c.set_target_pose([0, 0, 0], [0, 0, 0, 1.5]), fdcc.NonFiniteError),
        (lambda: c.set_posture(np.zeros(6)), None),  # six joints: accepted, no effect
        (lambda: c.set_posture(np.zeros(7)), fdcc.SizeError),
        # (as the C ABI: a link not on the chain)
        (lambda: fdcc.Controller(model, "no_link", sensor), fdcc.ChainError),
    ]
    for call, error in cases:
        if error is None:
            call()
            continue
        with pytest.raises(error):
            call()
        np.testing.assert_array_equal(c.command()[0], good, "a rejected call keeps the last command")
    # Lists and integer arrays are numbers too.
    q_cmd, qd_cmd = c.update(list(q0), np.zeros(6, dtype=int), 0.008)
    assert q_cmd.dtype == np.float64 and q_cmd.shape == (6,) and qd_cmd.shape == (6,)
    s = c.state()
    assert s.position.shape == (3,) and s.orientation.shape == (4,) and s.twist.shape == (6,)
    np.testing.assert_allclose(np.linalg.norm(s.orientation), 1.0)


def test_a_push_yields_by_f_over_k():
    urdf, base, tip, _, q0 = arm("ur10")
    # The sensor at the compliance point: the push has no moment about it.
    c = fdcc.Controller(fdcc.Model.from_urdf(urdf, base=base, tip=tip), tip, tip)
    c.reset(q0)
    start = c.state().position
    # 10 N along the sensor's x axis, which is the tool's.
    for _ in range(2000):
        q, _ = c.command()
        c.update(q, [10.0, 0, 0, 0, 0, 0], 0.008)
    _, quat = c.target_pose()
    x, y, z, w = quat
    tool_x = np.array([1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w)])
    moved = c.state().position - start
    np.testing.assert_allclose(moved @ tool_x, 10.0 / 500.0, rtol=1e-3)


def test_a_panic_poisons_the_controller_until_reset():
    urdf, base, tip, sensor, q0 = arm("ur10")
    c = fdcc.Controller(fdcc.Model.from_urdf(urdf, base=base, tip=tip), tip, sensor)
    c.reset(q0)
    q, _ = c.update(q0, np.zeros(6), 0.008)
    c._panic_next_update()
    with pytest.raises(fdcc.PanicError) as e:
        c.update(q, np.zeros(6), 0.008)
    assert e.value.status == 11 and isinstance(e.value, fdcc.Error)
    for call in (lambda: c.update(q, np.zeros(6), 0.008), lambda: c.set_target_wrench(np.zeros(6)), c.tare):
        with pytest.raises(fdcc.PoisonedError) as e:
            call()
        assert e.value.status == 12
    np.testing.assert_array_equal(c.command()[0], q, "the last good command is still there to send")
    c.reset(q)
    c.update(q, np.zeros(6), 0.008)


def test_a_failed_reset_leaves_the_controller_poisoned():
    # The binding contract (rust/fdcc/src/binding.rs), as in the C ABI's
    # Contract.AFailedResetLeavesTheControllerPoisoned: the reset runs on a
    # poisoned controller, and clears the poison only once it succeeds.
    # (The wrong length is Python's own check, before the reset runs: the
    # controller stays poisoned all the same.)
    urdf, base, tip, sensor, q0 = arm("ur10")
    c = fdcc.Controller(fdcc.Model.from_urdf(urdf, base=base, tip=tip), tip, sensor)
    c.reset(q0)
    c._panic_next_update()
    with pytest.raises(fdcc.PanicError):
        c.update(q0, np.zeros(6), 0.008)
    bad = np.array(q0, dtype=float)
    bad[2] = np.nan
    with pytest.raises(fdcc.NonFiniteError):
        c.reset(bad)
    with pytest.raises(fdcc.PoisonedError):
        c.update(q0, np.zeros(6), 0.008)
    with pytest.raises(fdcc.SizeError):
        c.reset(q0[:5])
    with pytest.raises(fdcc.PoisonedError):
        c.update(q0, np.zeros(6), 0.008)
    bad = np.array(q0, dtype=float)
    bad[0] = 10.0  # beyond the UR10's +-2 pi
    with pytest.raises(fdcc.MeasurementError):
        c.reset(bad)
    with pytest.raises(fdcc.PoisonedError):
        c.update(q0, np.zeros(6), 0.008)
    c.reset(q0)
    c.update(q0, np.zeros(6), 0.008)


def test_the_engine_says_when_an_update_re_synced():
    urdf, base, tip, sensor, q0 = arm("ur10")
    c = fdcc.Controller(fdcc.Model.from_urdf(urdf, base=base, tip=tip), tip, sensor)
    c.reset(q0)
    assert not c.resynced()
    stopped = np.array(q0, dtype=float)
    stopped[1] += 0.3  # a protective stop moved the arm
    q, _ = c.update(stopped, np.zeros(6), 0.008)
    assert c.resynced()
    np.testing.assert_array_equal(q, stopped)
    c.update(stopped, np.zeros(6), 0.008)
    assert not c.resynced()


def test_a_force_controllers_parameters_have_no_spring():
    p = fdcc.Params()
    p["damping/trans_z"] = 900.0
    f = p.force_control()
    for axis in ("trans_x", "trans_y", "trans_z", "rot_x", "rot_y", "rot_z"):
        assert f[f"stiffness/{axis}"] == 0.0
    assert f["damping/trans_z"] == 900.0, "the rest is kept"
    assert p["stiffness/trans_x"] == fdcc.Params()["stiffness/trans_x"], "a copy: the original keeps its spring"


def test_flags_are_any_truth_value():
    urdf, base, tip, sensor, q0 = arm("ur10")
    c = fdcc.Controller(fdcc.Model.from_urdf(urdf, base=base, tip=tip), tip, sensor)
    c.reset(q0)
    for flag in (1, 0, True, np.bool_(True)):
        c.set_target_twist([0.01, 0, 0, 0, 0, 0], flag)
    c.set_target_twist([0.0] * 6)
