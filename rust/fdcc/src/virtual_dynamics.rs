//! The virtual model's forward dynamics on its fast path (DESIGN 8): one
//! kinematic pass and the articulated-body algorithm in base coordinates,
//! specialised to the virtual model of Section III (point-mass links with an
//! isotropic rotational inertia, one end-effector inertia, no gravity).
//!
//! Why base coordinates: the general ABA ([`crate::aba`]) works in body
//! coordinates and moves a 6x6 articulated inertia into the parent frame at
//! every joint, the dominant cost of a step. In base coordinates no inertia is
//! ever transformed: the articulated inertia is one running 6x6 accumulator,
//! and a link's inertia is a point mass whose base-frame form needs only its
//! position (its rotational part `m r^2 1` is invariant under rotation).
//!
//! Why aligned joint frames: every body frame is turned by a constant
//! rotation so that its joint moves about (or along) its z axis; the joint
//! rotation then only mixes two columns of the body rotation.
//!
//! Velocity-product accelerations (`c_i` of Featherstone's ABA) are summed
//! along the chain in the kinematic pass (`a_vp`), and the ABA runs on the
//! accelerations that remain, `a - a_vp`: the bias force of each body is then
//! its RNEA force at zero joint acceleration, and the articulated inertia
//! never multiplies a `c_i` (one 6x6 product per joint saved). The tests
//! check the result against the general ABA on the same inertias.

use crate::model::{FrameId, JointKind, Model};
use crate::spatial::{Mat3, Mat6, Transform, Vec3, Vec6, ang, join, lin};

/// A joint with its frames turned so that it moves about or along z.
#[derive(Clone, Debug, PartialEq)]
struct AlignedJoint {
    kind: JointKind,
    /// Rotation of the aligned joint frame at q = 0 in the aligned parent frame.
    rot: Mat3,
    /// Origin of the joint frame in the aligned parent frame.
    pos: Vec3,
}

/// The constant part of the fast path for one chain: aligned joints and the
/// pose of every chain frame in its body's aligned frame.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct AlignedChain {
    joints: Vec<AlignedJoint>,
    frames: Vec<(Option<usize>, Transform)>,
}

/// A rotation taking z to the unit vector `axis`; exactly a signed
/// permutation when `axis` is a coordinate axis (no rounding enters then).
fn z_to(axis: &Vec3) -> Mat3 {
    let helper = if axis.x.abs() < 0.9 {
        Vec3::x()
    } else {
        Vec3::y()
    };
    let x = (helper - axis * helper.dot(axis)).normalize();
    let y = axis.cross(&x);
    Mat3::from_columns(&[x, y, *axis])
}

impl AlignedChain {
    pub(crate) fn new(model: &Model) -> Self {
        let align: Vec<Mat3> = model.joints.iter().map(|j| z_to(&j.axis)).collect();
        let mut parent = Mat3::identity();
        let mut joints = Vec::with_capacity(model.dof());
        for (joint, a) in model.joints.iter().zip(&align) {
            // Body i's aligned frame is its frame turned by A_i:
            // R'_i = R'_{i-1} (A_{i-1}^T P_i A_i) Rz(q).
            let pt = parent.transpose();
            joints.push(AlignedJoint {
                kind: joint.kind,
                rot: pt * joint.placement.rot * a,
                pos: pt * joint.placement.pos,
            });
            parent = *a;
        }
        let frames = model
            .frames
            .iter()
            .map(|f| {
                let offset = match f.body {
                    Some(b) => {
                        let at = align[b].transpose();
                        Transform::new(at * f.offset.rot, at * f.offset.pos)
                    }
                    None => f.offset,
                };
                (f.body, offset)
            })
            .collect();
        Self { joints, frames }
    }

