//! `fdcc stability`: where a press on a stiff surface settles and where it
//! bounces, over the surface's stiffness, the loop's dead time and the
//! robot's servo (a first-order lag of a few ms, or stiff joint servos),
//! at 125 and 500 Hz, for FDCC without and with its stabilizer and the FZI
//! reference solver; and a second map for a heavy tool. Each cell is one
//! press (`plant.rs`) judged by [`judge`]; the maps are drawn by `map.rs`.

mod map;
pub mod plant;

use fdcc::Params;

use crate::experiments::{Metric, Table};
use crate::fzi::FziGains;
use crate::robots::Robot;
pub use plant::{Law, Press, RobotModel, Trace, run};

/// The press's target force (N) and its distance to the surface (m).
pub const TARGET: f64 = 20.0;
/// See [`TARGET`].
pub const GAP: f64 = 0.005;
/// The surface's damping per stiffness (s): a little.
pub const SURFACE_DAMPING: f64 = 2e-4;
/// The joint loops of the servo rows (N m/rad): an industrial arm's stiff
/// position servo. `fdcc stability --servo` takes others (a compliant 2e4
/// for the compliant row of docs/contact.md's MuJoCo grid).
pub const STIFF_SERVO: f64 = 1e6;

/// How one press went.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Verdict {
    /// When the force first exceeded 1 N (s).
    pub touch: Option<f64>,
    /// Whether the force fell back to zero later than 0.2 s after it.
    pub lost: bool,
    /// How long after the touch the force came within 10 % of the target
    /// for good (it stays there for the last 0.3 s at least).
    pub settled: Option<f64>,
    /// The largest force after the touch (N).
    pub peak: f64,
    /// The force's peak-to-peak over the last 0.3 s (N).
    pub ripple: f64,
}

impl Verdict {
    /// One word for the map: settled, rings, bounces or no contact.
    pub fn class(&self) -> &'static str {
        match (self.touch, self.lost, self.settled) {
            (None, _, _) => "no contact",
            (_, true, _) => "bounces",
            (_, false, None) => "rings",
            _ => "settled",
        }
    }
}

/// The verdict on the force `f` at the times `t` of a press to `target`.
pub fn judge(t: &[f64], f: &[f64], target: f64) -> Verdict {
    let end = t.last().copied().unwrap_or(0.0);
    let tail: Vec<f64> = t
        .iter()
        .zip(f)
        .filter(|(t, _)| **t > end - 0.3)
        .map(|(_, f)| *f)
        .collect();
    let ripple = tail.iter().cloned().fold(f64::MIN, f64::max)
        - tail.iter().cloned().fold(f64::MAX, f64::min);
    let Some(i) = f.iter().position(|x| *x > 1.0) else {
        return Verdict {
            touch: None,
            lost: false,
            settled: None,
            peak: 0.0,
            ripple: ripple.max(0.0),
        };
    };
    let t0 = t[i];
    let lost = t[i..]
        .iter()
        .zip(&f[i..])
        .any(|(t, f)| *t > t0 + 0.2 && *f <= 0.0);
    let peak = f[i..].iter().cloned().fold(0.0, f64::max);
    // The first sample after the last one outside the band.
    let outside = (i..f.len())
        .rev()
        .find(|&k| (f[k] - target).abs() > 0.1 * target);
    let from = outside.map_or(i, |k| k + 1);
    let settled = (from < f.len() && t[from] <= end - 0.3).then(|| t[from] - t0);
    Verdict {
        touch: Some(t0),
        lost,
        settled,
        peak,
        ripple,
    }
}

/// Which cells a map has.
#[derive(Clone, Debug)]
pub struct Grid {
    /// Surface stiffnesses (N/m).
    pub stiffness: Vec<f64>,
    /// The robot models, each with every dead time.
    pub models: Vec<RobotModel>,
    /// Dead times (control cycles).
    pub delays: Vec<usize>,
    /// Control rates (Hz).
    pub rates: Vec<f64>,
    /// How long each press is simulated (s).
    pub duration: f64,
}

