//! The null-space posture spring: a joint-space spring towards a rest
//! posture that moves a redundant arm's self-motion (its elbow) and never
//! the compliance frame. Section III-B of the paper notes that on redundant
//! chains the virtual model resolves the redundancy by its own inertia; this
//! gives that self-motion a place to return to.
//!
//! Dynamically consistent: the spring's torque `tau_p` acts through the
//! virtual model's dynamics with the compliance frame held, so its joint
//! accelerations `qdd_p` lie in the null space of the frame's Jacobian `J`
//! and the tool's acceleration is the one it has without the spring. With
//! `Z` a basis of that null space (`J Z = 0`), `qdd_p = Z beta` and
//! `Z^T H Z beta = Z^T tau_p`: this is `H^-1 N^T tau_p` for the dynamically
//! consistent projector `N^T = 1 - J^T (J H^-1 J^T)^-1 J H^-1`, computed
//! without inverting `H`. `J Z = 0` means the compliance body does not move
//! along `Z`, so the end effector's inertia and the controller's implicit
//! inertia (all on that body) drop out of `Z^T H Z`: only the links and the
//! joints' armature remain, which makes it cheap.
//!
//! The spring is implicit (backward Euler, as the joint damping):
//! `tau_p = -K (e + dt qd + dt^2 qdd)` with `e = q - q_rest`, so a stiff
//! spring on the nearly massless links cannot make a step unstable.

// Eliminations and factorisations read as indices; iterators would hide them.
#![allow(clippy::needless_range_loop)]

use crate::spatial::{Vec3, Vec6};
use crate::virtual_dynamics::{PointMassLinks, VirtualData};

/// A row of the (scaled) Jacobian whose part orthogonal to the rows before
/// it is below this fraction of its length counts as dependent: the chain is
/// singular there, and the lost direction joins the null space.
const RANK_TOLERANCE: f64 = 1e-9;

/// Where the self-motion's curvature fades out (see
/// [`NullSpace::add_curvature`]): below this share of its length a row of
/// the Jacobian keeps against the rows before it, the chain counts as near
/// a singularity, and the curvature is off at it, full from 2.5 times it.
const CURVATURE_FADE: f64 = 0.02;

/// The buffers of the posture spring for a chain of `n` joints, allocated
/// once.
#[derive(Clone, Debug)]
pub(crate) struct NullSpace {
    n: usize,
    /// The compliance frame's Jacobian (6 x n, row major, linear rows scaled
    /// by the chain's reach), its rows made orthonormal in place.
    a: Vec<f64>,
    /// The orthonormal basis of the null space, one column of n after the
    /// other.
    z: Vec<f64>,
    /// Per basis vector and body: the velocity of the body's origin (where
    /// its point mass is) and the body's angular velocity.
    point_velocity: Vec<Vec3>,
    angular_velocity: Vec<Vec3>,
    /// `Z^T H Z` (m x m, row major), factorised in place; the right-hand
    /// side, then the solution.
    g: Vec<f64>,
    beta: Vec<f64>,
    /// The spring's joint accelerations (or the null-space velocity).
    qdd: Vec<f64>,
    /// The null space's dimension at the last `prepare`, the Jacobian's
    /// rank and the scale of its linear rows.
    m: usize,
    rank: usize,
    scale: f64,
    /// The smallest share of its length a row kept against the rows before
    /// it (1: orthogonal rows; near 0: near a singularity).
    conditioning: f64,
    /// `|Z^T qd|` at the last [`NullSpace::null_velocity`]: the
    /// self-motion's speed (rad/s).
    null_speed: f64,
    /// The Gram-Schmidt coefficients: row `r` of the scaled Jacobian is
    /// `sum_k coef[6 r + k] u_k` over the orthonormal rows `u_k` (6 x rank,
    /// lower triangular where the rank is 6).
    coef: [f64; 36],
    /// The curvature's joint accelerations of the last
    /// [`NullSpace::add_curvature`].
    curvature: Vec<f64>,
}

impl NullSpace {
    pub(crate) fn new(n: usize) -> Self {
        Self {
            n,
            a: vec![0.0; 6 * n],
            z: vec![0.0; n * n],
            point_velocity: vec![Vec3::zeros(); n * n],
            angular_velocity: vec![Vec3::zeros(); n * n],
            g: vec![0.0; n * n],
            beta: vec![0.0; n],
            qdd: vec![0.0; n],
            m: 0,
            rank: 0,
            scale: 1.0,
            coef: [0.0; 36],
            conditioning: 1.0,
            null_speed: 0.0,
            curvature: vec![0.0; n],
        }
    }

