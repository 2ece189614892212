//! One internal step of length `dt`: the stages of docs/architecture.md
//! ("The step"), numbered as there. The diagonal gains act along the
//! compliance frame's axes, so the wrenches are formed there (suffix `_c`)
//! and rotated into the base frame only for the state.
//!
//! `EXTRAS` is whether an optional feature (see `features.rs`) or the
//! target twist may act in this step: the plain step pays no branch for
//! them.

use super::joint_limits::{SpeedCap, integrate};
use super::posture::PostureStep;
use super::state::StepRecord;
use super::walls::Solved;
use super::wrenches;
use super::{Controller, VirtualJoints};
use crate::spatial::{Transform, Vec3, Vec6, ang, join, lin};

/// The wrenches of stages 2 to 5, compliance axes.
struct Wrenches {
    spring: Vec6,
    damper_explicit: Vec6,
    sensor: Vec6,
    target: Vec6,
}

impl Wrenches {
    /// `E`, the part of `F_net` (eq. 8) that does not depend on this step's
    /// acceleration.
    #[inline]
    fn explicit(&self) -> Vec6 {
        self.sensor + self.target + self.spring + self.damper_explicit
    }
}

impl Controller {
    pub(super) fn step<const EXTRAS: bool>(&mut self, dt: f64, near_limits: bool) {
        // 1. Pose and twist of the compliance frame from the virtual state
        // (the ones the last update ended with, if q and qd did not change).
        // The sensor wrench the stabilizer formed at these kinematics, if
        // they still hold.
        let mut formed = std::mem::take(&mut self.sensor.formed_valid);
        if !self.kinematics.fresh {
            formed = false;
            if EXTRAS {
                self.refresh_kinematics();
            } else {
                self.refresh_kinematics_at::<false>();
            }
        }
        let scale = &self.stabilizer.scale;
        self.consts.refresh(
            &self.model_params,
            &self.vm,
            dt,
            scale,
            &mut self.params_changed,
        );
        // Holding, a twist moves nothing (one set meanwhile acts once the
        // hold is over).
        if EXTRAS && self.target.moving() && !self.loss.holding {
            self.target.advance(dt);
        }
        // The base in the compliance frame: `rt` is R^T for the compliance
        // frame's orientation R in the base frame.
        let rt = self.ws.base_in_reference().rot;
        // 2. to 5.: impedance, admittance, force control, exact force control.
        let twist_c = self.vm.compliance_twist(&self.ws);
        let w = self.wrenches::<EXTRAS>(&twist_c, formed);
        if EXTRAS && self.loss.holding {
            self.hold_step(dt);
        }
        let explicit_c = w.explicit();
        // 6. PD on the net wrench (eq. 13).
        let coriolis_c = ang(&twist_c).cross(&lin(&twist_c));
        let control_c = self
            .pd
            .control_wrench(&self.consts, &explicit_c, &rt, &coriolis_c);
        // 7. Forward dynamics of the virtual model (eq. 16), with the
        // posture spring and the workspace walls.
        let a_c = self.dynamics::<EXTRAS>(dt, &control_c);
        // The classical acceleration of the compliance frame this step
        // produced: its spatial acceleration plus [w x v; 0].
        let acc_c = a_c + join(&coriolis_c, &Vec3::zeros());
        let filter_time = self.params.pd_d_filter_time;
        self.pd
            .record(&self.consts, filter_time, dt, &rt, &explicit_c, &acc_c);
        self.last_step = StepRecord {
            to_compliance: rt,
            acceleration: acc_c,
            spatial: a_c,
            spring: w.spring,
            damper_explicit: w.damper_explicit,
            sensor: w.sensor,
            target: w.target,
            control: control_c,
        };
        // 8. Semi-implicit Euler with the joint limits.
        self.integrate::<EXTRAS>(dt, near_limits);
    }

