//! The contact stabilizer (docs/architecture.md, "The stabilizer").
//!
//! A damper `d` pressing through a surface of stiffness `k` around a loop
//! with the delay `T` (dead time, servo lag and the sample hold) is the
//! loop `k e^{-sT} / (d s)`: it crosses over at `k / d` with the phase
//! `-pi/2 - T k / d`, so it is stable only while `d > 2 k T / pi`. The
//! stabilizer measures the two unknowns online, per axis of the compliance
//! frame, and raises that axis' damping to `margin * 2 k T / pi` while the
//! contact lasts:
//!
//! - `k`, from how the sensor wrench changes against how the measured pose
//!   moves between updates (`J (q_m - q_m_prev)`: both sampled together,
//!   so the loop's delay does not enter). A force that changes without
//!   motion (a push at rest) or motion without a force change (free space,
//!   a hand leading the tool) estimates nothing.
//! - `T`, from how far the measured joints lag the command while the arm
//!   moves, plus the one period the update itself takes; or as given. The
//!   lag is the covariance of the gap between command and measurement with
//!   the command's velocity: a servo's static deflection (the command ahead
//!   of the measured joints under gravity or a press) is a constant gap and
//!   drops out, where a plain `sum gap v / sum v^2` read it as motion still
//!   to come.
//! - the servo's own compliance, from how the gap (beyond the servo's
//!   deflection at rest without a load, less its lag share) grows with the
//!   force in contact: the command meets the surface through
//!   the servo, a spring in series, so the loop's stiffness is
//!   `k / (1 + k c)`. A compliant servo on a stiff surface is a soft loop
//!   that needs nothing; judged on the surface alone it was over-damped.
//!
//! It acts only where the contact needs more than the user's damping, so
//! free motion, and a hand moving the tool slower than about `1 / (8 T)`
//! Hz, are untouched. Once the force along an axis is gone its damping
//! relaxes back with `relax_time`.

use super::fades::Fades;
use super::finite::{larger, smaller, within};
use super::lag::LagEstimate;
use super::regression::{Axis, Regression};
use super::retraction::{RETRACT_SHARE, retraction};
use super::servo_compliance::{Rates, ServoCompliance};
use crate::params::Params;
use crate::spatial::{Vec6, ang, join, lin};
use crate::virtual_dynamics::jacobian_times;

/// The displacement (m, rad) below which a step's motion says nothing
/// about the contact's stiffness: it regularises `df dx / (dx^2 + eps^2)`.
/// Per axis, linear first.
const MOTION_FLOOR: [f64; 6] = [1e-6, 1e-6, 1e-6, 1e-5, 1e-5, 1e-5];

/// What the stabilizer is doing, for [`crate::Controller::stabilizer`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StabilizerState {
    /// The factor on each axis' damping, compliance axes, linear first
    /// (1: untouched).
    pub damping_scale: [f64; 6],
    /// The loop gain of the contact nearest the edge of stability against
    /// that edge: `2 k T / (pi d)` with the loop's stiffness `k` (the held
    /// surface stiffness in series with the servo's compliance), the loop
    /// delay `T` and the user's damping `d`; 1 is where the press starts to
    /// ring without the stabilizer, 0 is no contact.
    pub oscillation_index: f64,
    /// The loop delay the stabilizer works with (s).
    pub loop_delay: f64,
}

/// The stabilizer's state.
#[derive(Clone, Debug)]
pub(crate) struct Stabilizer {
    /// The factor on each axis' damping (1: untouched).
    pub(crate) scale: [f64; 6],
    /// The surface stiffness the scale is made for (relaxing in contact).
    surface_stiffness: [f64; 6],
    /// The estimated contact stiffness per axis (N/m, N m/rad), and what it
    /// is estimated from, per axis, for the force against this update's
    /// motion and against the last one's.
    stiffness: [f64; 6],
    regressions: [[Regression; 6]; 2],
    /// Each axis' motion in the last update.
    last_motion: Vec6,
    /// Whether an axis was in contact since the last `clear`.
    touched: bool,
    /// The fading factors of the last period.
    cached: Fades,
    /// The loop gain against the edge of stability, `2 k T / (pi d)`, of
    /// the axis nearest it (1: at the edge without the stabilizer).
    pub(crate) index: f64,
    delay: f64,
    /// Per axis, the sign of the force the last contact pushed with (0:
    /// none yet).
    side: [f64; 6],
    /// The force the contact will add for the motion already commanded
    /// but not yet made, compliance axes (see `anticipate`), or at the step
    /// into a stiff contact the force that takes a share of that motion
    /// back ([`retraction`]).
    pub(crate) anticipated: Vec6,
    /// The sensor wrench and the measured joints at the last update.
    last_wrench: Option<Vec6>,
    last_q: Vec<f64>,
    /// How far the measured joints trail the command, fading with
    /// [`super::fades::LAG_MEMORY`].
    lag: LagEstimate,
    /// Whether the last wrench was within the noise on every axis, and
    /// whether the last update was quiet (see [`Self::quiet`]): the
    /// joints' motion in it is then from `quiet_from` to `last_q`, to be
    /// made a motion of the compliance frame once the next one is not.
    last_quiet: bool,
    after_quiet: bool,
    quiet_from: Vec<f64>,
    /// The servo's compliance along each axis.
    servo: ServoCompliance,
    /// Whether the last update's wrench was above the noise on an axis
    /// (or the one before it): the servo deflects under a load then.
    loaded: bool,
}

