//! Cartesian limits on the virtual model's motion: a speed limit on the
//! compliance frame and a workspace box its origin cannot leave, so the
//! command respects them whatever the target, the sensor or the gains do.
//! The box is a wall the virtual end effector meets (a contact force in the
//! controller's step); the speed limit acts on the step's joint velocities.
//! The joint limits of step 8 stay in force: the no-jump rule wins where the
//! two disagree (see `joint_limits::integrate`).

use crate::params::{Params, limit_value};
use crate::spatial::{Transform, Vec3, Vec6, ang, lin};
use crate::virtual_dynamics::VirtualData;

/// How fast a compliance frame found outside the box (it started there, or
/// the joints' acceleration limits could not stop it at the wall) is
/// brought back, at most (m/s); also what takes up the rounding and the
/// curvature of a step that slides along a wall.
pub(crate) const WORKSPACE_RETURN_SPEED: f64 = 0.01;

/// The limits as a step applies them (from [`Params`]; `inf` for none).
#[derive(Clone, Copy, Debug)]
pub(crate) struct CartesianLimits {
    /// Linear and angular speed limits.
    pub(crate) speed: [f64; 2],
    /// The box in the base frame, if enabled.
    pub(crate) workspace: Option<(Vec3, Vec3)>,
    /// The largest spring force and torque.
    pub(crate) spring: [f64; 2],
}

impl CartesianLimits {
    pub(crate) fn new(p: &Params) -> Self {
        Self {
            speed: p.max_cartesian_velocity.map(limit_value),
            workspace: p
                .workspace_enabled
                .then(|| (Vec3::from(p.workspace_min), Vec3::from(p.workspace_max))),
            spring: p.max_spring_wrench.map(limit_value),
        }
    }

    /// Whether the twist `t` (compliance coordinates) is faster than the
    /// speed limit.
    pub(crate) fn too_fast(&self, t: &Vec6) -> bool {
        lin(t).norm_squared() > self.speed[0] * self.speed[0]
            || ang(t).norm_squared() > self.speed[1] * self.speed[1]
    }

    /// How far (0 to 1) to move from the twist `from` towards `to` to be
    /// within the speed limit (`from` is too fast): the first point of the
    /// segment inside both balls, or 1 if it has none.
    pub(crate) fn speed_fraction(&self, from: &Vec6, to: &Vec6) -> f64 {
        let d = to - from;
        let part = |a: Vec3, d: Vec3, limit: f64| {
            let excess = a.norm_squared() - limit * limit;
            if excess <= 0.0 {
                return 0.0;
            }
            // |a + t d|^2 = limit^2: the smaller root, where the segment
            // enters the ball.
            let (qa, qb) = (d.norm_squared(), a.dot(&d));
            let disc = qb * qb - qa * excess;
            if qa == 0.0 || disc < 0.0 {
                return 1.0;
            }
            let t = (-qb - disc.sqrt()) / qa;
            if (0.0..=1.0).contains(&t) { t } else { 1.0 }
        };
        let t_lin = part(lin(from), lin(&d), self.speed[0]);
        let t_ang = part(ang(from), ang(&d), self.speed[1]);
        t_lin.max(t_ang)
    }

    /// How the velocity of the compliance frame's origin (base axes) must
    /// change along each axis for a step of `dt` from `pose` with the joint
    /// velocities `v` to stay inside the box, and 0 where it need not (and
    /// everywhere without a box). Towards a wall the speed `u` is held to a
    /// braking curve: the joints brought to rest together, in `stop_time`
    /// at their acceleration limits (0 without), stop the frame within `u
    /// stop_time / 2`, so a step may move at `u` only if `u (dt + stop_time /
    /// 2)` is within the distance to the wall. Outside the box (it started
    /// there, or the curve did not hold because the kinematics changed on
    /// the way) it may not go further out, and comes back at
    /// [`WORKSPACE_RETURN_SPEED`].
    pub(crate) fn wall_change(
        &self,
        ws: &VirtualData,
        pose: &Transform,
        v: &[f64],
        dt: f64,
        stop_time: f64,
    ) -> Vec3 {
        let Some((lo, hi)) = self.workspace else {
            return Vec3::zeros();
        };
        let velocity = pose.rot * lin(&ws.reference_twist_of(v));
        let mut change = Vec3::zeros();
        for k in 0..3 {
            let p = pose.pos[k];
            let span = dt + 0.5 * stop_time;
            let up = ((hi[k] - p) / span).max(-WORKSPACE_RETURN_SPEED);
            let down = ((lo[k] - p) / span).min(WORKSPACE_RETURN_SPEED);
            if velocity[k] > up {
                change[k] = up - velocity[k];
            } else if velocity[k] < down {
                change[k] = down - velocity[k];
            }
        }
        change
    }
}
