//! The hold after a lost sensor (docs/architecture.md, "A lost sensor").
//!
//! A force controller presses with its target wrench against what the
//! sensor reads; a compliance controller's spring may press too. Once the
//! readings can no longer be trusted (silent, NaN, frozen), going on would
//! push the target wrench unopposed into the part. The hold instead keeps
//! the tool where it is, pressing as it was:
//!
//! - the drives that were acting at the loss (the last good sensor wrench,
//!   the target wrench, the spring's pull) fade out together over
//!   `sensor_loss/fade_time`. In a steady press they cancel, so their sum
//!   stays zero and the tool does not move; in free motion the push fades
//!   instead of stopping at once;
//! - while they fade the hold's target follows the virtual model, so the
//!   spring pulls nowhere; once they are gone it stays where the model came
//!   to rest, and the spring holds the tool there;
//! - a target twist stops.
//!
//! The damper and the joint limits act as always, so the arm decelerates
//! within its limits and no command jumps. The hold ends at the first target
//! (pose, wrench or twist) set while the sensor is valid again: the user's
//! targets then act as before.

use super::{Controller, wrenches};
use crate::spatial::{Transform, Vec6};

impl Controller {
    /// The application's word on its force-torque sensor: `false` once its
    /// readings can no longer be trusted (silent, NaN, frozen), `true` once
    /// they can again. A loss starts a hold (docs/architecture.md, "A lost
    /// sensor"): the sensor and target wrenches are no longer applied (they
    /// and the spring's pull at the loss fade out together over
    /// `sensor_loss/fade_time`, so a steady press stays as it was), the
    /// target pose becomes where the virtual model comes to rest, and a
    /// target twist stops; every command still obeys the no-jump rule.
    /// While the sensor is invalid, [`Controller::update`] ignores the
    /// wrench it is given (a NaN too). The hold ends at the first target
    /// (pose, wrench or twist) set while the sensor is valid again.
    /// Real-time safe.
    pub fn set_sensor_valid(&mut self, valid: bool) {
        let pose = self.pose();
        let spring = self.spring_now();
        if self.loss.set_valid(valid, pose, spring) {
            self.target.twist_left = 0.0;
        }
    }

    /// The spring wrench (compliance axes) the next step would form at the
    /// virtual state as it is (capped, and without its part along the
    /// target wrench with exact force control), for the hold's start: after
    /// a reset or a re-sync it is zero, not the last step's.
    fn spring_now(&self) -> Vec6 {
        let p = &self.params;
        let mut spring = self.spring_to(&self.target.pose, true);
        if p.exact_force_control {
            let rt = &self.ws.base_in_reference().rot;
            let target =
                wrenches::target_in_compliance(&self.target.wrench, p.hand_frame_control, rt);
            spring = wrenches::exact_force(&spring, &target);
        }
        spring
    }

    /// Whether the controller holds because of a lost sensor (see
    /// [`Controller::set_sensor_valid`]).
    pub fn holding(&self) -> bool {
        self.loss.holding
    }

    /// While `muted`, the sensor's wrench does not act: stage 3 (and the
    /// stabilizer, which judges it) see zero, so the tool moves as a motion
    /// controller's would, whatever the reading, the tare and `tool/*`.
    /// The readings are still taken, so a tare takes the real one and the
    /// sensor's loss holds as always. For an application that measures with
    /// the sensor while it moves the tool (tool identification). Real-time
    /// safe.
    pub fn set_sensor_muted(&mut self, muted: bool) {
        self.sensor.muted = muted;
    }

    /// Whether the sensor is muted ([`Controller::set_sensor_muted`]).
    pub fn sensor_muted(&self) -> bool {
        self.sensor.muted
    }
}

/// The hold's state.
#[derive(Clone, Copy, Debug)]
pub(crate) struct SensorLoss {
    /// The application's word on its sensor.
    valid: bool,
    /// Holding: from the loss until a target is set with the sensor valid.
    pub(crate) holding: bool,
    /// The share of the drives at the loss still acting (1 at the loss, 0
    /// once faded).
    pub(crate) fade: f64,
    /// The hold's target pose of the compliance frame (base frame).
    pub(crate) pose: Transform,
    /// The spring wrench at the loss (compliance axes), faded with the
    /// rest.
    pub(crate) spring: Vec6,
}

impl Default for SensorLoss {
    fn default() -> Self {
        Self {
            valid: true,
            holding: false,
            fade: 0.0,
            pose: Transform::identity(),
            spring: Vec6::zeros(),
        }
    }
}

impl SensorLoss {
    /// The application's word: false starts the hold (from `pose`, with
    /// the spring wrench `spring` acting there), true lets the next target
    /// end it. Whether a hold started.
    pub(crate) fn set_valid(&mut self, valid: bool, pose: Transform, spring: Vec6) -> bool {
        let lost = self.valid && !valid;
        self.valid = valid;
        if lost && !self.holding {
            *self = Self {
                valid,
                holding: true,
                fade: 1.0,
                pose,
                spring,
            };
            return true;
        }
        false
    }

    /// Whether the sensor's readings are to be used.
    #[inline]
    pub(crate) fn valid(&self) -> bool {
        self.valid
    }

    /// A target was set: with the sensor valid, the hold ends.
    #[inline]
    pub(crate) fn target_set(&mut self) {
        if self.valid {
            self.holding = false;
        }
    }

    /// A reset or a re-sync to a pose at rest: nothing left to fade, the
    /// hold (if any) is there.
    pub(crate) fn rest_at(&mut self, pose: Transform) {
        self.fade = 0.0;
        self.pose = pose;
        self.spring = Vec6::zeros();
    }

    /// One internal step of `dt` with the fade time `fade_time` (0: at
    /// once): the share left after it.
    #[inline]
    pub(crate) fn advance(&mut self, dt: f64, fade_time: f64) {
        self.fade = if fade_time > 0.0 {
            (self.fade - dt / fade_time).max(0.0)
        } else {
            0.0
        };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_loss_holds_until_a_target_is_set_with_the_sensor_valid() {
        let mut s = SensorLoss::default();
        assert!(s.valid() && !s.holding);
        s.target_set();
        assert!(!s.holding, "no loss, no hold");
        assert!(s.set_valid(false, Transform::identity(), Vec6::repeat(1.0)));
        assert!(s.holding && !s.valid());
        assert_eq!(s.fade, 1.0);
        assert!(
            !s.set_valid(false, Transform::identity(), Vec6::zeros()),
            "once"
        );
        s.target_set();
        assert!(
            s.holding,
            "a target while the sensor is lost does not end it"
        );
        assert!(!s.set_valid(true, Transform::identity(), Vec6::zeros()));
        assert!(s.holding, "the sensor back alone does not end it");
        s.target_set();
        assert!(!s.holding);
    }

    #[test]
    fn the_drives_fade_linearly_and_at_once_without_a_fade_time() {
        let mut s = SensorLoss::default();
        s.set_valid(false, Transform::identity(), Vec6::zeros());
        s.advance(0.025, 0.1);
        assert!((s.fade - 0.75).abs() < 1e-15);
        for _ in 0..10 {
            s.advance(0.025, 0.1);
        }
        assert_eq!(s.fade, 0.0);
        let mut t = SensorLoss::default();
        t.set_valid(false, Transform::identity(), Vec6::zeros());
        t.advance(0.001, 0.0);
        assert_eq!(t.fade, 0.0);
    }
}
