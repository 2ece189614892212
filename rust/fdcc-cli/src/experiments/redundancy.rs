//! Section III-B: a seven-joint arm's elbow pushed and released, without
//! the null-space posture spring, with a soft one and with a stiff one.

use fdcc::Params;
use fdcc::spatial::log_rotation;

use super::{Figure, Outcome, Panel, Table, cols, metric};
use crate::cell::{Cell, CellOptions};
use crate::robots::{self, Robot};
use crate::self_motion::{direction as self_motion_direction, onto_pose};

/// The posture spring of the redundancy experiment (N m/rad): with the
/// default joint damping of 0.1 N m s/rad a time constant of 0.2 s.
pub const POSTURE_STIFFNESS: f64 = 0.5;

/// A stiff posture spring (N m/rad): a time constant of 5 ms, so the elbow
/// returns as fast as the joints' velocity limits let it.
pub const STIFF_POSTURE_STIFFNESS: f64 = 20.0;

/// What one run of the redundancy experiment recorded per cycle: time, the
/// joints' distance from the rest posture (rad), and the commanded tool's
/// distance from its target (mm, mrad).
struct RedundancyRun {
    rows: Vec<[f64; 4]>,
    pushed: f64,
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
    let stiff = redundancy_run(
        &robot,
        &Params {
            nullspace_stiffness: STIFF_POSTURE_STIFFNESS,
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
        "posture error stiff spring [rad]",
        "tool error stiff spring [mm]",
        "tool rotation error stiff spring [mrad]",
    ]));
    for ((a, b), c) in free.rows.iter().zip(&sprung.rows).zip(&stiff.rows) {
        table.rows.push(vec![
            a[0], a[1], b[1], a[2], b[2], a[3], b[3], c[1], c[2], c[3],
        ]);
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
    let stiff_spring = format!("stiff posture spring ({STIFF_POSTURE_STIFFNESS} N m/rad)");
    for (run, spring, short) in [
        (&sprung, "posture spring", "posture spring"),
        (&stiff, stiff_spring.as_str(), "stiff posture spring"),
    ] {
        out.metrics.push(metric(
            exp,
            &robot.name,
            &format!("pushed elbow, {spring}: left after 3.5 s"),
            "(not in the paper)",
            format!("{:.2e} of {:.3} rad", last(run), run.pushed),
            last(run) < 1e-3 && run.pushed > 0.1,
        ));
        out.metrics.push(metric(
            exp,
            &robot.name,
            &format!("tool off its target, {short}"),
            "(not in the paper)",
            format!("{:.4} mm, {:.4} mrad", worst(run, 2), worst(run, 3)),
            worst(run, 2) < 0.1 && worst(run, 3) < 0.1,
        ));
    }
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
                    (
                        0,
                        "posture error stiff spring [rad]".to_owned(),
                        format!("posture spring {STIFF_POSTURE_STIFFNESS} N m/rad"),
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
                        format!("posture spring {POSTURE_STIFFNESS} N m/rad"),
                    ),
                    (
                        0,
                        "tool error stiff spring [mm]".to_owned(),
                        format!("posture spring {STIFF_POSTURE_STIFFNESS} N m/rad"),
                    ),
                ],
            },
            Panel {
                title: "commanded tool's rotation from its target".to_owned(),
                y_label: "tool rotation error [mrad]".to_owned(),
                series: vec![
                    (
                        0,
                        "tool rotation error free [mrad]".to_owned(),
                        "no posture spring".to_owned(),
                    ),
                    (
                        0,
                        "tool rotation error spring [mrad]".to_owned(),
                        format!("posture spring {POSTURE_STIFFNESS} N m/rad"),
                    ),
                    (
                        0,
                        "tool rotation error stiff spring [mrad]".to_owned(),
                        format!("posture spring {STIFF_POSTURE_STIFFNESS} N m/rad"),
                    ),
                ],
            },
        ],
    });
    Ok(out)
}
