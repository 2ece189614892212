"""Fig. 9 of the paper in MuJoCo: 50 mm steps of the target along x, y and z
on a position-controlled UR10 with stiff joint servos, against the linear
model the parameters make of each axis (docs/tuning.md):

    m_a x'' + d x' + c x = c x_target,   m_a = (m (1 + p) + links) / p

Run: ``python python/examples/fig9_steps.py [out_dir]`` (writes
fig9_steps_mujoco.png).
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import fdcc  # noqa: E402
from mujoco_cell import UR10, UR10_TOOL_DOWN, Cell, pyplot, save  # noqa: E402

STEP = 0.05  # m
START = 0.5  # s
DURATION = 4.5  # s
# The virtual links' share of the apparent mass at the tool (26 to 41 g on
# the UR10 with the defaults, `fdcc tune`); it moves the 95 % time by less
# than 0.1 %.
LINKS = 0.03


def linear_model(params: fdcc.Params, axis: str, t: np.ndarray) -> np.ndarray:
    """The step response x(t) / step of the axis' linear model (overdamped
    or not), from the closed form of the second-order ODE."""
    c = params[f"stiffness/trans_{axis}"]
    d = params[f"damping/trans_{axis}"]
    p = params[f"pd_gains/trans_{axis}/p"] * params["solver/error_scale"]
    m = params["end_effector/mass"]
    ma = (m * (1 + p) + LINKS) / p
    disc = d * d - 4 * ma * c
    tt = np.maximum(t, 0.0)
    if disc > 0:
        r1 = (-d + math.sqrt(disc)) / (2 * ma)
        r2 = (-d - math.sqrt(disc)) / (2 * ma)
        x = 1 - (r2 * np.exp(r1 * tt) - r1 * np.exp(r2 * tt)) / (r2 - r1)
    else:
        wn = math.sqrt(c / ma)
        zeta = d / (2 * math.sqrt(c * ma))
        if abs(zeta - 1) < 1e-9:
            x = 1 - (1 + wn * tt) * np.exp(-wn * tt)
        else:
            wd = wn * math.sqrt(1 - zeta * zeta)
            x = 1 - np.exp(-zeta * wn * tt) * (np.cos(wd * tt) + zeta * wn / wd * np.sin(wd * tt))
    return np.where(t >= 0, x, 0.0)


def time_to_95(params: fdcc.Params, axis: str) -> float:
    t = np.linspace(0, 20, 200001)
    x = linear_model(params, axis, t)
    return float(t[np.argmax(np.abs(x - 1) <= 0.05)])


def run(out_dir: str | None = None) -> dict:
    params = fdcc.Params()
    results = {}
    for i, axis in enumerate("xyz"):
        cell = Cell(UR10, UR10_TOOL_DOWN, params)
        start, quat = cell.ctrl.target_pose()
        p0 = cell.tool_point()
        t, x = [], []
        begin = round(START / cell.period)
        for k in range(round(DURATION / cell.period)):
            if k == begin:
                target = start.copy()
                target[i] += STEP
                cell.ctrl.set_target_pose(target, quat)
            cell.step()
            t.append(cell.t - begin * cell.period)
            x.append(cell.tool_point() - p0)
        t, x = np.array(t), np.array(x)
        t95 = time_to_95(params, axis)
        k95 = int(np.argmin(np.abs(t - t95)))
        along = x[:, i]
        model = linear_model(params, axis, t) * STEP
        results[axis] = {
            "t": t,
            "along": along,
            "model": model,
            "t95": t95,
            "at_t95": float(along[k95]),
            "model_at_t95": float(model[k95]),
            "cross": float(np.max(np.abs(np.delete(x, i, axis=1)))),
            "overshoot": float(max(0.0, along.max() - STEP)),
            "final": float(along[-1]),
        }
    if out_dir is not None:
        plot(results, Path(out_dir))
    return results


def plot(results: dict, out: Path) -> None:
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(9, 4.5))
    for axis, r in results.items():
        ax.plot(r["t"], r["along"] * 1e3, label=f"{axis}: MuJoCo, stiff servos")
        ax.plot(r["t"], r["model"] * 1e3, "--", label=f"{axis}: linear model")
    t95 = results["x"]["t95"]
    ax.axvline(t95, color="grey", lw=0.8)
    ax.text(t95, 5, " 95 % of the model", color="grey")
    ax.set_xlabel("time after the step [s]")
    ax.set_ylabel("tool point [mm]")
    ax.set_title("Fig. 9: 50 mm target steps, UR10 in MuJoCo (fdcc from Python)")
    ax.grid(True, alpha=0.3)
    ax.legend(ncol=3, fontsize=8)
    save(fig, out, "fig9_steps_mujoco.png")


if __name__ == "__main__":
    r = run(sys.argv[1] if len(sys.argv) > 1 else "mujoco-report")
    for axis, v in r.items():
        print(
            f"{axis}: at the model's 95 % time ({v['t95']:.3f} s) {v['at_t95'] * 1e3:.2f} mm"
            f" (model {v['model_at_t95'] * 1e3:.2f} mm), cross-axis {v['cross'] * 1e3:.3f} mm,"
            f" overshoot {v['overshoot'] * 1e3:.3f} mm"
        )
