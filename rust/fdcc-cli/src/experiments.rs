//! The paper's experiments (Section V) in simulation, with the pass/fail
//! criteria of the paper's experiments (Section V) evaluated on their own data.

use fdcc::spatial::{Vec3, log_rotation};
use fdcc::{Params, Transform};

use crate::cell::{Cell, CellOptions};
use crate::robots::{self, Robot};
use crate::sim::{BandLimitedNoise, Plane, to_sensor_frame};

/// A table of signals sampled at the control rate (one CSV file).
#[derive(Clone, Debug, Default)]
pub struct Table {
    /// Column names with units, e.g. `x [mm]`.
    pub columns: Vec<String>,
    /// One row per sample.
    pub rows: Vec<Vec<f64>>,
}

impl Table {
    fn new(columns: &[String]) -> Self {
        Self {
            columns: columns.to_vec(),
            rows: Vec::new(),
        }
    }

    /// The values of one column.
    pub fn column(&self, name: &str) -> Vec<f64> {
        let i = self.columns.iter().position(|c| c == name).unwrap_or(0);
        self.rows.iter().map(|r| r[i]).collect()
    }

    fn window(&self, name: &str, from: f64, to: f64) -> Vec<f64> {
        let t = self.column("t [s]");
        let v = self.column(name);
        t.iter()
            .zip(v)
            .filter(|(t, _)| **t >= from && **t <= to)
            .map(|(_, v)| v)
            .collect()
    }
}

/// One line of the summary table.
#[derive(Clone, Debug)]
pub struct Metric {
    /// Experiment (figure of the paper).
    pub experiment: String,
    /// Robot.
    pub robot: String,
    /// What is measured.
    pub metric: String,
    /// What the paper reports.
    pub paper: String,
    /// What the simulation gives.
    pub measured: String,
    /// Whether the criterion holds.
    pub pass: bool,
}

/// One panel of a figure: series are `(table, column, legend)`.
#[derive(Clone, Debug)]
pub struct Panel {
    /// Panel title.
    pub title: String,
    /// Y axis label with unit.
    pub y_label: String,
    /// Curves.
    pub series: Vec<(usize, String, String)>,
}

/// A figure shaped like the paper's.
#[derive(Clone, Debug)]
pub struct Figure {
    /// File stem of the PNG and SVG.
    pub file: String,
    /// Title.
    pub title: String,
    /// Panels, top to bottom.
    pub panels: Vec<Panel>,
}

/// Everything one experiment produced.
#[derive(Clone, Debug, Default)]
pub struct Outcome {
    /// Named tables (CSV file stems).
    pub tables: Vec<(String, Table)>,
    /// Figures.
    pub figures: Vec<Figure>,
    /// Summary lines.
    pub metrics: Vec<Metric>,
}

fn cols(names: &[&str]) -> Vec<String> {
    names.iter().map(|s| (*s).to_owned()).collect()
}

fn metric(
    experiment: &str,
    robot: &str,
    metric: &str,
    paper: &str,
    measured: String,
    pass: bool,
) -> Metric {
    Metric {
        experiment: experiment.to_owned(),
        robot: robot.to_owned(),
        metric: metric.to_owned(),
        paper: paper.to_owned(),
        measured,
        pass,
    }
}

fn mean(v: &[f64]) -> f64 {
    if v.is_empty() {
        f64::NAN
    } else {
        v.iter().sum::<f64>() / v.len() as f64
    }
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}

/// Step response of `m x'' + k x' + c x = c` from rest (overdamped or not).
fn linear_step(m: f64, k: f64, c: f64, t: f64) -> f64 {
    let disc = k * k - 4.0 * m * c;
    if disc > 0.0 {
        let (s1, s2) = (
            (-k + disc.sqrt()) / (2.0 * m),
            (-k - disc.sqrt()) / (2.0 * m),
        );
        1.0 - (s2 * (s1 * t).exp() - s1 * (s2 * t).exp()) / (s2 - s1)
    } else {
        let wn = (c / m).sqrt();
        let z = k / (2.0 * (m * c).sqrt());
        let wd = wn * (1.0 - z * z).max(1e-12).sqrt();
        1.0 - (-z * wn * t).exp() * ((wd * t).cos() + z * wn / wd * (wd * t).sin())
    }
}

const STEP: f64 = 0.05;
const STEP_EVERY: f64 = 4.0;

