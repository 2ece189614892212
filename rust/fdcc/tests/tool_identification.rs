//! Tool identification against the closed form: readings synthesised from
//! a known tool (weight and lever in the sensor frame, plus offsets and
//! noise) give that tool back.
#![allow(clippy::unwrap_used)]

use fdcc::{Error, identify_tool};
use nalgebra::{UnitQuaternion, Vector3};

const G: [f64; 3] = [0.0, 0.0, -9.81];

struct Tool {
    mass: f64,
    com: Vector3<f64>,
    force_bias: Vector3<f64>,
    torque_bias: Vector3<f64>,
}

const TOOL: Tool = Tool {
    mass: 1.5,
    com: Vector3::new(0.012, -0.021, 0.083),
    force_bias: Vector3::new(3.0, -1.5, 7.2),
    torque_bias: Vector3::new(0.21, -0.12, 0.05),
};

/// A deterministic normal noise source (an LCG and Box-Muller).
struct Noise(u64);
impl Noise {
    fn uniform(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }
    fn normal(&mut self) -> f64 {
        let (u, v) = (self.uniform(), self.uniform());
        (-2.0 * u.ln()).sqrt() * (2.0 * std::f64::consts::PI * v).cos()
    }
}

/// The sensor's reading at rest at orientation `r` (sensor in base): the
/// tool's weight and its moment about the sensor's origin, in sensor axes,
/// plus the offsets and noise (N, N m standard deviations).
fn reading(tool: &Tool, r: &UnitQuaternion<f64>, noise: &mut Noise, sd: (f64, f64)) -> [f64; 6] {
    let g = r.inverse() * Vector3::from(G);
    let f = g * tool.mass + tool.force_bias;
    let t = tool.com.cross(&(g * tool.mass)) + tool.torque_bias;
    let mut w = [f.x, f.y, f.z, t.x, t.y, t.z];
    for (i, v) in w.iter_mut().enumerate() {
        *v += noise.normal() * if i < 3 { sd.0 } else { sd.1 };
    }
    w
}

fn xyzw(r: &UnitQuaternion<f64>) -> [f64; 4] {
    [r.i, r.j, r.k, r.w]
}

/// The sensor pointing down (its z along gravity), tilted by up to `angle`
/// about the base's x and y axes: what a wrist does near its start.
fn tilts(angle: f64) -> Vec<UnitQuaternion<f64>> {
    let down = UnitQuaternion::from_euler_angles(std::f64::consts::PI, 0.0, 0.3);
    let steps = [-1.0, 0.0, 1.0];
    let mut out = Vec::new();
    for a in steps {
        for b in steps {
            out.push(UnitQuaternion::from_euler_angles(a * angle, b * angle, 0.0) * down);
        }
    }
    out
}

fn identify(
    rs: &[UnitQuaternion<f64>],
    noise: &mut Noise,
    sd: (f64, f64),
) -> fdcc::Result<fdcc::ToolEstimate> {
    let q: Vec<[f64; 4]> = rs.iter().map(xyzw).collect();
    let w: Vec<[f64; 6]> = rs.iter().map(|r| reading(&TOOL, r, noise, sd)).collect();
    identify_tool(&q, &w, G)
}

#[test]
fn exact_readings_give_the_tool_back_to_the_last_digits() {
    let mut none = Noise(1);
    let e = identify(&tilts(0.5), &mut none, (0.0, 0.0)).unwrap();
    assert!((e.mass - TOOL.mass).abs() < 1e-12, "{e:?}");
    assert!((Vector3::from(e.com) - TOOL.com).norm() < 1e-12, "{e:?}");
    assert!(
        (Vector3::from(e.force_bias) - TOOL.force_bias).norm() < 1e-11,
        "{e:?}"
    );
    assert!(
        (Vector3::from(e.torque_bias) - TOOL.torque_bias).norm() < 1e-12,
        "{e:?}"
    );
    assert!(
        e.residual_force < 1e-11 && e.residual_torque < 1e-12,
        "{e:?}"
    );
    assert!(e.condition > 1.0 && e.condition < 20.0, "{e:?}");
}

#[test]
fn with_sensor_noise_the_mass_is_within_2_percent_and_the_com_within_2_mm() {
    // 0.1 N and 0.01 N m of noise in one reading per orientation; nine
    // orientations within 30 degrees of pointing down.
    for seed in 1..=20 {
        let mut noise = Noise(seed);
        let e = identify(&tilts(30f64.to_radians()), &mut noise, (0.1, 0.01)).unwrap();
        assert!(
            (e.mass - TOOL.mass).abs() < 0.02 * TOOL.mass,
            "seed {seed}: {e:?}"
        );
        assert!(
            (Vector3::from(e.com) - TOOL.com).norm() < 2e-3,
            "seed {seed}: {e:?}"
        );
        // The residuals are the noise's size (RMS of a 3-vector's norm).
        assert!(
            e.residual_force > 0.05 && e.residual_force < 0.3,
            "seed {seed}: {e:?}"
        );
        // What the fit predicts at an orientation it never saw is within
        // 0.5 N of the truth: compensated and tared, the wrist reads less.
        let other = UnitQuaternion::from_euler_angles(2.6, 0.4, 1.0);
        let g = other.inverse() * Vector3::from(G);
        let predicted = g * e.mass + Vector3::from(e.force_bias);
        let truth = g * TOOL.mass + TOOL.force_bias;
        assert!((predicted - truth).norm() < 0.5, "seed {seed}: {e:?}");
    }
}