impl Press {
    /// The surface map's press: `TARGET` from `GAP` above a surface of
    /// `stiffness` (damped by `SURFACE_DAMPING`), by `model` at `rate`
    /// behind `delay` cycles, for `duration` (s); no tool, no step.
    pub fn on_surface(
        model: RobotModel,
        rate: f64,
        delay: usize,
        stiffness: f64,
        duration: f64,
    ) -> Self {
        Self {
            force: TARGET,
            gap: GAP,
            duration,
            stiffness,
            damping: SURFACE_DAMPING * stiffness,
            rate,
            delay,
            model,
            tool_mass: 0.0,
            tool_com: 0.0,
            step: 0.0,
        }
    }
}

impl Grid {
    /// The full map of `fdcc stability`, its servo rows with joint loops
    /// of `servo` N m/rad ([`STIFF_SERVO`] unless asked otherwise).
    pub fn full(servo: f64) -> Self {
        Self {
            stiffness: vec![1e3, 3e3, 1e4, 3e4, 1e5, 3e5, 1e6, 3e6, 1e7],
            models: vec![
                RobotModel::Lag(0.002),
                RobotModel::Lag(0.005),
                RobotModel::Lag(0.010),
                RobotModel::Servo(servo),
            ],
            delays: vec![0, 1, 2, 3],
            rates: vec![125.0, 500.0],
            duration: 1.5,
        }
    }

    /// A few cells of it, for a test.
    pub fn quick(servo: f64) -> Self {
        Self {
            stiffness: vec![1e4, 1e5, 1e6],
            models: vec![RobotModel::Lag(0.005), RobotModel::Servo(servo)],
            delays: vec![0, 2],
            rates: vec![125.0, 500.0],
            duration: 1.2,
        }
    }
}

/// The controllers a map compares.
#[derive(Clone, Debug)]
pub struct Contenders {
    /// The user's FDCC parameters (pressing with exact force control).
    pub params: Params,
    /// The FZI reference's gains (`None`: left out).
    pub fzi: Option<FziGains>,
}

impl Contenders {
    /// The controllers by name.
    pub fn laws(&self) -> Vec<(&'static str, Law)> {
        let on = Params {
            exact_force_control: true,
            stabilizer_enabled: true,
            ..self.params
        };
        let off = Params {
            stabilizer_enabled: false,
            ..on
        };
        let mut laws = vec![
            ("FDCC, stabilizer off", Law::Fdcc(Box::new(off))),
            ("FDCC, stabilizer on", Law::Fdcc(Box::new(on))),
        ];
        if let Some(g) = &self.fzi {
            laws.push(("FZI reference", Law::Fzi(g.clone())));
        }
        laws
    }
}

/// One cell of the surface map.
#[derive(Clone, Debug)]
pub struct Cell {
    /// Controller, robot model, rate, dead time, surface stiffness.
    pub law: &'static str,
    /// See `law`.
    pub model: RobotModel,
    /// See `law`.
    pub rate: f64,
    /// See `law`.
    pub delay: usize,
    /// See `law`.
    pub stiffness: f64,
    /// How it went.
    pub verdict: Verdict,
}

/// The distinct items, in the order they first come.
pub(crate) fn first_seen<T: PartialEq>(items: impl Iterator<Item = T>) -> Vec<T> {
    let mut out = Vec::new();
    for x in items {
        if !out.contains(&x) {
            out.push(x);
        }
    }
    out
}

/// Runs `jobs` on every core, results in order.
fn parallel<J: Sync, R: Send>(jobs: &[J], f: impl Fn(&J) -> R + Sync) -> Vec<R> {
    let workers = std::thread::available_parallelism().map_or(1, |n| n.get());
    let next = std::sync::atomic::AtomicUsize::new(0);
    let mut out: Vec<(usize, R)> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..workers)
            .map(|_| {
                s.spawn(|| {
                    let mut mine = Vec::new();
                    loop {
                        let i = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                        let Some(job) = jobs.get(i) else { break };
                        mine.push((i, f(job)));
                    }
                    mine
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().unwrap_or_default())
            .collect()
    });
    out.sort_by_key(|(i, _)| *i);
    out.into_iter().map(|(_, r)| r).collect()
}

