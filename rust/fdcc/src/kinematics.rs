//! Forward kinematics and the geometric Jacobian.

use crate::error::{Result, check_input};
use crate::model::{Data, FrameId, JointKind, Model};
use crate::spatial::{Transform, Vec3};

/// Computes the pose of every body for joint positions `q` (length n) and
/// stores them in `data`. [`frame_pose`] and [`jacobian`] read them.
pub fn forward_kinematics(model: &Model, data: &mut Data, q: &[f64]) -> Result<()> {
    check_input("q", q, model.dof())?;
    fk_unchecked(model, data, q);
    Ok(())
}

/// [`forward_kinematics`] without the input checks.
pub(crate) fn fk_unchecked(model: &Model, data: &mut Data, q: &[f64]) {
    let mut parent = Transform::identity();
    for (i, joint) in model.joints.iter().enumerate() {
        let x = joint.transform(q[i]);
        parent = parent.compose(&x);
        data.x_parent[i] = x;
        data.o_m[i] = parent;
    }
}

/// Pose of a chain frame in the base frame, from the last [`forward_kinematics`].
pub fn frame_pose(model: &Model, data: &Data, frame: FrameId) -> Transform {
    let f = model.frame(frame);
    match f.body {
        Some(b) => data.o_m[b].compose(&f.offset),
        None => f.offset,
    }
}

/// Geometric Jacobian of a chain frame from the last [`forward_kinematics`]:
/// 6 x n, rows `[v; w]`, in the base frame, reference point at the frame's
/// origin (the convention of KDL's `ChainJntToJacSolver`). Joints after the
/// frame's body have zero columns. The result is stored in `data.jacobian`.
pub fn jacobian<'a>(
    model: &Model,
    data: &'a mut Data,
    frame: FrameId,
) -> &'a nalgebra::Matrix6xX<f64> {
    let p = frame_pose(model, data, frame).pos;
    let last = model.frame(frame).body;
    for (i, joint) in model.joints.iter().enumerate() {
        let mut col = data.jacobian.column_mut(i);
        if last.is_none_or(|b| i > b) {
            col.fill(0.0);
            continue;
        }
        let o = &data.o_m[i];
        let z: Vec3 = o.rot * joint.axis;
        let (v, w) = match joint.kind {
            JointKind::Revolute => (z.cross(&(p - o.pos)), z),
            JointKind::Prismatic => (z, Vec3::zeros()),
        };
        col.fixed_rows_mut::<3>(0).copy_from(&v);
        col.fixed_rows_mut::<3>(3).copy_from(&w);
    }
    &data.jacobian
}