#[test]
fn a_tilt_about_one_axis_is_enough_and_a_massless_tool_has_its_com_at_the_origin() {
    let down = UnitQuaternion::from_euler_angles(std::f64::consts::PI, 0.0, 0.0);
    let rs: Vec<_> = [-0.6, 0.0, 0.6]
        .iter()
        .map(|a| UnitQuaternion::from_euler_angles(*a, 0.0, 0.0) * down)
        .collect();
    let mut none = Noise(3);
    let e = identify(&rs, &mut none, (0.0, 0.0)).unwrap();
    assert!(
        (e.mass - TOOL.mass).abs() < 1e-9 && (Vector3::from(e.com) - TOOL.com).norm() < 1e-9,
        "{e:?}"
    );
    // Offsets only: no weight, so no lever to find.
    let q: Vec<[f64; 4]> = rs.iter().map(xyzw).collect();
    let w = vec![[1.0, 2.0, 3.0, 0.1, 0.2, 0.3]; 3];
    let e = identify_tool(&q, &w, G).unwrap();
    assert!(e.mass.abs() < 1e-12 && e.com == [0.0; 3], "{e:?}");
    assert!(
        (Vector3::from(e.force_bias) - Vector3::new(1.0, 2.0, 3.0)).norm() < 1e-12,
        "{e:?}"
    );
}

fn poses_error(r: fdcc::Result<fdcc::ToolEstimate>) -> String {
    match r {
        Err(e @ Error::Poses(_)) => e.to_string(),
        other => panic!("expected Error::Poses, got {other:?}"),
    }
}

#[test]
fn too_few_or_too_alike_orientations_are_refused_and_say_why() {
    let mut none = Noise(4);
    let rs = tilts(0.5);
    let e = poses_error(identify(&rs[..2], &mut none, (0.0, 0.0)));
    assert!(e.contains("2 orientation(s) given; at least 3"), "{e}");
    // Turning about the vertical changes nothing the sensor weighs.
    let down = UnitQuaternion::from_euler_angles(std::f64::consts::PI, 0.0, 0.0);
    let yawed: Vec<_> = (0..6)
        .map(|k| UnitQuaternion::from_euler_angles(0.0, 0.0, f64::from(k)) * down)
        .collect();
    let e = poses_error(identify(&yawed, &mut none, (0.0, 0.0)));
    assert!(
        e.contains("too alike") && e.contains("about the vertical"),
        "{e}"
    );
    // A degree apart: refused, not fitted to noise; ten degrees: taken.
    let e = poses_error(identify(&tilts(1f64.to_radians()), &mut none, (0.1, 0.01)));
    assert!(e.contains("too alike"), "{e}");
    assert!(identify(&tilts(10f64.to_radians()), &mut none, (0.1, 0.01)).is_ok());
}

#[test]
fn bad_input_is_named() {
    let rs = tilts(0.5);
    let q: Vec<[f64; 4]> = rs.iter().map(xyzw).collect();
    let mut noise = Noise(5);
    let w: Vec<[f64; 6]> = rs
        .iter()
        .map(|r| reading(&TOOL, r, &mut noise, (0.0, 0.0)))
        .collect();
    assert!(matches!(
        identify_tool(&q, &w[..8], G),
        Err(Error::Dimension {
            expected: 9,
            got: 8,
            ..
        })
    ));
    let mut nan = w.clone();
    nan[3][4] = f64::NAN;
    assert!(matches!(
        identify_tool(&q, &nan, G),
        Err(Error::NonFinite { .. })
    ));
    let mut not_unit = q.clone();
    not_unit[0] = [0.0, 0.0, 0.0, 2.0];
    let e = identify_tool(&not_unit, &w, G).unwrap_err();
    assert!(e.to_string().contains("not a unit quaternion"), "{e}");
    assert!(matches!(
        identify_tool(&q, &w, [0.0; 3]),
        Err(Error::InvalidParameter {
            field: "gravity",
            ..
        })
    ));
    // Gravity's sign mistaken: a negative mass, refused.
    let e = poses_error(identify_tool(&q, &w, [0.0, 0.0, 9.81]));
    assert!(e.contains("negative mass"), "{e}");
}
