//! Stages 2 to 5 of the step as pure functions: the impedance (eqs. 2-3),
//! the admittance (the sensor wrench at the compliance point), the force
//! control target and the exact force control of eqs. 9-12. Everything is
//! in compliance axes (suffix `_c` at the call site), where the diagonal
//! gains act.

use crate::spatial::{Mat3, Transform, Vec3, Vec6, ang, join, lin, log_rotation, rotate6};

/// The pose error `[p_d - p; log(R_d R^T)]` in compliance axes, from the
/// base's pose in the compliance frame (`base`: `R^T`, `-R^T p`) and the
/// target in the base frame: `R^T (p_d - p)` is the target's position in
/// the compliance frame, and `R^T log(R_d R^T) = log(R^T R_d)`.
#[inline]
pub(crate) fn pose_error(base: &Transform, target: &Transform) -> Vec6 {
    let rt = base.rot;
    join(
        &(rt * target.pos + base.pos),
        &log_rotation(&(rt * target.rot)),
    )
}

/// The spring wrench `F_sp = K e` (eq. 2).
#[inline]
pub(crate) fn spring(stiffness: &[f64; 6], error_c: &Vec6) -> Vec6 {
    scaled(stiffness, error_c)
}

/// The explicit part of the damper wrench, `-D xd` (eq. 3; its implicit
/// part acts through the end effector's inertia, see `StepConstants`).
#[inline]
pub(crate) fn damper_explicit(damping: &[f64; 6], twist_c: &Vec6) -> Vec6 {
    -scaled(damping, twist_c)
}

/// A spring wrench with its force and torque each no larger than
/// `limits` (`inf`: no limit), directions kept.
#[inline]
pub(crate) fn cap_wrench(w: Vec6, limits: &[f64; 2]) -> Vec6 {
    let cap = |v: Vec3, limit: f64| {
        let n2 = v.norm_squared();
        if n2 > limit * limit {
            v * (limit / n2.sqrt())
        } else {
            v
        }
    };
    join(&cap(lin(&w), limits[0]), &cap(ang(&w), limits[1]))
}

/// The weight of a tool of `mass` with its centre of mass at `com` (sensor
/// frame) as the sensor sees it, for gravity in sensor axes.
#[inline]
pub(crate) fn tool_weight(mass: f64, com: &[f64; 3], gravity_in_sensor: &Vec3) -> Vec6 {
    let g = gravity_in_sensor * mass;
    join(&g, &Vec3::from(*com).cross(&g))
}

/// The sensor wrench `s` (sensor frame) moved to the compliance point, for
/// the sensor's pose in the compliance frame: force rotated, moment
/// rotated and shifted (Section II-B, the admittance).
#[inline]
pub(crate) fn sensor_at_compliance(s: &Vec6, sensor: &Transform) -> Vec6 {
    let f = sensor.rot * lin(s);
    join(&f, &(sensor.rot * ang(s) + sensor.pos.cross(&f)))
}

/// The target wrench `F_d` in compliance axes: as given with
/// `hand_frame_control`, else rotated from base axes by `rt` (`R^T`).
#[inline]
pub(crate) fn target_in_compliance(wrench: &Vec6, hand_frame: bool, rt: &Mat3) -> Vec6 {
    if hand_frame {
        *wrench
    } else {
        rotate6(rt, wrench)
    }
}

/// Exact force control (eqs. 9-12): the spring without its part along the
/// target force and torque (a projection, so the same in any axes).
#[inline]
pub(crate) fn exact_force(spring_c: &Vec6, target_c: &Vec6) -> Vec6 {
    let f = remove_parallel(&lin(spring_c), &lin(target_c));
    let m = remove_parallel(&ang(spring_c), &ang(target_c));
    join(&f, &m)
}

/// A 6-vector scaled entry by entry by diagonal gains.
#[inline]
pub(crate) fn scaled(gains: &[f64; 6], v: &Vec6) -> Vec6 {
    Vec6::from(*gains).component_mul(v)
}

