//! Converting: FDCC parameters with the fitted responses, and the
//! warnings where the URDF's joint limits cannot follow them.

use super::fit::{fit_axis, peaks};
use super::{AXES, AxisFit, Conversion, FziController, RobotAt, STEP};
use crate::fzi::{self, FziGains};

/// The apparent masses (kg; kg m^2) along the compliance axes of a model
/// with `link_mass` links and FZI's tip, at `q0`; FZI's tip alone without a
/// robot.
pub(crate) fn apparent_inertia(
    robot: Option<&RobotAt>,
    link_mass: f64,
) -> Result<[f64; 6], String> {
    let Some(r) = robot else {
        return Ok([
            fzi::TIP_MASS,
            fzi::TIP_MASS,
            fzi::TIP_MASS,
            fzi::TIP_INERTIA,
            fzi::TIP_INERTIA,
            fzi::TIP_INERTIA,
        ]);
    };
    let gains = FziGains {
        link_mass,
        ..FziGains::example()
    };
    let lambda = fzi::FziController::new(r.model, &gains, r.q0)?.cartesian_inertia(r.q0)?;
    Ok(std::array::from_fn(|i| lambda[(i, i)]))
}

/// The fastest the tool can move (`limit` = the joints' velocity limits) or
/// accelerate (their acceleration limits) along each compliance axis at
/// `q0` (m/s or m/s^2; rad for rotations). Infinite where the URDF has none.
pub(crate) fn tool_limits(
    r: &RobotAt,
    limit: impl Fn(&fdcc::Joint) -> f64,
) -> Result<[f64; 6], String> {
    let mut data = fdcc::Data::new(r.model);
    fdcc::forward_kinematics(r.model, &mut data, r.q0).map_err(|e| e.to_string())?;
    let jac = fdcc::jacobian(r.model, &mut data, r.model.tip()).clone();
    let rot = fdcc::frame_pose(r.model, &data, r.model.tip()).rot;
    let pinv = jac
        .clone()
        .pseudo_inverse(1e-9)
        .map_err(|e| format!("Jacobian: {e}"))?;
    let mut out = [f64::INFINITY; 6];
    for (axis, tool) in out.iter_mut().enumerate() {
        // A unit twist along the compliance axis, in base axes.
        let dir = rot.column(axis % 3).into_owned();
        let mut twist = nalgebra::DVector::<f64>::zeros(6);
        for k in 0..3 {
            twist[(axis / 3) * 3 + k] = dir[k];
        }
        let qd = &pinv * twist;
        for (j, joint) in r.model.joints().iter().enumerate() {
            let l = limit(joint);
            if qd[j].abs() > 1e-12 && l.is_finite() {
                *tool = tool.min(l / qd[j].abs());
            }
        }
    }
    Ok(out)
}

