//! Rigid-body dynamics on the URDF inertias: RNEA (inverse dynamics), CRBA
//! (joint-space inertia) and ABA (forward dynamics), after Featherstone,
//! "Rigid Body Dynamics Algorithms" (2008), in body coordinates.
//!
//! Gravity is a parameter (a vector in the base frame, e.g. `[0, 0, -9.81]`).
//! An external wrench acts at the origin of a chain frame, expressed in the
//! base frame (linear first), and is the wrench the environment exerts on the
//! robot: `H qdd + C = tau + J^T F_ext`.

use crate::data::Data;
use crate::error::{Result, check_finite, check_input};
use crate::kinematics::{fk_unchecked, frame_pose};
use crate::model::{FrameId, JointKind, Model};
use crate::spatial::{Mat6, Transform, Vec3, Vec6, cross_force, cross_motion, join};

/// An external wrench `[fx fy fz tx ty tz]` in base coordinates acting at the
/// origin of `frame`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ExternalWrench {
    /// Chain frame whose origin the wrench acts at.
    pub frame: FrameId,
    /// The wrench (N, N m), base coordinates, moment about the frame origin.
    pub wrench: Vec6,
}

/// Inverse dynamics: the joint torques `tau` (length n, stored in
/// `data.tau`) that produce accelerations `qdd` at state `(q, qd)`.
pub fn rnea<'a>(
    model: &Model,
    data: &'a mut Data,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
    gravity: &[f64; 3],
    f_ext: Option<&ExternalWrench>,
) -> Result<&'a [f64]> {
    check_state(model, q, qd, ("qdd", qdd), gravity, f_ext)?;
    fk_unchecked(model, data, q);
    rnea_after_fk(model, data, qd, qdd, gravity, f_ext);
    Ok(&data.tau)
}

#[allow(clippy::needless_range_loop)]
fn rnea_after_fk(
    model: &Model,
    data: &mut Data,
    qd: &[f64],
    qdd: &[f64],
    gravity: &[f64; 3],
    f_ext: Option<&ExternalWrench>,
) {
    let n = model.dof();
    let ext = f_ext.map(|f| body_wrench(model, data, f));
    let mut v_parent = Vec6::zeros();
    let mut a_parent = join(&-Vec3::from(*gravity), &Vec3::zeros());
    for i in 0..n {
        let s = model.joints[i].motion_subspace();
        let x = &data.x_parent[i];
        let vj = s * qd[i];
        let v = x.motion_to_child(&v_parent) + vj;
        let a = x.motion_to_child(&a_parent) + s * qdd[i] + cross_motion(&v, &vj);
        let inertia = &model.inertias[i];
        let mut f = inertia * a + cross_force(&v, &(inertia * v));
        if let Some((b, w)) = ext
            && b == i
        {
            f -= w;
        }
        data.v[i] = v;
        data.a[i] = a;
        data.f[i] = f;
        v_parent = v;
        a_parent = a;
    }
    for i in (0..n).rev() {
        data.tau[i] = model.joints[i].motion_subspace().dot(&data.f[i]);
        if i > 0 {
            let fp = data.x_parent[i].force_to_parent(&data.f[i]);
            data.f[i - 1] += fp;
        }
    }
}

/// Joint-space inertia matrix H(q) (n x n, symmetric positive definite for a
/// chain with mass), stored in `data.mass_matrix`.
pub fn crba<'a>(
    model: &Model,
    data: &'a mut Data,
    q: &[f64],
) -> Result<&'a nalgebra::DMatrix<f64>> {
    let n = model.dof();
    check_input("q", q, n)?;
    fk_unchecked(model, data, q);
    data.ia.copy_from_slice(&model.inertias);
    for i in (1..n).rev() {
        let ic = data.x_parent[i].inertia_to_parent(&data.ia[i]);
        data.ia[i - 1] += ic;
    }
    for i in 0..n {
        let mut f = data.ia[i] * model.joints[i].motion_subspace();
        data.mass_matrix[(i, i)] = model.joints[i].motion_subspace().dot(&f);
        for j in (0..i).rev() {
            f = data.x_parent[j + 1].force_to_parent(&f);
            let h = model.joints[j].motion_subspace().dot(&f);
            data.mass_matrix[(i, j)] = h;
            data.mass_matrix[(j, i)] = h;
        }
    }
    Ok(&data.mass_matrix)
}

/// Forward dynamics: the joint accelerations (length n, stored in
/// `data.qdd`) at state `(q, qd)` under joint torques `tau`, gravity and an
/// optional external wrench, by the Articulated Body Algorithm (O(n)).
pub fn aba<'a>(
    model: &Model,
    data: &'a mut Data,
    q: &[f64],
    qd: &[f64],
    tau: &[f64],
    gravity: &[f64; 3],
    f_ext: Option<&ExternalWrench>,
) -> Result<&'a [f64]> {
    check_state(model, q, qd, ("tau", tau), gravity, f_ext)?;
    fk_unchecked(model, data, q);
    let ext = f_ext.map(|f| body_wrench(model, data, f));
    let input = AbaInput {
        inertias: &model.inertias,
        extra_inertia: None,
        armature: 0.0,
        gravity: Vec3::from(*gravity),
        body_wrench: ext,
        symmetric: true, // rigid-body inertias
    };
    aba_after_fk(model, data, qd, tau, &input);
    Ok(&data.qdd)
}

