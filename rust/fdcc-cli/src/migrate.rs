//! `fdcc migrate-fzi`: an FZI `cartesian_controllers` compliance controller
//! YAML (ROS 1 or ROS 2 names) to FDCC parameters that move the tool the
//! same way at a given control rate.
//!
//! FZI's solver advances a fixed 0.02 s of virtual time per iteration
//! whatever the control period, with a velocity factor of 0.9 per step and a
//! hard-coded 1 kg tip ([`crate::fzi`]), so its gains only mean something
//! together with the rate. Per axis, the FZI loop is linear (`iterations`
//! Euler steps of error, PD and model per update); its 50 mm step response is
//! simulated at the rate, and an FDCC spring-damper-mass with the same
//! stiffness (so a push deflects the tool by the same F / K) is chosen to
//! reach 95 % as fast with the same overshoot.

use fdcc::Transform;
use fdcc::spatial::{Vec3, axis_angle, log_rotation};
use serde_norway::Value;

use crate::fzi::{self, FziGains};

const AXES: [&str; 6] = ["trans_x", "trans_y", "trans_z", "rot_x", "rot_y", "rot_z"];
/// The size of the step the responses are matched on (m; rad for rotations).
pub const STEP: [f64; 2] = [0.05, 0.1];
/// Longest simulated response (s).
const HORIZON: f64 = 30.0;

/// One FZI compliance controller of a YAML file.
#[derive(Clone, Debug)]
pub struct FziController {
    /// Its name (the YAML key).
    pub name: String,
    /// Its parameters, ROS 1 layout (ROS 2's `ros__parameters` removed).
    pub node: Value,
    /// Whether the file was a ROS 2 one (its `iterations` default is 1).
    pub ros2: bool,
    /// What shapes its motion.
    pub gains: FziGains,
}

/// How a step response looks.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Response {
    /// Time to 95 % of the step (s), interpolated between samples.
    pub t95: f64,
    /// Overshoot as a fraction of the step (0 if none).
    pub overshoot: f64,
}

/// The FDCC parameters of one axis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxisFit {
    /// The FZI response at the rate.
    pub fzi: Response,
    /// Damping ratio and natural frequency (rad/s) of the FDCC equivalent.
    pub zeta: f64,
    /// See `zeta`.
    pub omega: f64,
    /// Apparent mass or inertia `K / omega^2` (kg, kg m^2).
    pub mass: f64,
    /// Damping `2 zeta K / omega` (N s/m, N m s/rad).
    pub damping: f64,
}

fn number(v: &Value, path: &str) -> Result<f64, String> {
    v.as_f64()
        .or_else(|| v.as_i64().map(|i| i as f64))
        .ok_or_else(|| format!("`{path}` must be a number"))
}

fn get<'a>(v: &'a Value, path: &[&str]) -> Option<&'a Value> {
    path.iter().try_fold(v, |v, k| v.get(*k))
}

/// Whether `node` is an FZI compliance controller's parameters.
fn is_compliance(node: &Value) -> bool {
    let typed = node
        .get("type")
        .and_then(Value::as_str)
        .is_some_and(|t| t.contains("CartesianComplianceController"));
    typed || (node.get("stiffness").is_some() && node.get("end_effector_link").is_some())
}

/// The compliance controllers of an FZI YAML (or the one named).
pub fn read(yaml: &str, controller: Option<&str>) -> Result<Vec<FziController>, String> {
    let root: Value = serde_norway::from_str(yaml).map_err(|e| format!("not valid YAML: {e}"))?;
    let Value::Mapping(top) = &root else {
        return Err("the file is not a mapping of controllers".to_owned());
    };
    let mut found = Vec::new();
    for (key, value) in top {
        let Some(name) = key.as_str() else { continue };
        // ROS 2: `name: {ros__parameters: {...}}`.
        let (node, ros2) = match value.get("ros__parameters") {
            Some(p) => (p, true),
            None => (value, false),
        };
        if controller.is_some_and(|c| c != name) || !is_compliance(node) {
            continue;
        }
        found.push(FziController {
            name: name.to_owned(),
            node: node.clone(),
            ros2,
            gains: gains(node, ros2).map_err(|e| format!("{name}: {e}"))?,
        });
    }
    match (found.is_empty(), controller) {
        (true, Some(c)) => Err(format!("no compliance controller `{c}` in the file")),
        (true, None) => Err("no FZI compliance controller in the file (a `type` with \
                             CartesianComplianceController, or `stiffness` and `end_effector_link`)"
            .to_owned()),
        _ => Ok(found),
    }
}

