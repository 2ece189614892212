//! Step 8 of the controller (docs/architecture.md, "The step"): the
//! semi-implicit Euler integration of the virtual joints under their
//! velocity, acceleration and position limits, written once for every path
//! through the step. The position limits act as a braking curve: a joint
//! slows down in time to reach its limit at rest (`JointLimits::can_stop`).
//! This is what the no-jump rule rests on.

use crate::controller::cartesian_limits::CartesianLimits;
use crate::model::{Joint, JointKind};
use crate::params::Params;
use crate::virtual_dynamics::VirtualData;

/// The limits step 8 applies to one joint: the URDF's, capped by the
/// parameters.
#[derive(Clone, Copy, Debug)]
pub(crate) struct JointLimits {
    /// Measured positions beyond these (the position limits widened by
    /// `joint_limit_tolerance`) cannot be true.
    pub(crate) accept_lower: f64,
    pub(crate) accept_upper: f64,
    /// The distance it takes to stop from the velocity limit at the
    /// acceleration limit (infinite without a velocity limit).
    stop_distance: f64,
    /// Positions at or beyond these may need the braking curve within an
    /// update (see [`JointLimits::set_band`]).
    pub(crate) near_lower: f64,
    pub(crate) near_upper: f64,
    pub(crate) acceleration: f64,
    /// `1 / acceleration` and half of it; 0 for no acceleration limit.
    pub(crate) inv_acceleration: f64,
    half_inv_acceleration: f64,
    pub(crate) velocity: f64,
    pub(crate) lower: f64,
    pub(crate) upper: f64,
    /// A revolute joint without position limits: its angle is taken modulo
    /// a turn where that matters (the posture spring).
    wraps: bool,
}

impl JointLimits {
    pub(crate) fn new(joint: &Joint, p: &Params) -> Self {
        let acceleration = joint.max_acceleration.min(p.max_joint_acceleration);
        let velocity = joint.max_velocity.min(p.max_joint_velocity);
        let half_inv_acceleration = 0.5 / acceleration;
        Self {
            // As Model::check_positions computes them.
            accept_lower: joint.lower - p.joint_limit_tolerance,
            accept_upper: joint.upper + p.joint_limit_tolerance,
            stop_distance: if velocity.is_finite() {
                velocity * velocity * half_inv_acceleration
            } else {
                f64::INFINITY
            },
            // Set for the update's span by `Controller::survey`.
            near_lower: f64::INFINITY,
            near_upper: f64::NEG_INFINITY,
            acceleration,
            inv_acceleration: 1.0 / acceleration,
            half_inv_acceleration,
            velocity,
            lower: joint.lower,
            upper: joint.upper,
            wraps: joint.kind == JointKind::Revolute && !joint.has_position_limits(),
        }
    }

    /// `q - rest`, the shorter way round on a joint that [`wraps`](Self).
    #[inline]
    pub(crate) fn posture_error(&self, q: f64, rest: f64) -> f64 {
        let e = q - rest;
        if self.wraps {
            let turn = std::f64::consts::TAU;
            e - turn * (e / turn).round()
        } else {
            e
        }
    }

    /// The positions from which the joint can come within braking distance
    /// of a limit in `span`: within `reach = velocity * span +
    /// stop_distance` of it (everywhere with no velocity limit, nowhere
    /// without a position limit).
    pub(crate) fn set_band(&mut self, span: f64) {
        let reach = self.velocity * span + self.stop_distance;
        let (lower, upper) = (self.lower + reach, self.upper - reach);
        // -inf + inf: no position limit, so never near it.
        self.near_lower = if lower.is_nan() {
            f64::NEG_INFINITY
        } else {
            lower
        };
        self.near_upper = if upper.is_nan() { f64::INFINITY } else { upper };
    }

    /// Whether a measured position can be true (NaN cannot).
    #[inline]
    pub(crate) fn accepts(&self, m: f64) -> bool {
        m >= self.accept_lower && m <= self.accept_upper
    }

    /// Whether a joint that is at `q` with velocity `v` at the end of a step
    /// can still stop before the position limit ahead without braking
    /// harder than its acceleration limit: `v^2 / (2 a) <= room`.
    ///
    /// Braking in semi-implicit Euler steps of any lengths (the velocity
    /// first, then the position with the new velocity) covers a right
    /// Riemann sum of the falling speed, never more than the continuous
    /// `v^2 / (2 a)`. So a step that moves at `v` for `dt` may end where this
    /// holds, `v^2 / (2 a) + v dt <= room` ([`JointLimits::brake`]),
    /// and from there braking at `a` satisfies it again for every next step
    /// length: the set is invariant, the joint reaches its limit at rest and
    /// never needs more than its acceleration limit to stop. Outside its
    /// limits the room is zero: it may stand or move back in, never further
    /// out.
    #[inline]
    pub(crate) fn can_stop(&self, q: f64, v: f64) -> bool {
        let (room, speed) = self.room(q, v);
        speed * speed * self.half_inv_acceleration <= room
    }

    /// The distance to the limit the joint moves towards (0 outside), and
    /// its speed.
    #[inline]
    fn room(&self, q: f64, v: f64) -> (f64, f64) {
        let (room, speed) = if v >= 0.0 {
            (self.upper - q, v)
        } else {
            (q - self.lower, -v)
        };
        (if room > 0.0 { room } else { 0.0 }, speed)
    }

