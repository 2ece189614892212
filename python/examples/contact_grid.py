"""The contact grid in MuJoCo: a 20 N exact-force press (Fig. 8's gains,
damping 900 N s/m, so an approach at F/d = 22 mm/s) from 5 mm above a
frictionless table, on the UR10, for every

- joint servo stiffness (2e4, 1e5, 1e6 N m/rad, critically damped on each
  joint's inertia, as ``mujoco_cell`` builds them),
- surface stiffness (1e4, 1e5, 1e6, 1e7 N/m),
- dead time (0, 1, 2 control cycles, the command held per cycle),
- control rate (125, 500 Hz),
- contact model (MuJoCo's own soft contact, the cell's penalty spring),

with the stabilizer on and off. The sensor is the mean of the physics
steps of a cycle. Each cell is judged on the contact force (the table's
normal force, each cycle's mean):

- calm: within 20 +- 2 N over [1 s, 3 s] after the first touch, its ripple
  (largest less least cycle mean there) below 1 N, and contact never lost
  (no physics step without force) after 0.2 s;
- the peak (largest force of any physics step), the time from the touch
  until the force stays within 10 % of 20 N, the steady mean over [1 s, 3 s].

Run the whole grid: ``python python/examples/contact_grid.py [out_dir]``
(writes contact_grid.csv, contact_grid.md and contact_grid.png; two
processes). ``--servo 2e4,1e6 --rate 125`` runs a part.
"""

from __future__ import annotations

import argparse
import csv
import math
import sys
from dataclasses import asdict, dataclass
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import fdcc  # noqa: E402
from mujoco_cell import UR10, UR10_TOOL_DOWN, Cell, CellOptions, Table, pyplot, save  # noqa: E402

FORCE = 20.0  # N
GAP = 0.005  # m
DAMPING = 900.0  # N s/m, Fig. 8's
BAND = 2.0  # N, calm: within FORCE +- BAND
RIPPLE = 1.0  # N
SETTLED = (1.0, 3.0)  # s after the touch
KEEP_CONTACT = 0.2  # s after the touch
APPROACH_LIMIT = 2.0  # s: no touch by then is a failed cell
# The surface's damping per stiffness (s), as `fdcc stability`'s plant has
# it (SURFACE_DAMPING in rust/fdcc-cli/src/stability/mod.rs): the same
# surface in both models.
SURFACE_DAMPING = 2e-4

SERVOS = (2e4, 1e5, 1e6)
SURFACES = (1e4, 1e5, 1e6, 1e7)
DELAYS = (0, 1, 2)
RATES = (125.0, 500.0)
CONTACTS = ("mujoco", "penalty")
IMPEDANCE = 0.5  # solimp d: see mujoco_cell.Table (MuJoCo's default 0.9 to 0.95 is a near-rigid impact)


@dataclass(frozen=True)
class Case:
    servo: float  # N m/rad
    surface: float  # N/m
    delay: int  # cycles
    rate: float  # Hz
    contact: str  # "mujoco" or "penalty"
    stabilizer: bool
    tool_mass: float = 0.0  # kg at the tool point; 0: the URDF's 0.5 kg rod
    impedance: float = IMPEDANCE  # MuJoCo's contact: solimp's d


@dataclass
class Verdict:
    touched: bool
    calm: bool
    lost: bool  # contact lost after KEEP_CONTACT
    peak: float  # N
    settle: float  # s from the touch to within 10 % for good (inf: never)
    mean: float  # N over SETTLED
    ripple: float  # N over SETTLED
    why: str  # what fails, "" when calm


def params(case: Case) -> fdcc.Params:
    p = fdcc.Params()
    for axis in "xyz":
        p[f"damping/trans_{axis}"] = DAMPING
    p["exact_force_control"] = 1.0
    p["hand_frame_control"] = 1.0
    p["stabilizer/enabled"] = 1.0 if case.stabilizer else 0.0
    if case.tool_mass > 0.0:
        # As docs/tuning.md says for a tool heavier than the virtual end
        # effector.
        p["tool/inertia_compensation"] = 1.0
    return p


def cell_for(case: Case) -> Cell:
    tool = case.tool_mass if case.tool_mass > 0.0 else None
    # The same cell without the table: where its tool point rests.
    probe = Cell(UR10, UR10_TOOL_DOWN, params(case),
                 CellOptions(rate=case.rate, kp=case.servo, delay=case.delay, tool_mass=tool))
    table = Table(z=float(probe.tool_point()[2]) - GAP, stiffness=case.surface,
                  damping=SURFACE_DAMPING * case.surface, friction=0.0, contact=case.contact,
                  impedance=case.impedance)
    options = CellOptions(rate=case.rate, kp=case.servo, delay=case.delay, table=table, tool_mass=tool)
    return Cell(UR10, UR10_TOOL_DOWN, params(case), options)