/// One update's view of the arm for the stabilizer.
pub(crate) struct Observation<'a> {
    /// The sensor wrench at the compliance point, compliance axes.
    pub(crate) wrench: Vec6,
    /// The measured joints and the period.
    pub(crate) q_measured: &'a [f64],
    pub(crate) period: f64,
    /// The compliance frame's virtual twist, compliance axes.
    pub(crate) twist: Vec6,
    /// The gap between the last command and the measured joints beyond the
    /// servo's deflection without a load ([`Stabilizer::motion_and_gap`]), as a
    /// displacement of the compliance frame (compliance axes).
    pub(crate) gap: Vec6,
}

impl Stabilizer {
    pub(crate) fn new(dof: usize) -> Self {
        Self {
            scale: [1.0; 6],
            surface_stiffness: [0.0; 6],
            stiffness: [0.0; 6],
            regressions: [[Regression::default(); 6]; 2],
            last_motion: Vec6::zeros(),
            touched: false,
            cached: Fades::new(f64::NAN, f64::NAN),
            index: 0.0,
            delay: 0.0,
            anticipated: Vec6::zeros(),
            side: [0.0; 6],
            last_wrench: None,
            last_q: vec![0.0; dof],
            lag: LagEstimate::new(dof),
            last_quiet: true,
            after_quiet: false,
            quiet_from: vec![0.0; dof],
            servo: ServoCompliance::default(),
            loaded: false,
        }
    }

    /// Back to untouched (a reset, a re-sync, the stabilizer switched off).
    pub(crate) fn clear(&mut self) {
        self.scale = [1.0; 6];
        self.surface_stiffness = [0.0; 6];
        self.stiffness = [0.0; 6];
        self.regressions = [[Regression::default(); 6]; 2];
        self.last_motion = Vec6::zeros();
        self.touched = false;
        self.index = 0.0;
        self.anticipated = Vec6::zeros();
        self.side = [0.0; 6];
        self.last_wrench = None;
        self.last_quiet = true;
        self.after_quiet = false;
        self.servo.clear();
        self.loaded = false;
    }

    /// How far the measured joints trail the command (s): the loop's delay
    /// less the update's period.
    pub(crate) fn lag(&self, p: &Params, period: f64) -> f64 {
        self.loop_delay(p, period) - period
    }

    /// The loop's delay: the one given, else the measured lag (while there
    /// is no motion to measure it by, one period) plus the update's period.
    fn loop_delay(&self, p: &Params, period: f64) -> f64 {
        if p.stabilizer_loop_delay > 0.0 {
            return p.stabilizer_loop_delay;
        }
        larger(self.measured_lag(period), 0.5 * period) + 2.0 * period
    }

    /// How far the force felt trails the motion commanded, for the force
    /// still to come: the measured lag (0 while nothing measured it) and
    /// the reading's age, on average half a period (a cycle's mean, or a
    /// sample from within it); with a given loop delay, that delay less
    /// the rest of what [`Self::loop_delay`] adds to the lag.
    fn pending_lag(&self, p: &Params, period: f64) -> f64 {
        if p.stabilizer_loop_delay > 0.0 {
            return larger(p.stabilizer_loop_delay - 1.5 * period, 0.0);
        }
        self.lag.value().unwrap_or(0.0) + 0.5 * period
    }

    /// How far the measured joints trail the command, as estimated (while
    /// there is no motion to estimate it by, one period).
    fn measured_lag(&self, period: f64) -> f64 {
        self.lag.value().unwrap_or(period)
    }