/// The surface map of `robot` (its start posture with the tool free in
/// front of the surface) over `grid` for `contenders`.
pub fn surface_map(
    robot: &Robot,
    contenders: &Contenders,
    grid: &Grid,
) -> Result<Vec<Cell>, String> {
    let laws = contenders.laws();
    let mut jobs = Vec::new();
    for (name, law) in &laws {
        for &rate in &grid.rates {
            for &model in &grid.models {
                for &delay in &grid.delays {
                    for &stiffness in &grid.stiffness {
                        jobs.push((*name, law, model, rate, delay, stiffness));
                    }
                }
            }
        }
    }
    let results = parallel(&jobs, |&(name, law, model, rate, delay, stiffness)| {
        let press = Press::on_surface(model, rate, delay, stiffness, grid.duration);
        run(robot, law, &press).map(|tr| Cell {
            law: name,
            model,
            rate,
            delay,
            stiffness,
            verdict: judge(&tr.t, &tr.force, TARGET),
        })
    });
    results.into_iter().collect()
}

/// A robot model in a few words.
pub fn model_name(m: &RobotModel) -> String {
    match m {
        RobotModel::Lag(lag) => format!("lag {:.0} ms", lag * 1e3),
        RobotModel::Servo(k) => format!("servo {k:e} N m/rad"),
    }
}

/// The cells as a table (one CSV row each; the controller and robot model
/// as their index in `names` and `models`).
pub fn table(cells: &[Cell]) -> Table {
    let columns = [
        "controller",
        "servo lag [ms] (0: stiff servo)",
        "rate [Hz]",
        "dead time [cycles]",
        "surface stiffness [N/m]",
        "touch [s]",
        "contact lost",
        "settled after [s] (-1: never)",
        "peak [N]",
        "ripple [N]",
        // (Last, so that the columns before keep their places: the lag
        // column's 0 is any servo row, whatever its gain.)
        "servo gain [N m/rad] (0: a lag)",
    ];
    let names = [
        "FDCC, stabilizer off",
        "FDCC, stabilizer on",
        "FZI reference",
    ];
    Table {
        columns: columns.iter().map(|c| (*c).to_owned()).collect(),
        rows: cells
            .iter()
            .map(|c| {
                let v = &c.verdict;
                vec![
                    names.iter().position(|n| *n == c.law).unwrap_or(0) as f64,
                    c.model.lag() * 1e3,
                    c.rate,
                    c.delay as f64,
                    c.stiffness,
                    v.touch.unwrap_or(-1.0),
                    f64::from(u8::from(v.lost)),
                    v.settled.unwrap_or(-1.0),
                    v.peak,
                    v.ripple,
                    c.model.gain(),
                ]
            })
            .collect(),
    }
}

/// The counts of the summary and the criteria of issue "Calm contact":
/// with the stabilizer every cell up to `1e6` N/m and two cycles of dead
/// time settles without losing contact and touches no later than without
/// it.
pub fn surface_metrics(cells: &[Cell]) -> Vec<Metric> {
    let mut out = Vec::new();
    for law in first_seen(cells.iter().map(|c| c.law)) {
        let mine: Vec<&Cell> = cells.iter().filter(|c| c.law == law).collect();
        let count = |class: &str| mine.iter().filter(|c| c.verdict.class() == class).count();
        out.push(Metric {
            experiment: "Stability map".to_owned(),
            robot: law.to_owned(),
            metric: "cells settled / ringing / bouncing / no contact".to_owned(),
            paper: "-".to_owned(),
            measured: format!(
                "{} / {} / {} / {} of {}",
                count("settled"),
                count("rings"),
                count("bounces"),
                count("no contact"),
                mine.len()
            ),
            pass: true,
        });
    }
    let within = |c: &&Cell| c.stiffness <= 1e6 * (1.0 + 1e-9) && c.delay <= 2;
    let on: Vec<&Cell> = cells
        .iter()
        .filter(|c| c.law == "FDCC, stabilizer on")
        .filter(within)
        .collect();
    let calm = on.iter().filter(|c| c.verdict.class() == "settled").count();
    out.push(Metric {
        experiment: "Stability map".to_owned(),
        robot: "FDCC, stabilizer on".to_owned(),
        metric: "settled without losing contact, up to 1e6 N/m and 2 cycles".to_owned(),
        paper: "every cell".to_owned(),
        measured: format!("{calm} of {}", on.len()),
        pass: calm == on.len(),
    });
    let slower = on
        .iter()
        .filter(|c| {
            let off = cells.iter().find(|o| {
                o.law == "FDCC, stabilizer off"
                    && o.model == c.model
                    && o.rate == c.rate
                    && o.delay == c.delay
                    && o.stiffness == c.stiffness
            });
            match (c.verdict.touch, off.and_then(|o| o.verdict.touch)) {
                (Some(a), Some(b)) => a > b + 1e-9,
                (None, Some(_)) => true,
                _ => false,
            }
        })
        .count();
    out.push(Metric {
        experiment: "Stability map".to_owned(),
        robot: "FDCC, stabilizer on".to_owned(),
        metric: "cells whose first touch is later than without it".to_owned(),
        paper: "none".to_owned(),
        measured: format!("{slower} of {}", on.len()),
        pass: slower == 0,
    });
    out
}