def run(case: Case) -> tuple[Case, Verdict, dict]:
    """One cell: the press until SETTLED's end after the first touch."""
    cell = cell_for(case)
    cell.ctrl.set_target_wrench([0.0, 0.0, FORCE, 0.0, 0.0, 0.0])
    touch = None
    cycles = round((APPROACH_LIMIT + SETTLED[1]) * case.rate)
    for _ in range(cycles):
        cell.step()
        if touch is None and cell.log.contact_max[-1] > 0.0:
            touch = cell.t
        if touch is not None and cell.t >= touch + SETTLED[1]:
            break
        if touch is None and cell.t > APPROACH_LIMIT:
            break
    t = np.array(cell.log.t)
    trace = {
        "t": t,
        "mean": np.array(cell.log.contact_mean),
        "min": np.array(cell.log.contact_min),
        "max": np.array(cell.log.contact_max),
        "touch": touch,
    }
    return case, judge(trace), trace


def judge(trace: dict) -> Verdict:
    touch = trace["touch"]
    if touch is None:
        return Verdict(False, False, False, 0.0, math.inf, 0.0, 0.0, "no touch")
    t, mean, low, high = trace["t"], trace["mean"], trace["min"], trace["max"]
    since = t - touch
    settled = (since >= SETTLED[0]) & (since <= SETTLED[1])
    m = float(mean[settled].mean())
    ripple = float(mean[settled].max() - mean[settled].min())
    lost = bool(np.any(low[since > KEEP_CONTACT] <= 0.0))
    outside = np.abs(mean - FORCE) > 0.1 * FORCE
    after = np.nonzero(outside & (since >= 0.0))[0]
    settle = float(since[after[-1]] + (t[1] - t[0])) if after.size else 0.0
    if after.size and after[-1] == len(t) - 1:
        settle = math.inf
    within = bool(np.all(np.abs(mean[settled] - FORCE) <= BAND))
    why = []
    if not within:
        why.append(f"{m:.1f} N mean" if abs(m - FORCE) > BAND else "leaves the band")
    if ripple >= RIPPLE:
        why.append(f"ripple {ripple:.1f} N")
    if lost:
        why.append("contact lost")
    calm = within and ripple < RIPPLE and not lost
    return Verdict(True, calm, lost, float(high.max()), settle, m, ripple, ", ".join(why))


def grid(servos=SERVOS, surfaces=SURFACES, delays=DELAYS, rates=RATES, contacts=CONTACTS,
         stabilizer=(False, True), tool_mass: float = 0.0, impedance: float = IMPEDANCE) -> list[Case]:
    return [Case(k, s, n, r, c, on, tool_mass, impedance) for k in servos for s in surfaces for n in delays
            for r in rates for c in contacts for on in stabilizer]


def run_all(cases: list[Case], processes: int = 2) -> list[tuple[Case, Verdict, dict]]:
    """Every case, in ``processes`` worker processes (a worker that dies
    fails the run, BrokenProcessPool, instead of hanging it)."""
    if processes <= 1:
        return [run(c) for c in cases]
    with ProcessPoolExecutor(processes) as pool:
        return list(pool.map(run, cases))


def worse(on: Verdict, off: Verdict, period: float) -> str:
    """What makes ``on`` (the stabilizer on) worse than ``off`` in the same
    cell, "" if nothing: it settles later (by more than a cycle and 50 ms),
    its mean is further from the target, it loses contact where off keeps
    it, or its peak is more than 10 % higher."""
    why = []
    if on.settle > off.settle + period + 0.05:
        why.append(f"settles in {on.settle:.2f} s, off {off.settle:.2f} s")
    if abs(on.mean - FORCE) > abs(off.mean - FORCE) + 0.05:
        why.append(f"mean {on.mean:.2f} N, off {off.mean:.2f} N")
    if on.lost and not off.lost:
        why.append("loses contact")
    if on.peak > 1.1 * off.peak:
        why.append(f"peak {on.peak:.0f} N, off {off.peak:.0f} N")
    return "; ".join(why)


def table_rows(results) -> list[dict]:
    rows = []
    for case, v, _ in results:
        row = asdict(case)
        row.update(asdict(v))
        # The first impact's scale: k v T, the surface stiffness, the
        # approach speed (F / d) and the loop's delay (dead time, the
        # command's hold and the sensor's age: delay + 2 cycles).
        row["kvT"] = case.surface * (FORCE / DAMPING) * (case.delay + 2) / case.rate
        rows.append(row)
    return rows


