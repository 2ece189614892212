//! What the step's PD controller (eq. 13) and its implicit inertia depend
//! on that changes only with the parameters and the step length: computed
//! once, kept while the step length stays within a tolerance.

use crate::params::Params;
use crate::spatial::{Mat3, Vec3, Vec6, ang, join, lin};
use crate::virtual_dynamics::EndEffector;
use crate::virtual_model::VirtualModel;

/// How far (relative) a step's length may differ from the one the step
/// constants were made for before they are made again.
pub(crate) const STEP_LENGTH_TOLERANCE: f64 = 0.02;

/// A 6x6 matrix that is block diagonal with a diagonal linear block, the
/// form of every inertia of step 6 in compliance axes.
#[derive(Clone, Copy, Debug)]
pub(crate) struct BlockDiagonal {
    pub(crate) lin: Vec3,
    pub(crate) ang: Mat3,
}

impl BlockDiagonal {
    #[inline]
    pub(crate) fn times(&self, v: &Vec6) -> Vec6 {
        join(&self.lin.component_mul(&lin(v)), &(self.ang * ang(v)))
    }
}

/// The matrices of step 6 that depend only on the parameters and the step
/// length, computed once instead of every step.
#[derive(Clone, Copy, Debug)]
pub(crate) struct StepConstants {
    /// The dt they were made for; NaN: stale.
    pub(crate) dt: f64,
    /// `I + dt K` in the compliance frame.
    pub(crate) ee_c: BlockDiagonal,
    /// `(k_p + k_d / dt) (I + dt K)`, compliance frame: the implicit inertia.
    pub(crate) implicit_c: BlockDiagonal,
    /// The end effector with the implicit inertia added to its acceleration.
    pub(crate) ee: EndEffector,
    /// Per-axis gains with the FZI error scale applied.
    pub(crate) kp: [f64; 6],
    pub(crate) kd: [f64; 6],
    pub(crate) kd_dt: [f64; 6],
    /// Whether any derivative gain is non-zero (else the D terms vanish).
    pub(crate) has_kd: bool,
    /// The damping `D` of eq. 3 per axis, with the stabilizer's scale
    /// (`damping_scale`) on it.
    pub(crate) damping: [f64; 6],
    pub(crate) damping_scale: [f64; 6],
}

impl StepConstants {
    pub(crate) fn stale() -> Self {
        let zero = BlockDiagonal {
            lin: Vec3::zeros(),
            ang: Mat3::zeros(),
        };
        Self {
            dt: f64::NAN,
            ee_c: zero,
            implicit_c: zero,
            ee: EndEffector::default(),
            kp: [0.0; 6],
            kd: [0.0; 6],
            kd_dt: [0.0; 6],
            has_kd: false,
            damping: [0.0; 6],
            damping_scale: [1.0; 6],
        }
    }

    pub(crate) fn new(p: &Params, vm: &VirtualModel, dt: f64, scale: &[f64; 6]) -> Self {
        let kp = p.pd_p.map(|g| g * p.error_scale);
        let kd = p.pd_d.map(|g| g * p.error_scale);
        let kd_dt = kd.map(|g| g / dt);
        let gain = |i: usize| kp[i] + kd_dt[i];
        let damping: [f64; 6] = std::array::from_fn(|i| p.damping[i] * scale[i]);
        let d = |i: usize| damping[i];
        // The end-effector inertia of eq. 7 plus the damper's implicit share.
        let ee_c = BlockDiagonal {
            lin: Vec3::repeat(p.end_effector_mass) + Vec3::new(d(0), d(1), d(2)) * dt,
            ang: p.inertia_matrix() + Mat3::from_diagonal(&Vec3::new(d(3), d(4), d(5))) * dt,
        };
        // diag(k_p + k_d / dt) ee_c: rows scaled by their gains.
        let implicit_c = BlockDiagonal {
            lin: ee_c
                .lin
                .component_mul(&Vec3::new(gain(0), gain(1), gain(2))),
            ang: Mat3::from_diagonal(&Vec3::new(gain(3), gain(4), gain(5))) * ee_c.ang,
        };
        Self {
            dt,
            ee_c,
            implicit_c,
            ee: vm.end_effector(implicit_c.lin, &implicit_c.ang),
            kp,
            kd,
            kd_dt,
            has_kd: kd.iter().any(|g| *g != 0.0),
            damping,
            damping_scale: *scale,
        }
    }
}

impl StepConstants {
    /// Made again if the parameters `changed` or the step length `dt` is
    /// no longer within [`STEP_LENGTH_TOLERANCE`] of the one they were
    /// made for. A host's period jitters, and with it the step length; the
    /// constants (about 600 instructions to make) carry dt only in the
    /// damper's implicit share and the D term, where that is a 2 % change
    /// of a small term. Written so that NaN (stale) rebuilds.
    #[inline]
    pub(crate) fn refresh(
        &mut self,
        p: &Params,
        vm: &VirtualModel,
        dt: f64,
        scale: &[f64; 6],
        changed: &mut bool,
    ) {
        let same_dt = (dt - self.dt).abs() <= STEP_LENGTH_TOLERANCE * self.dt;
        if *changed || !same_dt {
            *self = Self::new(p, vm, dt, scale);
            *changed = false;
        }
    }
}
