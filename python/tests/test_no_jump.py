"""The no-jump rule from Python: between two accepted updates a joint
command moves at most what its velocity limit allows in that period, and its
rate changes at most what its acceleration limit allows; rejected updates
keep the last command."""

from __future__ import annotations

import numpy as np

import fdcc
from conftest import arm


def check_rule(name: str, settings: dict, seed: int):
    urdf, base, tip, sensor, q0 = arm(name)
    model = fdcc.Model.from_urdf(urdf, base=base, tip=tip)
    params = fdcc.Params(settings)
    c = fdcc.Controller(model, tip, sensor, params)
    c.reset(q0)
    lower, upper, vel, acc = model.joint_limits()
    vmax = np.minimum(vel, params["max_joint_velocity"])
    amax = np.minimum(acc, params["max_joint_acceleration"])
    rng = np.random.default_rng(seed)
    q_prev, qd_prev = c.command()
    rate_prev = np.zeros(model.dof)
    period_prev = 0.0
    start, quat = c.target_pose()
    rejected = 0
    for k in range(1500):
        period = float(rng.choice([0.002, 0.008, 0.012]))
        if k % 100 == 0:
            c.set_target_pose(start + rng.normal(scale=0.2, size=3), quat)
        w = rng.normal(scale=30.0, size=6)
        q_meas = q_prev + rng.normal(scale=1e-4, size=model.dof)
        if k % 97 == 13:
            q_meas = q_meas.copy()
            q_meas[k % model.dof] = np.nan
        try:
            q, qd = c.update(q_meas, w, period)
        except fdcc.NonFiniteError:
            rejected += 1
            np.testing.assert_array_equal(c.command()[0], q_prev)
            continue
        rate = (q - q_prev) / period
        assert np.all(np.abs(q - q_prev) <= vmax * period * (1 + 1e-9) + 1e-12), k
        span = 0.5 * (period + period_prev) + 0.001
        assert np.all(np.abs(rate - rate_prev) <= amax * span * (1 + 1e-9) + 1e-9), k
        assert np.all(np.isfinite(q)) and np.all(np.isfinite(qd))
        # The velocity command: within its limit, changing at most by the
        # acceleration limit over the period.
        assert np.all(np.abs(qd) <= vmax * (1 + 1e-12)), k
        assert np.all(np.abs(qd - qd_prev) <= amax * period * (1 + 1e-9) + 1e-9 + np.maximum(np.abs(qd_prev) - vmax, 0)), k
        # Never further out of the position limits.
        assert np.all((q <= np.maximum(upper, q_prev)) & (q >= np.minimum(lower, q_prev))), k
        q_prev, rate_prev, period_prev, qd_prev = q, rate, period, qd
    assert rejected > 10


def test_the_no_jump_rule_on_the_ur10_with_tight_limits():
    check_rule("ur10", {"max_joint_velocity": 0.5, "max_joint_acceleration": 2.0, "solver/iterations": 0}, 1)


def test_the_no_jump_rule_on_a_seven_joint_arm_with_a_stiff_posture_spring():
    check_rule("arm7", {"max_joint_velocity": 1.0, "max_joint_acceleration": 4.0, "nullspace/stiffness": 20.0}, 2)