def write(results, out: Path) -> None:
    out.mkdir(parents=True, exist_ok=True)
    rows = table_rows(results)
    with open(out / "contact_grid.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    (out / "contact_grid.md").write_text(summary(results))
    plot(results, out)


def summary(results) -> str:
    """Calm cells per servo, rate, contact model and stabilizer setting (up
    to 1e6 N/m and at 1e7 N/m), and the cells where on is worse than off."""
    by = {(c.servo, c.rate, c.contact, c.surface, c.delay, c.stabilizer, c.tool_mass): v
          for c, v, _ in results}
    lines = ["| servo [N m/rad] | rate [Hz] | contact | stabilizer | calm up to 1e6 N/m | calm at 1e7 N/m "
             "| worst settle [s] | worst peak [N] | failing cells |",
             "|---|---|---|---|---|---|---|---|---|"]
    keys = sorted({(c.servo, c.rate, c.contact, c.tool_mass) for c, _, _ in results})
    harm = []
    for servo, rate, contact, tool in keys:
        for on in (False, True):
            cells = [(s, n, by[(servo, rate, contact, s, n, on, tool)]) for s in SURFACES for n in DELAYS
                     if (servo, rate, contact, s, n, on, tool) in by]
            low = [(s, n, v) for s, n, v in cells if s <= 1e6]
            high = [(s, n, v) for s, n, v in cells if s > 1e6]
            failing = ", ".join(f"{s:.0e}/{n}: {v.why}" for s, n, v in low if not v.calm)
            settle = max((v.settle for _, _, v in low), default=0.0)
            peak = max((v.peak for _, _, v in low), default=0.0)
            lines.append(
                f"| {servo:.0e} | {rate:.0f} | {contact} | {'on' if on else 'off'} "
                f"| {sum(v.calm for _, _, v in low)} of {len(low)} | {sum(v.calm for _, _, v in high)} of {len(high)} "
                f"| {settle:.2f} | {peak:.0f} | {failing or '-'} |")
        for s in SURFACES:
            for n in DELAYS:
                a = by.get((servo, rate, contact, s, n, True, tool))
                b = by.get((servo, rate, contact, s, n, False, tool))
                if a is not None and b is not None:
                    w = worse(a, b, 1.0 / rate)
                    if w:
                        harm.append(f"- {servo:.0e} N m/rad, {rate:.0f} Hz, {contact}, {s:.0e} N/m, "
                                    f"{n} cycles: {w}")
    lines.append("")
    lines.append("Cells where the stabilizer on is worse than off:" if harm else
                 "No cell is worse with the stabilizer on than off.")
    lines.extend(harm)
    return "\n".join(lines) + "\n"


def plot(results, out: Path) -> None:
    """One panel per servo stiffness and rate: each cell's settling time
    against the surface stiffness and dead time, off and on; failing cells
    crossed."""
    plt = pyplot()
    servos = sorted({c.servo for c, _, _ in results})
    rates = sorted({c.rate for c, _, _ in results})
    fig, axes = plt.subplots(len(servos), len(rates), figsize=(5 * len(rates), 3.2 * len(servos)),
                             squeeze=False, sharey=True)
    for i, servo in enumerate(servos):
        for j, rate in enumerate(rates):
            ax = axes[i][j]
            for c, v, _ in results:
                if c.servo != servo or c.rate != rate:
                    continue
                x = math.log10(c.surface) + (c.delay - 1) * 0.12 + (0.04 if c.stabilizer else -0.04)
                y = min(v.settle, 3.0)
                color = "tab:green" if c.stabilizer else "tab:red"
                marker = ("o" if c.contact == "mujoco" else "s") if v.calm else "x"
                ax.scatter([x], [y], c=color, marker=marker, s=22)
            ax.set_title(f"servo {servo:.0e} N m/rad, {rate:.0f} Hz", fontsize=9)
            ax.set_xticks([4, 5, 6, 7], ["1e4", "1e5", "1e6", "1e7"])
            ax.grid(True, alpha=0.3)
            if i == len(servos) - 1:
                ax.set_xlabel("surface [N/m] (dead time 0, 1, 2 cycles left to right)")
            if j == 0:
                ax.set_ylabel("time to 10 % [s]")
    handles = [plt.Line2D([], [], color="tab:red", marker="o", ls="", label="off, calm"),
               plt.Line2D([], [], color="tab:green", marker="o", ls="", label="on, calm"),
               plt.Line2D([], [], color="grey", marker="x", ls="", label="not calm"),
               plt.Line2D([], [], color="grey", marker="s", ls="", label="penalty contact")]
    fig.legend(handles=handles, loc="upper right", fontsize=8)
    fig.suptitle("20 N press in MuJoCo: settling time per cell (capped at 3 s)", fontsize=10)
    save(fig, out, "contact_grid.png")


def word(v: Verdict) -> str:
    """The class ``fdcc stability`` gives a press: bounces (contact lost
    after 0.2 s), rings (never within 10 % for good), settled."""
    if not v.touched:
        return "no contact"
    if v.lost:
        return "bounces"
    return "rings" if math.isinf(v.settle) else "settled"


def reconcile(results, stability_csv: Path, servo: float = 1e6) -> str:
    """The cells of the ``servo`` row (N m/rad) against the same cells of
    ``fdcc stability``'s servo arm (its CSV, made with ``--servo`` of the
    same gain): one class per model, and how many cells the plant and each
    MuJoCo contact model agree on."""
    plant = {}
    with open(stability_csv) as f:
        for row in csv.DictReader(f):
            law = int(float(row["controller"]))
            if law > 1 or float(row["servo lag [ms] (0: stiff servo)"]) != 0.0:
                continue
            gain = float(row.get("servo gain [N m/rad] (0: a lag)", 1e6))
            if gain != servo:
                raise ValueError(f"{stability_csv} was made with --servo {gain:g}, not {servo:g}")
            lost = float(row["contact lost"]) != 0.0
            touched = float(row["touch [s]"]) >= 0.0
            settled = float(row["settled after [s] (-1: never)"]) >= 0.0
            cls = "no contact" if not touched else "bounces" if lost else "settled" if settled else "rings"
            key = (float(row["rate [Hz]"]), int(float(row["dead time [cycles]"])), float(row["surface stiffness [N/m]"]),
                   law == 1)
            plant[key] = cls
    lines = ["| rate [Hz] | dead time | surface [N/m] | stabilizer | our plant | MuJoCo penalty | MuJoCo contact |",
             "|---|---|---|---|---|---|---|"]
    agree = {"penalty": [0, 0], "mujoco": [0, 0]}
    by = {(c.rate, c.delay, c.surface, c.stabilizer, c.contact): v for c, v in results.items() if c.servo == servo}
    for (rate, delay, surface, on, contact), v in sorted(by.items()):
        if contact != "penalty":
            continue
        ours = plant.get((rate, delay, surface, on))
        if ours is None:
            continue
        other = by.get((rate, delay, surface, on, "mujoco"))
        classes = {"penalty": word(v), "mujoco": word(other) if other else "-"}
        for name, cls in classes.items():
            agree[name][0] += cls == ours
            agree[name][1] += 1
        lines.append(f"| {rate:.0f} | {delay} | {surface:.0e} | {'on' if on else 'off'} | {ours} | "
                     f"{classes['penalty']} | {classes['mujoco']} |")
    lines.append("")
    for name, (same, n) in agree.items():
        lines.append(f"Our plant and MuJoCo's {name} contact agree on {same} of {n} cells.")
    return "\n".join(lines) + "\n"


def parse(values: str, kind=float):
    return tuple(kind(float(v)) if kind is int else kind(v) for v in values.split(","))


def main(argv=None) -> int:
    a = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    a.add_argument("out", nargs="?", default="mujoco-report")
    a.add_argument("--servo", default=",".join(map(str, SERVOS)))
    a.add_argument("--surface", default=",".join(map(str, SURFACES)))
    a.add_argument("--delay", default=",".join(map(str, DELAYS)))
    a.add_argument("--rate", default=",".join(map(str, RATES)))
    a.add_argument("--contact", default=",".join(CONTACTS))
    a.add_argument("--tool-mass", type=float, default=0.0)
    a.add_argument("--impedance", type=float, default=IMPEDANCE)
    a.add_argument("--processes", type=int, default=2)
    a.add_argument("--reconcile", type=Path, default=None,
                   help="stability_map.csv of `fdcc stability --servo` with the one --servo of this run: "
                        "its servo row's cells side by side")
    args = a.parse_args(argv)
    if args.reconcile is not None and len(parse(args.servo)) != 1:
        a.error("--reconcile compares one servo row: give one --servo (the --servo of fdcc stability)")
    cases = grid(parse(args.servo), parse(args.surface), parse(args.delay, int), parse(args.rate),
                 tuple(args.contact.split(",")), tool_mass=args.tool_mass, impedance=args.impedance)
    results = run_all(cases, args.processes)
    write(results, Path(args.out))
    print(summary(results))
    if args.reconcile is not None:
        text = reconcile({c: v for c, v, _ in results}, args.reconcile, parse(args.servo)[0])
        (Path(args.out) / "reconcile.md").write_text(text)
        print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
