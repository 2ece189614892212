//! Tool identification: the tool's mass and centre of mass, and the force
//! sensor's offsets, from readings held still at several orientations
//! (docs/tool-identification.md).
//!
//! At rest the sensor reads only the tool's weight plus its own offsets.
//! In sensor axes, with the gravity `g_i = R_i^T g` of orientation `R_i`:
//!
//! ```text
//! f_i = m g_i + b_f
//! t_i = c x (m g_i) + b_t = -[g_i]x p + b_t,   p = m c
//! ```
//!
//! This is the model the controller compensates (`tool/mass`,
//! `tool/com_*`, `gravity/*`). Both parts are linear: `(m, b_f)` from the
//! forces, `(p, b_t)` from the torques, then `c = p / m`. Each is a least
//! squares solution by SVD. Three gravity directions at least, not close
//! together (three distinct ones never lie on a line, so a tilt about one
//! axis serves); the regressors' condition numbers say how far apart they
//! were.

use nalgebra::{DMatrix, DVector};

use crate::error::{Error, Result};
use crate::spatial::{Transform, Vec3};

/// Orientations whose regressor is worse conditioned than this are
/// refused as too alike: gravity directions only a few degrees apart
/// (nine tilts of +-5 degrees come to about 28), where sensor noise would
/// be read as mass and lever. Tilts of tens of degrees give 2 to 10.
pub const MAX_CONDITION: f64 = 30.0;

/// Below this mass (kg) the centre of mass is not defined by the readings
/// (no weight to have a lever): it is reported as the sensor's origin.
pub const MIN_MASS_FOR_COM: f64 = 1e-3;

/// What [`identify_tool`] found.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ToolEstimate {
    /// The tool's mass (kg): `tool/mass`.
    pub mass: f64,
    /// Its centre of mass in the sensor frame (m): `tool/com_*`.
    pub com: [f64; 3],
    /// The sensor's force offset (N): what taring at rest without the
    /// tool's weight would remove.
    pub force_bias: [f64; 3],
    /// The sensor's torque offset (N m).
    pub torque_bias: [f64; 3],
    /// RMS over the readings of the force residual's norm (N).
    pub residual_force: f64,
    /// RMS over the readings of the torque residual's norm (N m).
    pub residual_torque: f64,
    /// The worse of the two regressors' condition numbers (gravity scaled
    /// to unit length): 2 to 10 for tilts of tens of degrees; large means
    /// the orientations were too alike.
    pub condition: f64,
}

/// Fits a [`ToolEstimate`] to readings at rest. `orientations` are the
/// sensor frame's in the base (quaternions `[x, y, z, w]`), `wrenches` the
/// readings there (`[fx fy fz tx ty tz]`, untared), `gravity` in the base
/// (m/s^2).
///
/// Errors: [`Error::Dimension`] if the lengths differ;
/// [`Error::NonFinite`] for NaN, infinity or a quaternion that is not a
/// rotation; [`Error::InvalidParameter`] for a zero gravity;
/// [`Error::Poses`] for fewer than three orientations, orientations too
/// alike ([`MAX_CONDITION`]), or a negative mass (a gravity or sensor
/// sign mistaken).
pub fn identify_tool(
    orientations: &[[f64; 4]],
    wrenches: &[[f64; 6]],
    gravity: [f64; 3],
) -> Result<ToolEstimate> {
    let g = check(orientations, wrenches, gravity)?;
    let g_norm = g.norm();
    let n = orientations.len();
    let r = regressors(orientations, wrenches, &g)?;
    let (x_f, cond_f) = solve(r.a_f.clone(), &r.b_f)?;
    let (x_t, cond_t) = solve(r.a_t.clone(), &r.b_t)?;
    let condition = cond_f.max(cond_t);
    if condition > MAX_CONDITION {
        return Err(Error::Poses(format!(
            "the orientations are too alike (condition {condition:.1}, at most {MAX_CONDITION}): \
             tilt the sensor further apart, by tens of degrees (turning it about the vertical \
             changes nothing it weighs)"
        )));
    }
    // Undo the scaling: the columns held g / |g|.
    let mass = x_f[0] / g_norm;
    let p = Vec3::new(x_t[0], x_t[1], x_t[2]) / g_norm;
    if mass < -MIN_MASS_FOR_COM {
        return Err(Error::Poses(format!(
            "the fit gives a negative mass ({mass:.4} kg): is gravity's sign right, and are the \
             readings the environment's push on the tool?"
        )));
    }
    let com = if mass > MIN_MASS_FOR_COM {
        p / mass
    } else {
        Vec3::zeros()
    };
    let rms = |a: &DMatrix<f64>, x: &DVector<f64>, b: &DVector<f64>| {
        let r = a * x - b;
        (r.norm_squared() / n as f64).sqrt()
    };
    Ok(ToolEstimate {
        mass: mass.max(0.0),
        com: com.into(),
        force_bias: [x_f[1], x_f[2], x_f[3]],
        torque_bias: [x_t[3], x_t[4], x_t[5]],
        residual_force: rms(&r.a_f, &x_f, &r.b_f),
        residual_torque: rms(&r.a_t, &x_t, &r.b_t),
        condition,
    })
}

