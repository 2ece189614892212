"""A sensor that dies while pressing, in MuJoCo (issue "Fail safe"): the
UR10 presses 20 N (contact_grid's press) on a table of 1e4 to 1e6 N/m, with
a compliant and a stiff joint servo, on MuJoCo's own contact and the
penalty spring; 3 s after the touch the sensor dies (its readings are zeros
from then on, as a silent topic gives) and the application says so
(``set_sensor_valid(False)``). In the next 3 s the tool goes at most 0.5 mm
further into the table, and the table still bears most of the press."""

from __future__ import annotations

import numpy as np
import pytest

import contact_grid  # noqa: E402
from contact_grid import Case  # noqa: E402

PRESS = 3.0  # s after the touch
AFTER = 3.0  # s after the loss


def press_and_lose(case: Case, tell: bool = True) -> dict:
    cell = contact_grid.cell_for(case)
    cell.ctrl.set_target_wrench([0.0, 0.0, contact_grid.FORCE, 0.0, 0.0, 0.0])
    touch = None
    while touch is None or cell.t < touch + PRESS:
        cell.step()
        if touch is None and cell.log.contact_max[-1] > 0.0:
            touch = cell.t
        assert cell.t < contact_grid.APPROACH_LIMIT + PRESS, "no touch"
    at_loss = float(cell.tool_point()[2])
    pressing = float(np.mean(cell.log.contact_mean[-round(0.2 * case.rate):]))
    if tell:
        cell.ctrl.set_sensor_valid(False)
    lowest = at_loss
    for _ in range(round(AFTER * case.rate)):
        cell.reading = np.zeros(6)  # the dead sensor
        cell.step()
        lowest = min(lowest, float(cell.tool_point()[2]))
    return {
        "further": at_loss - lowest,
        "pressing": pressing,
        "held": float(np.mean(cell.log.contact_mean[-round(0.2 * case.rate):])),
        "holding": cell.ctrl.holding,
    }


@pytest.mark.parametrize("contact", ["mujoco", "penalty"])
@pytest.mark.parametrize("servo", [2e4, 1e6])
@pytest.mark.parametrize("surface", [1e4, 1e5, 1e6])
def test_a_press_whose_sensor_dies_holds_the_tool(contact, servo, surface):
    r = press_and_lose(Case(servo=servo, surface=surface, delay=1, rate=125.0, contact=contact, stabilizer=True))
    assert r["holding"]
    assert r["further"] < 0.5e-3, r
    assert r["held"] > 0.5 * r["pressing"], r


def test_without_the_word_the_press_drives_the_tool_into_the_table():
    r = press_and_lose(Case(servo=2e4, surface=1e4, delay=1, rate=125.0, contact="mujoco", stabilizer=True),
                       tell=False)
    assert not r["holding"]
    assert r["further"] > 5e-3, r