/// Fig. 9: 50 mm steps along x, y, z every 4 s on each robot, same parameters.
pub fn steps(
    params: &Params,
    opts: &CellOptions,
    robots: &[Robot],
    progress: &dyn Fn(&str),
) -> Result<Outcome, String> {
    let exp = "Fig. 9 position steps";
    let mut out = Outcome::default();
    let mut panels = Vec::new();
    let mut commanded_x: Vec<Vec<f64>> = Vec::new();
    let m_eff = params.end_effector_mass + params.end_effector_mass / params.pd_p[0].max(1e-9);
    for robot in robots {
        progress(&format!("{exp}: {}", robot.name));
        let mut cell = Cell::new(robot, params, opts)?;
        let start = cell.tool();
        let virtual_start = cell.ctrl.state().pose;
        let mut table = Table::new(&cols(&[
            "t [s]",
            "x [mm]",
            "y [mm]",
            "z [mm]",
            "x cmd [mm]",
            "y cmd [mm]",
            "z cmd [mm]",
        ]));
        let steps = (3.0 * STEP_EVERY * robot.rate).round() as usize;
        for k in 0..steps {
            let t = k as f64 * cell.period();
            let mut offset = Vec3::zeros();
            for axis in 0..3 {
                if t >= axis as f64 * STEP_EVERY {
                    offset[axis] = STEP;
                }
            }
            let target = Transform::new(virtual_start.rot, virtual_start.pos + offset);
            cell.ctrl
                .set_target_pose(&target)
                .map_err(|e| e.to_string())?;
            let truth = [0.0; 6];
            cell.step(&truth)?;
            let p = cell.tool().pos - start.pos;
            let c = cell.ctrl.state().pose.pos - virtual_start.pos;
            table.rows.push(vec![
                cell.t,
                p.x * 1e3,
                p.y * 1e3,
                p.z * 1e3,
                c.x * 1e3,
                c.y * 1e3,
                c.z * 1e3,
            ]);
        }
        // Criteria per step window.
        let (mut reached, mut overshoot, mut cross, mut linear) =
            (f64::INFINITY, 0.0_f64, 0.0_f64, 0.0_f64);
        let names = ["x", "y", "z"];
        for axis in 0..3 {
            let t0 = axis as f64 * STEP_EVERY;
            let win = |n: &str| table.window(n, t0 + 1e-9, t0 + STEP_EVERY);
            let along = win(&format!("{} [mm]", names[axis]));
            reached = reached.min(along.last().copied().unwrap_or(0.0) / (STEP * 1e3));
            overshoot = overshoot.max(along.iter().fold(f64::MIN, |m, v| m.max(*v)) - STEP * 1e3);
            for (o, name) in names.iter().enumerate().filter(|(o, _)| *o != axis) {
                let expected = if o < axis { STEP * 1e3 } else { 0.0 };
                let other = win(&format!("{name} [mm]"));
                cross = cross.max(other.iter().fold(0.0, |m, v| m.max((v - expected).abs())));
            }
            let t = win("t [s]");
            let cmd = win(&format!("{} cmd [mm]", names[axis]));
            for (ti, ci) in t.iter().zip(&cmd) {
                let model = STEP
                    * 1e3
                    * linear_step(m_eff, params.damping[axis], params.stiffness[axis], ti - t0);
                linear = linear.max((ci - model).abs());
            }
        }
        commanded_x.push(table.window("x cmd [mm]", 0.0, STEP_EVERY));
        let r = &robot.name;
        out.metrics.push(metric(
            exp,
            r,
            "step reached (worst axis, 4 s)",
            "reaches the target",
            format!("{:.1} %", reached * 100.0),
            reached >= 0.95,
        ));
        out.metrics.push(metric(
            exp,
            r,
            "overshoot (worst axis)",
            "no overshoot",
            format!("{overshoot:.3} mm"),
            overshoot < 0.5,
        ));
        out.metrics.push(metric(
            exp,
            r,
            "cross-axis motion",
            "decoupled (LWA4P less so)",
            format!("{cross:.2} mm"),
            cross < 2.0,
        ));
        out.metrics.push(metric(
            exp,
            r,
            "deviation from m x'' + k x' + c x = c x_d",
            "-",
            format!("{linear:.2} mm"),
            linear < 1.0,
        ));
        panels.push(Panel {
            title: format!("{} ({} Hz)", robot.name, robot.rate),
            y_label: "displacement [mm]".to_owned(),
            series: vec![
                (out.tables.len(), "x [mm]".to_owned(), "x".to_owned()),
                (out.tables.len(), "y [mm]".to_owned(), "y".to_owned()),
                (out.tables.len(), "z [mm]".to_owned(), "z".to_owned()),
            ],
        });
        out.tables
            .push((format!("fig9_steps_{}", robot.name.to_lowercase()), table));
    }
    if commanded_x.len() > 1 {
        // The robots run at different rates: compare their x steps at the
        // same instants, every 0.1 s of the first step window.
        let at = |samples: &[f64], rate: f64, t: f64| {
            let i = ((t * rate).round() as usize)
                .saturating_sub(1)
                .min(samples.len().saturating_sub(1));
            samples.get(i).copied().unwrap_or(f64::NAN)
        };
        let mut worst = 0.0_f64;
        for k in 1..40 {
            let t = k as f64 * 0.1;
            let reference = at(&commanded_x[0], robots[0].rate, t);
            for (samples, robot) in commanded_x.iter().zip(robots).skip(1) {
                worst = worst.max((at(samples, robot.rate, t) - reference).abs());
            }
        }
        out.metrics.push(metric(
            exp,
            "all",
            "x step difference between robots",
            "all respond very similarly",
            format!("{worst:.2} mm"),
            worst < 2.0,
        ));
    }
    out.figures.push(Figure {
        file: "fig9_steps".to_owned(),
        title: "Position steps of 50 mm along x, y, z every 4 s (Fig. 9)".to_owned(),
        panels,
    });
    Ok(out)
}