    /// Pose, velocity and velocity-product acceleration of every body at
    /// `(q, qd)`, in base coordinates (spatial vectors about the base origin).
    pub(crate) fn kinematics(&self, ws: &mut Workspace, q: &[f64], qd: &[f64]) {
        let mut rot = Mat3::identity();
        let mut pos = Vec3::zeros();
        let mut v = Vec6::zeros();
        let mut a_vp = Vec6::zeros();
        for (((joint, q), qd), body) in self.joints.iter().zip(q).zip(qd).zip(&mut ws.bodies) {
            let m = rot * joint.rot;
            pos += rot * joint.pos;
            let z = m.column(2).into_owned();
            let s = match joint.kind {
                JointKind::Revolute => {
                    // m Rz(q): only the first two columns change.
                    let (sn, cs) = q.sin_cos();
                    let (c0, c1) = (m.column(0), m.column(1));
                    rot = Mat3::from_columns(&[c0 * cs + c1 * sn, c1 * cs - c0 * sn, z]);
                    // A rotation about the axis z through pos: v_O = pos x z.
                    join(&pos.cross(&z), &z)
                }
                JointKind::Prismatic => {
                    rot = m;
                    pos += z * *q;
                    join(&z, &Vec3::zeros())
                }
            };
            let vj = s * *qd;
            // c_i = v_{i-1} x_m (S_i qd_i) (the same with v_i: S x_m S = 0).
            let (w, vl) = (ang(&v), lin(&v));
            let (sl, sw) = (lin(&vj), ang(&vj));
            let c = join(&(w.cross(&sl) + vl.cross(&sw)), &w.cross(&sw));
            v += vj;
            a_vp += c;
            body.rot = rot;
            body.pos = pos;
            body.s = s;
            body.v = v;
            body.a_vp = a_vp;
        }
    }

    /// Pose of a chain frame in the base frame after [`Self::kinematics`].
    pub(crate) fn frame_pose(&self, ws: &Workspace, frame: FrameId) -> Transform {
        match &self.frames[frame.0] {
            (Some(b), offset) => {
                let body = &ws.bodies[*b];
                Transform::new(body.rot * offset.rot, body.pos + body.rot * offset.pos)
            }
            (None, offset) => *offset,
        }
    }

    /// Twist `[v; w]` of a chain frame (linear velocity of its origin), base
    /// axes, after [`Self::kinematics`]; `origin` is the frame's position.
    pub(crate) fn frame_twist(&self, ws: &Workspace, frame: FrameId, origin: &Vec3) -> Vec6 {
        match self.frames[frame.0].0 {
            Some(b) => at_point(&ws.bodies[b].v, origin),
            None => Vec6::zeros(),
        }
    }
}

/// A motion about the base origin seen at `point` (same axes).
#[inline]
pub(crate) fn at_point(m: &Vec6, point: &Vec3) -> Vec6 {
    let w = ang(m);
    join(&(lin(m) + w.cross(point)), &w)
}

/// A wrench at `point` (base axes) as a wrench about the base origin.
#[inline]
fn about_origin(f: &Vec3, moment: &Vec3, point: &Vec3) -> Vec6 {
    join(f, &(moment + point.cross(f)))
}

/// What the passes keep per body.
#[derive(Clone, Copy, Debug, Default)]
struct BodyState {
    rot: Mat3,
    pos: Vec3,
    /// Motion subspace (joint axis) in base coordinates.
    s: Vec6,
    v: Vec6,
    /// Velocity-product acceleration (the acceleration at zero `qdd`).
    a_vp: Vec6,
    /// `IA^T S` and `1 / D` of the ABA, and its `u` (at `a - a_vp`).
    u_row: Vec6,
    inv_d: f64,
    u: f64,
}

/// The fast path's buffers, allocated once per chain.
#[derive(Clone, Debug)]
pub(crate) struct Workspace {
    bodies: Vec<BodyState>,
    /// Joint accelerations of the last [`forward_dynamics`].
    pub(crate) qdd: Vec<f64>,
}

impl Workspace {
    pub(crate) fn new(dof: usize) -> Self {
        Self {
            bodies: vec![BodyState::default(); dof],
            qdd: vec![0.0; dof],
        }
    }
}

