//! # fdcc: Forward Dynamics Compliance Control
//!
//! The engine of Scherzinger et al., "Forward Dynamics Compliance Control"
//! (IROS 2017): a virtual model of a manipulator (its exact kinematics from
//! URDF, nearly massless links, one chosen end-effector inertia, no gravity)
//! is pushed by the sum of a virtual spring, damper and inertia (impedance),
//! the measured sensor wrench (admittance) and a target wrench (force
//! control); its forward dynamics, integrated twice, are the joint position
//! commands of a position-controlled robot. No inverse kinematics anywhere.
//!
//! Layout (Pinocchio's Model/Data split): a [`Model`] is the constant chain
//! built by [`Model::from_urdf`]; a [`Data`] holds every buffer; the
//! algorithms [`forward_kinematics`], [`jacobian`], [`rnea`], [`crba`] and
//! [`aba`] are functions of `(&Model, &mut Data, inputs)` and never allocate.
//! [`Controller`] is the complete FDCC loop with [`Params`].
//!
//! Conventions: SI units; 6-vectors linear first (`[fx fy fz tx ty tz]`,
//! `[vx vy vz wx wy wz]`); Jacobians 6 x n in the base frame with the
//! reference point at the frame origin; rotation errors as the log map of
//! `R_desired R_current^T` in the base frame.
//!
//! ```
//! use fdcc::{Controller, Model, Params};
//! let urdf = include_str!("../../../robots/ur10.urdf");
//! let model = Model::from_urdf(urdf, "base_link", "tcp").unwrap();
//! let mut ctrl = Controller::new(&model, "tcp", "sensor_link", &Params::default()).unwrap();
//! let q = [0.0, -1.2, 1.5, -1.9, -1.57, 0.0];
//! ctrl.reset(&q).unwrap();
//! // A 10 N push along +x for one 8 ms cycle of a UR10.
//! ctrl.update(&q, &[10.0, 0.0, 0.0, 0.0, 0.0, 0.0], 0.008).unwrap();
//! assert_eq!(ctrl.q_command().len(), 6);
//! ```
#![forbid(unsafe_code)]

pub mod binding;
mod controller;
mod data;
mod dynamics;
mod error;
mod joint_kind;
mod kinematics;
mod model;
pub mod params;
pub mod spatial;
pub mod tool_identification;
mod trig;
mod urdf;
mod virtual_dynamics;
mod virtual_model;

pub use controller::{
    Controller, ControllerState, MAX_TARGET_SPEED, MAX_TARGET_TURN_RATE, StabilizerState, TCP_FRAME,
};
pub use data::Data;
pub use dynamics::{ExternalWrench, aba, crba, rnea};
pub use error::{Error, JointName, PositionFault, Result, VelocityFault};
pub use joint_kind::JointKind;
pub use kinematics::{forward_kinematics, frame_pose, jacobian};
pub use model::{Frame, FrameId, Joint, Model};
pub use params::{ParamInfo, ParamKind, Params};
pub use spatial::Transform;
pub use tool_identification::{ToolEstimate, identify_tool};
pub use virtual_model::{LINK_GYRATION_RADIUS, VirtualModel};
