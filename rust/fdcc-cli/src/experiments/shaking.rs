//! Fig. 7: noisy human shaking (KR16).

use fdcc::Params;

use super::{Figure, Outcome, Panel, Table, cols, labelled, max_abs, mean, metric};
use crate::cell::{Cell, CellOptions};
use crate::robots::{self};
use crate::sim::{BandLimitedNoise, to_sensor_frame};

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
    let table = shake(&robot, params, opts)?;
    // The same hand on the controller without the stabilizer: a hand is
    // no surface, its intentional motion (below 5 Hz) must keep its size.
    let without = shake(
        &robot,
        &Params {
            stabilizer_enabled: false,
            ..*params
        },
        opts,
    )?;
    let slow_motion = |t: &Table, c: &str| {
        let x = t.column(c);
        let m = mean(&x);
        let variance = x.iter().map(|v| (v - m) * (v - m)).sum::<f64>() / x.len() as f64;
        (variance * (1.0 - high_frequency_share(&x, robot.rate, 5.0))).sqrt()
    };
    let hand_change = ["x [mm]", "y [mm]", "z [mm]"]
        .iter()
        .map(|c| slow_motion(&table, c) / slow_motion(&without, c) - 1.0)
        .fold(0.0, |w: f64, r| if r.abs() > w.abs() { r } else { w });
    let mut out = judge(exp, &robot, params, table)?;
    out.metrics.push(metric(
        exp,
        "KR16",
        "hand's motion below 5 Hz, stabilizer on vs off",
        "not damped (within 5 %)",
        format!("{:+.2} % (worst axis)", hand_change * 100.0),
        hand_change.abs() <= 0.05,
    ));
    Ok(out)
}

/// The shaking on `robot` with `params`: forces and motion.
fn shake(robot: &robots::Robot, params: &Params, opts: &CellOptions) -> Result<Table, String> {
    let mut cell = Cell::new(robot, params, opts)?;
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
    Ok(table)
}

/// The criteria of the shaking in `table`.
fn judge(
    exp: &str,
    robot: &robots::Robot,
    params: &Params,
    table: Table,
) -> Result<Outcome, String> {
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
                series: labelled(&["Fx [N]", "Fy [N]", "Fz [N]"], 2),
            },
            Panel {
                title: "(b) resulting motion of the end effector".to_owned(),
                y_label: "displacement [mm]".to_owned(),
                series: labelled(&["x [mm]", "y [mm]", "z [mm]"], 1),
            },
        ],
    });
    Ok(out)
}
