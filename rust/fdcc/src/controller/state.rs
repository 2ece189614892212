//! What the controller shows of a step: the wrenches of Fig. 4, kept in
//! compliance axes by the step and rotated into the base frame only when
//! [`crate::Controller::state`] asks.

use crate::controller::constants::StepConstants;
use crate::spatial::{Mat3, Transform, Vec6, ang, join, lin, rotate6};

/// What the controller exposes after each update, all of the compliance
/// frame, in the base frame, 6-vectors linear first.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControllerState {
    /// Virtual pose of the compliance frame.
    pub pose: Transform,
    /// Twist of the compliance frame (m/s, rad/s; linear velocity of its origin).
    pub twist: Vec6,
    /// Classical acceleration of the compliance frame from the last step.
    pub acceleration: Vec6,
    /// Net wrench `F_net` of eq. 8 at the compliance point (N, N m).
    pub net_wrench: Vec6,
    /// Spring wrench `F_sp` (eq. 2; reduced by eq. 9 with exact force control).
    pub spring_wrench: Vec6,
    /// Damper wrench `F_da` (eq. 3).
    pub damper_wrench: Vec6,
    /// Inertia wrench `F_in` (eq. 4).
    pub inertia_wrench: Vec6,
    /// Sensor wrench `F_s` at the compliance point, bias and tool weight removed.
    pub sensor_wrench: Vec6,
    /// Target wrench `F_d` in base coordinates.
    pub target_wrench: Vec6,
    /// Wrench applied to the virtual model, the PD output `F_c` of eq. 13.
    pub control_wrench: Vec6,
}

impl Default for ControllerState {
    fn default() -> Self {
        Self {
            pose: Transform::identity(),
            twist: Vec6::zeros(),
            acceleration: Vec6::zeros(),
            net_wrench: Vec6::zeros(),
            spring_wrench: Vec6::zeros(),
            damper_wrench: Vec6::zeros(),
            inertia_wrench: Vec6::zeros(),
            sensor_wrench: Vec6::zeros(),
            target_wrench: Vec6::zeros(),
            control_wrench: Vec6::zeros(),
        }
    }
}

/// What one step formed, in compliance axes, and the rotation into them
/// from the base frame it was formed with; the wrenches of Fig. 4 follow from it and the
/// step's constants.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct StepRecord {
    /// R^T: base axes to compliance axes.
    pub(crate) to_compliance: Mat3,
    /// Classical and spatial acceleration of the compliance frame.
    pub(crate) acceleration: Vec6,
    pub(crate) spatial: Vec6,
    pub(crate) spring: Vec6,
    /// The damper's explicit part, `-D xd`.
    pub(crate) damper_explicit: Vec6,
    pub(crate) sensor: Vec6,
    pub(crate) target: Vec6,
    /// The control wrench without its implicit part (which acts through the
    /// end effector's inertia).
    pub(crate) control: Vec6,
}

impl StepRecord {
    /// The state for the compliance frame's `pose` and its `twist` (base
    /// axes), with the step's constants `k`. The implicit wrenches of the
    /// PD stage follow from the acceleration the step produced: `(I + dt K)
    /// xdd`, and the end-effector inertia's share.
    pub(crate) fn state(&self, k: &StepConstants, pose: Transform, twist: Vec6) -> ControllerState {
        let w = self;
        let r = &w.to_compliance.transpose();
        let implicit = k.ee_c.times(&w.acceleration);
        let inertia = -join(
            &(lin(&w.acceleration) * k.ee.mass),
            &(k.ee.rot_inertia * ang(&w.acceleration)),
        );
        let explicit = w.sensor + w.target + w.spring + w.damper_explicit;
        ControllerState {
            twist,
            pose,
            acceleration: rotate6(r, &w.acceleration),
            net_wrench: rotate6(r, &(explicit - implicit)),
            spring_wrench: rotate6(r, &w.spring),
            damper_wrench: rotate6(r, &(w.damper_explicit - implicit - inertia)),
            inertia_wrench: rotate6(r, &inertia),
            sensor_wrench: rotate6(r, &w.sensor),
            target_wrench: rotate6(r, &w.target),
            control_wrench: rotate6(r, &(w.control - k.implicit_c.times(&w.spatial))),
        }
    }
}
