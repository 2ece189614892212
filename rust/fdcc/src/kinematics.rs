//! Forward kinematics and the geometric Jacobian.

use crate::data::Data;
use crate::error::{Result, check_input};
use crate::model::{FrameId, JointKind, Model};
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
    let bodies = data.x_parent.iter_mut().zip(data.o_m.iter_mut());
    for ((kin, q), (x_parent, o_m)) in model.kinematics.iter().zip(q).zip(bodies) {
        let x = kin.transform(*q);
        parent = parent.compose(&x);
        *x_parent = x;
        *o_m = parent;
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

#[cfg(test)]
mod tests {
    use crate::model::Model;

    #[test]
    fn the_precomputed_joint_transform_is_the_joint_transform() {
        let model = Model::from_urdf(
            include_str!("../../../tests/urdf/tricky.urdf"),
            "base_link",
            "tool",
        )
        .expect("tricky.urdf loads");
        for (joint, kin) in model.joints.iter().zip(&model.kinematics) {
            for q in [-2.5, -0.3, 0.0, 0.7, 3.1] {
                let (a, b) = (joint.transform(q), kin.transform(q));
                assert!((a.rot - b.rot).norm() < 1e-15, "{}", joint.name);
                assert!((a.pos - b.pos).norm() < 1e-15, "{}", joint.name);
            }
        }
    }
}
