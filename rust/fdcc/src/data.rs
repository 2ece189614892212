//! The buffers of the algorithms ([`Data`], Pinocchio's split of a
//! constant [`Model`] and its mutable data): allocated once per model, so
//! that the algorithms never allocate.

use nalgebra::{DMatrix, Matrix6xX};

use crate::model::Model;
use crate::spatial::{Mat6, Transform, Vec6};
use crate::virtual_dynamics::VirtualData;

/// The buffers of the general algorithms: every one they need, allocated once for a
/// model. Algorithms take `(&Model, &mut Data, inputs)` and never allocate.
#[derive(Clone, Debug)]
pub struct Data {
    /// Pose of body `i` in body `i - 1` (or the base), from the last FK.
    pub(crate) x_parent: Vec<Transform>,
    /// Pose of body `i` in the base frame, from the last FK.
    pub(crate) o_m: Vec<Transform>,
    pub(crate) v: Vec<Vec6>,
    pub(crate) a: Vec<Vec6>,
    pub(crate) f: Vec<Vec6>,
    pub(crate) c: Vec<Vec6>,
    pub(crate) ia: Vec<Mat6>,
    pub(crate) pa: Vec<Vec6>,
    pub(crate) u_col: Vec<Vec6>,
    pub(crate) u_row: Vec<Vec6>,
    pub(crate) d: Vec<f64>,
    pub(crate) u: Vec<f64>,
    /// Joint torques of the last [`crate::rnea`] (N m or N).
    pub tau: Vec<f64>,
    /// Joint accelerations of the last [`crate::aba`] (rad/s^2 or m/s^2).
    pub qdd: Vec<f64>,
    /// Joint-space inertia H(q) of the last [`crate::crba`] (n x n).
    pub mass_matrix: DMatrix<f64>,
    /// Jacobian of the last [`crate::jacobian`] (6 x n, rows `[v; w]`).
    pub jacobian: Matrix6xX<f64>,
    /// The buffers of the virtual model's fast path.
    pub(crate) fast: VirtualData,
}

impl Data {
    /// Allocates the workspace for `model`.
    pub fn new(model: &Model) -> Self {
        let n = model.dof();
        Self {
            x_parent: vec![Transform::identity(); n],
            o_m: vec![Transform::identity(); n],
            v: vec![Vec6::zeros(); n],
            a: vec![Vec6::zeros(); n],
            f: vec![Vec6::zeros(); n],
            c: vec![Vec6::zeros(); n],
            ia: vec![Mat6::zeros(); n],
            pa: vec![Vec6::zeros(); n],
            u_col: vec![Vec6::zeros(); n],
            u_row: vec![Vec6::zeros(); n],
            d: vec![0.0; n],
            u: vec![0.0; n],
            tau: vec![0.0; n],
            qdd: vec![0.0; n],
            mass_matrix: DMatrix::zeros(n, n),
            jacobian: Matrix6xX::zeros(n),
            fast: VirtualData::new(n),
        }
    }
}