pub use map::{draw_surface_map, draw_tool_map};

/// One cell of the heavy-tool map.
#[derive(Clone, Debug)]
pub struct ToolCell {
    /// Controller (FDCC with the tool's inertia compensated or not).
    pub law: &'static str,
    /// The tool's mass (kg) and its centre of mass from the sensor (m).
    pub mass: f64,
    /// See `mass`.
    pub com: f64,
    /// Free motion (a 20 mm step of the target) or contact (the press on
    /// 1e5 N/m).
    pub contact: bool,
    /// Whether it came to rest: the press settled, or the step ended
    /// within 1 mm of its target and still.
    pub stable: bool,
    /// The press's verdict, or for a step its largest overshoot (mm) in
    /// `peak` and its last 0.3 s' peak-to-peak (mm) in `ripple`.
    pub verdict: Verdict,
}

/// The heavy-tool map: tools of `masses` (kg) with their centre of mass
/// `coms` (m) from the sensor, on stiff servos at the robot's rate with
/// one cycle of dead time, in free motion and pressing; FDCC with the
/// stabilizer, without and with the tool's inertia compensated (the
/// user's share, or all of it).
pub fn tool_map(
    robot: &Robot,
    params: &Params,
    masses: &[f64],
    coms: &[f64],
) -> Result<Vec<ToolCell>, String> {
    let base = Params {
        exact_force_control: true,
        ..*params
    };
    let compensated = Params {
        tool_inertia_compensation: if params.tool_inertia_compensation > 0.0 {
            params.tool_inertia_compensation
        } else {
            1.0
        },
        ..base
    };
    let plain = Params {
        tool_inertia_compensation: 0.0,
        ..base
    };
    let laws = [
        ("FDCC, tool inertia not compensated", plain),
        ("FDCC, tool inertia compensated", compensated),
    ];
    let mut jobs = Vec::new();
    for (name, p) in &laws {
        for contact in [false, true] {
            for &mass in masses {
                for &com in coms {
                    jobs.push((*name, *p, contact, mass, com));
                }
            }
        }
    }
    let results = parallel(&jobs, |&(name, p, contact, mass, com)| {
        let p = Params {
            tool_mass: mass,
            tool_com: [0.0, 0.0, com],
            ..p
        };
        let stiffness = if contact { 1e5 } else { 0.0 };
        let press = Press {
            force: if contact { TARGET } else { 0.0 },
            gap: GAP,
            duration: 2.0,
            stiffness,
            damping: SURFACE_DAMPING * stiffness,
            rate: robot.rate,
            delay: 1,
            model: RobotModel::Servo(STIFF_SERVO),
            tool_mass: mass,
            tool_com: com,
            step: if contact { 0.0 } else { 0.02 },
        };
        let tr = run(robot, &Law::Fdcc(Box::new(p)), &press)?;
        let (stable, verdict) = if contact {
            let v = judge(&tr.t, &tr.force, TARGET);
            (v.class() == "settled", v)
        } else {
            step_verdict(&tr, 0.02)
        };
        Ok(ToolCell {
            law: name,
            mass,
            com,
            contact,
            stable,
            verdict,
        })
    });
    results.into_iter().collect()
}