/// The input checks RNEA and ABA share: sizes and finiteness of the state,
/// of the third joint vector (`qdd` or `tau`), of gravity and of the wrench.
fn check_state(
    model: &Model,
    q: &[f64],
    qd: &[f64],
    third: (&'static str, &[f64]),
    gravity: &[f64; 3],
    f_ext: Option<&ExternalWrench>,
) -> Result<()> {
    let n = model.dof();
    check_input("q", q, n)?;
    check_input("qd", qd, n)?;
    check_input(third.0, third.1, n)?;
    check_finite("gravity", gravity)?;
    match f_ext {
        Some(f) => check_finite("external wrench", f.wrench.as_slice()),
        None => Ok(()),
    }
}

/// An external wrench in base coordinates at a frame origin, converted to
/// `(body, wrench in body coordinates about the body origin)`. `None` body
/// (a frame fixed to the base) is returned as `usize::MAX`, which no body has.
pub(crate) fn body_wrench(model: &Model, data: &Data, f: &ExternalWrench) -> (usize, Vec6) {
    let frame = model.frame(f.frame);
    let Some(b) = frame.body else {
        return (usize::MAX, Vec6::zeros());
    };
    // The wrench about the frame origin with base-frame axes is a wrench in a
    // frame at that origin with the base orientation; move it into body b.
    let at = Transform::new(
        nalgebra::Matrix3::identity(),
        frame_pose(model, data, f.frame).pos,
    );
    let in_base = at.force_to_parent(&f.wrench);
    (b, data.o_m[b].force_to_child(&in_base))
}

/// What the ABA kernel runs on besides the state.
pub(crate) struct AbaInput<'a> {
    /// Rigid-body inertia of each body (drives both the velocity terms and
    /// the response to acceleration).
    pub inertias: &'a [Mat6],
    /// An extra 6x6 inertia on one body that acts on its spatial acceleration
    /// only (no velocity terms); it need not be symmetric. This is how the
    /// controller solves the acceleration-dependent part of its wrench
    /// implicitly (docs/architecture.md, Implicit terms).
    pub extra_inertia: Option<(usize, Mat6)>,
    /// Armature added to every joint's own inertia (`H + armature I`); this
    /// is how a joint damping `-d qd` is made implicit (`armature = d dt`).
    pub armature: f64,
    /// Gravity in base coordinates.
    pub gravity: Vec3,
    /// An external wrench on one body, in body coordinates about its origin.
    pub body_wrench: Option<(usize, Vec6)>,
    /// Every inertia, the extra one included, is symmetric: the articulated
    /// inertias stay symmetric and the cheaper transform applies.
    pub symmetric: bool,
}

/// The three ABA passes, after [`fk_unchecked`] has filled `data.x_parent`.
///
/// The articulated inertias may be non-symmetric (see
/// [`AbaInput::extra_inertia`]): the algorithm then keeps `IA S` and
/// `IA^T S` apart, which for symmetric inertias are the same vector.
// The passes index several parallel per-body arrays; iterators would hide that.
#[allow(clippy::needless_range_loop)]
pub(crate) fn aba_after_fk(
    model: &Model,
    data: &mut Data,
    qd: &[f64],
    tau: &[f64],
    input: &AbaInput<'_>,
) {
    let n = model.dof();
    let mut v_parent = Vec6::zeros();
    for i in 0..n {
        let s = model.joints[i].motion_subspace();
        let vj = s * qd[i];
        let v = data.x_parent[i].motion_to_child(&v_parent) + vj;
        let inertia = &input.inertias[i];
        data.v[i] = v;
        data.c[i] = cross_motion(&v, &vj);
        data.ia[i] = *inertia;
        data.pa[i] = cross_force(&v, &(inertia * v));
        if let Some((b, extra)) = &input.extra_inertia
            && *b == i
        {
            data.ia[i] += extra;
        }
        if let Some((b, w)) = &input.body_wrench
            && *b == i
        {
            data.pa[i] -= w;
        }
        v_parent = v;
    }
    for i in (0..n).rev() {
        let joint = &model.joints[i];
        // S is the axis in the angular (revolute) or linear (prismatic)
        // half, so IA S and IA^T S take three columns or rows of IA.
        let half = match joint.kind {
            JointKind::Revolute => 3,
            JointKind::Prismatic => 0,
        };
        let ia = &data.ia[i];
        let u_col: Vec6 = ia.fixed_columns::<3>(half) * joint.axis;
        let u_row: Vec6 = if input.symmetric {
            u_col
        } else {
            ia.fixed_rows::<3>(half).transpose() * joint.axis
        };
        let d = u_col.fixed_rows::<3>(half).dot(&joint.axis) + input.armature;
        let u = tau[i] - data.pa[i].fixed_rows::<3>(half).dot(&joint.axis);
        data.u_col[i] = u_col;
        data.u_row[i] = u_row;
        data.d[i] = d;
        data.u[i] = u;
        if i > 0 {
            // The articulated inertia, in place: IA - U_col U_row^T / d.
            let ia = &mut data.ia[i];
            ia.ger(-1.0 / d, &u_col, &u_row, 1.0);
            let pa_art = data.pa[i] + *ia * data.c[i] + u_col * (u / d);
            let ia_parent = if input.symmetric {
                data.x_parent[i].inertia_to_parent_symmetric(ia)
            } else {
                data.x_parent[i].inertia_to_parent(ia)
            };
            data.ia[i - 1] += ia_parent;
            let pa_parent = data.x_parent[i].force_to_parent(&pa_art);
            data.pa[i - 1] += pa_parent;
        }
    }
    let mut a_parent = join(&-input.gravity, &Vec3::zeros());
    for i in 0..n {
        let s = model.joints[i].motion_subspace();
        let a_in = data.x_parent[i].motion_to_child(&a_parent) + data.c[i];
        let qdd = (data.u[i] - data.u_row[i].dot(&a_in)) / data.d[i];
        data.qdd[i] = qdd;
        let a = a_in + s * qdd;
        data.a[i] = a;
        a_parent = a;
    }
}
