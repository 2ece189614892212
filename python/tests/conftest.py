import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(ROOT / "python" / "examples"))


@pytest.fixture(scope="session")
def root() -> Path:
    return ROOT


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