/// Fig. 8: force control on a stiff plane with the UR10, with and without
/// exact force control.
pub fn force(
    params: &Params,
    opts: &CellOptions,
    progress: &dyn Fn(&str),
) -> Result<Outcome, String> {
    let exp = "Fig. 8 force control";
    let target_force = 20.0;
    let slide = 0.20;
    let mut out = Outcome::default();
    let mut series_force = Vec::new();
    let mut series_distance = Vec::new();
    for exact in [false, true] {
        let label = if exact { "exact" } else { "plain" };
        progress(&format!("{exp}: UR10, {label} force control"));
        let mut p = *params;
        p.damping[0] = 900.0;
        p.damping[1] = 900.0;
        p.damping[2] = 900.0;
        p.exact_force_control = exact;
        p.hand_frame_control = true;
        let robot = robots::ur10_tool_down();
        let mut cell = Cell::new(&robot, &p, opts)?;
        let start = cell.tool();
        let virtual_start = cell.ctrl.state().pose;
        let z_tool = start.rot.column(2).into_owned();
        let slide_dir = start.rot.column(0).into_owned();
        let plane = Plane {
            point: start.pos + z_tool * 0.005,
            normal: -z_tool,
            stiffness: 1e5,
            damping: 300.0,
            friction: 0.2,
        };
        let mut table = Table::new(&cols(&[
            "t [s]",
            "normal force [N]",
            "friction force [N]",
            "sensor normal [N]",
            "distance [mm]",
            "target distance [mm]",
            "gap [mm]",
        ]));
        let duration = 17.0;
        let mut prev = start.pos;
        for k in 0..(duration * robot.rate).round() as usize {
            let t = k as f64 * cell.period();
            let f_d = if (1.0..14.0).contains(&t) {
                target_force
            } else {
                0.0
            };
            cell.ctrl
                .set_target_wrench(&[0.0, 0.0, f_d, 0.0, 0.0, 0.0])
                .map_err(|e| e.to_string())?;
            let s = ((t - 4.0) / 4.0).clamp(0.0, 1.0);
            let target = Transform::new(
                virtual_start.rot,
                virtual_start.pos + slide_dir * (slide * s),
            );
            cell.ctrl
                .set_target_pose(&target)
                .map_err(|e| e.to_string())?;
            let tool = cell.tool();
            let v = (tool.pos - prev) / cell.period();
            prev = tool.pos;
            let contact = plane.force(&tool.pos, &v);
            let sensor = cell.sensor_pose();
            let truth = to_sensor_frame(&contact, &tool.pos, &sensor);
            cell.step(&truth)?;
            let reading = cell.reading;
            let reading_base = sensor.rot * Vec3::new(reading[0], reading[1], reading[2]);
            let travelled = (tool.pos - start.pos).dot(&slide_dir);
            let gap = (tool.pos - plane.point).dot(&plane.normal);
            table.rows.push(vec![
                cell.t,
                contact.dot(&plane.normal),
                contact.dot(&slide_dir),
                reading_base.dot(&plane.normal),
                travelled * 1e3,
                slide * s * 1e3,
                gap * 1e3,
            ]);
        }
        // Settled pressing after the slide, before the force is released.
        let normal = mean(&table.window("normal force [N]", 12.0, 14.0));
        let gap = mean(&table.window("gap [mm]", 12.0, 14.0)) * 1e-3;
        let distance = table
            .window("distance [mm]", 12.0, 14.0)
            .last()
            .copied()
            .unwrap_or(0.0);
        // The target is 5 mm above the surface: the spring pulls back by c times
        // the distance between target and tool along the normal (Section II-C).
        let spring_offset = p.stiffness[2] * (0.005 - gap);
        if exact {
            out.metrics.push(metric(
                exp,
                "UR10",
                "contact force, exact force control",
                "-",
                format!("{normal:.2} N"),
                (normal - target_force).abs() <= 0.01 * target_force,
            ));
        } else {
            let expected = target_force - spring_offset;
            out.metrics.push(metric(
                exp,
                "UR10",
                "contact force (spring offset explained)",
                "20 N with a slight offset",
                format!("{normal:.2} N (spring: {expected:.2} N)"),
                (normal - expected).abs() <= 0.5,
            ));
        }
        out.metrics.push(metric(
            exp,
            "UR10",
            &format!("distance slid, {label}"),
            "approx. 20 cm",
            format!("{distance:.0} mm"),
            distance >= 0.9 * slide * 1e3,
        ));
        let ti = out.tables.len();
        series_force.push((
            ti,
            "normal force [N]".to_owned(),
            format!("normal, {label}"),
        ));
        series_force.push((
            ti,
            "friction force [N]".to_owned(),
            format!("friction, {label}"),
        ));
        series_distance.push((ti, "distance [mm]".to_owned(), format!("tool, {label}")));
        if !exact {
            series_distance.push((ti, "target distance [mm]".to_owned(), "target".to_owned()));
        }
        out.tables.push((format!("fig8_force_{label}"), table));
    }
    out.figures.push(Figure {
        file: "fig8_force".to_owned(),
        title: "Force control on a stiff surface, UR10, 20 N target, k_t = 900 Ns/m (Fig. 8)"
            .to_owned(),
        panels: vec![
            Panel {
                title: "(b) contact forces".to_owned(),
                y_label: "force [N]".to_owned(),
                series: series_force,
            },
            Panel {
                title: "(c) distance covered".to_owned(),
                y_label: "distance [mm]".to_owned(),
                series: series_distance,
            },
        ],
    });
    Ok(out)
}

