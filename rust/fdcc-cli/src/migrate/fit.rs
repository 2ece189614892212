//! Fitting: the FZI loop's step response per axis, and the damping ratio
//! and natural frequency of a second-order model with the same response.

use fdcc::Transform;
use fdcc::spatial::{Vec3, axis_angle, log_rotation};

use super::{AXES, AxisFit, HORIZON, Response, RobotAt, STEP};
use crate::fzi::{self, FziGains};

/// Time to 95 % and overshoot of a sampled unit step response.
pub(crate) fn response(samples: &[(f64, f64)]) -> Option<Response> {
    let mut t95 = None;
    let mut peak: f64 = 0.0;
    for w in samples.windows(2) {
        let ((t0, x0), (t1, x1)) = (w[0], w[1]);
        if t95.is_none() && x0 < 0.95 && x1 >= 0.95 {
            t95 = Some(t0 + (t1 - t0) * (0.95 - x0) / (x1 - x0));
        }
        peak = peak.max(x1);
    }
    Some(Response {
        t95: t95?,
        overshoot: (peak - 1.0).max(0.0),
    })
}

/// The FZI loop on one axis at `rate` (Hz): a unit target step, `inertia`
/// the FZI model's apparent mass along the axis.
pub fn fzi_axis_response(
    g: &FziGains,
    axis: usize,
    inertia: f64,
    rate: f64,
) -> Result<Response, String> {
    let (k, p, d) = (g.stiffness[axis], g.p[axis], g.d[axis]);
    let (mut x, mut v, mut e_prev) = (0.0_f64, 0.0_f64, 0.0_f64);
    let mut samples = vec![(0.0, 0.0)];
    let updates = (HORIZON * rate) as usize;
    for n in 1..=updates {
        for _ in 0..g.iterations {
            let e = k * (1.0 - x);
            let u = g.error_scale * (p * e + d * (e - e_prev) / fzi::STEP);
            e_prev = e;
            x += v * fzi::STEP;
            v = (v + u / inertia * fzi::STEP) * fzi::VELOCITY_FACTOR;
        }
        if !x.is_finite() || x.abs() > 1e3 {
            return Err(format!(
                "{}: the FZI loop is unstable at {rate} Hz (it diverges within {n} updates)",
                AXES[axis]
            ));
        }
        samples.push((n as f64 / rate, x));
    }
    response(&samples).ok_or_else(|| {
        format!(
            "{}: the FZI loop does not reach 95 % within {HORIZON} s",
            AXES[axis]
        )
    })
}

/// The FZI controller itself on the robot: a step along (or about)
/// compliance axis `axis` from `q0`, the robot where it is commanded.
pub fn fzi_robot_response(
    g: &FziGains,
    axis: usize,
    r: &RobotAt,
    rate: f64,
) -> Result<Response, String> {
    let mut fzi = fzi::FziController::new(r.model, g, r.q0)?;
    let start = fzi.pose(r.q0);
    let size = STEP[axis / 3];
    let mut unit = Vec3::zeros();
    unit[axis % 3] = 1.0;
    let target = if axis < 3 {
        Transform::new(start.rot, start.pos + start.rot * unit * size)
    } else {
        Transform::new(start.rot * axis_angle(&unit, size), start.pos)
    };
    let mut q = r.q0.to_vec();
    let mut samples = vec![(0.0, 0.0)];
    for n in 1..=(HORIZON * rate) as usize {
        q = fzi.update(&q, &target, &[0.0; 6]).to_vec();
        let pose = fzi.pose(&q);
        let progress = if axis < 3 {
            (start.rot * unit).dot(&(pose.pos - start.pos))
        } else {
            unit.dot(&log_rotation(&(start.rot.transpose() * pose.rot)))
        } / size;
        if !progress.is_finite() || progress.abs() > 1e3 {
            return Err(format!(
                "{}: the FZI controller is unstable at {rate} Hz",
                AXES[axis]
            ));
        }
        samples.push((n as f64 / rate, progress));
        // Settled: no need to run the whole horizon.
        if n as f64 > 2.0 * rate
            && samples
                .iter()
                .rev()
                .take(rate as usize)
                .all(|(_, x)| (x - 1.0).abs() < 1e-3)
        {
            break;
        }
    }
    response(&samples).ok_or_else(|| {
        format!(
            "{}: the FZI controller does not reach 95 % within {HORIZON} s",
            AXES[axis]
        )
    })
}

/// The unit step of `x'' + 2 zeta x' + x = 1` from rest (time in 1/omega):
/// samples `(t, x)` and the peak speed.
pub(crate) fn normalized_step(zeta: f64) -> (Vec<(f64, f64)>, f64) {
    let dt = 1e-3;
    let (mut x, mut v, mut vmax, mut t) = (0.0_f64, 0.0_f64, 0.0_f64, 0.0);
    let mut samples = vec![(0.0, 0.0)];
    while t < 60.0 {
        // Semi-implicit Euler is plenty at 1e-3 of the natural period.
        v += (1.0 - x - 2.0 * zeta * v) * dt;
        x += v * dt;
        t += dt;
        vmax = vmax.max(v.abs());
        samples.push((t, x));
    }
    (samples, vmax)
}

/// The step response of `x'' + 2 zeta x' + x = 1` (time in 1/omega).
pub(crate) fn normalized_response(zeta: f64) -> Response {
    response(&normalized_step(zeta).0).unwrap_or(Response {
        t95: f64::INFINITY,
        overshoot: 0.0,
    })
}

/// The damping ratio whose step overshoots by `overshoot` (1 for none).
pub(crate) fn zeta_for(overshoot: f64) -> f64 {
    if overshoot <= 1e-6 {
        return 1.0;
    }
    let l = overshoot.ln();
    -l / (std::f64::consts::PI * std::f64::consts::PI + l * l).sqrt()
}

/// The FDCC spring-damper-mass of one axis matching the FZI response: the
/// FZI controller's on the robot when there is one, else the per-axis model's.
pub fn fit_axis(
    g: &FziGains,
    axis: usize,
    inertia: f64,
    rate: f64,
    robot: Option<&RobotAt>,
) -> Result<AxisFit, String> {
    let fzi = match robot {
        Some(r) => fzi_robot_response(g, axis, r, rate)?,
        None => fzi_axis_response(g, axis, inertia, rate)?,
    };
    let zeta = zeta_for(fzi.overshoot);
    let omega = normalized_response(zeta).t95 / fzi.t95;
    let k = g.stiffness[axis];
    Ok(AxisFit {
        fzi,
        zeta,
        omega,
        mass: k / (omega * omega),
        damping: 2.0 * zeta * k / omega,
    })
}

/// Peak speed and acceleration of the fitted axis for a step of `size`:
/// the FDCC equivalent's, so the FZI controller's up to the fit.
pub fn peaks(fit: &AxisFit, size: f64) -> (f64, f64) {
    let vmax = normalized_step(fit.zeta).1;
    // The largest acceleration is the initial one, omega^2 times the step.
    (vmax * fit.omega * size, fit.omega * fit.omega * size)
}