/// A free-motion step of `size` (m): whether it moves to its target
/// without shaking (finite, overshooting by less than a tenth, and over its
/// last 0.5 s never moving back by more than 0.05 mm in a cycle), its
/// overshoot and its last 0.3 s' peak-to-peak (mm).
fn step_verdict(tr: &Trace, size: f64) -> (bool, Verdict) {
    let end = tr.t.last().copied().unwrap_or(0.0);
    let window = |from: f64| -> Vec<f64> {
        tr.t.iter()
            .zip(&tr.travel)
            .filter(|(t, _)| **t > end - from)
            .map(|(_, x)| *x)
            .collect()
    };
    let tail = window(0.3);
    let hi = tail.iter().cloned().fold(f64::MIN, f64::max);
    let lo = tail.iter().cloned().fold(f64::MAX, f64::min);
    let overshoot = tr.travel.iter().cloned().fold(0.0, f64::max) - size;
    let calm = window(0.5).windows(2).all(|w| w[1] - w[0] > -5e-5);
    let stable = calm && overshoot < 0.1 * size && tr.travel.iter().all(|x| x.is_finite());
    (
        stable,
        Verdict {
            touch: None,
            lost: false,
            settled: None,
            peak: overshoot.max(0.0) * 1e3,
            ripple: (hi - lo) * 1e3,
        },
    )
}

/// The heavy-tool cells as a table.
pub fn tool_table(cells: &[ToolCell]) -> Table {
    let columns = [
        "inertia compensated",
        "contact",
        "tool mass [kg]",
        "centre of mass [m]",
        "stable",
        "peak [N] or overshoot [mm]",
        "ripple [N or mm]",
    ];
    Table {
        columns: columns.iter().map(|c| (*c).to_owned()).collect(),
        rows: cells
            .iter()
            .map(|c| {
                vec![
                    f64::from(u8::from(
                        c.law.ends_with(" compensated") && !c.law.contains("not"),
                    )),
                    f64::from(u8::from(c.contact)),
                    c.mass,
                    c.com,
                    f64::from(u8::from(c.stable)),
                    c.verdict.peak,
                    c.verdict.ripple,
                ]
            })
            .collect(),
    }
}

/// The heavy-tool map's counts, and its criterion: no unstable cell up to
/// 11 kg at 0.32 m with the compensation.
pub fn tool_metrics(cells: &[ToolCell]) -> Vec<Metric> {
    let mut out = Vec::new();
    for law in [
        "FDCC, tool inertia not compensated",
        "FDCC, tool inertia compensated",
    ] {
        let mine: Vec<&ToolCell> = cells.iter().filter(|c| c.law == law).collect();
        if mine.is_empty() {
            continue;
        }
        let stable = mine.iter().filter(|c| c.stable).count();
        let within: Vec<&&ToolCell> = mine
            .iter()
            .filter(|c| c.mass <= 11.0 + 1e-9 && c.com <= 0.32 + 1e-9)
            .collect();
        let within_stable = within.iter().filter(|c| c.stable).count();
        out.push(Metric {
            experiment: "Heavy-tool map".to_owned(),
            robot: law.to_owned(),
            metric: "stable cells, all / up to 11 kg at 0.32 m".to_owned(),
            paper: if law.contains("not") {
                "-"
            } else {
                "every cell up to 11 kg at 0.32 m"
            }
            .to_owned(),
            measured: format!(
                "{stable} of {} / {within_stable} of {}",
                mine.len(),
                within.len()
            ),
            pass: law.contains("not") || within_stable == within.len(),
        });
    }
    out
}

/// The heavy-tool map's axes: tool masses (kg) and centres of mass (m).
pub const TOOL_MASSES: [f64; 7] = [0.0, 2.5, 5.0, 7.5, 11.0, 13.0, 15.0];
/// See [`TOOL_MASSES`].
pub const TOOL_COMS: [f64; 5] = [0.0, 0.1, 0.2, 0.32, 0.4];

/// What `fdcc stability` wrote.
#[derive(Debug, Default)]
pub struct StabilityReport {
    /// The counts and criteria.
    pub metrics: Vec<Metric>,
    /// Every file written.
    pub files: Vec<std::path::PathBuf>,
    /// The cells of both maps.
    pub surface: Vec<Cell>,
    /// See `surface`.
    pub tool: Vec<ToolCell>,
}

/// The FZI gains of `yaml` (its first compliance controller), or FZI's
/// example gains without one.
fn fzi_gains(yaml: Option<&str>) -> FziGains {
    yaml.and_then(|y| crate::migrate::read(y, None).ok())
        .and_then(|c| c.into_iter().next())
        .map_or_else(FziGains::example, |c| c.gains)
}