/// Share of a signal's variance above `cutoff` Hz (plain DFT of the
/// mean-free signal).
pub fn high_frequency_share(signal: &[f64], rate: f64, cutoff: f64) -> f64 {
    let n = signal.len();
    let m = mean(signal);
    let (mut high, mut total) = (0.0, 0.0);
    for k in 1..n / 2 {
        let (mut re, mut im) = (0.0, 0.0);
        for (i, x) in signal.iter().enumerate() {
            let a = -2.0 * std::f64::consts::PI * (k * i) as f64 / n as f64;
            re += (x - m) * a.cos();
            im += (x - m) * a.sin();
        }
        let power = re * re + im * im;
        total += power;
        if k as f64 * rate / n as f64 > cutoff {
            high += power;
        }
    }
    if total > 0.0 { high / total } else { 0.0 }
}

/// Fig. 7: a human shakes the KR16's tool through a compliant grip.
pub fn shaking(
    params: &Params,
    opts: &CellOptions,
    progress: &dyn Fn(&str),
) -> Result<Outcome, String> {
    let exp = "Fig. 7 shaking";
    progress(&format!("{exp}: KR16"));
    let robot = robots::kr16();
    let mut cell = Cell::new(&robot, params, opts)?;
    let start = cell.tool();
    // The hand moves slowly (band-limited, ~1.5 Hz) and trembles (~12 Hz);
    // it holds the tool through a grip of 400 N/m and 15 N s/m.
    let mut hand = BandLimitedNoise::new(1.5, 0.03);
    let mut tremor = BandLimitedNoise::new(12.0, 4.0);
    let (k_grip, d_grip) = (400.0, 15.0);
    let mut table = Table::new(&cols(&[
        "t [s]",
        "Fx [N]",
        "Fy [N]",
        "Fz [N]",
        "x [mm]",
        "y [mm]",
        "z [mm]",
        "acceleration [m/s^2]",
    ]));
    let mut prev = start.pos;
    for k in 0..(10.0 * robot.rate).round() as usize {
        let dt = cell.period();
        let h = hand.next(dt, &mut cell.rng);
        let tr = tremor.next(dt, &mut cell.rng);
        let tool = cell.tool();
        let v = (tool.pos - prev) / dt;
        prev = tool.pos;
        let ramp = (k as f64 * dt / 0.5).min(1.0);
        let f = ((start.pos + h - tool.pos) * k_grip - v * d_grip + tr) * ramp;
        let sensor = cell.sensor_pose();
        cell.step(&to_sensor_frame(&f, &tool.pos, &sensor))?;
        let d = (tool.pos - start.pos) * 1e3;
        let acc = fdcc::spatial::lin(&cell.ctrl.state().acceleration).norm();
        table
            .rows
            .push(vec![cell.t, f.x, f.y, f.z, d.x, d.y, d.z, acc]);
    }
    // The worst axis: the largest share of motion above 5 Hz relative to
    // the force's on the same axis.
    let (mut force_hf, mut motion_hf) = (1.0, 0.0);
    for (f, x) in [
        ("Fx [N]", "x [mm]"),
        ("Fy [N]", "y [mm]"),
        ("Fz [N]", "z [mm]"),
    ] {
        let fh = high_frequency_share(&table.column(f), robot.rate, 5.0);
        let mh = high_frequency_share(&table.column(x), robot.rate, 5.0);
        if mh / fh > motion_hf / force_hf {
            (force_hf, motion_hf) = (fh, mh);
        }
    }
    let max_force = max_abs(&table.column("Fx [N]"))
        .max(max_abs(&table.column("Fy [N]")))
        .max(max_abs(&table.column("Fz [N]")));
    let max_acc = max_abs(&table.column("acceleration [m/s^2]"));
    let m_eff = params.end_effector_mass * (1.0 + 1.0 / params.pd_p[0].max(1e-9));
    let finite = table.rows.iter().flatten().all(|v| v.is_finite());
    out_shaking(
        exp,
        force_hf,
        motion_hf,
        max_acc,
        max_force / m_eff,
        finite,
        table,
    )
}

