"""fdcc.identify_tool against the closed form: readings synthesised from a
known tool (its weight and the weight's moment about the sensor's origin,
in sensor axes, plus the sensor's offsets and noise) give the tool back.
The same fit in MuJoCo, whose sensor reads a tool of its own, is in
test_mujoco.py."""

from __future__ import annotations

import numpy as np
import pytest

import fdcc
from conftest import rotation

G = np.array([0.0, 0.0, -9.81])
MASS, COM = 1.8, np.array([0.02, -0.01, 0.09])
FORCE_BIAS, TORQUE_BIAS = np.array([2.0, -3.0, 5.0]), np.array([0.1, 0.2, -0.05])


def about(axis, angle):
    axis = np.asarray(axis, dtype=float)
    return np.concatenate([axis * np.sin(angle / 2), [np.cos(angle / 2)]])


def times(a, b):
    av, aw, bv, bw = a[:3], a[3], b[:3], b[3]
    return np.concatenate([aw * bv + bw * av + np.cross(av, bv), [aw * bw - av @ bv]])


def readings(orientations, rng=None, noise=(0.0, 0.0)):
    out = []
    for q in orientations:
        g = rotation(q).T @ G
        f = MASS * g + FORCE_BIAS
        t = np.cross(COM, MASS * g) + TORQUE_BIAS
        w = np.concatenate([f, t])
        if rng is not None:
            w += np.concatenate([rng.normal(0, noise[0], 3), rng.normal(0, noise[1], 3)])
        out.append(w)
    return np.array(out)


def tilted(angle):
    down = about([1, 0, 0], np.pi)
    return np.array([times(times(about([1, 0, 0], a * angle), about([0, 1, 0], b * angle)), down)
                     for a in (-1, 0, 1) for b in (-1, 0, 1)])


def test_exact_readings_give_the_tool_back():
    q = tilted(0.5)
    e = fdcc.identify_tool(q, readings(q))
    assert abs(e["mass"] - MASS) < 1e-12
    assert np.abs(e["com"] - COM).max() < 1e-12
    assert np.abs(e["force_bias"] - FORCE_BIAS).max() < 1e-11
    assert np.abs(e["torque_bias"] - TORQUE_BIAS).max() < 1e-12
    assert e["residual_force"] < 1e-11 and 1.0 < e["condition"] < 100.0
    # gravity by keyword, as a list: the same fit.
    same = fdcc.identify_tool(q.tolist(), readings(q).tolist(), gravity=[0, 0, -9.81])
    assert same["mass"] == e["mass"]


def test_with_0_1_n_of_noise_the_mass_is_within_2_percent_and_the_com_within_2_mm():
    rng = np.random.default_rng(7)
    q = tilted(np.radians(30))
    for _ in range(20):
        e = fdcc.identify_tool(q, readings(q, rng, (0.1, 0.01)))
        assert abs(e["mass"] - MASS) < 0.02 * MASS, e
        assert np.linalg.norm(e["com"] - COM) < 2e-3, e


def test_too_few_or_too_alike_orientations_raise_poses_error():
    q = tilted(0.5)
    with pytest.raises(fdcc.PosesError, match="at least 3"):
        fdcc.identify_tool(q[:2], readings(q[:2]))
    yawed = np.array([times(about([0, 0, 1], k), about([1, 0, 0], np.pi)) for k in range(6)])
    with pytest.raises(fdcc.PosesError, match="too alike"):
        fdcc.identify_tool(yawed, readings(yawed))
    assert fdcc.PosesError.status == 18 and issubclass(fdcc.PosesError, fdcc.Error)
    with pytest.raises(fdcc.SizeError):
        fdcc.identify_tool(q[:, :3], readings(q))
    with pytest.raises(fdcc.NonFiniteError):
        bad = readings(q)
        bad[2, 1] = np.nan
        fdcc.identify_tool(q, bad)
