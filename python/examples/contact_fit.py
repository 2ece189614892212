"""What the cycle data of a press say about the contact: a least-squares fit
of each cycle's change of the sensor's z reading on the tool point's motion
and on the change of its second difference, `df = k dx + m dda / T^2`,
against the plain `df = k dx` the stabilizer uses (docs/contact.md, "The
instant share is an inertia in the reading"). `x` is the tool point's
height, `f` the reading along the tool's z, which points down into the
table: pressing deeper (`dx < 0`) reads less, and an inertial share
`m a` reads as the acceleration itself.

A surface of stiffness `k` alone gives `m` near 0; MuJoCo's soft contact,
which cancels a share of every push at once, gives the inertia of that
share. Over two windows after the first touch: the first 0.1 s (the
stabilizer's damping decides the settling there) and 0.1 s to 0.3 s.

    python python/examples/contact_fit.py                    # the stiff servo at 125 Hz, 1e4 N/m
    python python/examples/contact_fit.py --surface 1e4,1e6 --contact mujoco
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import contact_grid as grid  # noqa: E402

WINDOWS = ((1, 13), (13, 38))  # cycles after the touch (125 Hz: 0.1 s and 0.3 s)


def press(case: grid.Case) -> tuple[np.ndarray, np.ndarray, int]:
    """The tool point's z and the sensor's z reading per cycle, and the
    cycle of the first touch, over 0.6 s from it."""
    cell = grid.cell_for(case)
    cell.ctrl.set_target_wrench([0.0, 0.0, grid.FORCE, 0.0, 0.0, 0.0])
    touch = None
    for _ in range(round(grid.APPROACH_LIMIT * case.rate)):
        cell.step()
        if touch is None and cell.log.contact_max[-1] > 0.0:
            touch = len(cell.log.t) - 1
        if touch is not None and len(cell.log.t) > touch + 0.6 * case.rate:
            break
    if touch is None:
        raise RuntimeError(f"{case}: no touch")
    z = np.array([p[2] for p in cell.log.tool])
    f = np.array([s[2] for s in cell.log.sensor])
    return z, f, touch


def fit(z: np.ndarray, f: np.ndarray, first: int, last: int, period: float) -> tuple[float, float, float]:
    """Over cycles [first, last): `k` and `m` of the two-term fit, and `k`
    of the plain one."""
    dx = np.diff(z, prepend=np.nan)
    df = np.diff(f, prepend=np.nan)
    dda = np.full_like(dx, np.nan)
    dda[3:] = (dx[3:] - 2.0 * dx[2:-1] + dx[1:-2]) / period**2
    rows = np.arange(first, last)
    rows = rows[np.isfinite(dda[rows])]
    both = np.linalg.lstsq(np.c_[dx[rows], dda[rows]], df[rows], rcond=None)[0]
    plain = df[rows] @ dx[rows] / (dx[rows] @ dx[rows])
    return both[0], both[1], plain


def main(argv=None) -> int:
    a = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    a.add_argument("--servo", type=float, default=1e6)
    a.add_argument("--surface", default="1e4")
    a.add_argument("--delay", default="0,1,2")
    a.add_argument("--rate", type=float, default=125.0)
    a.add_argument("--contact", default="mujoco,penalty")
    args = a.parse_args(argv)
    print("stabilizer contact surface delay | window: k (two-term) m k (plain)")
    for stabilizer in (False, True):
        for contact in args.contact.split(","):
            for surface in grid.parse(args.surface):
                for delay in grid.parse(args.delay, int):
                    case = grid.Case(servo=args.servo, surface=surface, delay=delay, rate=args.rate,
                                     contact=contact, stabilizer=stabilizer)
                    z, f, touch = press(case)
                    cols = []
                    for first, last in WINDOWS:
                        k, m, plain = fit(z, f, touch + first, touch + last, 1.0 / args.rate)
                        cols.append(f"[{first},{last}): {k:9.3g} N/m {m:6.2f} kg {plain:9.3g} N/m")
                    on = "on " if stabilizer else "off"
                    print(f"{on} {contact:8s} {surface:.0e} {delay} | " + " | ".join(cols))
    return 0


if __name__ == "__main__":
    sys.exit(main())