fn out_shaking(
    exp: &str,
    force_hf: f64,
    motion_hf: f64,
    max_acc: f64,
    acc_bound: f64,
    finite: bool,
    table: Table,
) -> Result<Outcome, String> {
    let mut out = Outcome::default();
    out.metrics.push(metric(
        exp,
        "KR16",
        "share above 5 Hz, worst axis: motion / force",
        "smooth motion from noisy forces",
        format!("{:.4} % / {:.1} %", motion_hf * 100.0, force_hf * 100.0),
        motion_hf < 0.05 * force_hf,
    ));
    out.metrics.push(metric(
        exp,
        "KR16",
        "peak tool acceleration vs F_max / m_eff",
        "stable",
        format!("{max_acc:.2} vs {acc_bound:.2} m/s^2"),
        finite && max_acc <= acc_bound,
    ));
    out.tables.push(("fig7_shaking".to_owned(), table));
    out.figures.push(Figure {
        file: "fig7_shaking".to_owned(),
        title: "Admittance control under human shaking, KR16 (Fig. 7)".to_owned(),
        panels: vec![
            Panel {
                title: "(a) forces on the end effector".to_owned(),
                y_label: "force [N]".to_owned(),
                series: ["Fx [N]", "Fy [N]", "Fz [N]"]
                    .iter()
                    .map(|c| (0, (*c).to_owned(), c[..2].to_owned()))
                    .collect(),
            },
            Panel {
                title: "(b) resulting motion of the end effector".to_owned(),
                y_label: "displacement [mm]".to_owned(),
                series: ["x [mm]", "y [mm]", "z [mm]"]
                    .iter()
                    .map(|c| (0, (*c).to_owned(), c[..1].to_owned()))
                    .collect(),
            },
        ],
    });
    Ok(out)
}

