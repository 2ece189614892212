//! The first impact (docs/contact.md, "The first impact"): at the step
//! into a stiff contact the stabilizer takes back a share of the motion
//! commanded before the touch but not yet made.

use super::finite::smaller;
use super::regression::Axis;

/// The share of the motion committed before a touch that the step into a
/// stiff contact takes back (at a damping scale far above 1; see
/// [`retraction`]). Swept on `fdcc stability`'s maps (docs/contact.md,
/// "The first impact"): at 0.5 the 5 ms lag robot's first peaks on 3e6
/// and 1e7 N/m are 20 % higher than without the stabilizer; at 0.8 presses
/// behind 2 and 3 cycles of dead time lose the contact (262 of 288 settle,
/// 272 at 0.65).
pub(crate) const RETRACT_SHARE: f64 = 0.65;

/// At the step into a contact, the force that takes back a share of the
/// motion commanded before the touch but not yet made, within this update
/// (the first impact: docs/contact.md).
///
/// The committed motion is the gap between the command and the measured
/// pose (beyond the servo's deflection at rest), into the surface; no more
/// than the predictor's `L v` (`lag_motion`), since a compliant servo's
/// deflection under the impact's force is in the gap too. The predictor
/// alone, taken as a force through the raised damping, turns the command
/// back only slowly: behind a lag the arm then goes on into a stiff
/// surface by the whole committed motion, and the first peak is higher
/// than without the stabilizer, whose user's damping retreats at once.
///
/// The virtual model, damped at `scale d` along the axis, moves by
/// `F T / (scale d)` under a force `F` held for the update's `T` (its mass
/// settles within a small part of `T` at that damping). `rate` is
/// `RETRACT_SHARE (scale - 1) d / T`, so the command moves back by
/// `RETRACT_SHARE (1 - 1 / scale)` of the committed motion: nothing where
/// the contact needs no more than the user's damping, nearly
/// `RETRACT_SHARE` of it on a stiff surface. Only where the committed
/// motion would more than double the force already felt (`k_loop` the
/// loop's stiffness): a soft contact, or one whose force arrived with the
/// push (MuJoCo's, through its impedance), has little to take back. The
/// force passes through the sensor wrench into the step, so step 8's
/// limits hold the command to the no-jump rule.
#[inline]
pub(crate) fn retraction(a: &Axis, gap: f64, lag_motion: f64, k_loop: f64, rate: f64) -> f64 {
    let committed = smaller(gap.abs(), lag_motion.abs());
    if gap * a.force < 0.0 && k_loop * committed > a.force.abs() {
        -rate * committed.copysign(gap)
    } else {
        0.0
    }
}
