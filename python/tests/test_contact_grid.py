"""The contact grid in MuJoCo (python/examples/contact_grid.py), its part
for CI: the compliant (2e4 N m/rad) and stiff (1e6 N m/rad) joint servo rows
at 125 Hz, surfaces 1e4 to 1e6 N/m, dead time 0 to 2 cycles, MuJoCo's own
contact and the penalty spring, the stabilizer on and off (72 presses). The
whole grid (288 presses, 500 Hz and 1e7 N/m too) is
``python python/examples/contact_grid.py``; docs/contact.md has its table."""

from __future__ import annotations

import math
import os
from pathlib import Path

import numpy as np
import pytest

import contact_grid as grid
from mujoco_cell import UR10, UR10_TOOL_DOWN, Cell, CellOptions, Table


@pytest.fixture(scope="module")
def results():
    cases = grid.grid(servos=(2e4, 1e6), surfaces=(1e4, 1e5, 1e6), rates=(125.0,))
    out = grid.run_all(cases, processes=2)
    report = Path(os.environ.get("FDCC_MUJOCO_REPORT", Path(__file__).resolve().parents[2] / "build" / "mujoco-report"))
    grid.write(out, report)
    return {c: v for c, v, _ in out}


def verdicts(results, **match):
    return {c: v for c, v in results.items() if all(getattr(c, k) == x for k, x in match.items())}


@pytest.mark.parametrize("surface", [1e4, 1e5, 1e6, 1e7])
def test_mujocos_contact_is_as_stiff_as_the_surface_it_stands_for(surface):
    # A steady 20 N press on MuJoCo's own contact: the depth is F / k.
    p = grid.params(grid.Case(2e4, surface, 0, 125.0, "mujoco", False))
    probe = Cell(UR10, UR10_TOOL_DOWN, p, CellOptions(kp=2e4))
    table = Table(z=float(probe.tool_point()[2]) - grid.GAP, stiffness=surface,
                  damping=grid.SURFACE_DAMPING * surface, friction=0.0, contact="mujoco", impedance=grid.IMPEDANCE)
    cell = Cell(UR10, UR10_TOOL_DOWN, p, CellOptions(kp=2e4, table=table))
    cell.ctrl.set_target_wrench([0.0, 0.0, grid.FORCE, 0.0, 0.0, 0.0])
    for _ in range(int(4.0 * 125)):
        cell.step()
    depth = table.z - cell.tool_point()[2]
    force = cell.log.contact_mean[-1]
    assert abs(force - grid.FORCE) < 0.01 * grid.FORCE, force
    assert abs(force / depth - surface) < 0.01 * surface, (force / depth, surface)


def test_the_frozen_command_holds_still_on_mujocos_contact():
    # Friction off: with the commands frozen in contact MuJoCo's own
    # contact settles by itself (no chatter of its own to blame on the
    # controller).
    case = grid.Case(1e6, 1e6, 1, 125.0, "mujoco", True)
    cell = grid.cell_for(case)
    cell.ctrl.set_target_wrench([0.0, 0.0, grid.FORCE, 0.0, 0.0, 0.0])
    for _ in range(250):
        cell.step()
    for _ in range(125):
        cell.step(frozen=True)
    last = np.array(cell.log.contact_mean[-60:])
    assert last.min() > 0.0 and np.ptp(last) < 0.05, (last.min(), np.ptp(last))


def test_a_compliant_servo_is_calm_everywhere_with_and_without_the_stabilizer(results):
    for c, v in verdicts(results, servo=2e4).items():
        assert v.calm, (c, v)


def test_the_stabilizer_calms_every_stiff_servo_press_on_the_penalty_surface(results):
    on = verdicts(results, servo=1e6, contact="penalty", stabilizer=True)
    off = verdicts(results, servo=1e6, contact="penalty", stabilizer=False)
    # Without it most of these presses bounce.
    assert sum(v.calm for v in off.values()) <= 6, off
    for c, v in on.items():
        assert v.calm, (c, v)


def test_with_the_stabilizer_no_press_is_worse_than_without_but_the_open_ones(results):
    # Do no harm, cell by cell, by the grid's own rule (grid.worse: settling
    # no later than a cycle and 50 ms, the steady force no further from 20 N,
    # contact kept where it is kept without, the peak at most 10 % higher).
    # The one open exception, in docs/contact.md: the stiff servo on
    # MuJoCo's own contact at 1e4 N/m with dead time, rigid at the impact
    # for its impedance's share; there the steady force and the peak still
    # hold. (Without dead time it is no worse since the predictor counts
    # only the measured lag and the reading's age.)
    def open_case(c):
        return c.servo == 1e6 and c.contact == "mujoco" and c.surface == 1e4 and c.delay > 0

    worse = {}
    for c, on in results.items():
        if not c.stabilizer:
            continue
        off = results[grid.Case(c.servo, c.surface, c.delay, c.rate, c.contact, False, c.tool_mass, c.impedance)]
        why = grid.worse(on, off, 1.0 / c.rate)
        if why and not open_case(c):
            worse[c] = why
        if open_case(c):
            assert abs(on.mean - grid.FORCE) <= abs(off.mean - grid.FORCE) + 0.1, (c, on, off)
            assert on.peak <= 1.1 * off.peak, (c, on, off)
    assert not worse, worse


