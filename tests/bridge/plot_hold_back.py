"""The figure of docs/ros.md, "Time that waits": a trajectory followed on
the UR10 with a 20 N push against its motion in the middle, from the CSV
the bridge test writes:

    FDCC_HOLD_BACK_CSV=/tmp/hold_back.csv build/dev/tests/bridge_test \
        --gtest_filter='Follower.APush*'
    python3 tests/bridge/plot_hold_back.py /tmp/hold_back.csv docs/img/trajectory_hold_back.png

(matplotlib needed.)
"""

import csv
import sys

import matplotlib

matplotlib.use("Agg")
from matplotlib import pyplot  # noqa: E402


def main(csv_path: str, png_path: str) -> None:
    with open(csv_path, newline="") as f:
        rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
    clock = [r["clock"] for r in rows]
    fig, (path, time) = pyplot.subplots(1, 2, figsize=(11, 4.2))
    path.plot([1e3 * r["point_x"] for r in rows], [1e3 * r["point_y"] for r in rows], label="trajectory's point")
    path.plot([1e3 * r["tool_x"] for r in rows], [1e3 * r["tool_y"] for r in rows], "--", label="tool")
    pushed = [r for r in rows if r["push"] > 0]
    if pushed:
        path.plot([1e3 * r["tool_x"] for r in pushed], [1e3 * r["tool_y"] for r in pushed], "r.", ms=2,
                  label="tool, pushed 20 N")
    path.set_xlabel("x [mm]")
    path.set_ylabel("y [mm]")
    path.set_aspect("equal", adjustable="datalim")
    path.legend()
    path.set_title("Path (base frame, top view)")
    time.plot(clock, [r["time"] for r in rows], label="trajectory's time [s]")
    time.plot(clock, [1e2 * r["distance"] for r in rows], label="tool to the point [cm]")
    time.plot(clock, [r["push"] / 20.0 for r in rows], ":", label="push [20 N]")
    time.axhline(1.0, color="grey", lw=0.5, label="hold_back_distance [cm]")
    time.set_xlabel("clock [s]")
    time.legend()
    time.set_title("hold_back_distance 0.01 m: the time waits")
    fig.tight_layout()
    fig.savefig(png_path, dpi=110)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
