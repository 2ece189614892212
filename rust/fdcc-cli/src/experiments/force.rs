//! Fig. 8: force control on a stiff plane (UR10).

use fdcc::spatial::Vec3;
use fdcc::{Params, Transform};

use super::{Figure, Outcome, Panel, Table, cols, mean, metric};
use crate::cell::{Cell, CellOptions};
use crate::robots::{self};
use crate::sim::{Plane, to_sensor_frame};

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
        if exact {
            out.metrics.extend(first_contact(exp, &table, target_force));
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
    let zoom = first_second(&out.tables);
    out.tables.push(("fig8_first_contact".to_owned(), zoom));
    let zi = out.tables.len() - 1;
    out.figures.push(Figure {
        file: "fig8_first_contact".to_owned(),
        title: "Fig. 8: the first second of contact enlarged (stabilizer on)".to_owned(),
        panels: vec![Panel {
            title: "normal force from 0.1 s before the first touch".to_owned(),
            y_label: "force [N]".to_owned(),
            series: vec![
                (zi, "normal force, plain [N]".to_owned(), "plain".to_owned()),
                (zi, "normal force, exact [N]".to_owned(), "exact".to_owned()),
                (zi, "target [N]".to_owned(), "target".to_owned()),
            ],
        }],
    });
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

/// The first contact of the exact force control's press (issue "Calm
/// contact"): no loss of contact after the first touch, within 10 % of the
/// target no later than 0.3 s after it, and the peak. The cycle after the
/// touch was commanded before the touch could be seen (one cycle of dead
/// time): its force, `k v T` above the touch's, no controller can change,
/// so the peak is judged from the cycle after it and both are shown.
fn first_contact(exp: &str, table: &Table, target: f64) -> Vec<super::Metric> {
    let t = table.column("t [s]");
    let f = table.column("normal force [N]");
    // The press lasts until the target force is released at 14 s.
    let press: Vec<(f64, f64)> = t.into_iter().zip(f).filter(|(t, _)| *t < 13.9).collect();
    let Some(i) = press.iter().position(|(_, f)| *f > 1.0) else {
        return vec![metric(
            exp,
            "UR10",
            "first contact",
            "a touch",
            "none".to_owned(),
            false,
        )];
    };
    let t0 = press[i].0;
    let lost = press[i..].iter().any(|(_, f)| *f <= 0.0);
    // Until the slide starts at 4 s.
    let before_slide: Vec<&(f64, f64)> = press[i..].iter().filter(|(t, _)| *t < 4.0).collect();
    let settled = before_slide
        .iter()
        .rposition(|(_, f)| (f - target).abs() > 0.1 * target)
        .and_then(|k| before_slide.get(k + 1))
        .map_or(0.0, |(t, _)| t - t0);
    let peak = |from: usize| press[from..].iter().map(|(_, f)| *f).fold(0.0, f64::max);
    let (first, after) = (press.get(i + 1).map_or(0.0, |(_, f)| *f), peak(i + 2));
    vec![
        metric(
            exp,
            "UR10",
            "contact lost after the first touch, exact",
            "never (stabilizer)",
            if lost { "lost" } else { "kept" }.to_owned(),
            !lost,
        ),
        metric(
            exp,
            "UR10",
            "within 10 % of 20 N after the first touch, exact",
            "<= 0.3 s (stabilizer)",
            format!("{settled:.3} s"),
            settled <= 0.3,
        ),
        metric(
            exp,
            "UR10",
            "peak force once the controller can act, exact",
            "<= 1.5 x target (stabilizer)",
            format!("{after:.1} N (the cycle already commanded: {first:.1} N)"),
            after <= 1.5 * target,
        ),
    ]
}

/// The first second of contact of both presses, from 0.1 s before the
/// earlier first touch.
fn first_second(tables: &[(String, Table)]) -> Table {
    let force = |k: usize| {
        tables
            .get(k)
            .map(|(_, t)| t.column("normal force [N]"))
            .unwrap_or_default()
    };
    let t = tables
        .first()
        .map(|(_, t)| t.column("t [s]"))
        .unwrap_or_default();
    let (plain, exact) = (force(0), force(1));
    let touch = t
        .iter()
        .zip(plain.iter().zip(&exact))
        .find(|(_, (a, b))| **a > 1.0 || **b > 1.0)
        .map_or(0.0, |(t, _)| *t);
    let mut table = Table::new(&cols(&[
        "t [s]",
        "normal force, plain [N]",
        "normal force, exact [N]",
        "target [N]",
    ]));
    for (k, t) in t.iter().enumerate() {
        if *t >= touch - 0.1 && *t <= touch + 1.0 {
            table.rows.push(vec![*t, plain[k], exact[k], 20.0]);
        }
    }
    table
}
