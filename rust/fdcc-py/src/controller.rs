//! `fdcc.Controller` and `fdcc.State`: the FDCC controller over numpy
//! arrays, call for call the C ABI's `fdcc_controller_*` (same checks, same
//! statuses as exceptions, bit-identical commands; python/tests).

use numpy::PyArray1;
use pyo3::prelude::*;

use crate::arrays::{out, read, read_fixed, read_into};
use fdcc::binding::{Call, Poison, Refused};

use crate::errors::{NoCommandError, OrRaise, PanicError, PoisonedError, Raise};
use crate::model::{Model, Pose as Pair, pose_arrays};
use crate::params::Params;

/// The controller for one chain: call `reset(q)` with the measured joints,
/// then `update(q_measured, wrench, period)` every control cycle and send
/// the joint position command it returns. A rejected call raises and
/// changes nothing: the last good command holds (`command()`).
#[pyclass(module = "fdcc")]
pub struct Controller {
    inner: fdcc::Controller,
    /// The measured joints of an update, copied while the GIL is held.
    q: Vec<f64>,
    /// Set by a panic inside a call; cleared by a reset that succeeds (the
    /// binding contract's policy, as the C ABI's): until then every call
    /// but `reset`, `command`, `state` and the getters raises
    /// `PoisonedError`.
    poison: Poison,
    /// Test hook: the next update panics inside the library.
    panic_next_update: bool,
}

/// The contract's refusal as the exception. (No GIL needed: the errors
/// are built lazily.)
fn refused(r: Refused) -> PyErr {
    match r {
        Refused::Poisoned => PoisonedError::new_err(
            "the controller is poisoned by an earlier panic until reset() succeeds",
        ),
        Refused::Panicked => PanicError::new_err(
            "a panic inside the controller (a bug in fdcc: please report it); it is poisoned until reset()",
        ),
    }
}

impl Controller {
    /// Runs `f` as the binding contract's `call`: refused on a poisoned
    /// controller unless a read or a reset, a panic inside caught (it
    /// poisons).
    fn guarded<T, E: Raise>(
        &mut self,
        call: Call,
        f: impl FnOnce(&mut fdcc::Controller) -> Result<T, E>,
    ) -> PyResult<T> {
        let inner = &mut self.inner;
        self.poison
            .run(call, || f(inner), Result::is_ok)
            .map_err(refused)?
            .map_err(Raise::raise)
    }
}

#[pymethods]
impl Controller {
    /// A controller on `model` whose compliance frame is `compliance_link`
    /// and whose force-torque sensor is `sensor_link` (defaults: the links
    /// `params` read from a YAML named, else the model's tip).
    #[new]
    #[pyo3(signature = (model, compliance_link = None, sensor_link = None, params = None))]
    fn new(
        model: &Model,
        compliance_link: Option<&str>,
        sensor_link: Option<&str>,
        params: Option<&Params>,
    ) -> PyResult<Self> {
        let default = Params::default_params();
        let params = params.unwrap_or(&default);
        let links = params.yaml_links();
        let compliance = compliance_link
            .map(str::to_owned)
            .or_else(|| links.compliance.clone())
            .unwrap_or_else(|| model.inner.tip_name().to_owned());
        let sensor = sensor_link
            .map(str::to_owned)
            .or_else(|| links.sensor.clone())
            .unwrap_or_else(|| compliance.clone());
        let inner =
            fdcc::Controller::new(&model.inner, &compliance, &sensor, &params.inner).or_raise()?;
        let n = inner.model().dof();
        Ok(Self {
            inner,
            q: vec![0.0; n],
            poison: Poison::default(),
            panic_next_update: false,
        })
    }

    /// Number of joints.
    #[getter]
    fn dof(&self) -> usize {
        self.inner.model().dof()
    }

    /// Starts from the measured joints `q` (rad or m) at rest: the target
    /// pose is where the compliance frame is.
    fn reset(&mut self, q: &Bound<'_, PyAny>) -> PyResult<()> {
        let q = read("q", q, self.dof())?;
        // The only call that clears a poisoned controller, once it works.
        self.guarded(Call::Reset, |c| c.reset(&q))
    }

    /// Sets the virtual joints and their velocities (the command).
    fn set_state(&mut self, q: &Bound<'_, PyAny>, qd: &Bound<'_, PyAny>) -> PyResult<()> {
        let n = self.dof();
        let (q, qd) = (read("q", q, n)?, read("qd", qd, n)?);
        self.guarded(Call::Change, |c| c.set_virtual_state(&q, &qd))
    }

