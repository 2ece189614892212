//! Fig. 9: 50 mm position steps on every robot, against the linear model.

use fdcc::spatial::Vec3;
use fdcc::{Params, Transform};

use super::{Figure, Outcome, Panel, Table, cols, linear_step, metric};
use crate::cell::{Cell, CellOptions};
use crate::robots::Robot;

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