/// Both maps for `robot` with `params` (and `yaml`'s FZI gains), the
/// surface map's servo rows with joint loops of `servo` N m/rad (the
/// heavy-tool map's are [`STIFF_SERVO`] always), written into `out` as
/// CSV, PNG, SVG and `stability.md`.
pub fn report(
    robot: &Robot,
    params: &Params,
    yaml: Option<&str>,
    quick: bool,
    servo: f64,
    out: &std::path::Path,
    progress: &dyn Fn(&str),
) -> Result<StabilityReport, String> {
    std::fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let grid = if quick {
        Grid::quick(servo)
    } else {
        Grid::full(servo)
    };
    let fzi = fzi_gains(yaml);
    let contenders = Contenders {
        params: *params,
        fzi: (!quick).then(|| fzi.clone()),
    };
    progress(&format!(
        "surface map: {} on {} cells",
        robot.name,
        cells_of(&grid, &contenders)
    ));
    let surface = surface_map(robot, &contenders, &grid)?;
    let (masses, coms): (&[f64], &[f64]) = if quick {
        (&[0.0, 11.0], &[0.32])
    } else {
        (&TOOL_MASSES, &TOOL_COMS)
    };
    progress(&format!(
        "heavy-tool map: {} tools",
        masses.len() * coms.len()
    ));
    let tool = tool_map(robot, params, masses, coms)?;
    let mut rep = StabilityReport {
        metrics: surface_metrics(&surface),
        ..StabilityReport::default()
    };
    rep.metrics.extend(tool_metrics(&tool));
    let csv = out.join("stability_map.csv");
    crate::report::write_csv(&csv, &table(&surface))?;
    let tool_csv = out.join("tool_map.csv");
    crate::report::write_csv(&tool_csv, &tool_table(&tool))?;
    rep.files.extend([csv, tool_csv]);
    let d = params.damping[2];
    let fzi_damping = fzi_effective_damping(&fzi);
    let damping = |law: &str, rate: f64| match law {
        "FZI reference" => Some(fzi_damping(rate)),
        "FDCC, stabilizer off" | "FDCC, stabilizer on" => Some(d),
        _ => None,
    };
    rep.files.extend(draw_surface_map(
        out,
        &format!(
            "A {TARGET} N press from {} mm above a flat surface, {} (controller columns: rate)",
            GAP * 1e3,
            robot.name
        ),
        &surface,
        &grid,
        &damping,
    )?);
    rep.files.extend(draw_tool_map(
        out,
        &format!(
            "A heavy tool on {}: free motion and a press, stabilizer on",
            robot.name
        ),
        &tool,
        masses,
        coms,
    )?);
    let md = out.join("stability.md");
    let text = format!(
        "# Stability maps\n\nWritten by `fdcc stability`.\n\n{}\n![stability_map](stability_map.png)\n\n![tool_map](tool_map.png)\n",
        crate::report::markdown(&rep.metrics)
    );
    std::fs::write(&md, text).map_err(|e| format!("cannot write {}: {e}", md.display()))?;
    rep.files.push(md);
    rep.surface = surface;
    rep.tool = tool;
    Ok(rep)
}

/// How many presses the surface map makes.
fn cells_of(grid: &Grid, c: &Contenders) -> usize {
    c.laws().len() * grid.rates.len() * grid.models.len() * grid.delays.len() * grid.stiffness.len()
}

/// The damping FZI's solver acts with along an axis at `rate` (N s/m):
/// under a constant force `F` each internal step of `STEP` settles at `qd
/// = 9 a STEP` (velocity factor 0.9) with `a = error_scale p F / m` on the
/// 1 kg tip, so the tool moves `9 iterations a STEP^2` per update.
fn fzi_effective_damping(g: &FziGains) -> impl Fn(f64) -> f64 {
    let gain = g.error_scale * g.p[2];
    let its = f64::from(g.iterations.max(1));
    move |rate: f64| {
        let per = 1.0 / rate;
        let factor = crate::fzi::VELOCITY_FACTOR / (1.0 - crate::fzi::VELOCITY_FACTOR);
        crate::fzi::TIP_MASS * per
            / (its * factor * crate::fzi::STEP * crate::fzi::STEP * gain.max(1e-12))
    }
}
