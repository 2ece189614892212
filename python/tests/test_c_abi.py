"""The Python module against the C ABI (libfdcc.so, through ctypes): the
same sequence of calls gives bit-identical commands and the same statuses,
as exceptions, for bad input."""

from __future__ import annotations

import ctypes
import math

import numpy as np
import pytest

import fdcc
from cabi import CAbi, doubles, pose, wrench
from conftest import arm

SETTINGS = {
    "ur10": {"stiffness/trans_x": 700.0, "damping/rot_z": 40.0, "exact_force_control": 1.0},
    "arm7": {"nullspace/stiffness": 5.0, "stiffness/trans_z": 300.0},
}


class Pair:
    """One controller through Python and one through the C ABI."""

    def __init__(self, name: str):
        urdf, base, tip, sensor, self.q0 = arm(name)
        self.n = len(self.q0)
        self.c = CAbi()
        lib = self.c.lib
        params = fdcc.Params()
        cp = lib.fdcc_params_default()
        for path, v in SETTINGS[name].items():
            params[path] = v
            assert lib.fdcc_params_set(ctypes.byref(cp), path.encode(), v) == 0, self.c.error()
        self.py = fdcc.Controller(fdcc.Model.from_urdf(urdf, base=base, tip=tip), tip, sensor, params)
        model = ctypes.c_void_p()
        assert lib.fdcc_model_from_urdf(urdf.encode(), base.encode(), tip.encode(), ctypes.byref(model)) == 0
        ctrl = ctypes.c_void_p()
        assert lib.fdcc_controller_new(model, tip.encode(), sensor.encode(), ctypes.byref(cp), ctypes.byref(ctrl)) == 0, self.c.error()
        self.model, self.ctrl = model, ctrl

    def close(self):
        self.c.lib.fdcc_controller_free(self.ctrl)
        self.c.lib.fdcc_model_free(self.model)

    def call(self, py_call, c_call) -> int:
        """Both calls; their statuses (0 for no exception), which must agree."""
        try:
            py_call()
            py_status = 0
        except fdcc.Error as e:
            py_status = e.status
        c_status = c_call()
        assert py_status == c_status, f"Python {py_status}, C {c_status}: {self.c.error()}"
        return c_status

    def update(self, q, w, period, n=None):
        n = self.n if n is None else n
        out_q, out_qd = (ctypes.c_double * self.n)(), (ctypes.c_double * self.n)()
        result = {}

        def py():
            result["py"] = self.py.update(q, w, period)

        status = self.call(py, lambda: self.c.lib.fdcc_controller_update(
            self.ctrl, doubles(q), n, ctypes.byref(wrench(w)), period, out_q, out_qd))
        if status == 0:
            q_py, qd_py = result["py"]
            assert q_py.tobytes() == np.array(out_q[:]).tobytes(), (q_py, out_q[:])
            assert qd_py.tobytes() == np.array(out_qd[:]).tobytes()
        return status


