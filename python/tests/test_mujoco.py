"""The paper's experiments in MuJoCo (python/examples) against their
criteria: Fig. 9's steps within 1 mm of the linear model at its 95 % time,
a push that yields F/K, Fig. 8's press at exactly 20 N within 1 N while
sliding, and a policy loop that streams targets. Each example writes its
figure into the report directory."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

# mujoco is a test dependency: without it these fail to import, not skip.
import mujoco  # noqa: E402,F401

import fig8_press_slide  # noqa: E402
import fig9_steps  # noqa: E402
import policy  # noqa: E402
import push  # noqa: E402


@pytest.fixture(scope="module")
def report(root) -> Path:
    out = Path(os.environ.get("FDCC_MUJOCO_REPORT", root / "build" / "mujoco-report"))
    out.mkdir(parents=True, exist_ok=True)
    return out


def figure(path: Path):
    assert path.exists() and path.stat().st_size > 20_000, path


def test_fig9_steps_follow_the_linear_model(report):
    r = fig9_steps.run(str(report))
    for axis, v in r.items():
        assert abs(v["at_t95"] - v["model_at_t95"]) < 1e-3, (axis, v["at_t95"], v["model_at_t95"])
        assert v["overshoot"] < 0.5e-3, axis
        assert abs(v["final"] - fig9_steps.STEP) < 1e-3, axis
        assert v["cross"] < 3e-3, axis
    figure(report / "fig9_steps_mujoco.png")


def test_a_push_yields_by_f_over_k(report):
    r = push.run(str(report))
    assert abs(r["yielded"] - r["expected"]) < 0.02 * r["expected"], r["yielded"]
    assert r["back"] < 1e-3
    figure(report / "push_mujoco.png")


def test_fig8_presses_exactly_20_n_while_sliding(report):
    r = fig8_press_slide.run(str(report))
    assert r["worst_while_sliding"] < 1.0, r["worst_while_sliding"]
    assert abs(r["mean_settled"] - 20.0) < 0.5
    assert not r["lost_after_touch"]
    assert r["slid"] > 0.9 * fig8_press_slide.SLIDE
    figure(report / "fig8_press_slide_mujoco.png")


def test_a_policy_loop_streams_targets():
    r = policy.run(laps=1)
    assert r["worst_lag"] < 0.01


@pytest.mark.parametrize("exact", [True, False])
def test_fig8_on_a_compliant_servo_holds_with_the_stabilizer_what_it_holds_without(exact):
    # A compliant joint servo (2e4 N m/rad) with friction: the stabilizer
    # must not bias the press (exact force control: 20 N; the plain press:
    # what the spring explains) nor the force while sliding.
    off = fig8_press_slide.run(None, servo=2e4, exact=exact, stabilizer=False)
    on = fig8_press_slide.run(None, servo=2e4, exact=exact, stabilizer=True)
    assert abs(on["mean_settled"] - off["mean_settled"]) < 0.1, (on["mean_settled"], off["mean_settled"])
    assert on["worst_while_sliding"] < off["worst_while_sliding"] + 0.5, (on["worst_while_sliding"],
                                                                         off["worst_while_sliding"])
    assert not on["lost_after_touch"]
    if exact:
        assert abs(on["mean_settled"] - fig8_press_slide.FORCE) < 0.2


def test_tool_identification_weighs_mujocos_tool():
    """The wrist held still at nine orientations within 30 degrees of the
    tool pointing down, MuJoCo's sensor read (a cycle's mean, plus 0.1 N
    and 0.01 N m of noise): the fit finds MuJoCo's own tool (the bodies
    below the sensor: their mass and centre of mass) within 2 % and 2 mm,
    and the tool so compensated reads less than 0.5 N at an orientation
    the fit never saw."""
    import numpy as np

    import fdcc
    from conftest import rotation
    from mujoco_cell import UR10, UR10_TOOL_DOWN, Cell, CellOptions

    cell = Cell(UR10, UR10_TOOL_DOWN, fdcc.Params(), CellOptions(tool_mass=1.2))
    m, d = cell.m, cell.d
    rng = np.random.default_rng(11)

    def hold(q):
        # A 1 s ramp to q (a stiff servo given a step is far from at rest
        # a second later), half a second still, then a cycle's mean.
        start = d.ctrl.copy()
        n = round(1.0 / m.opt.timestep)
        for k in range(n):
            d.ctrl[:] = start + (q - start) * (k + 1) / n
            mujoco.mj_step(m, d)
        for _ in range(round(0.5 / m.opt.timestep)):
            mujoco.mj_step(m, d)
        reading = np.zeros(6)
        for _ in range(cell.substeps):
            mujoco.mj_step(m, d)
            reading += cell._sensor_sample()
        wxyz = np.zeros(4)
        mujoco.mju_mat2Quat(wxyz, d.site("ft").xmat)
        return np.roll(wxyz, -1), reading / cell.substeps

    angle = np.radians(30)
    orientations, wrenches = [], []
    for a in (-1, 0, 1):
        for b in (-1, 0, 1):
            q = np.array(UR10_TOOL_DOWN)
            q[3] += a * angle
            q[4] += b * angle
            xyzw, w = hold(q)
            orientations.append(xyzw)
            wrenches.append(w + np.concatenate([rng.normal(0, 0.1, 3), rng.normal(0, 0.01, 3)]))
    e = fdcc.identify_tool(np.array(orientations), np.array(wrenches), gravity=m.opt.gravity)
    assert abs(e["mass"] - cell.tool_mass) < 0.02 * cell.tool_mass, (e, cell.tool_mass)
    assert np.linalg.norm(e["com"] - cell.tool_com) < 2e-3, (e, cell.tool_com)
    # Elsewhere: the weight the fit predicts is the reading, within 0.5 N.
    q = np.array(UR10_TOOL_DOWN)
    q[3] += 0.7
    q[5] += 1.0
    xyzw, w = hold(q)
    r = rotation(xyzw)
    predicted = e["mass"] * (r.T @ m.opt.gravity) + e["force_bias"]
    assert np.linalg.norm(w[:3] - predicted) < 0.5, (w, predicted)
    print(f"MuJoCo's tool {cell.tool_mass:.4f} kg at {cell.tool_com}; identified {e['mass']:.4f} kg at "
          f"{e['com']}, condition {e['condition']:.1f}")