    /// Stages 2 to 5 at the kinematics in `ws` (the base's pose in the
    /// compliance frame: `R^T`, `-R^T p`), with the compliance frame's twist
    /// `twist_c` and stage 3's sensor wrench if `formed` already.
    #[inline]
    fn wrenches<const EXTRAS: bool>(&self, twist_c: &Vec6, formed: bool) -> Wrenches {
        let p = &self.params;
        let base = self.ws.base_in_reference();
        let rt = &base.rot;
        // 2. Impedance: spring (eq. 2) and the explicit part of the damper
        // (eq. 3).
        let mut spring = self.spring_to(&self.target.pose, EXTRAS);
        let damper_explicit = wrenches::damper_explicit(&self.consts.damping, twist_c);
        // 3. Admittance.
        let sensor = if formed {
            self.sensor.formed
        } else {
            self.sensor_in_compliance()
        } + self.stabilizer.anticipated;
        // 4. Force control: the target wrench in compliance axes.
        let target = wrenches::target_in_compliance(&self.target.wrench, p.hand_frame_control, rt);
        // 5. Exact force control (eqs. 9-12).
        if p.exact_force_control {
            spring = wrenches::exact_force(&spring, &target);
        }
        if EXTRAS && self.loss.holding {
            return self.held_wrenches(damper_explicit, sensor, target);
        }
        Wrenches {
            spring,
            damper_explicit,
            sensor,
            target,
        }
    }

    /// The spring wrench (eq. 2) towards `target` at the kinematics in `ws`,
    /// compliance axes; capped (`limits/spring_*`) where `capped` (a step
    /// that may apply the optional features).
    #[inline]
    pub(super) fn spring_to(&self, target: &Transform, capped: bool) -> Vec6 {
        let error = wrenches::pose_error(self.ws.base_in_reference(), target);
        let spring = wrenches::spring(&self.params.stiffness, &error);
        if capped && self.features.spring_cap {
            wrenches::cap_wrench(spring, &self.cartesian.spring)
        } else {
            spring
        }
    }

    /// Stages 2 to 5 while holding after a lost sensor (`sensor_loss.rs`):
    /// the sensor's last good wrench, the target wrench and the spring's
    /// pull at the loss, faded together; once they are gone the spring to
    /// where the model came to rest.
    #[inline]
    fn held_wrenches(&self, damper_explicit: Vec6, sensor: Vec6, target: Vec6) -> Wrenches {
        let fade = self.loss.fade;
        let spring = if fade > 0.0 {
            self.loss.spring * fade
        } else {
            self.spring_to(&self.loss.pose, true)
        };
        Wrenches {
            spring,
            damper_explicit,
            sensor: sensor * fade,
            target: target * fade,
        }
    }

    /// The hold's step: while the drives fade its target follows the model
    /// (the spring pulls nowhere), then it stays where the model came to
    /// rest.
    #[inline]
    fn hold_step(&mut self, dt: f64) {
        if self.loss.fade > 0.0 {
            self.loss.pose = self.pose();
        }
        self.loss.advance(dt, self.params.sensor_loss_fade_time);
    }

    /// The sensor wrench of stage 3 at the kinematics in `ws`: without bias
    /// and tool weight, moved to the compliance point (compliance axes).
    #[inline]
    pub(super) fn sensor_in_compliance(&self) -> Vec6 {
        if self.sensor.muted {
            return Vec6::zeros();
        }
        let p = &self.params;
        let rt = &self.ws.base_in_reference().rot;
        let sensor = self.vm.frame_in_compliance(&self.ws, self.sensor.frame);
        let mut s = self.sensor.raw - self.sensor.bias;
        if p.tool_mass != 0.0 {
            let g = sensor.rot.transpose() * (rt * Vec3::from(p.gravity));
            s -= wrenches::tool_weight(p.tool_mass, &p.tool_com, &g);
            // The share of its inertial force that is compensated.
            s += self.tool_inertia.wrench;
        }
        wrenches::sensor_at_compliance(&s, &sensor)
    }

