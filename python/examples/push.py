"""A push on the tool in MuJoCo: 10 N along the base x axis on the UR10's
tool point for 4 s, then released. The tool yields by F/K (500 N/m: 20 mm)
and returns.

Run: ``python python/examples/push.py [out_dir]`` (writes push_mujoco.png).
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import fdcc  # noqa: E402
from mujoco_cell import UR10, UR10_TOOL_DOWN, Cell, pyplot, save  # noqa: E402

FORCE = 10.0  # N
PUSH = (0.5, 4.5)  # s
DURATION = 7.0  # s


class PushedCell(Cell):
    """A cell whose tool point is pushed by a hand: a constant force while
    ``force`` is set."""

    force = np.zeros(3)

    def _table_force(self) -> None:
        super()._table_force()
        com = self.d.xipos[self._tcp]
        p = self.d.site("tool_point").xpos
        self.d.xfrc_applied[self._tcp, :3] += self.force
        self.d.xfrc_applied[self._tcp, 3:] += np.cross(p - com, self.force)


def run(out_dir: str | None = None) -> dict:
    params = fdcc.Params()
    cell = PushedCell(UR10, UR10_TOOL_DOWN, params)
    p0 = cell.tool_point()
    t, x = [], []
    for k in range(round(DURATION / cell.period)):
        now = k * cell.period
        cell.force = np.array([FORCE, 0.0, 0.0]) if PUSH[0] <= now < PUSH[1] else np.zeros(3)
        cell.step()
        t.append(cell.t)
        x.append(cell.tool_point() - p0)
    t, x = np.array(t), np.array(x)
    pushed = (t > PUSH[1] - 0.5) & (t < PUSH[1])
    result = {
        "t": t,
        "x": x,
        "expected": FORCE / params["stiffness/trans_x"],
        "yielded": float(x[pushed, 0].mean()),
        "back": float(np.abs(x[-1]).max()),
    }
    if out_dir is not None:
        plot(result, Path(out_dir))
    return result


def plot(r: dict, out: Path) -> None:
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(9, 4))
    for i, axis in enumerate("xyz"):
        ax.plot(r["t"], r["x"][:, i] * 1e3, label=f"tool {axis}")
    ax.axhline(r["expected"] * 1e3, color="grey", ls="--", lw=0.8, label="F/K")
    ax.axvspan(*PUSH, color="orange", alpha=0.1, label="10 N push")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("tool point [mm]")
    ax.set_title("A 10 N push on the UR10's tool in MuJoCo: it yields by F/K")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    save(fig, out, "push_mujoco.png")


if __name__ == "__main__":
    r = run(sys.argv[1] if len(sys.argv) > 1 else "mujoco-report")
    print(f"yielded {r['yielded'] * 1e3:.2f} mm for F/K = {r['expected'] * 1e3:.2f} mm; back to {r['back'] * 1e3:.3f} mm")
