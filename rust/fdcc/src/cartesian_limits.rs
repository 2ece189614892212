//! Cartesian limits on the virtual model's motion: a speed limit on the
//! compliance frame and a workspace box its origin cannot leave. Both act on
//! the joint velocities of a step, so the command respects them whatever the
//! target, the sensor or the gains do; the joint limits of step 8 stay in
//! force (the no-jump rule wins where the two disagree, see the functions).

use crate::params::{Params, limit_value};
use crate::posture::cholesky_solve;
use crate::spatial::{Transform, Vec3, Vec6, ang, lin};
use crate::virtual_dynamics::Workspace;

/// How fast a compliance frame found outside the box (it started there, or
/// the joints' acceleration limits could not stop it at the wall) is
/// brought back, at most (m/s); also what takes up the rounding and the
/// curvature of a step that slides along a wall.
pub(crate) const WORKSPACE_RETURN_SPEED: f64 = 1e-3;

/// The limits as a step applies them (from [`Params`]).
#[derive(Clone, Copy, Debug)]
pub(crate) struct CartesianLimits {
    /// Linear and angular speed limits; `inf` for none.
    pub(crate) speed: [f64; 2],
    /// The box in the base frame, if enabled.
    pub(crate) workspace: Option<(Vec3, Vec3)>,
}

impl CartesianLimits {
    pub(crate) fn new(p: &Params) -> Self {
        Self {
            speed: p.max_cartesian_velocity.map(limit_value),
            workspace: p
                .workspace_enabled
                .then(|| (Vec3::from(p.workspace_min), Vec3::from(p.workspace_max))),
        }
    }

    /// Whether a step has anything to do.
    pub(crate) fn active(&self) -> bool {
        self.workspace.is_some() || self.speed.iter().any(|s| s.is_finite())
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

    /// Changes the joint velocities `v` of a step of `dt` so that the
    /// compliance frame (at `pose` in the base frame) does not leave the
    /// box: the velocity of its origin along each wall it would cross is cut
    /// to what reaches the wall, by the least change of the joint velocities
    /// that leaves every other component of its twist as it is (it slides
    /// along the wall and turns as before). Returns whether it changed `v`.
    pub(crate) fn hold_in_workspace(
        &self,
        ws: &Workspace,
        pose: &Transform,
        v: &mut [f64],
        dt: f64,
    ) -> bool {
        let Some((lo, hi)) = self.workspace else {
            return false;
        };
        let twist = ws.reference_twist_of(v);
        let velocity = pose.rot * lin(&twist);
        let mut change = Vec3::zeros();
        for k in 0..3 {
            let p = pose.pos[k];
            // Inside, a step may end on the wall; outside, it may not go
            // further out and comes back at the return speed.
            let up = ((hi[k] - p) / dt).max(-WORKSPACE_RETURN_SPEED);
            let down = ((lo[k] - p) / dt).min(WORKSPACE_RETURN_SPEED);
            if velocity[k] > up {
                change[k] = up - velocity[k];
            } else if velocity[k] < down {
                change[k] = down - velocity[k];
            }
        }
        if change == Vec3::zeros() {
            return false;
        }
        // The least-norm joint velocity change with J dv = [R^T change; 0]:
        // dv = J^T y, (J J^T) y = [R^T change; 0], regularised a little so a
        // singular chain still gets an answer.
        let target = pose.rot.transpose() * change;
        let mut y = [target.x, target.y, target.z, 0.0, 0.0, 0.0];
        let b = ws.reference_body();
        let mut jjt = [0.0; 36];
        for i in 0..=b {
            let s = ws.joint_motion(i).0;
            for r in 0..6 {
                for c in 0..=r {
                    jjt[r * 6 + c] += s[r] * s[c];
                }
            }
        }
        let trace: f64 = (0..6).map(|i| jjt[i * 7]).sum();
        for i in 0..6 {
            jjt[i * 7] += 1e-12 * trace;
        }
        if !cholesky_solve(&mut jjt, &mut y, 6) {
            return false;
        }
        let y = Vec6::from(y);
        for (i, v) in v.iter_mut().enumerate().take(b + 1) {
            *v += ws.joint_motion(i).0.dot(&y);
        }
        true
    }
}