@pytest.mark.parametrize("name", ["ur10", "arm7"])
def test_the_same_calls_give_bit_identical_commands_and_statuses(name):
    p = Pair(name)
    lib = p.c.lib
    try:
        q0 = np.array(p.q0)
        assert p.call(lambda: p.py.reset(q0), lambda: lib.fdcc_controller_reset(p.ctrl, doubles(q0), p.n)) == 0
        if name == "arm7":
            rest = q0 + 0.1
            assert p.call(lambda: p.py.set_posture(rest), lambda: lib.fdcc_controller_set_posture(p.ctrl, doubles(rest), p.n)) == 0
        q = q0.copy()
        statuses = set()
        accepted = 0
        for k in range(400):
            period = 0.008 if k % 7 else 0.012
            w = [5 * math.sin(0.05 * k), -2.0, 3 * math.cos(0.03 * k), 0.1, 0.0, -0.2 * math.sin(0.1 * k)]
            if k == 40:
                pos, quat = p.py.target_pose()
                pos = pos + [0.02, -0.01, 0.015]
                p.call(lambda: p.py.set_target_pose(pos, quat),
                       lambda: lib.fdcc_controller_set_target_pose(p.ctrl, ctypes.byref(pose(pos, quat))))
            if k == 80:
                tw = [0.0, 0.0, 3.0, 0.0, 0.2, 0.0]
                p.call(lambda: p.py.set_target_wrench(tw),
                       lambda: lib.fdcc_controller_set_target_wrench(p.ctrl, ctypes.byref(wrench(tw))))
            if k == 120:
                tw = [0.01, 0.0, -0.01, 0.0, 0.0, 0.05]
                p.call(lambda: p.py.set_target_twist(tw, True),
                       lambda: lib.fdcc_controller_set_target_twist(p.ctrl, doubles(tw), 1))
            if k == 160:
                p.call(p.py.tare, lambda: lib.fdcc_controller_tare(p.ctrl))
            if k == 200:
                p.call(lambda: p.py.set_param("stiffness/trans_y", 900.0),
                       lambda: lib.fdcc_controller_set_param(p.ctrl, b"stiffness/trans_y", 900.0))
            if k == 240:
                # A new virtual state (the command jumps there on both).
                qs, qds = q + 0.01, np.full(p.n, 0.05)
                p.call(lambda: p.py.set_state(qs, qds),
                       lambda: lib.fdcc_controller_set_state(p.ctrl, doubles(qs), doubles(qds), p.n))
                q = qs
            if k == 280 and name == "arm7":
                p.call(lambda: p.py.set_posture(None),
                       lambda: lib.fdcc_controller_set_posture(p.ctrl, None, 0))
            # Bad input, each rejected by both with the same status; the
            # next good update continues from the same state on both sides.
            bad = {
                50: (np.where(np.arange(p.n) == 2, np.nan, q), w, period, None),  # NaN joint
                60: (q, [np.inf, 0, 0, 0, 0, 0], period, None),  # Inf wrench
                70: (q, w, -0.008, None),  # negative period
                90: (q, w, 10.0, None),  # beyond max_period
                100: (q + 1e3, w, period, None),  # a joint that cannot be there
            }
            if k in bad:
                bq, bw, bp, bn = bad[k]
                statuses.add(p.update(bq, bw, bp, bn))
                continue
            status = p.update(q, w, period)
            assert status == 0
            accepted += 1
            q_cmd, _ = p.py.command()
            # A servo that follows with a small lag and noise.
            q = q + 0.8 * (q_cmd - q) + 1e-5 * np.sin(np.arange(p.n) + k)
        assert statuses == {3, 9, 15}, statuses
        assert accepted == 395
        # Setter statuses for bad input.
        for py_call, c_call, expected in [
            (lambda: p.py.set_posture(np.zeros(p.n + 1)),
             lambda: lib.fdcc_controller_set_posture(p.ctrl, doubles(np.zeros(p.n + 1)), p.n + 1), 2),
            (lambda: p.py.set_target_pose([0, 0, 0], [0, 0, 0, 2]),
             lambda: lib.fdcc_controller_set_target_pose(p.ctrl, ctypes.byref(pose([0, 0, 0], [0, 0, 0, 2]))), 3),
            (lambda: p.py.set_param("stiffness/trans_x", -1.0),
             lambda: lib.fdcc_controller_set_param(p.ctrl, b"stiffness/trans_x", -1.0), 8),
            (lambda: p.py.set_param("no/such/path", 1.0),
             lambda: lib.fdcc_controller_set_param(p.ctrl, b"no/such/path", 1.0), 17),
            (lambda: p.py.set_target_twist([20.0, 0, 0, 0, 0, 0]),
             lambda: lib.fdcc_controller_set_target_twist(p.ctrl, doubles([20.0, 0, 0, 0, 0, 0]), 0), 8),
        ]:
            assert p.call(py_call, c_call) == expected
        # After all of it the state agrees too.
        s = p.py.state()
        from cabi import State
        cs = State()
        assert lib.fdcc_controller_state(p.ctrl, ctypes.byref(cs)) == 0
        assert s.position.tobytes() == np.array(cs.pose.position[:]).tobytes()
        assert s.net_wrench.tobytes() == np.array(cs.net_wrench[:]).tobytes()
        scale, index = p.py.stabilizer()
        c_scale, c_index = (ctypes.c_double * 6)(), ctypes.c_double()
        assert lib.fdcc_controller_stabilizer(p.ctrl, c_scale, ctypes.byref(c_index)) == 0
        assert scale.tobytes() == np.array(c_scale[:]).tobytes() and index == c_index.value
    finally:
        p.close()


def test_a_wrong_length_is_a_size_error_on_both():
    p = Pair("ur10")
    try:
        q0 = np.array(p.q0)
        p.py.reset(q0)
        assert p.c.lib.fdcc_controller_reset(p.ctrl, doubles(q0), p.n) == 0
        with pytest.raises(fdcc.SizeError) as e:
            p.py.update(q0[:5], np.zeros(6), 0.008)
        assert e.value.status == 2
        out = (ctypes.c_double * 6)()
        assert p.c.lib.fdcc_controller_update(p.ctrl, doubles(q0[:5]), 5, ctypes.byref(wrench([0] * 6)), 0.008, out, out) == 2
    finally:
        p.close()