/// Converts one FZI controller for a robot running at `rate` Hz.
pub fn convert(
    c: &FziController,
    rate: f64,
    robot: Option<&RobotAt>,
) -> Result<Conversion, String> {
    if !(rate > 0.0 && rate <= 10_000.0) {
        return Err(format!("--rate {rate}: must be in (0, 10000] Hz"));
    }
    let g = &c.gains;
    let fzi_inertia = apparent_inertia(robot, g.link_mass)?;
    let mut fits = Vec::with_capacity(6);
    for (axis, inertia) in fzi_inertia.iter().enumerate() {
        fits.push(
            fit_axis(g, axis, *inertia, rate, robot).map_err(|e| format!("{}: {e}", c.name))?,
        );
    }
    let fits: [AxisFit; 6] = fits.try_into().map_err(|_| "six axes".to_owned())?;
    let mut p = fdcc::Params {
        stiffness: g.stiffness,
        pd_d: [0.0; 6],
        error_scale: 1.0,
        solver_iterations: 0,
        ..fdcc::Params::default()
    };
    // A fast FZI response needs a light end effector: FDCC's links stay two
    // orders of magnitude lighter, and its internal steps short against the
    // fastest natural period.
    let lightest = fits[..3]
        .iter()
        .map(|f| f.mass)
        .fold(f64::INFINITY, f64::min);
    p.link_mass = p.link_mass.min(lightest / 100.0);
    let fastest = fits.iter().map(|f| f.omega).fold(0.0, f64::max);
    p.internal_rate = p.internal_rate.max((20.0 * fastest).ceil());
    // FDCC's own links add their apparent mass at the compliance point
    // (exactly, for a six-joint chain away from singularities): take it off
    // the end effector's.
    let ours = apparent_inertia(robot, p.link_mass)?;
    let links: [f64; 6] = std::array::from_fn(|i| {
        if robot.is_some() {
            ours[i]
                - if i < 3 {
                    fzi::TIP_MASS
                } else {
                    fzi::TIP_INERTIA
                }
        } else {
            0.0
        }
    });
    // FDCC's apparent mass along an axis is (m (1 + p) + links) / p: the
    // net wrench of eq. 8 holds the inertia force F_in = -m xdd, which the PD
    // (eq. 13) scales by p and the virtual end effector's own m adds to.
    // One mass for the three translations, set by x at p = 1; y and z get
    // their frequencies through their PD gains.
    let mass = (fits[0].mass - links[0]) / 2.0;
    if mass <= 0.0 {
        return Err(format!(
            "{}: the FZI response at {rate} Hz (95 % in {:.3} s) needs an apparent mass of {:.4} kg, \
             lighter than FDCC's links ({:.4} kg at q0): too fast to reproduce",
            c.name, fits[0].fzi.t95, fits[0].mass, links[0]
        ));
    }
    p.end_effector_mass = mass;
    for i in 0..3 {
        let room = fits[i].mass - mass;
        if room <= 0.0 {
            return Err(format!(
                "{}: {} is too fast next to x to reproduce at {rate} Hz",
                c.name, AXES[i]
            ));
        }
        p.pd_p[i] = (mass + links[i]) / room;
        // The damper's ratio to the spring sets zeta whatever p is.
        p.damping[i] = fits[i].damping;
    }
    for i in 3..6 {
        let inertia = (fits[i].mass - links[i]) / 2.0;
        if inertia <= 0.0 {
            return Err(format!(
                "{}: {} is too fast to reproduce at {rate} Hz",
                c.name, AXES[i]
            ));
        }
        p.end_effector_inertia[i - 3] = inertia;
        p.pd_p[i] = 1.0;
        p.damping[i] = fits[i].damping;
    }
    // FZI clamps the pose error; the same force and torque cap FDCC's spring.
    let cap = |k: &[f64]| k.iter().cloned().fold(0.0, f64::max);
    p.max_spring_wrench = [
        cap(&g.stiffness[..3]) * fzi::ERROR_CLAMP[0],
        cap(&g.stiffness[3..]) * fzi::ERROR_CLAMP[1],
    ];
    p.validate().map_err(|e| format!("{}: {e}", c.name))?;
    let mut warnings = Vec::new();
    if let Some(r) = robot {
        let speeds = tool_limits(r, |j| j.max_velocity)?;
        let accelerations = tool_limits(r, |j| j.max_acceleration)?;
        for (i, fit) in fits.iter().enumerate() {
            let size = STEP[i / 3];
            let (v, a) = peaks(fit, size);
            let (unit, step_unit) = if i < 3 { ("m", "m") } else { ("rad", "rad") };
            for (what, peak, limit, per, urdf) in [
                ("faster", v, speeds[i], "/s", "velocity"),
                ("harder", a, accelerations[i], "/s^2", "acceleration"),
            ] {
                if peak > limit {
                    warnings.push(format!(
                        "{}: a {size} {step_unit} step along {} peaks at {peak:.2} {unit}{per}, {what} than the \
                         joints allow here ({limit:.2} {unit}{per} at q0, URDF {urdf} limits): FDCC holds the \
                         joints to their limits and takes longer than FZI's (unlimited) solver",
                        c.name, AXES[i]
                    ));
                }
            }
        }
    } else {
        warnings.push(format!(
            "{}: without --robot the FZI model's link masses ({} kg each) are left out and no speed \
             check is made; pass the robot's URDF for a closer match",
            c.name, g.link_mass
        ));
    }
    Ok(Conversion {
        name: c.name.clone(),
        fits,
        params: p,
        warnings,
        fzi_inertia,
    })
}
