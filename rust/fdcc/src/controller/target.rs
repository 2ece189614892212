//! What the controller is asked to do: the target pose `x_d` (eq. 2), the
//! target wrench `F_d` (force control, eqs. 8-12), and the target twist of
//! teleoperation with its dead-man.

use crate::error::{Error, Result, check_finite};
use crate::spatial::{Mat3, Transform, Vec6, ang, axis_angle, lin};

/// The fastest target twist [`crate::Controller::set_target_twist`] accepts
/// (m/s): faster is not a tool motion but a mistake (a unit, a scale).
pub const MAX_TARGET_SPEED: f64 = 10.0;
/// The fastest target turn rate it accepts (rad/s).
pub const MAX_TARGET_TURN_RATE: f64 = 10.0;

/// The targets of the compliance frame, base frame unless said otherwise.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Target {
    pub(crate) pose: Transform,
    /// `[f; m]` in the compliance frame with `hand_frame_control`, else in
    /// the base frame.
    pub(crate) wrench: Vec6,
    /// The target twist (`[v; w]`, base axes, or the target's own axes with
    /// `in_compliance_frame`), and for how much more of the updates' time
    /// it moves the target (s; the dead-man).
    twist: Vec6,
    in_compliance_frame: bool,
    pub(crate) twist_left: f64,
}

impl Default for Target {
    fn default() -> Self {
        Self {
            pose: Transform::identity(),
            wrench: Vec6::zeros(),
            twist: Vec6::zeros(),
            in_compliance_frame: false,
            twist_left: 0.0,
        }
    }
}

impl Target {
    /// Holds still at `pose`: no wrench, no twist.
    pub(crate) fn hold(&mut self, pose: Transform) {
        self.pose = pose;
        self.wrench = Vec6::zeros();
        self.twist_left = 0.0;
    }

    /// Sets the pose if it is finite and a proper rotation.
    pub(crate) fn set_pose(&mut self, pose: &Transform) -> Result<()> {
        check_finite("target position", pose.pos.as_slice())?;
        check_finite("target orientation", pose.rot.as_slice())?;
        let r = &pose.rot;
        let orthonormal =
            (r.transpose() * r - Mat3::identity()).norm() < 1e-6 && r.determinant() > 0.0;
        if !orthonormal {
            return Err(Error::NonFinite {
                what: "target orientation (not a rotation)",
            });
        }
        self.pose = *pose;
        Ok(())
    }

    /// Sets the twist, to move the target for `timeout` of the updates'
    /// time; rejects NaN, infinity and speeds above the maxima.
    pub(crate) fn set_twist(
        &mut self,
        twist: &[f64; 6],
        in_compliance_frame: bool,
        timeout: f64,
    ) -> Result<()> {
        check_finite("target twist", twist)?;
        let t = Vec6::from(*twist);
        if lin(&t).norm() > MAX_TARGET_SPEED {
            return Err(Error::InvalidParameter {
                field: "target twist",
                index: Some(0),
                reason: "linear speed above 10 m/s",
            });
        }
        if ang(&t).norm() > MAX_TARGET_TURN_RATE {
            return Err(Error::InvalidParameter {
                field: "target twist",
                index: Some(3),
                reason: "angular speed above 10 rad/s",
            });
        }
        self.twist = t;
        self.in_compliance_frame = in_compliance_frame;
        self.twist_left = timeout;
        Ok(())
    }

    /// Whether the twist still moves the target.
    #[inline]
    pub(crate) fn moving(&self) -> bool {
        self.twist_left > 0.0
    }

    /// Moves the pose by the twist over `dt` of a step, or over what is
    /// left of the dead-man's time.
    pub(crate) fn advance(&mut self, dt: f64) {
        let t = dt.min(self.twist_left);
        self.twist_left -= t;
        let (mut v, mut w) = (lin(&self.twist), ang(&self.twist));
        if self.in_compliance_frame {
            v = self.pose.rot * v;
            w = self.pose.rot * w;
        }
        self.pose.pos += v * t;
        let angle = w.norm() * t;
        if angle > 0.0 {
            self.pose.rot = axis_angle(&(w / w.norm()), angle) * self.pose.rot;
        }
    }
}