/// Fig. 10: the LWA4P pulled into its stretched singularity by noisy forces.
pub fn singularity(
    params: &Params,
    opts: &CellOptions,
    progress: &dyn Fn(&str),
) -> Result<Outcome, String> {
    let exp = "Fig. 10 singularity";
    progress(&format!("{exp}: LWA4P"));
    let mut robot = robots::lwa4p();
    robot.q0 = vec![0.0, 0.2, 0.3, 0.0, 0.3, 0.0];
    let mut cell = Cell::new(&robot, params, opts)?;
    let mut noise = BandLimitedNoise::new(3.0, 4.0);
    let n = robot.q0.len();
    let mut columns = vec!["t [s]".to_owned()];
    columns.extend((1..=n).map(|i| format!("qd{i} [rad/s]")));
    columns.extend(
        ["Fx [N]", "Fy [N]", "Fz [N]"]
            .iter()
            .map(|s| (*s).to_owned()),
    );
    columns.extend((1..=n).map(|i| format!("q{i} [rad]")));
    let mut table = Table::new(&columns);
    let start_rot = cell.tool().rot;
    let mut max_flip = 0.0_f64;
    for k in 0..(12.0 * robot.rate).round() as usize {
        let dt = cell.period();
        let t = k as f64 * dt;
        // Pull up along the arm, harder than the spring can hold, so the arm
        // stretches fully into its singularity; noisy forces on top.
        let pull = 60.0 * (t / 4.0).min(1.0);
        let f = Vec3::new(0.0, 0.0, pull) + noise.next(dt, &mut cell.rng);
        let tool = cell.tool();
        max_flip = max_flip.max(log_rotation(&(tool.rot * start_rot.transpose())).norm());
        let sensor = cell.sensor_pose();
        cell.step(&to_sensor_frame(&f, &tool.pos, &sensor))?;
        let mut row = vec![cell.t];
        row.extend_from_slice(cell.ctrl.qd_command());
        row.extend_from_slice(&[f.x, f.y, f.z]);
        row.extend_from_slice(cell.arm.q());
        table.rows.push(row);
    }
    let finite = table.rows.iter().flatten().all(|v| v.is_finite());
    let model = robot.model().map_err(|e| e.to_string())?;
    let mut worst_share = 0.0_f64;
    let mut max_qd = 0.0_f64;
    for (i, joint) in model.joints().iter().enumerate() {
        let qd = max_abs(&table.column(&format!("qd{} [rad/s]", i + 1)));
        max_qd = max_qd.max(qd);
        worst_share = worst_share.max(qd / joint.max_velocity);
    }
    let elbow = table
        .column("q3 [rad]")
        .iter()
        .fold(f64::INFINITY, |m, v| m.min(*v));
    let mut out = Outcome::default();
    out.metrics.push(metric(
        exp,
        "LWA4P",
        "peak commanded joint velocity",
        "within safe margins",
        format!(
            "{max_qd:.3} rad/s ({:.0} % of the limit)",
            worst_share * 100.0
        ),
        finite && worst_share < 0.8,
    ));
    out.metrics.push(metric(
        exp,
        "LWA4P",
        "no flip: tool rotation, lowest elbow angle",
        "stable",
        format!("{:.1} deg, {:.3} rad", max_flip.to_degrees(), elbow),
        finite && max_flip < 0.5 && elbow > -0.05,
    ));
    out.tables.push(("fig10_singularity".to_owned(), table));
    let joints = |prefix: &str, unit: &str| {
        (1..=n)
            .map(|i| (0, format!("{prefix}{i} [{unit}]"), format!("joint {i}")))
            .collect::<Vec<_>>()
    };
    out.figures.push(Figure {
        file: "fig10_singularity".to_owned(),
        title: "Pulling the stretched LWA4P into singularity (Fig. 10)".to_owned(),
        panels: vec![
            Panel {
                title: "(b) commanded joint velocities".to_owned(),
                y_label: "velocity [rad/s]".to_owned(),
                series: joints("qd", "rad/s"),
            },
            Panel {
                title: "(c) applied forces on the end effector".to_owned(),
                y_label: "force [N]".to_owned(),
                series: ["Fx [N]", "Fy [N]", "Fz [N]"]
                    .iter()
                    .map(|c| (0, (*c).to_owned(), c[..2].to_owned()))
                    .collect(),
            },
            Panel {
                title: "(d) measured joint positions".to_owned(),
                y_label: "position [rad]".to_owned(),
                series: joints("q", "rad"),
            },
        ],
    });
    Ok(out)
}

/// The posture spring of the redundancy experiment (N m/rad): with the
/// default joint damping of 0.1 N m s/rad a time constant of 0.2 s.
pub const POSTURE_STIFFNESS: f64 = 0.5;

