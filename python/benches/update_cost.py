"""The cost of one ``Controller.update`` call from Python, per call (median
and 99th percentile), the same sequence as update_cost.c through the C ABI.
Usage: python update_cost.py URDF [N]. Prints; asserts nothing about time."""

import sys
import time

import numpy as np

import fdcc


def main() -> None:
    urdf = sys.argv[1]
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 20000
    model = fdcc.Model.from_urdf_file(urdf, base="base_link", tip="tcp")
    ctrl = fdcc.Controller(model, "tcp", "sensor_link")
    q = np.array([0.0, -1.9, 1.9, -1.5707963267948966, -1.5707963267948966, 0.0])
    ctrl.reset(q)
    w = np.array([2.0, -1.0, 3.0, 0.1, 0.0, -0.1])
    t = np.empty(n)
    clock = time.perf_counter_ns
    for k in range(-2000, n):
        a = clock()
        q, _ = ctrl.update(q, w, 0.008)
        b = clock()
        if k >= 0:
            t[k] = (b - a) * 1e-3
    t.sort()
    print(f"Python      median {t[n // 2]:.2f} us  p99 {t[int(0.99 * n)]:.2f} us  ({n} calls, UR10, defaults, period 8 ms)")


if __name__ == "__main__":
    main()
