//! The stabilizer's stiffness estimate along one axis (`stabilizer.rs`):
//! the sums of the least squares of the force's change on the measured
//! motion, over the updates in contact from start to end only, and the
//! work the environment did on the tool since the touch, which tells a
//! passive one (a surface) from an active one (a hand, a push).

use super::finite::larger;

/// The environment is active along an axis once it did the work of its
/// noise over this travel (m or rad) on the tool.
const ACTIVE_TRAVEL: f64 = 1e-4;

/// Motion beyond this many motion floors in an update is new information
/// on the contact's stiffness.
const MOVING: f64 = 10.0;

/// One axis of one update.
pub(crate) struct Axis {
    /// The force (or torque) now, whether it and the last update's are
    /// above the noise, its change since the last update (less the noise),
    /// the measured motion, the noise and the motion floor.
    pub(crate) force: f64,
    pub(crate) in_contact: bool,
    pub(crate) was_in_contact: bool,
    pub(crate) change: f64,
    pub(crate) motion: f64,
    pub(crate) previous_motion: f64,
    pub(crate) noise: f64,
    pub(crate) floor: f64,
}

/// A stiffness estimate's sums, `sum df dx` and `sum dx^2` (fading), and
/// the environment's work on the tool since the touch and the most it took.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Regression {
    fx: f64,
    xx: f64,
    work: f64,
    took: f64,
}

impl Axis {
    /// Whether the measured motion along the axis says something new.
    #[inline(always)]
    pub(crate) fn moving(&self) -> bool {
        self.motion.abs() > MOVING * self.floor
    }

    /// Whether the axis steps into contact in this update, moving into it
    /// (a force that appears at rest, a sensor's spike or a push, is no
    /// surface).
    #[inline(always)]
    pub(crate) fn steps_in(&self) -> bool {
        let entering = self.force * self.motion < 0.0 && self.moving();
        self.in_contact && !self.was_in_contact && entering
    }
}

impl Regression {
    /// One update of axis `a` with the motion `dx` it is paired with, the
    /// sums faded by `window`; whether the environment is active along it
    /// (does work on the tool).
    #[inline(always)]
    pub(crate) fn add(&mut self, a: &Axis, dx: f64, window: f64) -> bool {
        let in_contact = a.in_contact;
        self.fx *= window;
        self.xx *= window;
        if in_contact && a.was_in_contact {
            self.fx += a.change * dx;
            self.xx += dx * dx;
        }
        // The work the environment did on the tool since the touch: a
        // passive one (a surface, a tool's inertia) gives back no more than
        // it took, `sum f dx <= 0` (the force at the end of each step); a
        // hand or a push that moves the tool does work. Only work on both
        // pairings counts.
        self.work = match (in_contact, a.was_in_contact) {
            (true, true) => self.work + a.force * dx,
            // The step into contact: the surface took the tool's work.
            (true, false) => a.force * dx,
            (false, _) => 0.0,
        };
        self.took = if in_contact {
            larger(self.took, -self.work)
        } else {
            0.0
        };
        // What a sensor's noise and a tool's inertia (compensated from an
        // estimate) can make of it: a little, and a share of what the
        // contact took.
        self.work > a.noise * ACTIVE_TRAVEL + 0.5 * self.took
    }

    /// The larger of `estimate` and this pairing's lower confidence bound
    /// on the stiffness (two standard errors for a force noise of `noise`
    /// per sample): force noise on little motion (a push at rest, a hand's
    /// tremor) is no stiffness.
    #[inline(always)]
    pub(crate) fn bound(&self, a: &Axis, estimate: f64) -> f64 {
        if self.fx < 0.0 {
            let spread = self.xx + a.floor * a.floor;
            larger(estimate, -self.fx / spread - 2.0 * a.noise / spread.sqrt())
        } else {
            estimate
        }
    }
}
