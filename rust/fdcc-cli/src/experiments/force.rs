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