fn gains(node: &Value, ros2: bool) -> Result<FziGains, String> {
    let mut g = FziGains {
        stiffness: [0.0; 6],
        p: [0.0; 6],
        d: [0.0; 6],
        error_scale: 1.0,
        iterations: if ros2 { 1 } else { 10 },
        link_mass: fzi::DEFAULT_LINK_MASS,
    };
    for (i, axis) in AXES.iter().enumerate() {
        let k = get(node, &["stiffness", axis])
            .ok_or_else(|| format!("`stiffness/{axis}` is missing"))?;
        g.stiffness[i] = number(k, &format!("stiffness/{axis}"))?;
        let p = get(node, &["pd_gains", axis, "p"])
            .ok_or_else(|| format!("`pd_gains/{axis}/p` is missing"))?;
        g.p[i] = number(p, &format!("pd_gains/{axis}/p"))?;
        if let Some(d) = get(node, &["pd_gains", axis, "d"]) {
            g.d[i] = number(d, &format!("pd_gains/{axis}/d"))?;
        }
        let valid =
            |x: f64, positive: bool| x.is_finite() && if positive { x > 0.0 } else { x >= 0.0 };
        if !(valid(g.stiffness[i], true) && valid(g.p[i], true) && valid(g.d[i], false)) {
            return Err(format!(
                "`stiffness/{axis}` and `pd_gains/{axis}/p` must be > 0, `d` >= 0"
            ));
        }
    }
    if let Some(v) = get(node, &["solver", "error_scale"]) {
        g.error_scale = number(v, "solver/error_scale")?;
    }
    if let Some(v) = get(node, &["solver", "iterations"]) {
        let n = number(v, "solver/iterations")?;
        if !(1.0..=1000.0).contains(&n) || n.fract() != 0.0 {
            return Err("`solver/iterations` must be a whole number in [1, 1000]".to_owned());
        }
        g.iterations = n as u32;
    }
    if let Some(v) = get(node, &["solver", "forward_dynamics", "link_mass"]) {
        g.link_mass = number(v, "solver/forward_dynamics/link_mass")?;
    }
    if !(g.error_scale > 0.0
        && g.error_scale.is_finite()
        && g.link_mass > 0.0
        && g.link_mass.is_finite())
    {
        return Err(
            "`solver/error_scale` and `solver/forward_dynamics/link_mass` must be > 0".to_owned(),
        );
    }
    Ok(g)
}