/// What one run of the redundancy experiment recorded per cycle: time, the
/// joints' distance from the rest posture (rad), and the commanded tool's
/// distance from its target (mm, mrad).
struct RedundancyRun {
    rows: Vec<[f64; 4]>,
    pushed: f64,
}

/// The arm's self-motion direction at `q`: the unit joint vector the tool
/// frame's Jacobian maps to zero (the eigenvector of `J^T J` with the
/// smallest eigenvalue), signed like `previous`.
fn self_motion_direction(
    model: &fdcc::Model,
    data: &mut fdcc::Data,
    tool: fdcc::FrameId,
    q: &[f64],
    previous: &[f64],
) -> Vec<f64> {
    if fdcc::forward_kinematics(model, data, q).is_err() {
        return previous.to_vec();
    }
    let j = fdcc::jacobian(model, data, tool);
    let eig = (j.transpose() * j).symmetric_eigen();
    let k = (0..eig.eigenvalues.len())
        .min_by(|a, b| eig.eigenvalues[*a].total_cmp(&eig.eigenvalues[*b]))
        .unwrap_or(0);
    let mut dir: Vec<f64> = eig.eigenvectors.column(k).iter().copied().collect();
    let along: f64 = dir.iter().zip(previous).map(|(a, b)| a * b).sum();
    if along < 0.0 {
        dir.iter_mut().for_each(|d| *d = -*d);
    }
    dir
}

/// Newton steps that bring the pose of `tool` at `q` onto `target` (the
/// self-motion path leaves it by the path's curvature).
fn onto_pose(
    model: &fdcc::Model,
    data: &mut fdcc::Data,
    tool: fdcc::FrameId,
    target: &Transform,
    q: &mut [f64],
) {
    for _ in 0..3 {
        if fdcc::forward_kinematics(model, data, q).is_err() {
            return;
        }
        let pose = fdcc::frame_pose(model, data, tool);
        let dp = target.pos - pose.pos;
        let dr = log_rotation(&(target.rot * pose.rot.transpose()));
        let e = fdcc::spatial::join(&dp, &dr);
        let j = fdcc::jacobian(model, data, tool);
        if let Ok(pinv) = j.clone().pseudo_inverse(1e-12) {
            let step = pinv * e;
            for (q, s) in q.iter_mut().zip(step.iter()) {
                *q += s;
            }
        }
    }
}

/// One run: the tool held at its start pose; from 0.5 s to 1.5 s a hand
/// moves the elbow along the arm's self-motion at 0.3 rad/s (it sets the
/// virtual model's joints on that path every cycle, the tool kept on its
/// target by Newton steps), then lets go.
fn redundancy_run(
    robot: &Robot,
    params: &Params,
    opts: &CellOptions,
) -> Result<RedundancyRun, String> {
    let mut cell = Cell::new(robot, params, opts)?;
    let model = robot.model().map_err(|e| e.to_string())?;
    let tool = model.frame_id(&robot.tip).ok_or("no tool frame")?;
    let mut data = fdcc::Data::new(&model);
    let mut kin = crate::sim::Kinematics::new(&model);
    let target = *cell.ctrl.target_pose();
    let rest = robot.q0.clone();
    let mut dir = vec![0.0; rest.len()];
    dir[0] = 1.0;
    let mut hand = rest.clone();
    let (mut rows, mut pushed) = (Vec::new(), 0.0_f64);
    let period = cell.period();
    for k in 0..(5.0 * robot.rate).round() as usize {
        let t = k as f64 * period;
        if (0.5..1.5).contains(&t) {
            let speed = 0.3;
            dir = self_motion_direction(&model, &mut data, tool, &hand, &dir);
            let before = hand.clone();
            for (h, d) in hand.iter_mut().zip(&dir) {
                *h += d * speed * period;
            }
            onto_pose(&model, &mut data, tool, &target, &mut hand);
            let qd: Vec<f64> = hand
                .iter()
                .zip(&before)
                .map(|(a, b)| (a - b) / period)
                .collect();
            cell.ctrl
                .set_virtual_state(&hand, &qd)
                .map_err(|e| e.to_string())?;
        }
        cell.step(&[0.0; 6])?;
        let q = cell.ctrl.q_command().to_vec();
        let away = q
            .iter()
            .zip(&rest)
            .map(|(a, b)| (a - b) * (a - b))
            .sum::<f64>()
            .sqrt();
        if t < 1.5 {
            pushed = pushed.max(away);
        }
        let pose = kin.pose(&q, tool);
        let dp = (pose.pos - target.pos).norm() * 1e3;
        let dr = log_rotation(&(target.rot * pose.rot.transpose())).norm() * 1e3;
        rows.push([cell.t, away, dp, dr]);
    }
    Ok(RedundancyRun { rows, pushed })
}

