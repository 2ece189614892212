import os
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]

# The MuJoCo experiments need MuJoCo 3.3 or newer, which needs Python 3.9:
# on Python 3.8 (ROS Noetic's) the module is tested without them, and only
# when asked to (FDCC_WITHOUT_MUJOCO=1); elsewhere a missing MuJoCo fails.
MUJOCO_TESTS = ["test_contact_grid.py", "test_mujoco.py", "test_sensor_loss.py"]
if os.environ.get("FDCC_WITHOUT_MUJOCO") == "1":
    collect_ignore = MUJOCO_TESTS
sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(ROOT / "python" / "examples"))


@pytest.fixture(scope="session")
def root() -> Path:
    return ROOT


def rotation(q):
    """The rotation matrix of a unit quaternion [x, y, z, w]."""
    import numpy as np

    x, y, z, w = q
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


def arm(name: str):
    """(urdf text, base, tip, sensor, q0) of a robot of the repository."""
    import math

    if name == "ur10":
        return (ROOT / "robots" / "ur10.urdf").read_text(), "base_link", "tcp", "sensor_link", [
            0.0, -1.9, 1.9, -math.pi / 2, -math.pi / 2, 0.0]
    if name == "arm7":
        return (ROOT / "tests" / "urdf" / "arm7.urdf").read_text(), "base_link", "tcp", "sensor_link", [
            0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5]
    raise KeyError(name)
