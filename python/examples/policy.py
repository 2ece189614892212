"""A policy on top of fdcc: a Python loop at 125 Hz streams a target (here a
hand-written one: a 30 mm circle in the horizontal plane, in 8 s) and reads
the state back, while FDCC keeps the arm compliant. The loop is what a
learned policy would be; FDCC is the layer that turns its targets into joint
commands on a position-controlled arm (Section I of the paper).

Run: ``python python/examples/policy.py`` (MuJoCo as the robot).
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import fdcc  # noqa: E402
from mujoco_cell import UR10, UR10_TOOL_DOWN, Cell  # noqa: E402

RADIUS = 0.03  # m
LAP = 8.0  # s
# Stiffer than the defaults (500 N/m), so that the frame follows a moving
# target closely: an overdamped axis lags by d v / c.
STIFFNESS = 1500.0  # N/m


def policy(t: float, centre: np.ndarray) -> np.ndarray:
    """The target position at time t: a circle about ``centre``."""
    a = 2 * math.pi * t / LAP
    return centre + RADIUS * np.array([math.cos(a) - 1.0, math.sin(a), 0.0])


def run(laps: int = 2) -> dict:
    params = fdcc.Params({f"stiffness/trans_{a}": STIFFNESS for a in "xyz"})
    cell = Cell(UR10, UR10_TOOL_DOWN, params)
    centre, quat = cell.ctrl.target_pose()
    errors = []
    for k in range(round(laps * LAP / cell.period)):
        target = policy(k * cell.period, centre)
        cell.ctrl.set_target_pose(target, quat)
        cell.step()
        # Where the tool is in MuJoCo, not where the controller's model is.
        errors.append(np.linalg.norm(cell.tool_point() - target))
    errors = np.array(errors)
    return {"worst_lag": float(errors.max()), "last_lap_mean": float(errors[-round(LAP / cell.period):].mean())}


if __name__ == "__main__":
    r = run()
    print(f"the compliance frame follows the policy's circle within {r['worst_lag'] * 1e3:.1f} mm "
          f"(mean {r['last_lap_mean'] * 1e3:.1f} mm on the last lap: the compliant axes lag by d v / c)")