/// Section III-B (redundant robots): the virtual model resolves a redundant
/// arm's redundancy by its own inertia, so an elbow pushed away stays where
/// it ended up; the null-space posture spring brings it back without moving
/// the tool.
pub fn redundancy(
    params: &Params,
    opts: &CellOptions,
    progress: &dyn Fn(&str),
) -> Result<Outcome, String> {
    let exp = "III-B redundancy";
    let robot = robots::arm7();
    progress(&format!("{exp}: {}", robot.name));
    // Nothing touches the tool: a quiet sensor, so that what moves the tool
    // is the controller's doing (sensor noise of 0.05 N alone moves it 0.1 mm
    // at 500 N/m).
    let opts = &CellOptions {
        noise_force: 0.0,
        noise_torque: 0.0,
        ..opts.clone()
    };
    let free = redundancy_run(
        &robot,
        &Params {
            nullspace_stiffness: 0.0,
            ..*params
        },
        opts,
    )?;
    let sprung = redundancy_run(
        &robot,
        &Params {
            nullspace_stiffness: POSTURE_STIFFNESS,
            ..*params
        },
        opts,
    )?;
    let mut table = Table::new(&cols(&[
        "t [s]",
        "posture error free [rad]",
        "posture error spring [rad]",
        "tool error free [mm]",
        "tool error spring [mm]",
        "tool rotation error free [mrad]",
        "tool rotation error spring [mrad]",
    ]));
    for (a, b) in free.rows.iter().zip(&sprung.rows) {
        table
            .rows
            .push(vec![a[0], a[1], b[1], a[2], b[2], a[3], b[3]]);
    }
    let last = |r: &RedundancyRun| r.rows.last().map_or(f64::NAN, |row| row[1]);
    let worst = |r: &RedundancyRun, i: usize| r.rows.iter().fold(0.0_f64, |m, row| m.max(row[i]));
    let mut out = Outcome::default();
    out.metrics.push(metric(
        exp,
        &robot.name,
        "pushed elbow, no posture spring: left after 3.5 s",
        "stays (inertia resolves the redundancy)",
        format!("{:.3} of {:.3} rad", last(&free), free.pushed),
        last(&free) > 0.8 * free.pushed,
    ));
    out.metrics.push(metric(
        exp,
        &robot.name,
        "pushed elbow, posture spring: left after 3.5 s",
        "(not in the paper)",
        format!("{:.2e} of {:.3} rad", last(&sprung), sprung.pushed),
        last(&sprung) < 1e-3 && sprung.pushed > 0.1,
    ));
    out.metrics.push(metric(
        exp,
        &robot.name,
        "tool off its target, posture spring",
        "(not in the paper)",
        format!("{:.4} mm, {:.4} mrad", worst(&sprung, 2), worst(&sprung, 3)),
        worst(&sprung, 2) < 0.1 && worst(&sprung, 3) < 0.1,
    ));
    out.tables.push(("redundancy_posture".to_owned(), table));
    out.figures.push(Figure {
        file: "redundancy_posture".to_owned(),
        title: format!(
            "{}: elbow pushed 0.5-1.5 s and released, tool held (Section III-B)",
            robot.name
        ),
        panels: vec![
            Panel {
                title: "joints' distance from the rest posture".to_owned(),
                y_label: "posture error [rad]".to_owned(),
                series: vec![
                    (
                        0,
                        "posture error free [rad]".to_owned(),
                        "no posture spring".to_owned(),
                    ),
                    (
                        0,
                        "posture error spring [rad]".to_owned(),
                        format!("posture spring {POSTURE_STIFFNESS} N m/rad"),
                    ),
                ],
            },
            Panel {
                title: "commanded tool's distance from its target".to_owned(),
                y_label: "tool error [mm]".to_owned(),
                series: vec![
                    (
                        0,
                        "tool error free [mm]".to_owned(),
                        "no posture spring".to_owned(),
                    ),
                    (
                        0,
                        "tool error spring [mm]".to_owned(),
                        "posture spring".to_owned(),
                    ),
                ],
            },
        ],
    });
    Ok(out)
}
