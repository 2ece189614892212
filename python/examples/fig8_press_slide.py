"""Fig. 8 of the paper in MuJoCo: the UR10's tool, 5 mm above a stiff table
(1e5 N/m), pushes down with a target force of 20 N (exact force control,
Section II-C), slides 20 cm along the table and lets go. Stiff joint servos,
the command held per cycle after one cycle of dead time, the sensor averaged
per cycle.

Run: ``python python/examples/fig8_press_slide.py [out_dir]`` (writes
fig8_press_slide_mujoco.png).
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import fdcc  # noqa: E402
from mujoco_cell import UR10, UR10_TOOL_DOWN, Cell, CellOptions, Table, pyplot, save  # noqa: E402

FORCE = 20.0  # N
SLIDE = 0.20  # m
GAP = 0.005  # m
PRESS = (1.0, 14.0)  # s: the target force is on
SLIDING = (4.0, 8.0)  # s
DURATION = 17.0  # s


def params(exact: bool = True, stabilizer: bool = True) -> fdcc.Params:
    p = fdcc.Params()
    for axis in "xyz":
        p[f"damping/trans_{axis}"] = 900.0
    p["exact_force_control"] = 1.0 if exact else 0.0
    p["hand_frame_control"] = 1.0
    p["stabilizer/enabled"] = 1.0 if stabilizer else 0.0
    return p


def run(out_dir: str | None = None, servo: float = 1e6, exact: bool = True, stabilizer: bool = True) -> dict:
    """The press and slide; ``servo`` the joint servos' stiffness (N m/rad),
    ``exact`` exact force control (else the spring's share stays in the
    force), ``stabilizer`` on or off."""
    probe = Cell(UR10, UR10_TOOL_DOWN, params(exact, stabilizer), CellOptions(kp=servo))
    table = Table(z=float(probe.tool_point()[2]) - GAP)
    cell = Cell(UR10, UR10_TOOL_DOWN, params(exact, stabilizer), CellOptions(kp=servo, table=table))
    start, quat = cell.ctrl.target_pose()
    # The tool points down: its x axis is the slide's direction.
    r = rotation(quat)
    slide_dir = r[:, 0]
    p0 = cell.tool_point()
    t, force, distance, target_distance = [], [], [], []
    for k in range(round(DURATION / cell.period)):
        now = k * cell.period
        f = FORCE if PRESS[0] <= now < PRESS[1] else 0.0
        cell.ctrl.set_target_wrench([0.0, 0.0, f, 0.0, 0.0, 0.0])
        s = min(max((now - SLIDING[0]) / (SLIDING[1] - SLIDING[0]), 0.0), 1.0)
        cell.ctrl.set_target_pose(start + slide_dir * SLIDE * s, quat)
        cell.step()
        t.append(cell.t)
        force.append(cell.log.contact[-1])
        distance.append(float((cell.tool_point() - p0) @ slide_dir))
        target_distance.append(SLIDE * s)
    t, force = np.array(t), np.array(force)
    sliding = (t >= SLIDING[0]) & (t <= SLIDING[1])
    settled = (t >= 12.0) & (t < PRESS[1])
    touch = np.argmax(force > 0.0)
    result = {
        "t": t,
        "force": force,
        "distance": np.array(distance),
        "target_distance": np.array(target_distance),
        "first_touch": float(t[touch]) if force.max() > 0 else float("nan"),
        "worst_while_sliding": float(np.max(np.abs(force[sliding] - FORCE))),
        "mean_settled": float(force[settled].mean()),
        "slid": float(np.array(distance)[settled].mean()),
        "lost_after_touch": bool(np.any(force[touch:np.searchsorted(t, PRESS[1])] == 0.0)),
        "peak": float(force.max()),
    }
    if out_dir is not None:
        plot(result, Path(out_dir))
    return result


def rotation(q) -> np.ndarray:
    x, y, z, w = q
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


def plot(r: dict, out: Path) -> None:
    plt = pyplot()
    fig, (a, b) = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    a.plot(r["t"], r["force"], label="contact force (MuJoCo)")
    a.axhline(FORCE, color="grey", ls="--", lw=0.8, label="target 20 N")
    a.axvspan(*SLIDING, color="orange", alpha=0.1, label="sliding")
    a.set_ylabel("normal force [N]")
    a.legend(fontsize=8)
    a.grid(True, alpha=0.3)
    a.set_title("Fig. 8: press 20 N and slide 20 cm on a stiff table, UR10 in MuJoCo (exact force control)")
    b.plot(r["t"], r["distance"] * 1e3, label="tool")
    b.plot(r["t"], r["target_distance"] * 1e3, "--", label="target")
    b.set_ylabel("distance slid [mm]")
    b.set_xlabel("time [s]")
    b.legend(fontsize=8)
    b.grid(True, alpha=0.3)
    save(fig, out, "fig8_press_slide_mujoco.png")


if __name__ == "__main__":
    r = run(sys.argv[1] if len(sys.argv) > 1 else "mujoco-report")
    print(
        f"first touch {r['first_touch']:.2f} s, peak {r['peak']:.2f} N, "
        f"while sliding within {r['worst_while_sliding']:.3f} N of 20 N, "
        f"settled {r['mean_settled']:.3f} N, slid {r['slid'] * 1e3:.1f} mm, "
        f"contact lost after the touch: {r['lost_after_touch']}"
    )