/// Time to 95 % and overshoot of a sampled unit step response.
fn response(samples: &[(f64, f64)]) -> Option<Response> {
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
fn normalized_step(zeta: f64) -> (Vec<(f64, f64)>, f64) {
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
fn normalized_response(zeta: f64) -> Response {
    response(&normalized_step(zeta).0).unwrap_or(Response {
        t95: f64::INFINITY,
        overshoot: 0.0,
    })
}

/// The damping ratio whose step overshoots by `overshoot` (1 for none).
fn zeta_for(overshoot: f64) -> f64 {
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

/// The robot a conversion is for: the FZI model's (and FDCC's) apparent
/// masses at `q0` and the URDF's joint speed limits.
pub struct RobotAt<'a> {
    /// The chain from `robot_base_link` to `end_effector_link`.
    pub model: &'a fdcc::Model,
    /// A typical configuration.
    pub q0: &'a [f64],
}

/// The result for one controller.
#[derive(Clone, Debug)]
pub struct Conversion {
    /// The controller's name.
    pub name: String,
    /// Per axis (compliance frame): the FZI response and its FDCC equivalent.
    pub fits: [AxisFit; 6],
    /// The FDCC parameters (the physical ones; the rest default).
    pub params: fdcc::Params,
    /// What the user should know (speeds beyond the URDF's limits...).
    pub warnings: Vec<String>,
    /// Apparent masses of FZI's model along the compliance axes.
    pub fzi_inertia: [f64; 6],
}

/// The apparent masses (kg; kg m^2) along the compliance axes of a model
/// with `link_mass` links and FZI's tip, at `q0`; FZI's tip alone without a
/// robot.
fn apparent_inertia(robot: Option<&RobotAt>, link_mass: f64) -> Result<[f64; 6], String> {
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
fn tool_limits(r: &RobotAt, limit: impl Fn(&fdcc::Joint) -> f64) -> Result<[f64; 6], String> {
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

/// The FDCC type for an FZI controller type.
fn fdcc_type(fzi_type: Option<&str>) -> &'static str {
    match fzi_type {
        Some(t) if t.starts_with("velocity_controllers/") => {
            "fdcc_controllers/VelocityCartesianComplianceController"
        }
        _ => "fdcc_controllers/CartesianComplianceController",
    }
}

fn fmt(x: f64) -> String {
    // Enough digits to reproduce the fit, none of the noise.
    let s = format!("{x:.6}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s.is_empty() || s == "-" {
        "0".to_owned()
    } else {
        s.to_owned()
    }
}

/// The rows of the parameter table directly under `group` (e.g.
/// `stiffness`, `pd_gains/trans_x`) as one flow mapping of their values in
/// `p`, at `indent`: `  stiffness: {trans_x: 500, ...}`.
fn table_group(p: &fdcc::Params, group: &str, indent: &str) -> String {
    let prefix = format!("{group}/");
    let parts: Vec<String> = fdcc::params::table::rows()
        .filter_map(|r| {
            let name = r.path.strip_prefix(&prefix)?;
            (!name.contains('/')).then(|| format!("{name}: {}", fmt(r.get(p))))
        })
        .collect();
    let name = group.rsplit('/').next().unwrap_or(group);
    format!("{indent}{name}: {{{}}}\n", parts.join(", "))
}

/// One row of the parameter table as `  path: value` (a top-level path).
fn table_value(p: &fdcc::Params, path: &str) -> String {
    let value = p.get(path).map_or_else(|e| e.to_string(), fmt);
    format!("  {path}: {value}\n")
}

/// The FDCC YAML of one converted controller, every conversion explained.
pub fn to_yaml(
    c: &FziController,
    conv: &Conversion,
    rate: f64,
    command: &str,
) -> Result<String, String> {
    let g = &c.gains;
    let p = &conv.params;
    let mut out = String::new();
    let speedup = f64::from(g.iterations) * fzi::STEP * rate;
    out += &format!(
        "# FDCC parameters for the FZI compliance controller `{}` at {} Hz, written by\n#   {command}\n",
        c.name,
        fmt(rate)
    );
    out += &format!(
        "# FZI's solver advances a fixed {} s of virtual time per iteration whatever the period:\n\
         # iterations: {} at {} Hz runs its model {} times faster than real time, with its velocity\n\
         # scaled by {} after every step (its only damping), error_scale {} and a hard-coded\n\
         # {} kg / {} kg m^2 tip on {} kg links. Per axis, that loop's {} m (rotations: {} rad)\n\
         # step response was simulated at {} Hz; FDCC gets the same stiffness (a push F deflects\n\
         # the tool by F / K in both) and a mass and damper that reach 95 % as fast with the same\n\
         # overshoot:\n",
        fzi::STEP,
        g.iterations,
        fmt(rate),
        fmt(speedup),
        fzi::VELOCITY_FACTOR,
        fmt(g.error_scale),
        fzi::TIP_MASS,
        fzi::TIP_INERTIA,
        fmt(g.link_mass),
        STEP[0],
        STEP[1],
        fmt(rate)
    );
    for (i, f) in conv.fits.iter().enumerate() {
        out += &format!(
            "#   {:7} FZI p {} d {} on {} {}: 95 % in {:.3} s, overshoot {:.1} %  ->  zeta {:.3}, \
             omega {:.1} rad/s\n",
            AXES[i],
            fmt(g.p[i]),
            fmt(g.d[i]),
            fmt(conv.fzi_inertia[i]),
            if i < 3 { "kg" } else { "kg m^2" },
            f.fzi.t95,
            100.0 * f.fzi.overshoot,
            f.zeta,
            f.omega
        );
    }
    out += &format!(
        "# FZI clamps the pose error at {} m and {} rad; limits/spring_force and spring_torque cap\n\
         # FDCC's spring at the same force and torque.\n",
        fzi::ERROR_CLAMP[0],
        fzi::ERROR_CLAMP[1]
    );
    for w in &conv.warnings {
        out += &format!("# WARNING: {w}\n");
    }
    out += &format!("{}:\n", c.name);
    out += &format!(
        "  type: \"{}\"\n",
        fdcc_type(c.node.get("type").and_then(Value::as_str))
    );
    // Frames, joints, topics and the rest carry over as they are.
    if let Value::Mapping(m) = &c.node {
        for (k, v) in m {
            let Some(key) = k.as_str() else { continue };
            if matches!(
                key,
                "type"
                    | "stiffness"
                    | "damping"
                    | "pd_gains"
                    | "solver"
                    | "end_effector"
                    | "limits"
            ) {
                continue;
            }
            let mut one = serde_norway::Mapping::new();
            one.insert(k.clone(), v.clone());
            let text = serde_norway::to_string(&Value::Mapping(one)).map_err(|e| e.to_string())?;
            for line in text.lines() {
                out += &format!("  {line}\n");
            }
        }
    }
    out += "  # kept from FZI: the deflection under a push is F / K\n";
    out += &table_group(p, "stiffness", "  ");
    out += "  # 2 zeta K / omega: FDCC's damper stands for FZI's velocity factor and PD\n";
    out += &table_group(p, "damping", "  ");
    out += "  # apparent mass K / omega^2 = (m (1 + p) + links) / p (F_in of eq. 8 counts m once\n";
    out += "  # more); x sets m at p = 1, y and z their pd_gains\n";
    out += &format!("  end_effector:\n    mass: {}\n", fmt(p.end_effector_mass));
    out += &table_group(p, "end_effector/inertia", "    ");
    out += "  pd_gains:\n";
    for axis in AXES {
        out += &table_group(p, &format!("pd_gains/{axis}"), "    ");
    }
    out += "  # FDCC steps in real time, 20 steps or more per natural period; no iteration count\n";
    out += &table_group(p, "solver", "  ");
    out += &table_value(p, "internal_rate");
    out += "  # two orders of magnitude below the end effector\n";
    out += &table_value(p, "link_mass");
    let limits = ["spring_force", "spring_torque"];
    let parts: Vec<String> = limits
        .iter()
        .map(|l| {
            format!(
                "{l}: {}",
                fmt(p.get(&format!("limits/{l}")).unwrap_or(f64::NAN))
            )
        })
        .collect();
    out += &format!("  limits: {{{}}}\n", parts.join(", "));
    Ok(out)
}