/// The end effector of the virtual model as the dynamics see it: its rigid
/// inertia (mass at the compliance point, rotational inertia in compliance
/// axes) and the inertia that acts on its spatial acceleration, the rigid one
/// plus the controller's implicit terms, block diagonal in compliance axes:
/// a diagonal linear block and an angular block.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct EndEffector {
    pub(crate) body: usize,
    pub(crate) mass: f64,
    pub(crate) rot_inertia: Mat3,
    pub(crate) accel_lin: Vec3,
    pub(crate) accel_ang: Mat3,
}

/// The virtual model's links: every body has `mass` at its origin with the
/// rotational inertia `mass * radius^2` about every axis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct PointMassLinks {
    pub(crate) mass: f64,
    pub(crate) rot: f64,
}

/// Forward dynamics (eq. 16) after [`AlignedChain::kinematics`]: joint
/// torques `tau`, an armature on every joint and a `wrench` `[f; m]` on the
/// end effector at the compliance point `pose` (base axes). Fills `ws.qdd`
/// and returns the end-effector body's spatial acceleration (base
/// coordinates, about the base origin).
pub(crate) fn forward_dynamics(
    ws: &mut Workspace,
    links: &PointMassLinks,
    ee: &EndEffector,
    pose: &Transform,
    tau: &[f64],
    armature: f64,
    wrench: &Vec6,
) -> Vec6 {
    let (r, c) = (&pose.rot, &pose.pos);
    // The acceleration inertia moved to the base origin: with L, N its
    // blocks in base axes, [[L, -L[c]x], [[c]x L, N - [c]x L [c]x]].
    let l = r * Mat3::from_diagonal(&ee.accel_lin) * r.transpose();
    let n = r * ee.accel_ang * r.transpose();
    let la = -l * crate::spatial::skew(c);
    let aa = n + crate::spatial::skew(c) * la;
    // The end effector's bias: velocity terms of its rigid inertia (the
    // force m w x u at the compliance point and w x I w about it), its
    // acceleration inertia on a_vp, minus the applied wrench.
    let body = &ws.bodies[ee.body];
    let (w, u_c) = (ang(&body.v), lin(&at_point(&body.v, c)));
    let f = ee.mass * w.cross(&u_c);
    let iw = r * (ee.rot_inertia * (r.transpose() * w));
    let bias = about_origin(&f, &w.cross(&iw), c) - about_origin(&lin(wrench), &ang(wrench), c);
    let (avl, ava) = (lin(&body.a_vp), ang(&body.a_vp));
    let accel_f = join(&(l * avl + la * ava), &(la.transpose() * avl + aa * ava));
    let bias = bias + accel_f;
    let symmetric = ee.accel_ang == ee.accel_ang.transpose();
    if symmetric {
        let inertia = SymInertia::from_blocks(&l, &la, &aa);
        solve(ws, links, ee.body, &inertia, &bias, tau, armature)
    } else {
        let mut inertia = Mat6::zeros();
        inertia.fixed_view_mut::<3, 3>(0, 0).copy_from(&l);
        inertia.fixed_view_mut::<3, 3>(0, 3).copy_from(&la);
        inertia
            .fixed_view_mut::<3, 3>(3, 0)
            .copy_from(&la.transpose());
        inertia.fixed_view_mut::<3, 3>(3, 3).copy_from(&aa);
        solve(ws, links, ee.body, &inertia, &bias, tau, armature)
    }
}

/// The operations the ABA needs of an articulated inertia in base
/// coordinates, for the symmetric case (21 numbers) and the general one.
trait ArticulatedInertia: Copy {
    fn zero() -> Self;
    /// Adds a point mass `m` at `p` with rotational inertia `rot` (kg m^2)
    /// about every axis: `[[m 1, -m[p]x], [m[p]x, rot 1 - m[p]x[p]x]]`.
    fn add_point_mass(&mut self, m: f64, p: &Vec3, rot: f64);
    fn add(&mut self, other: &Self);
    /// `(IA S, IA^T S)`.
    fn times(&self, s: &Vec6) -> (Vec6, Vec6);
    /// `IA - col row^T / D`.
    fn project(&mut self, col: &Vec6, row: &Vec6, inv_d: f64);
}