    /// `v` limited to the fastest speed a step of `dt` may move at and still
    /// end where the joint can stop ([`JointLimits::can_stop`]): while
    /// `s dt + s^2 / (2 a) <= room` it is unchanged, else the speed is that
    /// equation's root, in the form without cancellation (`room / dt`
    /// without an acceleration limit). NaN stays NaN.
    #[inline]
    fn brake(&self, q: f64, v: f64, dt: f64) -> f64 {
        let (room, speed) = self.room(q, v);
        if speed * (speed * self.half_inv_acceleration + dt) > room {
            let s = 2.0 * room / (dt + (dt * dt + 2.0 * room * self.inv_acceleration).sqrt());
            if v >= 0.0 { s } else { -s }
        } else {
            v
        }
    }

    /// The velocity at the end of a step of `dt` from `(q, qd)` with the
    /// acceleration `qdd`: the acceleration within its limit, the velocity
    /// within its limit, and (`NEAR`) on the braking curve.
    #[inline(always)]
    fn velocity_after<const NEAR: bool>(&self, q: f64, qd: f64, qdd: f64, dt: f64) -> f64 {
        let v = within(qd + within(qdd, self.acceleration) * dt, self.velocity);
        if NEAR { self.brake(q, v, dt) } else { v }
    }

    /// The slowest velocity a step of `dt` from `(q, qd)` may end at: the
    /// one nearest zero within the acceleration limit, then the velocity
    /// limit and (`NEAR`) the braking curve.
    #[inline(always)]
    fn slowest_velocity<const NEAR: bool>(&self, q: f64, qd: f64, dt: f64) -> f64 {
        let reach = self.acceleration * dt;
        let v = within(between(0.0, qd - reach, qd + reach), self.velocity);
        if NEAR { self.brake(q, v, dt) } else { v }
    }

    /// The position after a step of `dt` at `v`. Near a limit (`NEAR`),
    /// rounding aside the curve keeps it inside; outside the limits it
    /// never goes further out than `q` already is.
    #[inline(always)]
    fn position_after<const NEAR: bool>(&self, q: f64, v: f64, dt: f64) -> f64 {
        if NEAR {
            let lower = if q < self.lower { q } else { self.lower };
            let upper = if q > self.upper { q } else { self.upper };
            between(q + v * dt, lower, upper)
        } else {
            q + v * dt
        }
    }
}

/// The compliance frame's speed limit as step 8 applies it: the limit, the
/// kinematics the twist of a joint velocity is taken from, and the buffers
/// for the step's velocities and the slowest ones the joints allow.
pub(crate) struct SpeedCap<'a> {
    pub(crate) limits: &'a CartesianLimits,
    pub(crate) ws: &'a VirtualData,
    pub(crate) v_next: &'a mut [f64],
    pub(crate) v_braked: &'a mut [f64],
}

/// Step 8: one semi-implicit Euler step of `dt` of the virtual joints `(q,
/// qd)` with the accelerations `qdd`, within each joint's limits. `NEAR`:
/// some joint may come within braking distance of a position limit in this
/// update (else the braking curve holds without being checked).
///
/// With a speed cap the velocities are moved from the joint limits' towards
/// the slowest ones they allow, as far as it takes: both ends of that
/// segment keep the joint limits (and the workspace box: neither moves the
/// frame further out of it). With no acceleration limit the slowest
/// velocities are zero and this scales the joint velocities, so the path
/// keeps its direction.
#[inline(always)]
pub(crate) fn integrate<const NEAR: bool>(
    limits: &[JointLimits],
    q: &mut [f64],
    qd: &mut [f64],
    qdd: &[f64],
    dt: f64,
    speed: Option<SpeedCap<'_>>,
) {
    let Some(cap) = speed else {
        for ((lim, qdd), (q, qd)) in limits.iter().zip(qdd).zip(q.iter_mut().zip(qd.iter_mut())) {
            let v = lim.velocity_after::<NEAR>(*q, *qd, *qdd, dt);
            *q = lim.position_after::<NEAR>(*q, v, dt);
            *qd = v;
        }
        return;
    };
    let joints = limits.iter().zip(q.iter().zip(qd.iter()));
    for ((lim, (q, qd)), (v, qdd)) in joints.zip(cap.v_next.iter_mut().zip(qdd)) {
        *v = lim.velocity_after::<NEAR>(*q, *qd, *qdd, dt);
    }
    let from = cap.ws.reference_twist_of(cap.v_next);
    let mut t = 0.0;
    if cap.limits.too_fast(&from) {
        let joints = limits.iter().zip(q.iter().zip(qd.iter()));
        for ((lim, (q, qd)), b) in joints.zip(cap.v_braked.iter_mut()) {
            *b = lim.slowest_velocity::<NEAR>(*q, *qd, dt);
        }
        let to = cap.ws.reference_twist_of(cap.v_braked);
        t = cap.limits.speed_fraction(&from, &to);
    }
    let joints = limits.iter().zip(q.iter_mut().zip(qd.iter_mut()));
    for ((lim, (q, qd)), (v, b)) in joints.zip(cap.v_next.iter().zip(cap.v_braked.iter())) {
        let v = if t > 0.0 { v + t * (b - v) } else { *v };
        *q = lim.position_after::<NEAR>(*q, v, dt);
        *qd = v;
    }
}

/// `x` limited to `[-limit, limit]` (`limit >= 0`); NaN stays NaN, so the
/// update's finiteness check still sees it (`f64::clamp` would too, but
/// checks its bounds on every call, and `min`/`max` would drop the NaN).
#[inline]
pub(crate) fn within(x: f64, limit: f64) -> f64 {
    if x > limit {
        limit
    } else if x < -limit {
        -limit
    } else {
        x
    }
}

/// `x` limited to `[lo, hi]` (`lo <= hi`); NaN stays NaN, as in [`within`].
#[inline]
pub(crate) fn between(x: f64, lo: f64, hi: f64) -> f64 {
    if x > hi {
        hi
    } else if x < lo {
        lo
    } else {
        x
    }
}
