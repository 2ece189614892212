//! The FZI `cartesian_controllers` (ROS 1) compliance controller, written
//! here from its documented algorithm (the FZI cartesian_controllers, ros1 branch) as the reference that
//! `fdcc migrate-fzi` converts from. Its kernel is the FZI-style step of
//! `benches/compare`:
//!
//! - the virtual model is the URDF chain with every moving link replaced by
//!   `link_mass` at its origin and the tip by 1 kg with 1 kg m^2 on each axis,
//!   no gravity and no Coriolis terms;
//! - each update runs `iterations` internal steps of a fixed 0.02 s,
//!   whatever the real period; each step computes the error at the model's
//!   pose, `e = K_base * pose_error + wrench` (pose error clamped to 1 m and
//!   1 rad), the command `u = error_scale * (p e + d (e - e_prev) / 0.02)`
//!   per base axis, and `qdd = H^-1 J^T u`, `q += qd dt`,
//!   `qd = (qd + qdd dt) * 0.9`;
//! - the measured joints are copied into the model every update (the
//!   velocity is kept), and the model's joints are the command.
//!
//! Link masses get our virtual model's gyration radius (1e-5 kg m^2 at
//! 0.1 kg where FZI sets 1e-6): a difference far below the tip's inertia.

use fdcc::spatial::{Mat3, Vec3, Vec6, log_rotation};
use fdcc::{Data, FrameId, Model, Params, Transform, VirtualModel};

/// The solver's internal step (s), fixed whatever the control period.
pub const STEP: f64 = 0.02;
/// The solver's velocity factor after each internal step (its damping).
pub const VELOCITY_FACTOR: f64 = 0.9;
/// Mass (kg) and inertia (kg m^2 per axis) FZI gives the chain's last segment.
pub const TIP_MASS: f64 = 1.0;
/// See [`TIP_MASS`].
pub const TIP_INERTIA: f64 = 1.0;
/// `solver/forward_dynamics/link_mass` when the YAML has none (kg).
pub const DEFAULT_LINK_MASS: f64 = 0.1;
/// The pose error is clamped to this (m, rad).
pub const ERROR_CLAMP: [f64; 2] = [1.0, 1.0];

/// The parameters of an FZI compliance controller that shape its motion.
#[derive(Clone, Debug, PartialEq)]
pub struct FziGains {
    /// `stiffness/{trans,rot}_{x,y,z}`, along the compliance frame's axes.
    pub stiffness: [f64; 6],
    /// `pd_gains/<axis>/p`.
    pub p: [f64; 6],
    /// `pd_gains/<axis>/d`.
    pub d: [f64; 6],
    /// `solver/error_scale`.
    pub error_scale: f64,
    /// `solver/iterations`: internal steps per update.
    pub iterations: u32,
    /// `solver/forward_dynamics/link_mass` (kg).
    pub link_mass: f64,
}

impl FziGains {
    /// The FZI README's example compliance gains (ROS 1 iterations default).
    pub fn example() -> Self {
        Self {
            stiffness: [500.0, 500.0, 500.0, 100.0, 100.0, 100.0],
            p: [0.05, 0.05, 0.05, 1.5, 1.5, 1.5],
            d: [0.0; 6],
            error_scale: 0.5,
            iterations: 10,
            link_mass: DEFAULT_LINK_MASS,
        }
    }

    /// Our engine's parameters describing FZI's virtual model (the masses
    /// only; the rest is unused).
    fn model_params(&self) -> Params {
        Params {
            link_mass: self.link_mass,
            end_effector_mass: TIP_MASS,
            end_effector_inertia: [TIP_INERTIA, TIP_INERTIA, TIP_INERTIA, 0.0, 0.0, 0.0],
            ..Params::default()
        }
    }
}

/// The FZI solver on one chain, compliance frame = its tip.
pub struct FziController {
    model: Model,
    virtual_model: VirtualModel,
    data: Data,
    tip: FrameId,
    gains: FziGains,
    q: Vec<f64>,
    qd: Vec<f64>,
    zeros: Vec<f64>,
    e_prev: [f64; 6],
}

/// `v` shortened to at most `limit` long.
fn clamp_norm(v: Vec3, limit: f64) -> Vec3 {
    let n = v.norm();
    if n > limit { v * (limit / n) } else { v }
}

impl FziController {
    /// The solver at rest at `q0`; the previous error is zero.
    pub fn new(model: &Model, gains: &FziGains, q0: &[f64]) -> Result<Self, String> {
        let tip = model.tip();
        let virtual_model = VirtualModel::new(model, tip, &gains.model_params())
            .map_err(|e| format!("FZI model: {e}"))?;
        if q0.len() != model.dof() {
            return Err(format!(
                "q0 has {} joints, the chain {}",
                q0.len(),
                model.dof()
            ));
        }
        Ok(Self {
            model: model.clone(),
            virtual_model,
            data: Data::new(model),
            tip,
            gains: gains.clone(),
            q: q0.to_vec(),
            qd: vec![0.0; model.dof()],
            zeros: vec![0.0; model.dof()],
            e_prev: [0.0; 6],
        })
    }