    /// What it is doing.
    pub(crate) fn state(&self) -> StabilizerState {
        StabilizerState {
            damping_scale: self.scale,
            oscillation_index: self.index,
            loop_delay: self.delay,
        }
    }

    /// The measured pose's motion since the last update and the gap
    /// between the last command and the measured joints beyond the servo's
    /// deflection without a load, as twists for the Jacobian's columns
    /// `jacobian` (compliance axes).
    pub(crate) fn motion_and_gap<'a>(
        &self,
        jacobian: impl Iterator<Item = &'a Vec6>,
        q_cmd: &[f64],
        q_measured: &[f64],
    ) -> (Vec6, Vec6) {
        let (mut motion, mut gap) = (Vec6::zeros(), Vec6::zeros());
        let joints = q_measured.iter().zip(q_cmd).zip(&self.last_q);
        for (s, (((m, c), l), u)) in jacobian.zip(joints.zip(self.lag.unloaded())) {
            motion += s * (m - l);
            gap += s * (c - m - u);
        }
        (motion, gap)
    }

    /// Before any contact, an update whose wrench and the last one are
    /// within the noise on every axis: nothing to observe, only the wrench
    /// and the joints to remember (free motion pays for no Jacobian
    /// product). Whether it was such an update; `within` is
    /// [`Self::within_noise`] of `wrench`.
    pub(crate) fn quiet(
        &mut self,
        p: &Params,
        wrench: &Vec6,
        within: bool,
        q_measured: &[f64],
        period: f64,
    ) -> bool {
        if self.touched {
            return false;
        }
        let quiet = within && self.last_quiet;
        self.last_quiet = within;
        self.loaded = !within;
        if !quiet {
            return false;
        }
        self.delay = self.loop_delay(p, period);
        // The motion is only known from the second update on (after a
        // `clear`, `last_q` is from before it).
        self.after_quiet = self.last_wrench.replace(*wrench).is_some();
        // The motion itself only once a loud update needs it.
        std::mem::swap(&mut self.quiet_from, &mut self.last_q);
        self.last_q.copy_from_slice(q_measured);
        true
    }

    /// After a quiet update, its motion (for the Jacobian's columns
    /// `jacobian`) as the compliance frame's motion in the last update,
    /// where [`Self::quiet`] did not form it: the late sensor's pairing of
    /// the first contact update sees the motion before it, as when every
    /// update was observed.
    pub(crate) fn take_quiet_motion<'a>(&mut self, jacobian: impl Iterator<Item = &'a Vec6>) {
        if !std::mem::take(&mut self.after_quiet) {
            return;
        }
        let motion = self.last_q.iter().zip(&self.quiet_from).map(|(m, l)| m - l);
        self.last_motion = jacobian_times(jacobian, motion);
    }

    /// One update: the lag and the stiffness estimates, and from them the
    /// damping scales. `dx` is the measured pose's motion since the last
    /// update in compliance axes ([`Self::motion_and_gap`]).
    pub(crate) fn observe(&mut self, p: &Params, o: &Observation<'_>, dx: &Vec6) {
        let delay = self.loop_delay(p, o.period);
        self.delay = delay;
        let last = self.last_wrench.replace(o.wrench);
        self.last_q.copy_from_slice(o.q_measured);
        let Some(last) = last else {
            return;
        };
        // The last wrench in this update's axes: a wrench constant in the
        // base frame (a push, a weight) seen from a turning frame is no
        // change (`v' = v - dtheta x v`, dtheta the frame's turn, its own
        // axes).
        let turn = ang(dx);
        let last = join(
            &(lin(&last) - turn.cross(&lin(&last))),
            &(ang(&last) - turn.cross(&ang(&last))),
        );
        let fades = self.fades(p, o.period);
        // Until an axis first touches, every sum, estimate and scale is
        // exactly where the loop below would leave it: free motion skips it
        // (and `quiet` skips the whole of it, with the motion kept).
        let noises = axis_noises(p);
        let touching = (0..6).any(|i| o.wrench[i].abs() > noises[i] || last[i].abs() > noises[i]);
        // The gap less its lag share: the servo's deflection under the
        // load (the gap is beyond the deflection without one).
        let deflection = o.gap - o.twist * self.measured_lag(o.period);
        self.loaded = touching;
        self.touched |= touching;
        if !self.touched {
            self.last_motion = *dx;
            return;
        }
        self.index = 0.0;
        // The servo's compliance estimate's rates, the same for every axis.
        let rates = Rates::new(o.period, self.lag.value().unwrap_or(0.0), fades.window);
        self.servo.add(&o.wrench, &noises, &deflection, &rates);
        for i in 0..6 {
            let noise = noises[i];
            let axis = Axis {
                force: o.wrench[i],
                in_contact: o.wrench[i].abs() > noise,
                was_in_contact: last[i].abs() > noise,
                change: shrink(o.wrench[i] - last[i], noise),
                motion: dx[i],
                previous_motion: self.last_motion[i],
                noise,
                floor: MOTION_FLOOR[i],
            };
            let in_contact = self.estimate_stiffness(i, &axis, &fades);
            self.set_scale(p, i, in_contact, &axis, &fades, o);
        }
        self.last_motion = *dx;
    }

    /// The fading factors for `period`, made again only when it or the
    /// relax time changed.
    fn fades(&mut self, p: &Params, period: f64) -> Fades {
        let c = &self.cached;
        if c.period != period || c.relax_time != p.stabilizer_relax_time {
            self.cached = Fades::new(period, p.stabilizer_relax_time);
        }
        self.cached
    }

    /// Whether a wrench is within the noise on every axis (no load).
    pub(crate) fn within_noise(p: &Params, wrench: &Vec6) -> bool {
        // (Element by element: nalgebra's `amax` costs a NaN test each.)
        let noises = axis_noises(p);
        (wrench.iter().zip(&noises)).fold(true, |ok, (x, n)| ok & (x.abs() <= *n))
    }

    /// The lag estimate's update for the last command `q_cmd` and its
    /// velocity `qd_cmd` (before [`Self::observe`], and for the tool's
    /// inertia without it); `felt`: this update's reading is a load (the
    /// servo's deflection without one holds while this one's or the last
    /// one's is).
    pub(crate) fn measure_lag(
        &mut self,
        p: &Params,
        q_cmd: &[f64],
        q_measured: &[f64],
        qd_cmd: &[f64],
        period: f64,
        felt: bool,
    ) {
        let fade = self.fades(p, period).lag;
        let loaded = self.loaded || felt;
        self.lag
            .add(fade, period, q_cmd, q_measured, qd_cmd, loaded);
    }

    /// The contact stiffness along axis `i`; whether the axis is in contact.
    fn estimate_stiffness(&mut self, i: usize, a: &Axis, fades: &Fades) -> bool {
        let in_contact = a.in_contact;
        // Least squares of the force's change on the motion, over the steps
        // in contact from start to end only (the approach's do not dilute
        // the contact, and a force that vanishes, a sensor's spike or a tool
        // lifted off, says nothing): a surface pushes back against motion
        // into it, `df = -k dx`, whatever the loop's phase.
        // Against the motion of this update and of the last: a sensor a
        // sample late (a reading sent over a topic) pairs each force with
        // the motion before.
        let motions = [a.motion, a.previous_motion];
        let mut active = true;
        for (lag, dx) in motions.iter().enumerate() {
            active &= self.regressions[lag][i].add(a, *dx, fades.window);
        }
        if active {
            // No surface to stabilize: the axis is left alone.
            self.stiffness[i] = 0.0;
            return false;
        }
        let mut estimate: f64 = 0.0;
        for r in &self.regressions {
            estimate = r[i].bound(a, estimate);
        }
        if a.steps_in() {
            // The step into contact, moving into it: its force came from
            // only part of its motion (the rest was free), so `|df| / |dx|`
            // is the least the surface can be; the steps after it tell the
            // rest.
            let dx = larger(a.motion.abs(), a.floor);
            estimate = larger(estimate, (a.change.abs() - 2.0 * a.noise) / dx);
        }
        let k = &mut self.stiffness[i];
        *k = if estimate >= *k || !in_contact {
            // Up at once; out of contact, kept for the next touch.
            larger(estimate, *k * fades.relax)
        } else if a.moving() {
            // Motion that says less (a push that began against the motion,
            // then moves the tool without changing): the window's estimate.
            estimate
        } else {
            // A calm contact says nothing new: what it needed, it needs.
            *k
        };
        in_contact
    }

    /// The damping scale and the anticipated force of axis `i`.
    fn set_scale(
        &mut self,
        p: &Params,
        i: usize,
        in_contact: bool,
        a: &Axis,
        fades: &Fades,
        o: &Observation<'_>,
    ) {
        let (d, delay) = (p.damping[i], self.delay);
        if in_contact {
            self.side[i] = 1.0_f64.copysign(o.wrench[i]);
        }
        // Back towards a surface just felt (against the force it pushed
        // with), the damping it needs holds: a tool that bounced off does
        // not come back at full speed. Any other motion out of contact is
        // free motion, never slowed.
        let towards = self.side[i] * o.twist[i] < 0.0;
        let moving = a.moving();
        let held = held_stiffness(
            self.stiffness[i],
            self.surface_stiffness[i],
            in_contact,
            moving,
            fades.relax,
        );
        self.surface_stiffness[i] = held;
        if held == 0.0 {
            // Nothing to damp (free motion, a hand): what a loop gain of 0
            // makes below, without its divisions.
            self.scale[i] = 1.0;
            self.anticipated[i] = 0.0;
            return;
        }
        // The command meets the surface through the servo, a spring in
        // series: the loop's stiffness is `k / (1 + k c)`.
        let k_loop = held / (1.0 + held * self.servo.along(i));
        let d_safe = larger(d, f64::MIN_POSITIVE);
        let gain = 2.0 * k_loop * delay / (std::f64::consts::PI * d_safe);
        if in_contact {
            self.index = larger(self.index, gain);
        }
        // A heavy virtual end effector (a tool's inertia on it) on the
        // contact is a mass on a spring: critically damped at `2 sqrt(k m)`.
        let mass = if i < 3 {
            p.end_effector_mass
        } else {
            p.end_effector_inertia[i - 3]
        };
        let critical = 2.0 * (k_loop * mass).sqrt() / d_safe;
        let needed = if in_contact || towards {
            within(
                larger(p.stabilizer_margin * gain, critical),
                1.0,
                p.stabilizer_max_scale,
            )
        } else {
            1.0
        };
        self.scale[i] = needed;
        self.anticipated[i] = self.anticipate(p, i, a, o, (k_loop, needed, in_contact));
    }

    /// The anticipated force of axis `i` (see `anticipated`), for the
    /// loop's stiffness, the damping scale and whether the axis is in a
    /// contact the stabilizer damps.
    fn anticipate(
        &self,
        p: &Params,
        i: usize,
        a: &Axis,
        o: &Observation<'_>,
        (k_loop, needed, in_contact): (f64, f64, bool),
    ) -> f64 {
        // The motion already commanded but not yet made, `v L` for the lag
        // `L` the measured joints trail the command by, will press `k v L`
        // more into the contact: it is taken as if felt now (a predictor of
        // the delayed loop), so the command turns back before that force
        // arrives. Only where the contact needs the stabilizer: a soft one
        // (a hand) is left as it is. It acts on the last update's velocity,
        // so it is kept below half the damping that acts on this one's,
        // where the iteration is calm. (The lag is the measured one plus the
        // reading's age, with no floor: a servo that reaches its command within the update, or a
        // contact whose force arrives with the push, as MuJoCo's does
        // through its impedance, has little force still to come, and
        // predicting more counts a force already felt: docs/contact.md.)
        let (d, lag) = (p.damping[i], self.pending_lag(p, o.period));
        let anticipation = smaller(k_loop * lag, 0.5 * d * needed);
        let predicted = if in_contact && needed > 1.0 {
            -anticipation * o.twist[i]
        } else {
            0.0
        };
        if !a.steps_in() {
            return predicted;
        }
        // At the step into contact, instead where it is larger: a share of
        // that motion taken back.
        let rate = RETRACT_SHARE * (needed - 1.0) * d / o.period;
        let back = retraction(a, o.gap[i], lag * o.twist[i], k_loop, rate);
        if back.abs() > predicted.abs() {
            back
        } else {
            predicted
        }
    }
}

/// The stiffness the damping is made for, from the estimate `k` and the
/// one held so far: up at once; in contact it relaxes to a lower estimate
/// by `relax` an update only while the contact is `moving` (what a calm
/// contact needed, it needs: relaxed, it rings again).
#[inline(always)]
fn held_stiffness(k: f64, held: f64, in_contact: bool, moving: bool, relax: f64) -> f64 {
    if k >= held || !in_contact {
        k
    } else if moving {
        k + relax * (held - k)
    } else {
        held
    }
}

/// The noise of each axis (compliance axes, linear first): a force's or a
/// torque's.
fn axis_noises(p: &Params) -> [f64; 6] {
    let (f, t) = (p.stabilizer_force_noise, p.stabilizer_torque_noise);
    [f, f, f, t, t, t]
}

/// `x` moved towards 0 by `by` (and 0 within it): a change within the
/// noise is no change.
fn shrink(x: f64, by: f64) -> f64 {
    larger(x.abs() - by, 0.0).copysign(x)
}