/// `v` minus its component along `d` (eqs. 11-12); `v` unchanged where `d` is zero.
fn remove_parallel(v: &Vec3, d: &Vec3) -> Vec3 {
    let n2 = d.norm_squared();
    if n2 > 0.0 {
        v - d * (v.dot(d) / n2)
    } else {
        *v
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spatial::axis_angle;

    fn close(a: &Vec6, b: &Vec6) -> bool {
        (a - b).amax() < 1e-12
    }

    #[test]
    fn the_pose_error_is_the_target_in_compliance_axes() {
        // Compliance frame at p, turned 90 degrees about z; target 0.1 m
        // further along base x and turned 0.2 rad more about z.
        let rot = axis_angle(&Vec3::z(), std::f64::consts::FRAC_PI_2);
        let pose = Transform {
            rot,
            pos: Vec3::new(0.3, 0.0, 0.5),
        };
        let target = Transform {
            rot: axis_angle(&Vec3::z(), 0.2) * rot,
            pos: pose.pos + Vec3::new(0.1, 0.0, 0.0),
        };
        let e = pose_error(&pose.inverse(), &target);
        // Base x is the compliance frame's -y.
        assert!(close(&e, &Vec6::new(0.0, -0.1, 0.0, 0.0, 0.0, 0.2)), "{e}");
    }

    #[test]
    fn the_spring_and_damper_are_diagonal() {
        let k = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
        let e = Vec6::new(1.0, 1.0, -1.0, 0.5, 0.0, 2.0);
        assert!(close(
            &spring(&k, &e),
            &Vec6::new(1.0, 2.0, -3.0, 2.0, 0.0, 12.0)
        ));
        assert!(close(
            &damper_explicit(&k, &e),
            &Vec6::new(-1.0, -2.0, 3.0, -2.0, 0.0, -12.0)
        ));
    }

    #[test]
    fn a_capped_spring_keeps_its_direction() {
        let w = Vec6::new(30.0, 40.0, 0.0, 0.0, 0.0, 1.0);
        let c = cap_wrench(w, &[10.0, f64::INFINITY]);
        assert!(close(&c, &Vec6::new(6.0, 8.0, 0.0, 0.0, 0.0, 1.0)), "{c}");
    }

    #[test]
    fn the_sensor_moment_is_shifted_to_the_compliance_point() {
        // Sensor 0.1 m below the compliance point along its z, same axes:
        // a force along x there is a moment r x f about the point.
        let sensor = Transform {
            rot: Mat3::identity(),
            pos: Vec3::new(0.0, 0.0, -0.1),
        };
        let s = sensor_at_compliance(&Vec6::new(10.0, 0.0, 0.0, 0.0, 0.0, 0.0), &sensor);
        assert!(close(&s, &Vec6::new(10.0, 0.0, 0.0, 0.0, -1.0, 0.0)), "{s}");
        let w = tool_weight(2.0, &[0.0, 0.1, 0.0], &Vec3::new(0.0, 0.0, -9.81));
        assert!(
            close(&w, &Vec6::new(0.0, 0.0, -19.62, -1.962, 0.0, 0.0)),
            "{w}"
        );
    }

    #[test]
    fn exact_force_control_drops_the_spring_along_the_target() {
        let spring_c = Vec6::new(3.0, 4.0, 5.0, 1.0, 1.0, 0.0);
        let target_c = Vec6::new(0.0, 0.0, 20.0, 0.0, 0.0, 0.0);
        let e = exact_force(&spring_c, &target_c);
        assert!(close(&e, &Vec6::new(3.0, 4.0, 0.0, 1.0, 1.0, 0.0)), "{e}");
        let rt = axis_angle(&Vec3::x(), std::f64::consts::PI);
        let t = target_in_compliance(&target_c, false, &rt);
        assert!(close(&t, &Vec6::new(0.0, 0.0, -20.0, 0.0, 0.0, 0.0)), "{t}");
        assert_eq!(target_in_compliance(&target_c, true, &rt), target_c);
    }
}