    /// Stage 7: the forward dynamics of the virtual model (eq. 16) under
    /// the control wrench, with the joint damping of Section III-B: `tau =
    /// -d (qd + dt qdd)`, implicit, so that internal motions of the nearly
    /// massless links (the null space of a redundant chain, or of any chain
    /// at a singularity) die out without the explicit form's step limit `dt
    /// < 2 I / d`. With the posture spring the joint damping of the
    /// null-space velocity is left to it. Leaves the joint accelerations in
    /// `ws.qdd`; returns the compliance frame's spatial acceleration.
    #[inline]
    fn dynamics<const EXTRAS: bool>(&mut self, dt: f64, control_c: &Vec6) -> Vec6 {
        let d = self.params.nullspace_damping;
        let posture = EXTRAS && self.features.posture && self.posture.prepare(&self.ws);
        // With the posture spring the dynamics run without the self-motion
        // (the null-space velocity): its velocity products are left out, so
        // they cannot reach the compliance frame, and the joints' path along
        // its curvature is added afterwards (docs/architecture.md, "The
        // posture spring").
        let with_self_motion = *self.ws.reference_a_vp();
        let damped: &[f64] = if posture {
            let range = self.posture.range_velocity(self.joints.dynamic());
            self.vm.velocities(&mut self.ws, range);
            range
        } else {
            &self.joints.qd
        };
        for (t, v) in self.tau.iter_mut().zip(damped) {
            *t = -d * v;
        }
        let armature = d * dt;
        let ee = &self.consts.ee;
        let a_c = self
            .vm
            .solve(&mut self.ws, ee, &self.tau, armature, control_c);
        let walls = EXTRAS && self.features.walls;
        if walls {
            self.walls.remember_solved(&self.ws);
        }
        if posture {
            let dvp = with_self_motion - self.ws.reference_a_vp();
            let delta = self.posture.add_curvature(&mut self.ws, &dvp, dt);
            bend(&mut self.joints, &mut self.ws.qdd, delta, dt);
            // The spring's implicit terms and its share within the limits
            // on the rate the positions move at (`ws.qdd` is now what step
            // 8 integrates).
            let q = if self.kinematics.at_measured {
                &self.kinematics.q
            } else {
                &self.joints.q
            };
            let step = PostureStep {
                links: self.vm.links(),
                limits: &self.limits,
                q,
                qd: &self.joints.qd,
                stiffness: self.params.nullspace_stiffness,
                damping: d,
                dt,
            };
            self.posture.accelerate(&mut self.ws, &step);
        } else if EXTRAS && self.joints.curved {
            self.joints.straighten();
        }
        if !walls {
            return a_c;
        }
        let solved = Solved {
            vm: &self.vm,
            ee,
            tau: &self.tau,
            armature,
            control_c,
            a_c: &a_c,
        };
        let (c, l, qd) = (&self.cartesian, &self.limits, &self.joints.qd);
        a_c + self.walls.hold(c, l, qd, &mut self.ws, &solved, dt)
    }

    /// Stage 8 on the accelerations in `ws.qdd` (see `joint_limits.rs`).
    #[inline]
    fn integrate<const EXTRAS: bool>(&mut self, dt: f64, near: bool) {
        let speed = (EXTRAS && self.features.speed_cap).then(|| SpeedCap {
            limits: &self.cartesian,
            ws: &self.ws,
            v_next: &mut self.v_next,
            v_braked: &mut self.v_braked,
        });
        let (l, j, qdd) = (&self.limits, &mut self.joints, &self.ws.qdd);
        if near {
            integrate::<true>(l, &mut j.q, &mut j.qd, qdd, dt, speed);
        } else {
            integrate::<false>(l, &mut j.q, &mut j.qd, qdd, dt, speed);
        }
        self.kinematics.fresh = false;
    }
}

/// Semi-implicit Euler moves the positions by the whole of a step's
/// acceleration, where the exact path moves them by half of it: on the
/// curvature acceleration `delta` of a fast self-motion that difference
/// moves the compliance frame (by `dt^2 J delta / 2` a step). So the
/// positions take only half of `delta` in the step it arises, and the
/// velocity the dynamics see keeps the other half, `dt delta / 2`, as the
/// joints' `curvature`: the joint velocities (the rate the positions move
/// at, which step 8 limits) accelerate by `qdd + (c_old - c_new) / dt`.
#[inline]
fn bend(j: &mut VirtualJoints, qdd: &mut [f64], delta: &[f64], dt: f64) {
    for ((a, c), d) in qdd.iter_mut().zip(j.curvature.iter_mut()).zip(delta) {
        let new = 0.5 * dt * d;
        *a += (*c - new) / dt;
        *c = new;
    }
    j.curved = true;
}