/// The inputs' sizes and values; gravity as a vector.
fn check(orientations: &[[f64; 4]], wrenches: &[[f64; 6]], gravity: [f64; 3]) -> Result<Vec3> {
    let n = orientations.len();
    if wrenches.len() != n {
        return Err(Error::Dimension {
            what: "wrenches (one per orientation)",
            expected: n,
            got: wrenches.len(),
        });
    }
    if !gravity.iter().all(|g| g.is_finite()) || !wrenches.iter().flatten().all(|w| w.is_finite()) {
        return Err(Error::NonFinite {
            what: "tool identification input",
        });
    }
    let g = Vec3::from(gravity);
    if g.norm() < 1e-3 {
        return Err(Error::InvalidParameter {
            field: "gravity",
            index: None,
            reason: "is zero: a tool without weight cannot be weighed",
        });
    }
    if n < 3 {
        return Err(Error::Poses(format!(
            "{n} orientation(s) given; at least 3 are needed, tilted apart"
        )));
    }
    Ok(g)
}

/// The two linear problems: forces `[u_i | I] [m |g|; b_f] = f_i` and
/// torques `[-[u_i]x | I] [p |g|; b_t] = t_i`, with `u_i` gravity in
/// sensor axes scaled to unit length, so that the condition numbers
/// measure the orientations, not the units.
struct Regressors {
    a_f: DMatrix<f64>,
    b_f: DVector<f64>,
    a_t: DMatrix<f64>,
    b_t: DVector<f64>,
}

fn regressors(orientations: &[[f64; 4]], wrenches: &[[f64; 6]], g: &Vec3) -> Result<Regressors> {
    let n = orientations.len();
    let mut r = Regressors {
        a_f: DMatrix::zeros(3 * n, 4),
        b_f: DVector::zeros(3 * n),
        a_t: DMatrix::zeros(3 * n, 6),
        b_t: DVector::zeros(3 * n),
    };
    for (i, (q, w)) in orientations.iter().zip(wrenches).enumerate() {
        let t =
            Transform::from_position_quaternion([0.0; 3], *q, Transform::QUATERNION_NORM_TOLERANCE)
                .ok_or(Error::NonFinite {
                    what: "sensor orientation (not a unit quaternion x, y, z, w)",
                })?;
        let u = t.rot.transpose() * g / g.norm();
        // -[u]x, row by row.
        let skew = [[0.0, u[2], -u[1]], [-u[2], 0.0, u[0]], [u[1], -u[0], 0.0]];
        for k in 0..3 {
            let row = 3 * i + k;
            r.a_f[(row, 0)] = u[k];
            r.a_f[(row, 1 + k)] = 1.0;
            r.b_f[row] = w[k];
            for (c, v) in skew[k].iter().enumerate() {
                r.a_t[(row, c)] = *v;
            }
            r.a_t[(row, 3 + k)] = 1.0;
            r.b_t[row] = w[3 + k];
        }
    }
    Ok(r)
}

/// The least-squares solution of `a x = b` and `a`'s condition number.
fn solve(a: DMatrix<f64>, b: &DVector<f64>) -> Result<(DVector<f64>, f64)> {
    let cols = a.ncols();
    let svd = a.svd(true, true);
    let (max, min) = svd
        .singular_values
        .iter()
        .fold((0.0_f64, f64::INFINITY), |(hi, lo), s| {
            (hi.max(*s), lo.min(*s))
        });
    let condition = if min > 0.0 { max / min } else { f64::INFINITY };
    if !condition.is_finite() || condition > MAX_CONDITION {
        return Ok((DVector::zeros(cols), condition));
    }
    let x = svd
        .solve(b, 0.0)
        .map_err(|_| Error::Numerical("the tool identification's least squares"))?;
    Ok((x, condition))
}