/// The ABA's backward and forward passes (Featherstone 2008, Table 7.1) in
/// base coordinates on `a - a_vp`, with the end-effector inertia and bias.
fn solve<I: ArticulatedInertia>(
    ws: &mut Workspace,
    links: &PointMassLinks,
    ee_body: usize,
    ee_inertia: &I,
    ee_bias: &Vec6,
    tau: &[f64],
    armature: f64,
) -> Vec6 {
    let mut ia = I::zero();
    let mut pa = Vec6::zeros();
    for (i, (body, tau)) in ws.bodies.iter_mut().zip(tau).enumerate().rev() {
        let p = &body.pos;
        ia.add_point_mass(links.mass, p, links.rot);
        // The link's RNEA force at zero qdd: m times the acceleration of its
        // origin (a point of the body), and rot times its angular acceleration.
        let (w, alpha) = (ang(&body.v), ang(&body.a_vp));
        let u = lin(&body.v) + w.cross(p);
        let g = links.mass * (lin(&body.a_vp) + alpha.cross(p) + w.cross(&u));
        pa += join(&g, &(p.cross(&g) + alpha * links.rot));
        if i == ee_body {
            ia.add(ee_inertia);
            pa += ee_bias;
        }
        let (col, row) = ia.times(&body.s);
        let inv_d = 1.0 / (body.s.dot(&col) + armature);
        let u = tau - body.s.dot(&pa);
        body.u_row = row;
        body.inv_d = inv_d;
        body.u = u;
        if i > 0 {
            ia.project(&col, &row, inv_d);
            pa += col * (u * inv_d);
        }
    }
    let mut a = Vec6::zeros();
    let mut a_ee = Vec6::zeros();
    for (i, (body, qdd)) in ws.bodies.iter().zip(&mut ws.qdd).enumerate() {
        *qdd = (body.u - body.u_row.dot(&a)) * body.inv_d;
        a += body.s * *qdd;
        if i == ee_body {
            a_ee = a + body.a_vp;
        }
    }
    a_ee
}

/// A symmetric 6x6 inertia by its blocks: `ll` and `aa` as
/// `[xx, yy, zz, xy, xz, yz]`, `la` the upper right block (row major).
#[derive(Clone, Copy, Debug)]
struct SymInertia {
    ll: [f64; 6],
    la: [f64; 9],
    aa: [f64; 6],
}

fn sym_of(m: &Mat3) -> [f64; 6] {
    [
        m[(0, 0)],
        m[(1, 1)],
        m[(2, 2)],
        m[(0, 1)],
        m[(0, 2)],
        m[(1, 2)],
    ]
}

/// `S v` for a symmetric block stored as `[xx, yy, zz, xy, xz, yz]`.
#[inline]
fn sym_times(s: &[f64; 6], v: &Vec3) -> Vec3 {
    Vec3::new(
        s[0] * v.x + s[3] * v.y + s[4] * v.z,
        s[3] * v.x + s[1] * v.y + s[5] * v.z,
        s[4] * v.x + s[5] * v.y + s[2] * v.z,
    )
}

/// `S -= k a a^T` on a stored symmetric block.
#[inline]
fn sym_sub_outer(s: &mut [f64; 6], a: &Vec3, k: f64) {
    let ka = a * k;
    s[0] -= ka.x * a.x;
    s[1] -= ka.y * a.y;
    s[2] -= ka.z * a.z;
    s[3] -= ka.x * a.y;
    s[4] -= ka.x * a.z;
    s[5] -= ka.y * a.z;
}

impl SymInertia {
    fn from_blocks(ll: &Mat3, la: &Mat3, aa: &Mat3) -> Self {
        let mut la_rows = [0.0; 9];
        for r in 0..3 {
            for c in 0..3 {
                la_rows[3 * r + c] = la[(r, c)];
            }
        }
        Self {
            ll: sym_of(ll),
            la: la_rows,
            aa: sym_of(aa),
        }
    }
}

