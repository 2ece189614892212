//! `fdcc.Model`: a kinematic chain from a URDF, with its joints, limits,
//! forward kinematics, Jacobian and the rigid-body algorithms on the URDF's
//! inertias (as the C ABI's `fdcc_model_*`).

use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;

use crate::arrays::{out, out_matrix, read, read_fixed};
use crate::errors::{OrRaise, UnknownLinkError, UrdfError};

/// A kinematic chain from a URDF, base link to tip link. Lengths are in
/// metres, angles in radians, masses in kilograms (the URDF's units).
#[pyclass(module = "fdcc", frozen)]
pub struct Model {
    pub(crate) inner: fdcc::Model,
}

impl Model {
    fn frame(&self, link: Option<&str>) -> PyResult<fdcc::FrameId> {
        match link {
            None => Ok(self.inner.tip()),
            Some(name) => self.inner.frame_id(name).ok_or_else(|| {
                UnknownLinkError::new_err(format!("unknown link `{name}` (not on the chain)"))
            }),
        }
    }

    fn kinematics(&self, q: &Bound<'_, PyAny>) -> PyResult<fdcc::Data> {
        let q = read("q", q, self.inner.dof())?;
        let mut data = fdcc::Data::new(&self.inner);
        fdcc::forward_kinematics(&self.inner, &mut data, &q).or_raise()?;
        Ok(data)
    }
}

/// Two arrays: a pose's position and quaternion, or a command's positions
/// and velocities.
pub(crate) type Pose<'py> = (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>);

/// `(position[3], quaternion_xyzw[4])` of a pose.
pub(crate) fn pose_arrays<'py>(py: Python<'py>, t: &fdcc::Transform) -> Pose<'py> {
    let q = t.quaternion();
    (
        out(py, &[t.pos.x, t.pos.y, t.pos.z]),
        out(py, &[q.i, q.j, q.k, q.w]),
    )
}

#[pymethods]
impl Model {
    /// The chain from `base` to `tip` of a URDF document (its text).
    #[staticmethod]
    #[pyo3(signature = (xml, base = "base_link", tip = "tcp"))]
    fn from_urdf(py: Python<'_>, xml: &str, base: &str, tip: &str) -> PyResult<Self> {
        let inner = py
            .detach(|| fdcc::Model::from_urdf(xml, base, tip))
            .or_raise()?;
        Ok(Self { inner })
    }

    /// The chain from `base` to `tip` of a URDF file.
    #[staticmethod]
    #[pyo3(signature = (path, base = "base_link", tip = "tcp"))]
    fn from_urdf_file(
        py: Python<'_>,
        path: std::path::PathBuf,
        base: &str,
        tip: &str,
    ) -> PyResult<Self> {
        let xml = std::fs::read_to_string(&path)
            .map_err(|e| UrdfError::new_err(format!("cannot read {}: {e}", path.display())))?;
        Self::from_urdf(py, &xml, base, tip)
    }

    /// Number of moving joints.
    #[getter]
    fn dof(&self) -> usize {
        self.inner.dof()
    }

    /// The moving joints' names, base to tip.
    #[getter]
    fn joint_names(&self) -> Vec<String> {
        self.inner.joints().iter().map(|j| j.name.clone()).collect()
    }

    /// The base and tip link names.
    #[getter]
    fn base(&self) -> String {
        self.inner.base_name().to_owned()
    }

    #[getter]
    fn tip(&self) -> String {
        self.inner.tip_name().to_owned()
    }

    /// `(lower, upper, velocity, acceleration)`, one array each (rad or m,
    /// per second, per second squared); `-inf`/`inf` where the URDF sets no
    /// limit.
    #[allow(clippy::type_complexity)]
    fn joint_limits<'py>(
        &self,
        py: Python<'py>,
    ) -> (
        Bound<'py, PyArray1<f64>>,
        Bound<'py, PyArray1<f64>>,
        Bound<'py, PyArray1<f64>>,
        Bound<'py, PyArray1<f64>>,
    ) {
        let j = self.inner.joints();
        let col = |f: fn(&fdcc::Joint) -> f64| out(py, &j.iter().map(f).collect::<Vec<_>>());
        (
            col(|j| j.lower),
            col(|j| j.upper),
            col(|j| j.max_velocity),
            col(|j| j.max_acceleration),
        )
    }

    /// Pose of the tip (or of `link`) in the base frame at `q`:
    /// `(position[3] in m, quaternion_xyzw[4])`.
    #[pyo3(signature = (q, link = None))]
    fn forward_kinematics<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        link: Option<&str>,
    ) -> PyResult<Pose<'py>> {
        let frame = self.frame(link)?;
        let data = self.kinematics(q)?;
        Ok(pose_arrays(
            py,
            &fdcc::frame_pose(&self.inner, &data, frame),
        ))
    }

    /// Jacobian of the tip (or of `link`) at `q`: a (6, n) array, rows `[v;
    /// w]`, base axes, reference point at the frame's origin (as KDL's
    /// ChainJntToJacSolver).
    #[pyo3(signature = (q, link = None))]
    fn jacobian<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        link: Option<&str>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let frame = self.frame(link)?;
        let mut data = self.kinematics(q)?;
        out_matrix(py, fdcc::jacobian(&self.inner, &mut data, frame))
    }

    /// Joint-space inertia H(q) (CRBA on the URDF inertias): (n, n).
    fn mass_matrix<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let q = read("q", q, self.inner.dof())?;
        let mut data = fdcc::Data::new(&self.inner);
        let h = fdcc::crba(&self.inner, &mut data, &q).or_raise()?;
        out_matrix(py, h)
    }

    /// Inverse dynamics (RNEA): the joint torques (N m or N) for the
    /// accelerations `qdd` at `(q, qd)` under `gravity` (base frame, m/s^2).
    #[pyo3(signature = (q, qd, qdd, gravity = None))]
    fn inverse_dynamics<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        qdd: &Bound<'py, PyAny>,
        gravity: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let n = self.inner.dof();
        let (q, qd, qdd) = (read("q", q, n)?, read("qd", qd, n)?, read("qdd", qdd, n)?);
        let g = gravity_of(gravity)?;
        let mut data = fdcc::Data::new(&self.inner);
        let tau = fdcc::rnea(&self.inner, &mut data, &q, &qd, &qdd, &g, None).or_raise()?;
        Ok(out(py, tau))
    }

    /// Forward dynamics (ABA): the joint accelerations at `(q, qd)` under
    /// the joint torques `tau` and `gravity` (base frame, m/s^2).
    #[pyo3(signature = (q, qd, tau, gravity = None))]
    fn forward_dynamics<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        tau: &Bound<'py, PyAny>,
        gravity: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let n = self.inner.dof();
        let (q, qd, tau) = (read("q", q, n)?, read("qd", qd, n)?, read("tau", tau, n)?);
        let g = gravity_of(gravity)?;
        let mut data = fdcc::Data::new(&self.inner);
        let qdd = fdcc::aba(&self.inner, &mut data, &q, &qd, &tau, &g, None).or_raise()?;
        Ok(out(py, qdd))
    }

    fn __repr__(&self) -> String {
        format!(
            "fdcc.Model({} -> {}, {} joints)",
            self.inner.base_name(),
            self.inner.tip_name(),
            self.inner.dof()
        )
    }
}

/// Gravity, default `(0, 0, -9.81)`.
fn gravity_of(g: Option<&Bound<'_, PyAny>>) -> PyResult<[f64; 3]> {
    match g {
        None => Ok([0.0, 0.0, -9.81]),
        Some(g) => read_fixed::<3>("gravity", g),
    }
}
