//! The aligned joint frames of the kinematic pass against the general
//! rotations they stand for.

use super::chain::*;
use crate::spatial::rpy_to_matrix;
use crate::spatial::{Mat3, Vec3};

fn rot_x((s, c): (f64, f64)) -> Mat3 {
    Mat3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c)
}

/// The parallel and perpendicular twists are told apart exactly, and
/// all three forms turn as the general one does, both ways.
#[test]
fn every_twist_turns_as_the_general_one() {
    let m = rpy_to_matrix(&Vec3::new(0.4, -0.9, 2.1));
    let quarter = (-1.0, 0.0);
    let general = (0.6, 0.8);
    assert_eq!(Twist::new((0.0, 1.0)), Twist::Parallel);
    assert_eq!(Twist::new(quarter), Twist::Quarter(-1.0));
    assert_eq!(Twist::new(general), Twist::General(0.6, 0.8));
    // An rpy of pi/2 or 0 as a URDF has it is a quarter turn or none.
    let (s, c) = std::f64::consts::FRAC_PI_2.sin_cos();
    assert_eq!(Twist::new((s, c)), Twist::Quarter(1.0));
    assert_eq!(Twist::new((-s, c)), Twist::Quarter(-1.0));
    assert_eq!(Twist::new((1e-17, 1.0)), Twist::Parallel);
    assert_eq!(Twist::new((1e-9, 1.0)), Twist::General(1e-9, 1.0));
    let near = Twist::new((s, c)).turn(&m, 1.0);
    for (a, b) in near.iter().zip(turn_about_x(&m, s, c).iter()) {
        assert!((a - b).abs() <= 1e-15, "{a} vs {b}");
    }
    for (s, c) in [(0.0, 1.0), quarter, (1.0, 0.0), general] {
        for sign in [1.0, -1.0] {
            let expected = turn_about_x(&m, sign * s, c);
            assert_eq!(Twist::new((s, c)).turn(&m, sign), expected);
        }
    }
}

/// An offset along one axis is told apart exactly and rotates as the
/// full product does.
#[test]
fn every_offset_rotates_as_the_full_product() {
    let rot = rpy_to_matrix(&Vec3::new(-1.3, 0.2, 0.8));
    let cases = [
        (Vec3::new(0.3, 0.0, 0.0), Offset::X(0.3)),
        (Vec3::new(0.0, -0.2, 0.0), Offset::Y(-0.2)),
        (Vec3::new(0.0, 0.0, 0.6), Offset::Z(0.6)),
        (Vec3::zeros(), Offset::X(0.0)),
    ];
    for (p, expected) in cases {
        assert_eq!(Offset::new(p), expected);
        assert_eq!(Offset::new(p).rotated(&rot), rot * p);
    }
    let p = Vec3::new(0.0, 1e-300, 0.4);
    assert_eq!(Offset::new(p), Offset::General(p));
    assert_eq!(Offset::new(p).rotated(&rot), rot * p);
}

/// Every constant joint rotation splits into Z(a) X(b) Z(g), to rounding,
/// also next to the gimbal cases (z axis kept or flipped) where `a` is
/// ill-conditioned; signed permutations split exactly.
#[test]
fn a_rotation_splits_into_turns_about_z_x_z() {
    let mut cases = vec![Mat3::identity(), rot_x((0.0, -1.0))];
    for (r, p, y) in [
        (0.3, -1.2, 2.9),
        (1e-13, 2e-14, 0.7),
        (std::f64::consts::PI - 1e-12, 1e-13, -2.0),
        (std::f64::consts::FRAC_PI_2, 0.0, 0.0),
        (0.0, std::f64::consts::FRAC_PI_2, 0.0),
        (-2.2, 0.4, 1.1),
    ] {
        cases.push(rpy_to_matrix(&Vec3::new(r, p, y)));
    }
    let permutation = Mat3::new(0.0, 0.0, 1.0, -1.0, 0.0, 0.0, 0.0, -1.0, 0.0);
    cases.push(permutation);
    for f in &cases {
        let a = leading_turn(f);
        let g = rot_z(a).transpose() * f;
        let (twist, turn) = twist_and_turn(&g);
        let back = rot_z(a) * rot_x(twist) * rot_z(turn);
        for (x, y) in back.iter().zip(f.iter()) {
            assert!((x - y).abs() < 1e-15, "{f} split into {back}");
        }
    }
    let a = leading_turn(&permutation);
    let g = rot_z(a).transpose() * permutation;
    let (twist, turn) = twist_and_turn(&g);
    assert_eq!(rot_z(a) * rot_x(twist) * rot_z(turn), permutation);
}