    /// One control cycle: the measured joints `q_measured`, the sensor's
    /// wrench `[fx, fy, fz, tx, ty, tz]` (N, N m, sensor frame) and the
    /// cycle's period (s). Returns `(q_cmd, qd_cmd)`, the joint position
    /// and velocity command. The GIL is released while the controller steps.
    fn update<'py>(
        &mut self,
        py: Python<'py>,
        q_measured: &Bound<'py, PyAny>,
        wrench: &Bound<'py, PyAny>,
        period: f64,
    ) -> PyResult<Pair<'py>> {
        let (inner, q, poison) = (&mut self.inner, &mut self.q, &mut self.poison);
        let hook = &mut self.panic_next_update;
        let stepped = poison.run(
            Call::Change,
            || -> PyResult<()> {
                let panic_now = std::mem::take(hook);
                read_into("q_measured", q_measured, q)?;
                let w = read_fixed::<6>("sensor_wrench", wrench)?;
                py.detach(|| {
                    if panic_now {
                        panic!("fdcc testing: Controller._panic_next_update");
                    }
                    inner.update(q, &w, period)
                })
                .or_raise()
            },
            Result::is_ok,
        );
        stepped.map_err(refused)??;
        Ok((
            out(py, self.inner.q_command()),
            out(py, self.inner.qd_command()),
        ))
    }

    /// Whether the last accepted update re-synced to the measured joints (a
    /// measured joint further than `resync_tolerance` from the virtual one:
    /// its command is the measured position at rest), as
    /// `fdcc_controller_resynced`.
    fn resynced(&self) -> bool {
        self.inner.resynced()
    }

    /// The last good command `(q_cmd, qd_cmd)`; `NoCommandError` before the
    /// first reset, state or accepted update.
    fn command<'py>(&self, py: Python<'py>) -> PyResult<Pair<'py>> {
        if !self.inner.has_command() {
            return Err(NoCommandError::new_err(
                "no command yet: the controller was neither reset nor updated successfully",
            ));
        }
        Ok((
            out(py, self.inner.q_command()),
            out(py, self.inner.qd_command()),
        ))
    }

    /// The target pose of the compliance frame in the base frame: position
    /// (m) and quaternion `[x, y, z, w]` (normalised; one further than 1e-3
    /// from unit length raises `NonFiniteError`).
    fn set_target_pose(
        &mut self,
        position: &Bound<'_, PyAny>,
        quaternion_xyzw: &Bound<'_, PyAny>,
    ) -> PyResult<()> {
        let p = read_fixed::<3>("position", position)?;
        let q = read_fixed::<4>("quaternion_xyzw", quaternion_xyzw)?;
        self.guarded(Call::Change, |c| {
            let pose = fdcc::binding::pose(p, q).map_err(Raise::raise)?;
            c.set_target_pose(&pose).map_err(Raise::raise)
        })
    }

    /// The target pose `(position[3], quaternion_xyzw[4])`.
    fn target_pose<'py>(&self, py: Python<'py>) -> Pair<'py> {
        pose_arrays(py, self.inner.target_pose())
    }

    /// The target wrench `[fx, fy, fz, tx, ty, tz]` (N, N m; base frame, or
    /// the compliance frame with `hand_frame_control`).
    fn set_target_wrench(&mut self, wrench: &Bound<'_, PyAny>) -> PyResult<()> {
        let w = read_fixed::<6>("target_wrench", wrench)?;
        self.guarded(Call::Change, |c| c.set_target_wrench(&w))
    }

    /// The application's word on its sensor: `False` once its readings can
    /// no longer be trusted (silent, NaN, frozen), `True` once they can
    /// again. A loss starts the hold (`holding`): the sensor and target
    /// wrenches fade out with the spring's pull at the loss over
    /// `sensor_loss/fade_time`, the target becomes where the virtual model
    /// comes to rest, a twist stops. The hold ends at the first target set
    /// with the sensor valid again. As `fdcc_controller_set_sensor_valid`.
    fn set_sensor_valid(&mut self, valid: bool) -> PyResult<()> {
        self.guarded(Call::Change, |c| {
            c.set_sensor_valid(valid);
            Ok::<(), fdcc::Error>(())
        })
    }

    /// Whether it holds because of a lost sensor (`set_sensor_valid`).
    #[getter]
    fn holding(&self) -> bool {
        self.inner.holding()
    }

    /// A target twist `[vx, vy, vz, wx, wy, wz]` (m/s, rad/s) that moves the
    /// target pose; base axes unless `in_compliance_frame` (any truth
    /// value, as the C ABI's int flag).
    #[pyo3(signature = (twist, in_compliance_frame = None))]
    fn set_target_twist(
        &mut self,
        twist: &Bound<'_, PyAny>,
        in_compliance_frame: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<()> {
        let t = read_fixed::<6>("target_twist", twist)?;
        let local = match in_compliance_frame {
            Some(flag) => flag.is_truthy()?,
            None => false,
        };
        self.guarded(Call::Change, |c| c.set_target_twist(&t, local))
    }

    /// The posture spring's rest posture, or None for the default (the
    /// posture at each reset).
    fn set_posture(&mut self, q_rest: Option<&Bound<'_, PyAny>>) -> PyResult<()> {
        match q_rest {
            None => self.guarded(Call::Change, |c| c.set_posture(None)),
            Some(q) => {
                let q = read("posture", q, self.dof())?;
                self.guarded(Call::Change, |c| c.set_posture(Some(&q)))
            }
        }
    }

    /// The rest posture.
    #[getter]
    fn posture<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        out(py, self.inner.posture())
    }

    /// Takes the sensor's current reading as its bias.
    fn tare(&mut self) -> PyResult<()> {
        self.guarded(Call::Change, |c| {
            c.tare();
            Ok::<(), fdcc::Error>(())
        })
    }

    /// The compliance frame's state after the last update.
    fn state(&self) -> State {
        State {
            inner: self.inner.state(),
        }
    }

    /// The parameters (a copy).
    #[getter]
    fn params(&self) -> Params {
        Params::of(*self.inner.params())
    }

    /// Replaces the parameters.
    fn set_params(&mut self, params: &Params) -> PyResult<()> {
        self.guarded(Call::Change, |c| c.set_params(&params.inner))
    }

    /// Sets one parameter by its path, as `fdcc_controller_set_param`.
    fn set_param(&mut self, path: &str, value: f64) -> PyResult<()> {
        self.guarded(Call::Change, |c| c.set_param(path, value))
    }

    /// One parameter by its path.
    fn get_param(&self, path: &str) -> PyResult<f64> {
        self.inner.param(path).or_raise()
    }

    /// Test hook, as the C ABI's `fdcc_testing_panic_next_update`: the next
    /// update panics inside the library (raises `PanicError` and poisons the
    /// controller).
    fn _panic_next_update(&mut self) {
        self.panic_next_update = true;
    }

    /// The stabilizer: `(damping_scale[6], oscillation_index)`.
    fn stabilizer<'py>(&self, py: Python<'py>) -> (Bound<'py, PyArray1<f64>>, f64) {
        let s = self.inner.stabilizer();
        (out(py, &s.damping_scale), s.oscillation_index)
    }

    fn __repr__(&self) -> String {
        format!("fdcc.Controller({} joints)", self.dof())
    }
}

