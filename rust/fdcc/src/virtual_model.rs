//! The virtual model of Section III (Fig. 6): the robot's exact kinematics
//! with every moving link nearly massless and one freely chosen inertia at
//! the compliance point, without gravity.

use crate::data::Data;
#[cfg(test)]
use crate::dynamics::{AbaInput, aba_after_fk};
use crate::error::{Error, Result, check_finite, check_input};
use crate::model::{FrameId, Model};
use crate::params::Params;
use crate::spatial::{Mat3, Mat6, Transform, Vec3, Vec6, rigid_inertia, rotate6};
use crate::virtual_dynamics::{
    self, AlignedChain, EndEffector, Method, PointMassLinks, VirtualData,
};

/// Radius of gyration giving each link its negligible rotational inertia
/// `link_mass * r^2` (kg m^2): small enough not to matter (1e-6 kg m^2 for the
/// default 10 g), non-zero so every joint keeps a finite acceleration.
pub const LINK_GYRATION_RADIUS: f64 = 0.01;

/// Inertias of the virtual model of a chain, ready for forward dynamics.
#[derive(Clone, Debug, PartialEq)]
pub struct VirtualModel {
    /// Body-frame inertias, for the general algorithms and inspection.
    inertias: Vec<Mat6>,
    body: usize,
    offset: Transform,
    compliance: FrameId,
    /// The fast path's view of the same model (`virtual_dynamics`).
    chain: AlignedChain,
    links: PointMassLinks,
    ee_mass: f64,
    /// Rotational inertia of the end effector in compliance axes.
    ee_rot: Mat3,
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
            compliance,
            chain: AlignedChain::new(model, compliance),
            links: PointMassLinks {
                mass: 0.0,
                rot: 0.0,
            },
            ee_mass: 0.0,
            ee_rot: Mat3::zeros(),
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
        self.links = PointMassLinks {
            mass: link,
            rot: link * LINK_GYRATION_RADIUS * LINK_GYRATION_RADIUS,
        };
        self.ee_mass = params.end_effector_mass;
        self.ee_rot = params.inertia_matrix();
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
        let ws = &mut data.fast;
        self.kinematics(ws, q, qd);
        let ee = self.end_effector(Vec3::zeros(), &Mat3::zeros());
        // The base's rotation in the compliance frame takes base axes to
        // compliance axes.
        let rt = ws.base_in_reference().rot;
        self.solve(ws, &ee, tau, 0.0, &rotate6(&rt, &Vec6::from(*wrench)));
        data.qdd.copy_from_slice(&data.fast.qdd);
        Ok(&data.qdd)
    }

    /// The fast path's kinematics of every body at `(q, qd)`, in compliance
    /// coordinates (sizes checked by the caller).
    pub(crate) fn kinematics(&self, ws: &mut VirtualData, q: &[f64], qd: &[f64]) {
        self.chain.kinematics(ws, q, qd);
    }

    /// The velocity pass of [`Self::kinematics`] again, for other joint
    /// velocities at the same poses.
    pub(crate) fn velocities(&self, ws: &mut VirtualData, qd: &[f64]) {
        self.chain.velocities(ws, qd);
    }

    /// The links' point masses.
    pub(crate) fn links(&self) -> &PointMassLinks {
        &self.links
    }

    /// Pose of the compliance frame in the base frame after [`Self::kinematics`].
    pub(crate) fn compliance_pose(&self, ws: &VirtualData) -> Transform {
        ws.base_in_reference().inverse()
    }

    /// Pose of a chain frame in the compliance frame after [`Self::kinematics`].
    pub(crate) fn frame_in_compliance(&self, ws: &VirtualData, frame: FrameId) -> Transform {
        self.chain.frame_in_reference(ws, frame)
    }

    /// Twist `[v; w]` of the compliance frame (velocity of its origin) in
    /// compliance axes after [`Self::kinematics`].
    pub(crate) fn compliance_twist(&self, ws: &VirtualData) -> Vec6 {
        *ws.reference_velocity()
    }

    /// The end effector with an extra inertia on its acceleration, block
    /// diagonal in compliance axes (diagonal linear block `extra_lin`,
    /// angular block `extra_ang`).
    pub(crate) fn end_effector(&self, extra_lin: Vec3, extra_ang: &Mat3) -> EndEffector {
        EndEffector::new(
            self.ee_mass,
            self.ee_rot,
            Vec3::repeat(self.ee_mass) + extra_lin,
            self.ee_rot + extra_ang,
        )
    }

    /// The fast path's forward dynamics after [`Self::kinematics`], with an
    /// armature on every joint and a `wrench` `[f; m]` at the compliance
    /// point in compliance axes; `ws.qdd` gets the joint accelerations, the
    /// end-effector body's spatial acceleration (compliance coordinates) is
    /// returned.
    pub(crate) fn solve(
        &self,
        ws: &mut VirtualData,
        ee: &EndEffector,
        tau: &[f64],
        armature: f64,
        wrench: &Vec6,
    ) -> Vec6 {
        let method = Method::for_chain(tau.len(), ee);
        virtual_dynamics::forward_dynamics(method, ws, &self.links, ee, tau, armature, wrench)
    }

    /// The general ABA (body coordinates) on the same model: the reference
    /// the fast path is tested against. `extra` is an inertia on the
    /// end-effector body's acceleration (body coordinates), `wrench` acts on
    /// that body (body coordinates about its origin).
    #[cfg(test)]
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn solve_general(
        &self,
        model: &Model,
        data: &mut Data,
        qd: &[f64],
        tau: &[f64],
        extra: Option<(Mat6, bool)>,
        armature: f64,
        wrench: Vec6,
    ) {
        let input = AbaInput {
            inertias: &self.inertias,
            extra_inertia: extra.map(|(m, _)| (self.body, m)),
            armature,
            gravity: Vec3::zeros(),
            body_wrench: Some((self.body, wrench)),
            symmetric: extra.is_none_or(|(_, symmetric)| symmetric),
        };
        aba_after_fk(model, data, qd, tau, &input);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::fk_unchecked;

    /// The symmetric fast path of the dynamics against the general one, on
    /// the virtual model with a symmetric extra inertia (equal PD gains).
    #[test]
    fn the_symmetric_path_gives_the_general_result() {
        let model = Model::from_urdf(
            include_str!("../../../robots/lwa4p.urdf"),
            "base_link",
            "tcp",
        )
        .expect("lwa4p loads");
        let compliance = model.frame_id("tcp").expect("tcp on the chain");
        let vm = VirtualModel::new(&model, compliance, &Params::default()).expect("valid");
        let mut extra = Mat6::from_diagonal(&Vec6::new(1.0, 1.0, 1.0, 0.04, 0.04, 0.04));
        extra[(0, 4)] = 0.02;
        extra[(4, 0)] = 0.02;
        let extra = vm.offset().inertia_to_parent(&(extra * 1.3));
        let extra = (extra + extra.transpose()) * 0.5;
        let n = model.dof();
        let q: Vec<f64> = (0..n).map(|i| 0.3 - 0.2 * i as f64).collect();
        let qd: Vec<f64> = (0..n).map(|i| 0.1 * i as f64 - 0.2).collect();
        let tau: Vec<f64> = (0..n).map(|i| 0.05 * i as f64).collect();
        let wrench = Vec6::new(2.0, -1.0, 3.0, 0.1, 0.2, -0.3);
        let mut data = Data::new(&model);
        fk_unchecked(&model, &mut data, &q);
        vm.solve_general(
            &model,
            &mut data,
            &qd,
            &tau,
            Some((extra, true)),
            0.001,
            wrench,
        );
        let fast = data.qdd.clone();
        vm.solve_general(
            &model,
            &mut data,
            &qd,
            &tau,
            Some((extra, false)),
            0.001,
            wrench,
        );
        for (f, g) in fast.iter().zip(&data.qdd) {
            assert!((f - g).abs() <= 1e-9 * g.abs().max(1.0), "{f} vs {g}");
        }
    }

    /// Deterministic pseudo-random numbers in [-1, 1) for the tests' states.
    struct Lcg(u64);
    impl Lcg {
        fn next(&mut self) -> f64 {
            self.0 = self
                .0
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (self.0 >> 11) as f64 / (1u64 << 52) as f64 - 1.0
        }
        fn vec(&mut self, n: usize, scale: f64) -> Vec<f64> {
            (0..n).map(|_| scale * self.next()).collect()
        }
    }

    /// A serial chain of `n` joints with every kind of constant rotation the
    /// fast path tells apart (none, quarter turns as a URDF rounds them,
    /// skewed ones), offsets along one axis and general ones, a prismatic
    /// joint every fourth, from `l0` to `tcp` with a `sensor_link` before it.
    fn synthetic_chain(n: usize) -> String {
        let mut urdf = String::from("<robot name=\"synthetic\"><link name=\"l0\"/>");
        for k in 1..=n {
            let kind = if k % 4 == 3 { "prismatic" } else { "revolute" };
            let (xyz, rpy, axis) = match k % 5 {
                0 => ("0 0 0.1", "1.5707963267948966 0 0", "0 0 1"),
                1 => ("0.2 0 0", "0 0 0", "0 1 0"),
                2 => ("0.05 -0.03 0.12", "0.3 -0.7 1.1", "0.6 0 0.8"),
                3 => ("0 0.15 0", "0 -1.5707963267948966 0", "1 0 0"),
                _ => ("0.1 0.02 0.3", "0 0 0.4", "0 0 -1"),
            };
            urdf += &format!(
                "<joint name=\"j{k}\" type=\"{kind}\"><parent link=\"l{}\"/>\
                 <child link=\"l{k}\"/><origin xyz=\"{xyz}\" rpy=\"{rpy}\"/>\
                 <axis xyz=\"{axis}\"/><limit lower=\"-3\" upper=\"3\" \
                 velocity=\"2\" effort=\"10\"/></joint><link name=\"l{k}\"/>",
                k - 1
            );
        }
        urdf += &format!(
            "<joint name=\"s\" type=\"fixed\"><parent link=\"l{n}\"/><child link=\"sensor_link\"/>\
             <origin xyz=\"0 0 0.05\" rpy=\"0 0 0.3\"/></joint><link name=\"sensor_link\"/>\
             <joint name=\"t\" type=\"fixed\"><parent link=\"sensor_link\"/><child link=\"tcp\"/>\
             <origin xyz=\"0.01 0 0.1\"/></joint><link name=\"tcp\"/></robot>"
        );
        urdf
    }

    /// The chains the fast path is checked on: revolute and prismatic joints,
    /// skewed axes, a compliance frame on a body before the last, and 1 to 10
    /// joints (every size the dense method is made for, and beyond).
    fn chains() -> Vec<(Model, &'static str, &'static str)> {
        let ur10 = include_str!("../../../robots/ur10.urdf");
        let lwa4p = include_str!("../../../robots/lwa4p.urdf");
        let arm7 = include_str!("../../../tests/urdf/arm7.urdf");
        let tricky = include_str!("../../../tests/urdf/tricky.urdf");
        // (URDF, base, tip, compliance frame, sensor frame)
        let cases = [
            (ur10, "base_link", "tcp", "tcp", "sensor_link"),
            (lwa4p, "base_link", "tcp", "tcp", "sensor_link"),
            (arm7, "base_link", "tcp", "tcp", "sensor_link"),
            (arm7, "base_link", "l5", "l5", "l3"),
            (tricky, "world", "tool", "tool", "rod"),
            (tricky, "world", "tool", "bracket_link", "base_link"),
            (tricky, "world", "rod", "rod", "base_link"),
            (tricky, "world", "bracket_link", "bracket_link", "base_link"),
            (tricky, "world", "carriage", "carriage", "base_link"),
        ];
        let mut chains: Vec<_> = cases
            .into_iter()
            .map(|(urdf, base, tip, compliance, sensor)| {
                let model = Model::from_urdf(urdf, base, tip).expect("test chain loads");
                (model, compliance, sensor)
            })
            .collect();
        for n in 8..=10 {
            let model = Model::from_urdf(&synthetic_chain(n), "l0", "tcp").expect("loads");
            chains.push((model, "tcp", "sensor_link"));
        }
        chains
    }

    fn close(what: &str, fast: &[f64], general: &[f64]) {
        let scale = general.iter().fold(1.0_f64, |m, v| m.max(v.abs()));
        for (f, g) in fast.iter().zip(general) {
            assert!((f - g).abs() <= 1e-10 * scale, "{what}: {f} vs {g}");
        }
    }

    /// The fast path's kinematics against forward kinematics and the Jacobian
    /// of the general algorithms.
    #[test]
    fn the_fast_kinematics_are_the_general_ones() {
        let mut rng = Lcg(7);
        for (model, compliance, _) in chains() {
            let frame = model.frame_id(compliance).expect("on the chain");
            let vm = VirtualModel::new(&model, frame, &Params::default()).expect("valid");
            let mut data = Data::new(&model);
            let n = model.dof();
            for _ in 0..20 {
                let (q, qd) = (rng.vec(n, 2.5), rng.vec(n, 1.5));
                vm.kinematics(&mut data.fast, &q, &qd);
                fk_unchecked(&model, &mut data, &q);
                let pose = vm.compliance_pose(&data.fast);
                for id in 0..model.frames().len() {
                    let fast = pose.compose(&vm.frame_in_compliance(&data.fast, FrameId(id)));
                    let general = crate::kinematics::frame_pose(&model, &data, FrameId(id));
                    close("rotation", fast.rot.as_slice(), general.rot.as_slice());
                    close("position", fast.pos.as_slice(), general.pos.as_slice());
                }
                let twist = rotate6(&pose.rot, &vm.compliance_twist(&data.fast));
                let j = crate::kinematics::jacobian(&model, &mut data, frame);
                let expected = j * nalgebra::DVector::from_column_slice(&qd);
                close("twist", twist.as_slice(), expected.as_slice());
            }
        }
    }

    /// The fast path's joint and end-effector accelerations by each method
    /// that applies (the dense one for symmetric inertias on arm-sized
    /// chains only).
    fn fast_methods(
        vm: &VirtualModel,
        data: &mut Data,
        ee: &EndEffector,
        tau: &[f64],
        armature: f64,
        w_c: &Vec6,
    ) -> Vec<(Method, Vec<f64>, Vec6)> {
        let mut fast = Vec::new();
        for method in [Method::Articulated, Method::Dense] {
            if method == Method::Dense && !(Method::dense_for(tau.len()) && ee.symmetric()) {
                continue;
            }
            let ws = &mut data.fast;
            let a =
                virtual_dynamics::forward_dynamics(method, ws, &vm.links, ee, tau, armature, w_c);
            fast.push((method, data.fast.qdd.clone(), a));
        }
        fast
    }

    /// The fast path's forward dynamics against the general ABA on the same
    /// inertias, with symmetric and non-symmetric extra end-effector
    /// inertias, an armature, joint torques and a wrench.
    #[test]
    fn the_fast_dynamics_are_the_general_aba() {
        let mut rng = Lcg(11);
        let mut dense_sizes = std::collections::BTreeSet::new();
        for (model, compliance, _) in chains() {
            let frame = model.frame_id(compliance).expect("on the chain");
            let params = Params {
                link_mass: 0.03,
                end_effector_mass: 2.5,
                end_effector_inertia: [0.05, 0.06, 0.04, 0.004, -0.003, 0.002],
                ..Params::default()
            };
            let vm = VirtualModel::new(&model, frame, &params).expect("valid");
            let mut data = Data::new(&model);
            let n = model.dof();
            for k in 0..40 {
                let (q, qd, tau) = (rng.vec(n, 2.5), rng.vec(n, 1.5), rng.vec(n, 0.5));
                let w = Vec6::from_column_slice(&rng.vec(6, 10.0));
                let lin = Vec3::new(3.0 + rng.next(), 2.0 + rng.next(), 4.0 + rng.next());
                let mut ang = Mat3::from_diagonal(&Vec3::new(0.3, 0.2, 0.4));
                ang[(0, 1)] = 0.05 * rng.next();
                ang[(1, 0)] = if k % 2 == 0 { ang[(0, 1)] } else { 0.03 };
                ang[(2, 1)] = 0.02;
                ang[(1, 2)] = if k % 2 == 0 { 0.02 } else { -0.01 };
                let armature = 0.001 * (k % 3) as f64;

                vm.kinematics(&mut data.fast, &q, &qd);
                let pose = vm.compliance_pose(&data.fast);
                let ee = vm.end_effector(lin, &ang);
                let w_c = rotate6(&pose.rot.transpose(), &w);
                let fast = fast_methods(&vm, &mut data, &ee, &tau, armature, &w_c);

                fk_unchecked(&model, &mut data, &q);
                let mut extra_c = Mat6::zeros();
                extra_c
                    .fixed_view_mut::<3, 3>(0, 0)
                    .copy_from(&Mat3::from_diagonal(&lin));
                extra_c.fixed_view_mut::<3, 3>(3, 3).copy_from(&ang);
                let symmetric = extra_c == extra_c.transpose();
                let extra = vm.offset().inertia_to_parent(&extra_c);
                let at = Transform::new(Mat3::identity(), pose.pos);
                let body = vm.body();
                let w_body = data.o_m[body].force_to_child(&at.force_to_parent(&w));
                vm.solve_general(
                    &model,
                    &mut data,
                    &qd,
                    &tau,
                    Some((extra, symmetric)),
                    armature,
                    w_body,
                );
                let a_base = data.o_m[body].motion_to_parent(&data.a[body]);
                let a_general = pose.motion_to_child(&a_base);
                assert!(!fast.is_empty());
                for (method, qdd, a) in &fast {
                    close(&format!("{method:?} qdd"), qdd, &data.qdd);
                    let what = format!("{method:?} end-effector acceleration");
                    close(&what, a.as_slice(), a_general.as_slice());
                    if *method == Method::Dense {
                        dense_sizes.insert(n);
                    }
                }
            }
        }
        // The dense method was checked on the long chains it is made for,
        // and only on those.
        for n in [6, 7, 8, 9] {
            assert!(
                dense_sizes.contains(&n),
                "dense method untested on {n} joints"
            );
        }
        assert!(dense_sizes.iter().all(|&n| Method::dense_for(n)));
    }
}
