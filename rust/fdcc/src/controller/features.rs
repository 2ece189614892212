//! The optional features of the controller, each off by default: a step
//! with none of them on runs a plain path that pays not one branch for them
//! (a const generic), so they are decided once, when the parameters are.

use crate::params::Params;

/// Which optional features a step has to do (the target twist is decided
/// per step: it stops by itself).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Features {
    /// The null-space posture spring (a chain of more than six joints).
    pub(crate) posture: bool,
    /// The limit on the spring wrench.
    pub(crate) spring_cap: bool,
    /// The compliance frame's speed limit.
    pub(crate) speed_cap: bool,
    /// The workspace box.
    pub(crate) walls: bool,
    /// The compensation of the tool's inertia (a tool mass and a share of
    /// it to compensate; it acts outside the steps, so not in `any`).
    pub(crate) tool_inertia: bool,
    /// Any of them (kept, not derived: the step's choice between its plain
    /// and its full instantiation reads one flag).
    pub(crate) any: bool,
}

impl Features {
    pub(crate) fn new(p: &Params, dof: usize) -> Self {
        let on = |limits: &[f64; 2]| limits.iter().any(|l| *l > 0.0 && l.is_finite());
        let posture = p.nullspace_stiffness > 0.0 && dof > 6;
        let spring_cap = on(&p.max_spring_wrench);
        let speed_cap = on(&p.max_cartesian_velocity);
        let walls = p.workspace_enabled;
        let tool_inertia = p.tool_mass > 0.0 && p.tool_inertia_compensation > 0.0;
        Self {
            tool_inertia,
            posture,
            spring_cap,
            speed_cap,
            walls,
            any: posture || spring_cap || speed_cap || walls,
        }
    }
}

// A flag agrees with what its limit does: a cap of 0 or inf is off, any
// finite positive value on.
#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zero_and_infinity_are_off() {
        let mut p = Params::default();
        assert!(!Features::new(&p, 7).any);
        p.max_spring_wrench = [0.0, f64::INFINITY];
        assert!(!Features::new(&p, 7).spring_cap);
        p.max_cartesian_velocity = [0.0, 0.5];
        assert!(Features::new(&p, 7).speed_cap);
        p.nullspace_stiffness = 1.0;
        assert!(!Features::new(&p, 6).posture && Features::new(&p, 7).posture);
    }
}
