//! The virtual model of Section III (Fig. 6): the robot's exact kinematics
//! with every moving link nearly massless and one freely chosen inertia at
//! the compliance point, without gravity.

use crate::dynamics::{AbaInput, aba_after_fk};
use crate::error::{Error, Result, check_finite, check_input};
use crate::kinematics::fk_unchecked;
use crate::model::{Data, FrameId, Model};
use crate::params::Params;
use crate::spatial::{Mat3, Mat6, Transform, Vec3, Vec6, rigid_inertia};

/// Radius of gyration giving each link its negligible rotational inertia
/// `link_mass * r^2` (kg m^2): small enough not to matter (1e-6 kg m^2 for the
/// default 10 g), non-zero so every joint keeps a finite acceleration.
pub const LINK_GYRATION_RADIUS: f64 = 0.01;

/// Inertias of the virtual model of a chain, ready for forward dynamics.
#[derive(Clone, Debug, PartialEq)]
pub struct VirtualModel {
    inertias: Vec<Mat6>,
    body: usize,
    offset: Transform,
}

impl VirtualModel {
    /// The virtual model of `model` with its end-effector inertia at the origin
    /// of `compliance` (a chain frame after at least one moving joint).
    pub fn new(model: &Model, compliance: FrameId, params: &Params) -> Result<Self> {
        params.validate()?;
        let frame = model.frame(compliance);
        let Some(body) = frame.body else {
            return Err(Error::LinkNotOnChain {
                name: frame.name.clone(),
                role: "compliance link (it must come after a moving joint)",
            });
        };
        let mut vm = Self {
            inertias: vec![Mat6::zeros(); model.dof()],
            body,
            offset: frame.offset,
        };
        vm.set_params(params);
        Ok(vm)
    }

    /// Rebuilds the inertias from `params` (assumed valid). Never allocates.
    pub fn set_params(&mut self, params: &Params) {
        let link = params.link_mass;
        let link_rot = Mat3::identity() * (link * LINK_GYRATION_RADIUS * LINK_GYRATION_RADIUS);
        for inertia in &mut self.inertias {
            *inertia = rigid_inertia(link, &Vec3::zeros(), &link_rot);
        }
        // Eq. 7: mass m and inertia I at the compliance point, axes of the
        // compliance frame, expressed in the frame of the body carrying it.
        let r = self.offset.rot;
        let ee_rot = r * params.inertia_matrix() * r.transpose();
        self.inertias[self.body] +=
            rigid_inertia(params.end_effector_mass, &self.offset.pos, &ee_rot);
    }

    /// Spatial inertia of each body of the virtual model in its own frame.
    pub fn inertias(&self) -> &[Mat6] {
        &self.inertias
    }

    /// The body carrying the end-effector inertia.
    pub fn body(&self) -> usize {
        self.body
    }

    /// Pose of the compliance frame in that body's frame.
    pub fn offset(&self) -> &Transform {
        &self.offset
    }

    /// Forward dynamics of the virtual model (eq. 16) under joint torques
    /// `tau` and a wrench `[f; m]` at the compliance point in base
    /// coordinates; the result is in `data.qdd`. No gravity.
    pub fn forward_dynamics<'a>(
        &self,
        model: &Model,
        data: &'a mut Data,
        q: &[f64],
        qd: &[f64],
        tau: &[f64],
        wrench: &[f64; 6],
    ) -> Result<&'a [f64]> {
        let n = model.dof();
        check_input("q", q, n)?;
        check_input("qd", qd, n)?;
        check_input("tau", tau, n)?;
        check_finite("wrench", wrench)?;
        fk_unchecked(model, data, q);
        let pose = data.o_m[self.body].compose(&self.offset);
        // Base axes at the compliance point -> body coordinates.
        let at = Transform::new(Mat3::identity(), pose.pos);
        let w = data.o_m[self.body].force_to_child(&at.force_to_parent(&Vec6::from(*wrench)));
        self.solve(model, data, qd, tau, None, 0.0, w);
        Ok(&data.qdd)
    }

    /// ABA on the virtual inertias after FK, with an optional extra inertia
    /// (body coordinates) on the end-effector body, an armature on every
    /// joint and a wrench on the end-effector body (body coordinates about
    /// the body origin).
    // The kernel's inputs are all needed; grouping them would only rename them.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn solve(
        &self,
        model: &Model,
        data: &mut Data,
        qd: &[f64],
        tau: &[f64],
        extra: Option<Mat6>,
        armature: f64,
        wrench: Vec6,
    ) {
        let input = AbaInput {
            inertias: &self.inertias,
            extra_inertia: extra.map(|m| (self.body, m)),
            armature,
            gravity: Vec3::zeros(),
            body_wrench: Some((self.body, wrench)),
        };
        aba_after_fk(model, data, qd, tau, &input);
    }
}