def test_the_grid_writes_its_table_and_figure(results):
    report = Path(os.environ.get("FDCC_MUJOCO_REPORT", Path(__file__).resolve().parents[2] / "build" / "mujoco-report"))
    text = (report / "contact_grid.md").read_text()
    assert "| 2e+04 | 125 | mujoco | on |" in text
    assert (report / "contact_grid.png").stat().st_size > 20_000
    rows = (report / "contact_grid.csv").read_text().splitlines()
    assert len(rows) == 1 + len(results)


def test_the_contact_fit_recovers_a_stiffness_and_an_inertia_it_is_given():
    # Closed form: a reading made of k x and m times the acceleration
    # centred a cycle back, on a motion rich enough to tell them apart.
    import contact_fit

    period, k, m = 0.008, 3.0e4, 2.5
    t = np.arange(60) * period
    z = 1e-3 * (np.sin(9.0 * t) + 0.3 * np.sin(40.0 * t) + 0.1 * np.sin(150.0 * t))
    accel = np.full_like(z, np.nan)
    accel[2:] = (z[2:] - 2.0 * z[1:-1] + z[:-2]) / period**2
    f = 5.0 + k * z + m * accel
    fitted_k, fitted_m, plain = contact_fit.fit(z, f, 4, 60, period)
    assert abs(fitted_k - k) < 1e-6 * k, fitted_k
    assert abs(fitted_m - m) < 1e-6 * m, fitted_m
    assert abs(plain - k) > 0.05 * k, "the plain fit takes the inertia for stiffness"


def test_the_contact_fit_finds_mujocos_instant_share_and_no_inertia_in_the_penalty_surface():
    # docs/contact.md ("The instant share is an inertia in the reading"):
    # the stiff servo at 125 Hz on 1e4 N/m, the first 0.1 s after the touch.
    import contact_fit

    fitted = {}
    for contact in ("penalty", "mujoco"):
        z, f, touch = contact_fit.press(grid.Case(1e6, 1e4, 1, 125.0, contact, False))
        fitted[contact] = contact_fit.fit(z, f, touch + 1, touch + 13, 1.0 / 125.0)
    k, m, _ = fitted["penalty"]
    assert abs(k - 1e4) < 0.05 * 1e4 and abs(m) < 0.5, fitted["penalty"]
    assert fitted["mujoco"][1] > 2.0, fitted["mujoco"]


def test_reconcile_compares_the_servo_row_it_is_given(tmp_path):
    # `fdcc stability`'s CSV: a servo row's cell (lag 0) and a lag robot's,
    # its servo rows' gain in the last column (a CSV without it, from
    # before `--servo`, is the stiff servo's). Against the grid's cells of
    # the servo asked for, not of another.
    header = ("controller,servo lag [ms] (0: stiff servo),rate [Hz],dead time [cycles],surface stiffness [N/m],"
              "touch [s],contact lost,settled after [s] (-1: never),peak [N],ripple [N]")
    cells = ["1,0,125,0,100000,0.1,0,0.2,30,0.01", "1,5,125,0,100000,0.1,1,-1,30,0.01"]
    named = tmp_path / "named.csv"
    named.write_text("\n".join([header + ",servo gain [N m/rad] (0: a lag)", cells[0] + ",20000",
                                 cells[1] + ",0"]) + "\n")
    older = tmp_path / "older.csv"
    older.write_text("\n".join([header] + cells) + "\n")
    settled = grid.Verdict(True, True, False, 30.0, 0.2, 20.0, 0.01, "")
    bounces = grid.Verdict(True, False, True, 30.0, math.inf, 20.0, 5.0, "contact lost")
    results = {}
    for servo, verdict in ((2e4, settled), (1e6, bounces)):
        for contact in ("penalty", "mujoco"):
            results[grid.Case(servo, 1e5, 0, 125.0, contact, True)] = verdict
    text = grid.reconcile(results, named, 2e4)
    assert "penalty contact agree on 1 of 1 cells" in text and "mujoco contact agree on 1 of 1 cells" in text, text
    with pytest.raises(ValueError, match="--servo 20000, not 1e"):
        grid.reconcile(results, named, 1e6)
    text = grid.reconcile(results, older, 1e6)
    assert "penalty contact agree on 0 of 1 cells" in text, text
    with pytest.raises(ValueError, match="--servo 1e.06, not 20000"):
        grid.reconcile(results, older, 2e4)
