//! The tool's inertia (docs/architecture.md, "The tool's inertia").
//!
//! The sensor between flange and tool reads the tool's weight and its
//! inertial force, `m (g - a)` at its centre of mass. The weight is known
//! and removed (stage 3). The inertial force `-m a` is a mass on the
//! robot's real acceleration, which trails the virtual model's by the
//! loop's lag `L`: `m_v a_v(t) = F - m a_v(t - L)`, a neutral delay
//! equation, unstable as soon as the tool is heavier than the virtual end
//! effector (the tool's inertia cancels the virtual mass).
//!
//! With a share `c > 0` (`tool/inertia_compensation`) two things change:
//! the virtual end effector carries the tool's inertia (its mass, and its
//! rotational inertia about the compliance point), so the virtual mass is
//! always the heavier, whatever is left of the sensed one; and `c` of the
//! sensed inertial force is added back from the virtual model's
//! acceleration `L` ago, the real one's best estimate, so the arm feels
//! like the tool it carries (`m_v + (2 - c) m` at low frequencies) rather
//! than twice it. The estimate errs where the servo's own dynamics shape
//! the real motion; the virtual mass that carries the tool keeps that
//! error from cancelling it.

use crate::params::Params;
use crate::spatial::{Mat3, Vec3, Vec6, join};

/// How many updates of the virtual acceleration are kept: the longest lag
/// compensated is this many periods.
pub(crate) const HISTORY: usize = 32;

/// The virtual tool's accelerations of the last updates and this update's
/// compensation.
#[derive(Clone, Debug)]
pub(crate) struct ToolInertia {
    /// The centre of mass' acceleration at the end of each of the last
    /// updates, base axes, newest at `head`.
    history: [Vec3; HISTORY],
    head: usize,
    filled: usize,
    /// The wrench added to the sensor reading this update (sensor frame,
    /// about the sensor).
    pub(crate) wrench: Vec6,
}

impl Default for ToolInertia {
    fn default() -> Self {
        Self {
            history: [Vec3::zeros(); HISTORY],
            head: 0,
            filled: 0,
            wrench: Vec6::zeros(),
        }
    }
}

impl ToolInertia {
    pub(crate) fn clear(&mut self) {
        *self = Self::default();
    }

    /// Keeps the end of an update's acceleration of the centre of mass.
    pub(crate) fn record(&mut self, a_com: Vec3) {
        self.head = (self.head + 1) % HISTORY;
        self.history[self.head] = a_com;
        self.filled = (self.filled + 1).min(HISTORY);
    }

    /// The acceleration `updates` ago (interpolated; the oldest kept
    /// beyond the history).
    fn delayed(&self, updates: f64) -> Vec3 {
        if self.filled == 0 {
            return Vec3::zeros();
        }
        let back = updates.clamp(0.0, (self.filled - 1) as f64);
        let i = back.floor() as usize;
        let frac = back - i as f64;
        let at = |k: usize| self.history[(self.head + HISTORY - k.min(self.filled - 1)) % HISTORY];
        at(i) * (1.0 - frac) + at(i + 1) * frac
    }

    /// This update's compensation: `c m a(t - lag)` at the centre of mass
    /// `com` (sensor frame), for the sensor's orientation `sensor_rot` in
    /// the base frame.
    pub(crate) fn prepare(
        &mut self,
        share_mass: f64,
        com: &Vec3,
        sensor_rot: &Mat3,
        lag_updates: f64,
    ) {
        let f = sensor_rot.transpose() * self.delayed(lag_updates) * share_mass;
        self.wrench = join(&f, &com.cross(&f));
    }
}

/// The classical acceleration of a point `r` (compliance axes, from the
/// compliance origin) of the body moving with the compliance frame's
/// classical acceleration `acc` and twist `twist`.
pub(crate) fn point_acceleration(acc: &Vec6, twist: &Vec6, r: &Vec3) -> Vec3 {
    let (a, alpha) = (crate::spatial::lin(acc), crate::spatial::ang(acc));
    let w = crate::spatial::ang(twist);
    a + alpha.cross(r) + w.cross(&w.cross(r))
}

/// The parameters of the virtual model: `p` with the tool's inertia on the
/// end effector when its inertia is compensated, the centre of mass at `r`
/// (compliance frame): its mass, and `m (|r|^2 1 - r r^T)` on the
/// rotational inertia (the coupling of a mass off the origin left out).
pub(crate) fn virtual_params(p: &Params, r: &Vec3) -> Params {
    if p.tool_mass <= 0.0 || p.tool_inertia_compensation <= 0.0 {
        return *p;
    }
    let m = p.tool_mass;
    let mut out = *p;
    out.end_effector_mass += m;
    let i = &mut out.end_effector_inertia;
    i[0] += m * (r.y * r.y + r.z * r.z);
    i[1] += m * (r.x * r.x + r.z * r.z);
    i[2] += m * (r.x * r.x + r.y * r.y);
    i[3] -= m * r.x * r.y;
    i[4] -= m * r.x * r.z;
    i[5] -= m * r.y * r.z;
    out
}
