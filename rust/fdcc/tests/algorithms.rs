//! Rigid-body algorithms against closed forms, finite differences and each
//! other, on a planar 2R arm, the embedded robots, a 7-DoF arm and a chain
//! with prismatic joints, fixed joints between moving ones, rotated inertial
//! frames and non-unit, negative axes.

#![allow(clippy::unwrap_used)] // tests fail loudly on purpose

mod common;

use common::{ARM7, KR16, LWA4P, Rng, UR10};
use fdcc::{
    Data, ExternalWrench, Model, aba, crba, forward_kinematics, frame_pose, jacobian, rnea,
    spatial::log_rotation,
};
use nalgebra::{DMatrix, DVector};

const L1: f64 = 0.7;
const L2: f64 = 0.5;
const LC1: f64 = 0.3;
const LC2: f64 = 0.2;
const M1: f64 = 2.0;
const M2: f64 = 1.5;
const I1: f64 = 0.05;
const I2: f64 = 0.03;

/// Planar 2R arm in the x-y plane, both axes along z, link masses on the links.
fn planar_2r() -> Model {
    let urdf = format!(
        r#"<robot name="planar">
  <link name="base_link"/>
  <joint name="j1" type="continuous"><parent link="base_link"/><child link="l1"/><axis xyz="0 0 1"/></joint>
  <link name="l1"><inertial><origin xyz="{LC1} 0 0"/><mass value="{M1}"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="{I1}"/></inertial></link>
  <joint name="j2" type="continuous"><parent link="l1"/><child link="l2"/><origin xyz="{L1} 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l2"><inertial><origin xyz="{LC2} 0 0"/><mass value="{M2}"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="{I2}"/></inertial></link>
  <joint name="tip_joint" type="fixed"><parent link="l2"/><child link="tip"/><origin xyz="{L2} 0 0"/></joint>
  <link name="tip"/>
</robot>"#
    );
    Model::from_urdf(&urdf, "base_link", "tip").unwrap()
}

/// A chain with everything the importer must get right: prismatic joints,
/// fixed joints between moving ones, rotated and offset origins, non-unit and
/// negative axes, inertial frames rotated and offset from the link frame.
pub const TRICKY: &str = include_str!("../../../tests/urdf/tricky.urdf");

fn models() -> Vec<(&'static str, Model)> {
    vec![
        ("ur10", UR10.model()),
        ("lwa4p", LWA4P.model()),
        ("kr16", KR16.model()),
        ("arm7", ARM7.model()),
        ("tricky", Model::from_urdf(TRICKY, "world", "tool").unwrap()),
    ]
}

const G: [f64; 3] = [0.0, 0.0, -9.81];

#[test]
fn planar_2r_fk_jacobian_and_mass_matrix_match_the_closed_form() {
    let model = planar_2r();
    let mut data = Data::new(&model);
    let mut rng = Rng::new(1);
    for _ in 0..50 {
        let q = [rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0)];
        let (c1, s1) = (q[0].cos(), q[0].sin());
        let (c12, s12) = ((q[0] + q[1]).cos(), (q[0] + q[1]).sin());
        forward_kinematics(&model, &mut data, &q).unwrap();
        let tip = frame_pose(&model, &data, model.tip());
        assert!((tip.pos.x - (L1 * c1 + L2 * c12)).abs() < 1e-14);
        assert!((tip.pos.y - (L1 * s1 + L2 * s12)).abs() < 1e-14);
        assert!(
            (log_rotation(&tip.rot).z - (q[0] + q[1]).sin().atan2((q[0] + q[1]).cos())).abs()
                < 1e-12
        );

        let j = jacobian(&model, &mut data, model.tip());
        let expected = [
            [-L1 * s1 - L2 * s12, -L2 * s12],
            [L1 * c1 + L2 * c12, L2 * c12],
            [0.0, 0.0],
            [0.0, 0.0],
            [0.0, 0.0],
            [1.0, 1.0],
        ];
        for (r, row) in expected.iter().enumerate() {
            for (c, v) in row.iter().enumerate() {
                assert!((j[(r, c)] - v).abs() < 1e-14, "J[{r},{c}]");
            }
        }

        let c2 = q[1].cos();
        let h = crba(&model, &mut data, &q).unwrap().clone();
        let h11 = I1 + M1 * LC1 * LC1 + I2 + M2 * (L1 * L1 + LC2 * LC2 + 2.0 * L1 * LC2 * c2);
        let h12 = I2 + M2 * (LC2 * LC2 + L1 * LC2 * c2);
        let h22 = I2 + M2 * LC2 * LC2;
        assert!((h[(0, 0)] - h11).abs() < 1e-13);
        assert!((h[(0, 1)] - h12).abs() < 1e-13 && (h[(1, 0)] - h12).abs() < 1e-13);
        assert!((h[(1, 1)] - h22).abs() < 1e-13);

        // Static torques with gravity along -y of the arm's plane.
        let g = 9.81;
        let tau = rnea(
            &model,
            &mut data,
            &q,
            &[0.0; 2],
            &[0.0; 2],
            &[0.0, -g, 0.0],
            None,
        )
        .unwrap();
        let t2 = M2 * LC2 * g * c12;
        let t1 = (M1 * LC1 + M2 * L1) * g * c1 + t2;
        assert!((tau[0] - t1).abs() < 1e-12 && (tau[1] - t2).abs() < 1e-12);

        // Coriolis/centrifugal terms of the textbook 2R: h = -m2 l1 lc2 sin q2.
        let qd = [rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0)];
        let hc = -M2 * L1 * LC2 * q[1].sin();
        let tau = rnea(&model, &mut data, &q, &qd, &[0.0; 2], &[0.0; 3], None).unwrap();
        assert!((tau[0] - (hc * qd[1] * qd[1] + 2.0 * hc * qd[0] * qd[1])).abs() < 1e-12);
        assert!((tau[1] - (-hc * qd[0] * qd[0])).abs() < 1e-12);
    }
}

