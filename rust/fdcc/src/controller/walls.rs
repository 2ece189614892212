//! The workspace box's walls as contacts of the virtual end effector
//! (within stage 7 of the step): where the step would take the compliance
//! frame's origin through a wall, a force along the wall's normal on the
//! end effector, the one that makes its velocity along the normal just
//! reach the wall, found from the model's response to a unit force there
//! (one more forward dynamics per wall). A contact force acts through the
//! model's own dynamics, so the end effector slides along the wall as the
//! other forces on it say (a pure velocity correction would let the force
//! into the wall leak sideways through the links' inertia).

use crate::controller::cartesian_limits::CartesianLimits;
use crate::controller::joint_limits::JointLimits;
use crate::spatial::{Vec3, Vec6, join, lin};
use crate::virtual_dynamics::{EndEffector, VirtualData};
use crate::virtual_model::VirtualModel;

/// The walls' buffers for a chain of `n` joints.
#[derive(Clone, Debug)]
pub(crate) struct Walls {
    /// The joint velocities the step would end at without the walls.
    v_next: Vec<f64>,
    /// The accelerations of the step's forward dynamics alone, the step's
    /// accelerations before the contacts, and per wall the accelerations of
    /// a unit contact force.
    qdd_solved: Vec<f64>,
    qdd_total: Vec<f64>,
    units: Vec<f64>,
}

/// What the step's forward dynamics was solved with, and its result.
pub(crate) struct Solved<'a> {
    pub(crate) vm: &'a VirtualModel,
    pub(crate) ee: &'a EndEffector,
    pub(crate) tau: &'a [f64],
    pub(crate) armature: f64,
    pub(crate) control_c: &'a Vec6,
    /// The compliance frame's spatial acceleration (compliance axes).
    pub(crate) a_c: &'a Vec6,
}

impl Walls {
    pub(crate) fn new(n: usize) -> Self {
        Self {
            v_next: vec![0.0; n],
            qdd_solved: vec![0.0; n],
            qdd_total: vec![0.0; n],
            units: vec![0.0; 3 * n],
        }
    }

    /// Keeps the accelerations of the step's forward dynamics (in
    /// `ws.qdd`) before anything else is added to them.
    #[inline]
    pub(crate) fn remember_solved(&mut self, ws: &VirtualData) {
        self.qdd_solved.copy_from_slice(&ws.qdd);
    }

    /// Adds the contact forces' joint accelerations to `ws.qdd` and returns
    /// their acceleration of the compliance frame (spatial, compliance
    /// axes), for a step of `dt` from the joint velocities `qd`.
    pub(crate) fn hold(
        &mut self,
        cartesian: &CartesianLimits,
        limits: &[JointLimits],
        qd: &[f64],
        ws: &mut VirtualData,
        s: &Solved<'_>,
        dt: f64,
    ) -> Vec6 {
        for ((v, qd), qdd) in self.v_next.iter_mut().zip(qd).zip(&ws.qdd) {
            *v = qd + qdd * dt;
        }
        let pose = s.vm.compliance_pose(ws);
        let stop_time = limits
            .iter()
            .zip(&self.v_next)
            .fold(0.0, |t: f64, (lim, v)| {
                t.max(v.abs() * lim.inv_acceleration)
            });
        let change = cartesian.wall_change(ws, &pose, &self.v_next, dt, stop_time);
        let walls: [usize; 3] = [0, 1, 2];
        let mut active = [false; 3];
        for k in walls {
            active[k] = change[k] != 0.0;
        }
        if !active.iter().any(|a| *a) {
            return Vec6::zeros();
        }
        // The step's accelerations so far (with the posture spring's).
        self.qdd_total.copy_from_slice(&ws.qdd);
        let n = qd.len();
        // Per wall: the joint accelerations and the compliance frame's
        // acceleration a unit force along its base axis adds, and the base
        // velocity change of the frame's origin it makes in one step.
        let mut unit_a = [Vec6::zeros(); 3];
        let mut response = [[0.0; 3]; 3];
        for k in walls.into_iter().filter(|k| active[*k]) {
            let dir = pose.rot.transpose() * Vec3::ith(k, 1.0);
            let wrench = s.control_c + join(&dir, &Vec3::zeros());
            let a = s.vm.solve(ws, s.ee, s.tau, s.armature, &wrench);
            unit_a[k] = a - s.a_c;
            let unit = &mut self.units[k * n..(k + 1) * n];
            for ((u, q), q0) in unit.iter_mut().zip(&ws.qdd).zip(&self.qdd_solved) {
                *u = q - q0;
            }
            let dv = pose.rot * lin(&unit_a[k]) * dt;
            for (r, row) in response.iter_mut().enumerate() {
                row[k] = dv[r];
            }
        }
        // The forces, pushing only (a wall cannot pull): solved for the
        // walls together, a wall whose force would pull is let go and the
        // rest solved again.
        let mut force = [0.0; 3];
        for _ in 0..3 {
            force = solve_contacts(&response, &change, &active);
            let mut pulling = false;
            for k in walls {
                if active[k] && force[k] * change[k] < 0.0 {
                    active[k] = false;
                    pulling = true;
                }
            }
            if !pulling {
                break;
            }
        }
        ws.qdd.copy_from_slice(&self.qdd_total);
        let mut extra = Vec6::zeros();
        for k in walls.into_iter().filter(|k| active[*k]) {
            let unit = &self.units[k * n..(k + 1) * n];
            for (q, u) in ws.qdd.iter_mut().zip(unit) {
                *q += force[k] * u;
            }
            extra += unit_a[k] * force[k];
        }
        extra
    }
}

/// The contact forces `f` on the `active` walls with `response f = change`
/// there (Gaussian elimination with partial pivoting on at most 3 x 3);
/// 0 on the others, and where the walls' responses are degenerate.
// An elimination reads as indices.
#[allow(clippy::needless_range_loop)]
fn solve_contacts(response: &[[f64; 3]; 3], change: &Vec3, active: &[bool; 3]) -> [f64; 3] {
    let mut map = [0usize; 3];
    let mut m = 0;
    for k in 0..3 {
        if active[k] {
            map[m] = k;
            m += 1;
        }
    }
    let mut a = [[0.0; 4]; 3];
    for i in 0..m {
        for j in 0..m {
            a[i][j] = response[map[i]][map[j]];
        }
        a[i][3] = change[map[i]];
    }
    for col in 0..m {
        let pivot = (col..m)
            .max_by(|x, y| a[*x][col].abs().total_cmp(&a[*y][col].abs()))
            .unwrap_or(col);
        a.swap(col, pivot);
        if a[col][col] == 0.0 || a[col][col].is_nan() {
            return [0.0; 3];
        }
        for r in 0..m {
            if r != col {
                let f = a[r][col] / a[col][col];
                for c in col..4 {
                    a[r][c] -= f * a[col][c];
                }
            }
        }
    }
    let mut force = [0.0; 3];
    for i in 0..m {
        force[map[i]] = a[i][3] / a[i][i];
    }
    force
}