impl ArticulatedInertia for SymInertia {
    fn zero() -> Self {
        Self {
            ll: [0.0; 6],
            la: [0.0; 9],
            aa: [0.0; 6],
        }
    }

    #[inline]
    fn add_point_mass(&mut self, m: f64, p: &Vec3, rot: f64) {
        let mp = p * m;
        self.ll[0] += m;
        self.ll[1] += m;
        self.ll[2] += m;
        // -m [p]x
        self.la[1] += mp.z;
        self.la[2] -= mp.y;
        self.la[3] -= mp.z;
        self.la[5] += mp.x;
        self.la[6] += mp.y;
        self.la[7] -= mp.x;
        // rot 1 - m [p]x[p]x = rot 1 + m (|p|^2 1 - p p^T)
        self.aa[0] += rot + mp.y * p.y + mp.z * p.z;
        self.aa[1] += rot + mp.x * p.x + mp.z * p.z;
        self.aa[2] += rot + mp.x * p.x + mp.y * p.y;
        self.aa[3] -= mp.x * p.y;
        self.aa[4] -= mp.x * p.z;
        self.aa[5] -= mp.y * p.z;
    }

    #[inline]
    fn add(&mut self, other: &Self) {
        for (a, b) in self.ll.iter_mut().zip(&other.ll) {
            *a += b;
        }
        for (a, b) in self.la.iter_mut().zip(&other.la) {
            *a += b;
        }
        for (a, b) in self.aa.iter_mut().zip(&other.aa) {
            *a += b;
        }
    }

    #[inline]
    fn times(&self, s: &Vec6) -> (Vec6, Vec6) {
        let (a, b) = (lin(s), ang(s));
        let la = &self.la;
        let la_b = Vec3::new(
            la[0] * b.x + la[1] * b.y + la[2] * b.z,
            la[3] * b.x + la[4] * b.y + la[5] * b.z,
            la[6] * b.x + la[7] * b.y + la[8] * b.z,
        );
        let lat_a = Vec3::new(
            la[0] * a.x + la[3] * a.y + la[6] * a.z,
            la[1] * a.x + la[4] * a.y + la[7] * a.z,
            la[2] * a.x + la[5] * a.y + la[8] * a.z,
        );
        let col = join(
            &(sym_times(&self.ll, &a) + la_b),
            &(lat_a + sym_times(&self.aa, &b)),
        );
        (col, col)
    }

    #[inline]
    fn project(&mut self, col: &Vec6, _row: &Vec6, inv_d: f64) {
        let (a, b) = (lin(col), ang(col));
        sym_sub_outer(&mut self.ll, &a, inv_d);
        sym_sub_outer(&mut self.aa, &b, inv_d);
        let ka = a * inv_d;
        let la = &mut self.la;
        la[0] -= ka.x * b.x;
        la[1] -= ka.x * b.y;
        la[2] -= ka.x * b.z;
        la[3] -= ka.y * b.x;
        la[4] -= ka.y * b.y;
        la[5] -= ka.y * b.z;
        la[6] -= ka.z * b.x;
        la[7] -= ka.z * b.y;
        la[8] -= ka.z * b.z;
    }
}

impl ArticulatedInertia for Mat6 {
    fn zero() -> Self {
        Mat6::zeros()
    }

    fn add_point_mass(&mut self, m: f64, p: &Vec3, rot: f64) {
        let point = crate::spatial::rigid_inertia(m, p, &(Mat3::identity() * rot));
        *self += point;
    }

    fn add(&mut self, other: &Self) {
        *self += other;
    }

    fn times(&self, s: &Vec6) -> (Vec6, Vec6) {
        (self * s, self.tr_mul(s))
    }

    fn project(&mut self, col: &Vec6, row: &Vec6, inv_d: f64) {
        self.ger(-inv_d, col, row, 1.0);
    }
}