#[test]
fn jacobian_matches_finite_differences_of_fk_on_every_frame() {
    let h = 1e-6;
    for (name, model) in models() {
        let mut data = Data::new(&model);
        let mut rng = Rng::new(7);
        for _ in 0..20 {
            let q = rng.joints(&model);
            for (fi, frame) in model.frames().iter().enumerate().skip(1) {
                let id = model.frame_id(&frame.name).unwrap();
                forward_kinematics(&model, &mut data, &q).unwrap();
                let j = jacobian(&model, &mut data, id).clone();
                for c in 0..model.dof() {
                    let mut qp = q.clone();
                    let mut qm = q.clone();
                    qp[c] += h;
                    qm[c] -= h;
                    forward_kinematics(&model, &mut data, &qp).unwrap();
                    let p = frame_pose(&model, &data, id);
                    forward_kinematics(&model, &mut data, &qm).unwrap();
                    let m = frame_pose(&model, &data, id);
                    let v = (p.pos - m.pos) / (2.0 * h);
                    let w = log_rotation(&(p.rot * m.rot.transpose())) / (2.0 * h);
                    for r in 0..3 {
                        assert!(
                            (j[(r, c)] - v[r]).abs() < 1e-7,
                            "{name} frame {fi} J[{r},{c}]: {} vs {}",
                            j[(r, c)],
                            v[r]
                        );
                        assert!(
                            (j[(r + 3, c)] - w[r]).abs() < 1e-7,
                            "{name} frame {fi} J[{},{c}]",
                            r + 3
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn mass_matrix_is_symmetric_positive_definite_and_matches_rnea_columns() {
    for (name, model) in models() {
        let n = model.dof();
        let mut data = Data::new(&model);
        let mut rng = Rng::new(11);
        for _ in 0..30 {
            let q = rng.joints(&model);
            let h = crba(&model, &mut data, &q).unwrap().clone();
            assert!(
                (&h - h.transpose()).amax() < 1e-12 * h.amax(),
                "{name}: H not symmetric"
            );
            let eig = h.clone().symmetric_eigen();
            assert!(
                eig.eigenvalues.min() > 0.0,
                "{name}: H not positive definite"
            );
            // Column i of H is RNEA with qdd = e_i and no velocity or gravity.
            for i in 0..n {
                let mut e = vec![0.0; n];
                e[i] = 1.0;
                let tau = rnea(&model, &mut data, &q, &vec![0.0; n], &e, &[0.0; 3], None).unwrap();
                for r in 0..n {
                    assert!(
                        (tau[r] - h[(r, i)]).abs() < 1e-12 * (1.0 + h.amax()),
                        "{name}: H[{r},{i}]"
                    );
                }
            }
        }
    }
}

#[test]
fn aba_equals_crba_solve_and_rnea_inverts_aba() {
    for (name, model) in models() {
        let n = model.dof();
        let mut data = Data::new(&model);
        let mut rng = Rng::new(13);
        let tip = model.tip();
        for k in 0..50 {
            let q = rng.joints(&model);
            let qd = rng.vector(n, 2.0);
            let tau = rng.vector(n, 20.0);
            let ext = ExternalWrench {
                frame: tip,
                wrench: nalgebra::Vector6::from_iterator(rng.vector(6, 10.0)),
            };
            let f_ext = (k % 2 == 1).then_some(&ext);
            let qdd = aba(&model, &mut data, &q, &qd, &tau, &G, f_ext)
                .unwrap()
                .to_vec();

            // RNEA(q, qd, ABA(tau)) = tau.
            let back = rnea(&model, &mut data, &q, &qd, &qdd, &G, f_ext).unwrap();
            let scale = tau.iter().fold(1.0_f64, |m, t| m.max(t.abs()));
            for i in 0..n {
                assert!(
                    (back[i] - tau[i]).abs() < 1e-10 * scale,
                    "{name}: RNEA(ABA) tau[{i}] {} vs {}",
                    back[i],
                    tau[i]
                );
            }

            // H qdd = tau + J^T F - C with C the bias of RNEA at qdd = 0.
            let bias = rnea(&model, &mut data, &q, &qd, &vec![0.0; n], &G, None)
                .unwrap()
                .to_vec();
            let h = crba(&model, &mut data, &q).unwrap().clone();
            let mut rhs = DVector::from_iterator(n, tau.iter().zip(&bias).map(|(t, c)| t - c));
            if let Some(f) = f_ext {
                forward_kinematics(&model, &mut data, &q).unwrap();
                let j =
                    DMatrix::from_column_slice(6, n, jacobian(&model, &mut data, tip).as_slice());
                rhs += j.transpose() * DVector::from_column_slice(f.wrench.as_slice());
            }
            let solved = h.cholesky().expect("H is SPD").solve(&rhs);
            let scale = solved.amax().max(1.0);
            for i in 0..n {
                assert!(
                    (solved[i] - qdd[i]).abs() < 1e-10 * scale,
                    "{name}: ABA qdd[{i}] {} vs {}",
                    qdd[i],
                    solved[i]
                );
            }
        }
    }
}

#[test]
fn fixed_joints_are_folded_and_off_chain_branches_ignored() {
    let model = Model::from_urdf(TRICKY, "world", "tool").unwrap();
    assert_eq!(model.dof(), 4);
    let names: Vec<_> = model.joints().iter().map(|j| j.name.as_str()).collect();
    assert_eq!(names, ["slide", "twist", "lift", "wrist"]);
    let frames: Vec<_> = model.frames().iter().map(|f| f.name.as_str()).collect();
    assert_eq!(
        frames,
        [
            "world",
            "base_link",
            "carriage",
            "arm1",
            "bracket_link",
            "rod",
            "hand",
            "tool"
        ]
    );
    // Axes are normalised, sign kept.
    let twist = &model.joints()[1];
    assert!((twist.axis - nalgebra::Vector3::new(0.0, -1.0, 0.0)).norm() < 1e-15);
    assert_eq!(
        (twist.lower, twist.upper, twist.max_velocity),
        (-2.0, 2.0, 2.0)
    );
    let wrist = &model.joints()[3];
    assert!(!wrist.has_position_limits());
    // The chain between two inner links is a sub-chain.
    let sub = Model::from_urdf(TRICKY, "carriage", "rod").unwrap();
    assert_eq!(sub.dof(), 2);
    // At q = 0 the folded chain places the tool exactly where the product of
    // all URDF origins does.
    let mut data = Data::new(&model);
    forward_kinematics(&model, &mut data, &[0.0; 4]).unwrap();
    let origins = [
        ([0.1, 0.2, 0.3], [0.1, 0.2, 0.3]),
        ([0.0, 0.0, 0.2], [0.0, 0.3, 0.0]),
        ([0.1, 0.0, 0.05], [0.5, 0.0, -0.4]),
        ([0.4, 0.02, 0.0], [0.0, 0.0, 0.7]),
        ([0.0, 0.0, 0.1], [-0.2, 0.1, 0.0]),
        ([0.0, 0.05, 0.2], [1.0, -0.5, 0.2]),
        ([0.05, 0.0, 0.12], [0.0, 0.4, 0.0]),
    ];
    let mut expected = fdcc::Transform::identity();
    for (xyz, rpy) in origins {
        expected = expected.compose(&fdcc::Transform::from_xyz_rpy(&xyz.into(), &rpy.into()));
    }
    let tip = frame_pose(&model, &data, model.tip());
    assert!((tip.pos - expected.pos).norm() < 1e-14 && (tip.rot - expected.rot).norm() < 1e-14);
}

#[test]
fn inputs_of_the_wrong_size_or_not_finite_are_rejected() {
    let model = UR10.model();
    let mut data = Data::new(&model);
    let q = [0.0; 6];
    assert!(matches!(
        forward_kinematics(&model, &mut data, &[0.0; 5]),
        Err(fdcc::Error::Dimension {
            expected: 6,
            got: 5,
            ..
        })
    ));
    assert!(matches!(
        aba(
            &model,
            &mut data,
            &q,
            &[0.0, f64::NAN, 0.0, 0.0, 0.0, 0.0],
            &q,
            &G,
            None
        ),
        Err(fdcc::Error::NonFinite { what: "qd" })
    ));
    assert!(matches!(
        rnea(
            &model,
            &mut data,
            &q,
            &q,
            &q,
            &[0.0, 0.0, f64::INFINITY],
            None
        ),
        Err(fdcc::Error::NonFinite { .. })
    ));
    assert!(crba(&model, &mut data, &[0.0; 7]).is_err());
}
