//! Fig. 10: pulled into singularity (LWA4P).

use fdcc::Params;
use fdcc::spatial::{Vec3, log_rotation};

use super::{Figure, Outcome, Panel, Table, labelled, max_abs, metric};
use crate::cell::{Cell, CellOptions};
use crate::robots::{self};
use crate::sim::{BandLimitedNoise, to_sensor_frame};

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
                series: labelled(&["Fx [N]", "Fy [N]", "Fz [N]"], 2),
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
