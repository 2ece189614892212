//! The null-space posture spring within stage 7 of the step: the joint
//! damping of the null-space velocity left to it, and its acceleration
//! (computed by [`NullSpace`]) added to the step's, scaled as a whole where
//! a joint's limits bind.

use crate::controller::joint_limits::JointLimits;
use crate::controller::null_space::NullSpace;
use crate::error::Result;
use crate::model::Model;
use crate::spatial::Vec6;
use crate::virtual_dynamics::{PointMassLinks, VirtualData};

/// The rest posture and the spring's buffers.
#[derive(Clone, Debug)]
pub(crate) struct Posture {
    /// The rest posture, and whether the caller set it (else each reset and
    /// re-sync sets it to where the arm is).
    pub(crate) rest: Vec<f64>,
    pub(crate) is_set: bool,
    pub(crate) null_space: NullSpace,
    /// `q - rest` per joint, the shorter way round where a joint wraps.
    error: Vec<f64>,
    /// The joint velocities without their self-motion (the null-space part).
    range: Vec<f64>,
}

/// What the posture stage reads of the step.
pub(crate) struct PostureStep<'a> {
    pub(crate) links: &'a PointMassLinks,
    pub(crate) limits: &'a [JointLimits],
    /// The joints the kinematics are taken at, and the velocities.
    pub(crate) q: &'a [f64],
    pub(crate) qd: &'a [f64],
    pub(crate) stiffness: f64,
    pub(crate) damping: f64,
    pub(crate) dt: f64,
}

impl Posture {
    pub(crate) fn new(n: usize) -> Self {
        Self {
            rest: vec![0.0; n],
            is_set: false,
            null_space: NullSpace::new(n),
            error: vec![0.0; n],
            range: vec![0.0; n],
        }
    }

    /// Sets the rest posture (`Some`, checked against the position limits)
    /// or returns to the default (`None`: the virtual posture `q` now, and
    /// from then on the one of each reset or re-sync).
    pub(crate) fn set(&mut self, model: &Model, rest: Option<&[f64]>, q: &[f64]) -> Result<()> {
        match rest {
            Some(r) => {
                crate::error::check_input("posture", r, model.dof())?;
                model.check_positions("posture", r, 0.0)?;
                self.rest.copy_from_slice(r);
                self.is_set = true;
            }
            None => {
                self.rest.copy_from_slice(q);
                self.is_set = false;
            }
        }
        Ok(())
    }

    /// A reset or re-sync at `q`: the default rest posture follows it.
    pub(crate) fn hold_at(&mut self, q: &[f64]) {
        if !self.is_set {
            self.rest.copy_from_slice(q);
        }
    }

    /// Finds the null space at the kinematics in `ws`; whether the spring
    /// has one to act in this step.
    #[inline]
    pub(crate) fn prepare(&mut self, ws: &VirtualData) -> bool {
        self.null_space.prepare(ws) > 0
    }

    /// The joint velocities `qd` without their self-motion: what the
    /// virtual model's dynamics see while the spring is on (its velocity
    /// products and the joint damping; the spring damps the self-motion,
    /// projected, so that it does not push the tool). After
    /// [`Posture::prepare`].
    pub(crate) fn range_velocity(&mut self, qd: &[f64]) -> &[f64] {
        let null = self.null_space.null_velocity(qd);
        for ((r, v), vn) in self.range.iter_mut().zip(qd).zip(null) {
            *r = v - vn;
        }
        &self.range
    }

    /// The self-motion's own share of the joint accelerations, added to
    /// `ws.qdd` after a forward dynamics run without it: the path its
    /// curvature takes (see [`NullSpace::add_curvature`]). `dvp` is the
    /// compliance body's velocity-product acceleration with the self-motion
    /// minus the one without. Returns them.
    pub(crate) fn add_curvature(&mut self, ws: &mut VirtualData, dvp: &Vec6, dt: f64) -> &[f64] {
        self.null_space.add_curvature(ws, dvp, dt)
    }

    /// Adds the spring's acceleration (in the null space of the compliance
    /// frame's Jacobian: it adds nothing to the frame's) to `ws.qdd`, the
    /// step's accelerations after its forward dynamics. Scaled down as a
    /// whole where it would take a joint past its velocity or acceleration
    /// limit: step 8 would cut that joint alone, which moves the tool; a
    /// scaled null-space motion does not.
    pub(crate) fn accelerate(&mut self, ws: &mut VirtualData, s: &PostureStep<'_>) {
        let joints = self.error.iter_mut().zip(s.q).zip(&self.rest).zip(s.limits);
        for (((e, q), rest), lim) in joints {
            *e = lim.posture_error(*q, *rest);
        }
        let armature = s.damping * s.dt;
        let Some(posture) = self.null_space.posture_acceleration(
            ws,
            s.links,
            s.stiffness,
            s.damping,
            armature,
            s.dt,
            &self.error,
            s.qd,
        ) else {
            return;
        };
        let dt = s.dt;
        // The shares of the spring's acceleration that keep every joint
        // within its limits form an interval; a negative share (the spring's
        // null-space acceleration reversed for the step) slows the
        // self-motion, which a joint at its velocity limit needs to keep
        // following the self-motion's curved path (cut alone, it would move
        // the tool).
        let mut span = Share::WHOLE;
        let joints = s.limits.iter().zip(s.qd);
        for ((lim, qd), (qdd, extra)) in joints.zip(ws.qdd.iter().zip(posture)) {
            span.keep(qd + qdd * dt, extra * dt, lim.velocity);
            span.keep(*qdd, *extra, lim.acceleration);
        }
        let share = span.largest();
        for (qdd, extra) in ws.qdd.iter_mut().zip(posture) {
            *qdd += share * extra;
        }
    }
}

/// The shares `s` of the spring's acceleration allowed so far: an interval
/// within [-1, 1], empty when `lo > hi`.
#[derive(Clone, Copy)]
struct Share {
    lo: f64,
    hi: f64,
}

impl Share {
    const WHOLE: Self = Self { lo: -1.0, hi: 1.0 };

    /// Keeps the shares with `|base + s extra| <= limit`.
    #[inline]
    fn keep(&mut self, base: f64, extra: f64, limit: f64) {
        if extra == 0.0 {
            // Nothing the spring does changes this joint: step 8's limits
            // act on it as without the spring.
            return;
        }
        let (a, b) = ((-limit - base) / extra, (limit - base) / extra);
        let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
        self.lo = self.lo.max(lo);
        self.hi = self.hi.min(hi);
    }

    /// The largest allowed share, or 0 (the spring left out) if none is.
    #[inline]
    fn largest(&self) -> f64 {
        if self.lo <= self.hi { self.hi } else { 0.0 }
    }
}
