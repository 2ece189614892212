//! A redundant arm's self-motion: the joint direction that moves no tool
//! frame, and Newton steps back onto a tool pose. Used by the redundancy
//! experiment and, by path, the engine's redundancy tests (one copy).

use fdcc::Transform;

/// The arm's self-motion direction at `q`: the unit joint vector the tool
/// frame's Jacobian maps to zero (the eigenvector of `J^T J` with the
/// smallest eigenvalue), signed like `previous`.
pub fn direction(
    model: &fdcc::Model,
    data: &mut fdcc::Data,
    tool: fdcc::FrameId,
    q: &[f64],
    previous: &[f64],
) -> Vec<f64> {
    if fdcc::forward_kinematics(model, data, q).is_err() {
        return previous.to_vec();
    }
    let j = fdcc::jacobian(model, data, tool);
    let eig = (j.transpose() * j).symmetric_eigen();
    let k = (0..eig.eigenvalues.len())
        .min_by(|a, b| eig.eigenvalues[*a].total_cmp(&eig.eigenvalues[*b]))
        .unwrap_or(0);
    let mut dir: Vec<f64> = eig.eigenvectors.column(k).iter().copied().collect();
    let along: f64 = dir.iter().zip(previous).map(|(a, b)| a * b).sum();
    if along < 0.0 {
        dir.iter_mut().for_each(|d| *d = -*d);
    }
    dir
}

/// Newton steps that bring the pose of `tool` at `q` onto `target` (the
/// self-motion path leaves it by the path's curvature).
pub fn onto_pose(
    model: &fdcc::Model,
    data: &mut fdcc::Data,
    tool: fdcc::FrameId,
    target: &Transform,
    q: &mut [f64],
) {
    for _ in 0..3 {
        if fdcc::forward_kinematics(model, data, q).is_err() {
            return;
        }
        let pose = fdcc::frame_pose(model, data, tool);
        let dp = target.pos - pose.pos;
        let dr = fdcc::spatial::log_rotation(&(target.rot * pose.rot.transpose()));
        let e = fdcc::spatial::join(&dp, &dr);
        let j = fdcc::jacobian(model, data, tool);
        if let Ok(pinv) = j.clone().pseudo_inverse(1e-12) {
            let step = pinv * e;
            for (q, s) in q.iter_mut().zip(step.iter()) {
                *q += s;
            }
        }
    }
}