    /// Finds the null space of the compliance frame's Jacobian at the
    /// kinematics in `ws`; returns its dimension (0: none, the spring has
    /// nothing to act in). The other methods use it.
    pub(crate) fn prepare(&mut self, ws: &VirtualData) -> usize {
        self.m = self.null_basis(ws);
        self.m
    }

    /// The part of the joint velocities `qd` in the null space (the
    /// orthogonal projection onto it), which the posture spring's damping
    /// acts on: the joint damping's torque on it is applied, projected, by
    /// [`NullSpace::posture_acceleration`] (unprojected it would push the
    /// tool).
    pub(crate) fn null_velocity(&mut self, qd: &[f64]) -> &[f64] {
        // Z is orthonormal: the projection is Z Z^T qd.
        let n = self.n;
        for k in 0..self.m {
            self.beta[k] = dot(&self.z[k * n..(k + 1) * n], qd);
        }
        self.null_speed = dot(&self.beta[..self.m], &self.beta[..self.m]).sqrt();
        self.qdd.fill(0.0);
        self.combine();
        &self.qdd
    }

    /// The posture spring's joint accelerations (in the null space found by
    /// [`NullSpace::prepare`]) for a step whose accelerations without it are
    /// `ws.qdd` (after the forward dynamics in `ws`), or `None`. `error` is
    /// `q - q_rest` per joint, `qd` the velocities, `damping` the joint
    /// damping `d` and `armature` its implicit share `d dt`.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn posture_acceleration(
        &mut self,
        ws: &VirtualData,
        links: &PointMassLinks,
        stiffness: f64,
        damping: f64,
        armature: f64,
        dt: f64,
        error: &[f64],
        qd: &[f64],
    ) -> Option<&[f64]> {
        let m = self.m;
        if m == 0 {
            return None;
        }
        let n = self.n;
        self.body_motions(ws, m);
        let qdd = &ws.qdd;
        // G = Z^T (H_links + (armature + K dt^2) 1) Z, and the right-hand side
        // -K Z^T (e + dt qd + dt^2 qdd) - d Z^T qd: the spring and the
        // explicit part of the damping of the null-space velocity (Z^T qd =
        // Z^T qd_null).
        let diagonal = armature + stiffness * dt * dt;
        for k in 0..m {
            let zk = &self.z[k * n..(k + 1) * n];
            let mut r = 0.0;
            for i in 0..n {
                r += zk[i] * (error[i] + dt * qd[i] + dt * dt * qdd[i]);
            }
            self.beta[k] = -stiffness * r - damping * dot(zk, qd);
            for l in 0..=k {
                let zl = &self.z[l * n..(l + 1) * n];
                let (uk, ul) = (
                    &self.point_velocity[k * n..(k + 1) * n],
                    &self.point_velocity[l * n..(l + 1) * n],
                );
                let (wk, wl) = (
                    &self.angular_velocity[k * n..(k + 1) * n],
                    &self.angular_velocity[l * n..(l + 1) * n],
                );
                let mut h = 0.0;
                for i in 0..n {
                    h += links.mass * uk[i].dot(&ul[i])
                        + links.rot * wk[i].dot(&wl[i])
                        + diagonal * zk[i] * zl[i];
                }
                self.g[k * m + l] = h;
            }
        }
        if !cholesky_solve(&mut self.g[..m * m], &mut self.beta[..m], m) {
            // Not positive definite: only NaN in the state gets here, and
            // the update's finiteness check deals with that.
            return None;
        }
        self.qdd.fill(0.0);
        self.combine();
        Some(&self.qdd)
    }

    /// Adds to `ws.qdd`, and returns, the joint accelerations the
    /// self-motion's curvature takes: `delta` with `J delta = -dvp`, the
    /// least-norm one (it lies in the row space of `J`, spanned by the
    /// orthonormal rows `U` of [`NullSpace::prepare`]). `dvp` is the
    /// compliance body's velocity-product acceleration at the whole joint
    /// velocity minus the one without the self-motion (reference
    /// coordinates, about its origin): the joints must take this path so
    /// that the compliance frame does not follow the curved self-motion.
    /// With `delta = U^T y` and the Gram-Schmidt coefficients `L` (`J_s = L
    /// U`, `J_s` the Jacobian with its linear rows scaled by `D`) this is `L
    /// y = -D dvp`, a forward substitution at full rank; the least-norm
    /// solution does not depend on the scaling there.
    ///
    /// Near a singularity `delta` grows as `|qd_n|^2 / sigma` with the
    /// Jacobian's smallest singular value `sigma`, and carried half a step
    /// in the velocity (`controller/step.rs`, `bend`) it feeds back on
    /// itself with a gain of about `dt |qd_n| / sigma`. So it fades out
    /// where a row keeps less than `fade = max(CURVATURE_FADE, 4 dt
    /// |qd_n|)` of its length against the rows before it (linearly, from
    /// 2.5 `fade` down): there the tool drifts by the first-order error of
    /// the self-motion's path, as without the compensation, and nothing
    /// grows. `dt` is the step's length.
    pub(crate) fn add_curvature(&mut self, ws: &mut VirtualData, dvp: &Vec6, dt: f64) -> &[f64] {
        let (n, rank) = (self.n, self.rank);
        self.curvature.fill(0.0);
        let fade = CURVATURE_FADE.max(4.0 * dt * self.null_speed);
        let weight = ((self.conditioning - fade) / (1.5 * fade)).clamp(0.0, 1.0);
        if rank == 0 || weight == 0.0 {
            return &self.curvature;
        }
        // J_s delta = D (-dvp) with J_s = L U and delta = U^T y: L y = rhs.
        let l = &self.coef;
        let mut rhs = [0.0; 6];
        for (r, x) in rhs.iter_mut().enumerate() {
            *x = -dvp[r] * if r < 3 { self.scale } else { 1.0 };
        }
        let mut y = [0.0; 6];
        if rank == 6 {
            // L is lower triangular: forward substitution.
            for r in 0..6 {
                let mut s = rhs[r];
                for k in 0..r {
                    s -= l[6 * r + k] * y[k];
                }
                y[r] = s / l[6 * r + r];
            }
        } else {
            // A singular chain: least squares, L^T L y = L^T rhs.
            let mut g = [0.0; 36];
            for k in 0..rank {
                for j in 0..=k {
                    g[k * rank + j] = (0..6).map(|r| l[6 * r + k] * l[6 * r + j]).sum();
                }
                y[k] = (0..6).map(|r| l[6 * r + k] * rhs[r]).sum();
            }
            if !cholesky_solve(&mut g[..rank * rank], &mut y[..rank], rank) {
                return &self.curvature;
            }
        }
        for k in 0..rank {
            let yk = weight * y[k];
            for (d, u) in self.curvature.iter_mut().zip(&self.a[k * n..(k + 1) * n]) {
                *d += u * yk;
            }
        }
        for (a, d) in ws.qdd.iter_mut().zip(&self.curvature) {
            *a += d;
        }
        &self.curvature
    }

    /// `qdd += Z beta`.
    fn combine(&mut self) {
        let n = self.n;
        for k in 0..self.m {
            let b = self.beta[k];
            for (a, z) in self.qdd.iter_mut().zip(&self.z[k * n..(k + 1) * n]) {
                *a += z * b;
            }
        }
    }

    /// An orthonormal basis of the null space of the compliance frame's
    /// Jacobian in `z`; returns its dimension. The Jacobian's rows are made
    /// orthonormal by modified Gram-Schmidt (a row that all but vanishes
    /// against the others is a direction the chain lost: it is singular
    /// there, and that direction joins the null space); the null space is
    /// then the range of the projector `1 - U^T U`, whose columns (the
    /// images of the joint axes) are orthonormalised in turn, the longest
    /// first. The joints after the compliance body have zero columns, so
    /// each is a direction of its own.
    fn null_basis(&mut self, ws: &VirtualData) -> usize {
        let b = ws.reference_body();
        // Metres and radians side by side: the linear rows are divided by
        // the chain's reach so that both kinds of entries are about 1.
        let reach = (0..=b)
            .map(|i| ws.joint_motion(i).1.norm())
            .fold(0.0, f64::max);
        let scale = if reach > 0.0 { 1.0 / reach } else { 1.0 };
        self.load_jacobian(ws, b, scale);
        let rank = self.orthonormal_rows();
        self.rank = rank;
        self.scale = scale;
        self.complete_basis(rank)
    }

    /// The compliance frame's Jacobian into `a` (6 x n, row major), the
    /// linear rows multiplied by `scale`; zero past the reference body `b`.
    fn load_jacobian(&mut self, ws: &VirtualData, b: usize, scale: f64) {
        let n = self.n;
        let a = &mut self.a[..6 * n];
        for c in 0..n {
            let s = ws.joint_motion(c).0;
            for r in 0..6 {
                a[r * n + c] = if c > b {
                    0.0
                } else if r < 3 {
                    s[r] * scale
                } else {
                    s[r]
                };
            }
        }
    }

    /// The rows of `a` made orthonormal (Gram-Schmidt) and packed at the
    /// top; returns how many there are (the rank).
    fn orthonormal_rows(&mut self) -> usize {
        let n = self.n;
        let a = &mut self.a[..6 * n];
        // The rows, orthonormal, packed at the top.
        let mut rank = 0;
        self.coef = [0.0; 36];
        self.conditioning = 1.0;
        for r in 0..6 {
            let (done, rest) = a.split_at_mut(r * n);
            let row = &mut rest[..n];
            let before = dot(row, row);
            for k in 0..rank {
                let u = &done[k * n..(k + 1) * n];
                let along = dot(u, row);
                self.coef[6 * r + k] = along;
                for (x, u) in row.iter_mut().zip(u) {
                    *x -= along * u;
                }
            }
            let left = dot(row, row);
            // What is left of a row within the rank tolerance of what it
            // was is rounding (NaN never counts).
            if left > RANK_TOLERANCE * RANK_TOLERANCE * before && left > 0.0 {
                let norm = left.sqrt();
                self.coef[6 * r + rank] = norm;
                self.conditioning = self.conditioning.min((left / before).sqrt());
                let inv = 1.0 / norm;
                for x in row.iter_mut() {
                    *x *= inv;
                }
                // Packed: over the first dependent row before it, if any.
                if rank < r {
                    a.copy_within(r * n..(r + 1) * n, rank * n);
                }
                rank += 1;
            }
        }
        rank
    }

    /// An orthonormal basis of the complement of the `rank` rows of `a`,
    /// into `z`; returns its dimension.
    fn complete_basis(&mut self, rank: usize) -> usize {
        let n = self.n;
        let a = &self.a[..6 * n];
        let m = n - rank;
        // z_k: the longest remaining image of a joint axis under 1 - U^T U,
        // orthogonal to the z's before it.
        let (u, _) = a.split_at(rank * n);
        for k in 0..m {
            let (chosen, rest) = self.z.split_at_mut(k * n);
            let zk = &mut rest[..n];
            let mut best = (-1.0, 0);
            for j in 0..n {
                // |P e_j - sum z_l (z_l . P e_j)|^2 = P_jj - sum z_lj^2, as
                // P e_j is orthogonal to U and z_l = P z_l.
                let mut norm2 = 1.0;
                for r in 0..rank {
                    norm2 -= u[r * n + j] * u[r * n + j];
                }
                for l in 0..k {
                    norm2 -= chosen[l * n + j] * chosen[l * n + j];
                }
                if norm2 > best.0 {
                    best = (norm2, j);
                }
            }
            let j = best.1;
            zk.fill(0.0);
            zk[j] = 1.0;
            for r in 0..rank {
                let w = u[r * n + j];
                for (z, x) in zk.iter_mut().zip(&u[r * n..(r + 1) * n]) {
                    *z -= w * x;
                }
            }
            for l in 0..k {
                let w = chosen[l * n + j];
                for (z, x) in zk.iter_mut().zip(&chosen[l * n..(l + 1) * n]) {
                    *z -= w * x;
                }
            }
            let norm = dot(zk, zk).sqrt();
            for z in zk.iter_mut() {
                *z /= norm;
            }
        }
        m
    }

    /// The bodies' motion along each basis vector: spatial velocities summed
    /// from the base, then the velocity of each body's origin.
    fn body_motions(&mut self, ws: &VirtualData, m: usize) {
        let n = self.n;
        for k in 0..m {
            let zk = &self.z[k * n..(k + 1) * n];
            let (mut v, mut w) = (Vec3::zeros(), Vec3::zeros());
            for i in 0..n {
                let (s, p) = ws.joint_motion(i);
                v += Vec3::new(s[0], s[1], s[2]) * zk[i];
                w += Vec3::new(s[3], s[4], s[5]) * zk[i];
                self.point_velocity[k * n + i] = v + w.cross(p);
                self.angular_velocity[k * n + i] = w;
            }
        }
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Solves `G x = rhs` in place for a symmetric positive definite `G` (m x m,
/// row major, lower triangle read) by Cholesky; false if it is not.
pub(crate) fn cholesky_solve(g: &mut [f64], rhs: &mut [f64], m: usize) -> bool {
    for i in 0..m {
        for j in 0..=i {
            let mut s = g[i * m + j];
            for k in 0..j {
                s -= g[i * m + k] * g[j * m + k];
            }
            if i == j {
                if s.is_nan() || s <= 0.0 {
                    return false;
                }
                g[i * m + i] = s.sqrt();
            } else {
                g[i * m + j] = s / g[j * m + j];
            }
        }
    }
    for i in 0..m {
        let mut s = rhs[i];
        for k in 0..i {
            s -= g[i * m + k] * rhs[k];
        }
        rhs[i] = s / g[i * m + i];
    }
    for i in (0..m).rev() {
        let mut s = rhs[i];
        for k in i + 1..m {
            s -= g[k * m + i] * rhs[k];
        }
        rhs[i] = s / g[i * m + i];
    }
    true
}