    /// The tip's pose at joint positions `q`.
    pub fn pose(&mut self, q: &[f64]) -> Transform {
        if fdcc::forward_kinematics(&self.model, &mut self.data, q).is_err() {
            return Transform::identity();
        }
        fdcc::frame_pose(&self.model, &self.data, self.tip)
    }

    /// One controller update: the measured joints `q`, the target pose of
    /// the tip and the wrench on it (sensor plus target, base axes, at the
    /// tip). Returns the joint position command.
    pub fn update(&mut self, q: &[f64], target: &Transform, wrench: &[f64; 6]) -> &[f64] {
        self.q.copy_from_slice(q);
        for _ in 0..self.gains.iterations {
            // The error and the PD are recomputed at every internal step,
            // from the model's own (not the measured) pose.
            let u = self.control(target, wrench);
            let Ok(qdd) = self.virtual_model.forward_dynamics(
                &self.model,
                &mut self.data,
                &self.q,
                &self.zeros,
                &self.zeros,
                &u,
            ) else {
                break;
            };
            for ((q, qd), a) in self.q.iter_mut().zip(self.qd.iter_mut()).zip(qdd) {
                *q += *qd * STEP;
                *qd = (*qd + a * STEP) * VELOCITY_FACTOR;
            }
        }
        &self.q
    }

    /// `u = error_scale * PD(K_base * pose_error + wrench)` at the model's pose.
    fn control(&mut self, target: &Transform, wrench: &[f64; 6]) -> [f64; 6] {
        // The model's own pose (no copy of q: the fields are borrowed apart).
        let pose = if fdcc::forward_kinematics(&self.model, &mut self.data, &self.q).is_ok() {
            fdcc::frame_pose(&self.model, &self.data, self.tip)
        } else {
            Transform::identity()
        };
        let position_error = clamp_norm(target.pos - pose.pos, ERROR_CLAMP[0]);
        let rotation_error = clamp_norm(
            log_rotation(&(target.rot * pose.rot.transpose())),
            ERROR_CLAMP[1],
        );
        // The stiffness acts along the compliance (tip) frame's axes.
        let k = |offset: usize| {
            Mat3::from_diagonal(&Vec3::new(
                self.gains.stiffness[offset],
                self.gains.stiffness[offset + 1],
                self.gains.stiffness[offset + 2],
            ))
        };
        let r = pose.rot;
        let f = r * k(0) * r.transpose() * position_error;
        let m = r * k(3) * r.transpose() * rotation_error;
        let mut u = [0.0; 6];
        for i in 0..6 {
            let e = if i < 3 { f[i] } else { m[i - 3] } + wrench[i];
            let g = &self.gains;
            u[i] = g.error_scale * (g.p[i] * e + g.d[i] * (e - self.e_prev[i]) / STEP);
            self.e_prev[i] = e;
        }
        u
    }

    /// The Cartesian inertia `(J H^-1 J^T)^-1` of FZI's model at `q`, along
    /// the tip frame's axes (kg, kg m^2), from the tip accelerations unit
    /// wrenches cause.
    pub fn cartesian_inertia(&mut self, q: &[f64]) -> Result<nalgebra::Matrix6<f64>, String> {
        fdcc::forward_kinematics(&self.model, &mut self.data, q).map_err(|e| e.to_string())?;
        let jac = fdcc::jacobian(&self.model, &mut self.data, self.tip).clone();
        let r = fdcc::frame_pose(&self.model, &self.data, self.tip).rot;
        // Column j of J H^-1 J^T: the tip acceleration under unit wrench j.
        let mut mobility = nalgebra::Matrix6::<f64>::zeros();
        for j in 0..6 {
            let mut w = [0.0; 6];
            w[j] = 1.0;
            let qdd = self
                .virtual_model
                .forward_dynamics(&self.model, &mut self.data, q, &self.zeros, &self.zeros, &w)
                .map_err(|e| e.to_string())?
                .to_vec();
            let a = &jac * nalgebra::DVector::from_vec(qdd);
            mobility.set_column(j, &Vec6::from_iterator(a.iter().copied()));
        }
        let base = mobility.try_inverse().ok_or_else(|| {
            "singular configuration: the tip cannot move along every axis".to_owned()
        })?;
        let mut to_tip = nalgebra::Matrix6::<f64>::zeros();
        to_tip
            .fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&r.transpose());
        to_tip
            .fixed_view_mut::<3, 3>(3, 3)
            .copy_from(&r.transpose());
        Ok(to_tip * base * to_tip.transpose())
    }
}