/// The compliance frame after an update: base frame, `[linear; angular]`.
#[pyclass(module = "fdcc", frozen)]
pub struct State {
    inner: fdcc::ControllerState,
}

#[pymethods]
impl State {
    /// Position (m).
    #[getter]
    fn position<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let p = &self.inner.pose.pos;
        out(py, &[p.x, p.y, p.z])
    }

    /// Orientation, quaternion `[x, y, z, w]`.
    #[getter]
    fn orientation<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let q = self.inner.pose.quaternion();
        out(py, &[q.i, q.j, q.k, q.w])
    }

    /// Twist (m/s, rad/s).
    #[getter]
    fn twist<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        out(py, self.inner.twist.as_slice())
    }

    /// Acceleration (m/s^2, rad/s^2).
    #[getter]
    fn acceleration<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        out(py, self.inner.acceleration.as_slice())
    }

    /// The net wrench of eq. 8 (N, N m).
    #[getter]
    fn net_wrench<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        out(py, self.inner.net_wrench.as_slice())
    }

    /// The sensor wrench at the compliance point (N, N m).
    #[getter]
    fn sensor_wrench<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        out(py, self.inner.sensor_wrench.as_slice())
    }

    /// The spring wrench of eq. 2 (N, N m).
    #[getter]
    fn spring_wrench<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        out(py, self.inner.spring_wrench.as_slice())
    }

    /// The PD's control wrench of eq. 13 (N, N m).
    #[getter]
    fn control_wrench<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        out(py, self.inner.control_wrench.as_slice())
    }

    fn __repr__(&self) -> String {
        let p = &self.inner.pose.pos;
        format!("fdcc.State(position=[{:.6}, {:.6}, {:.6}])", p.x, p.y, p.z)
    }
}
