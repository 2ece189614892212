//! `fdcc.identify_tool`: the engine's tool identification
//! (docs/tool-identification.md) over numpy arrays.

use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::arrays::{out, read_fixed, read_rows};
use crate::errors::OrRaise;

/// The tool's mass and centre of mass and the sensor's offsets fitted to
/// readings at rest: `orientations` (n, 4), the sensor frame's in the base
/// as quaternions x, y, z, w; `wrenches` (n, 6), the readings in the sensor
/// frame, untared; `gravity` in the base (m/s^2; default (0, 0, -9.81)).
/// Returns a dict: `mass`
/// (kg), `com` (m, sensor frame), `force_bias` (N), `torque_bias` (N m),
/// `residual_force`, `residual_torque` (RMS of the fit) and `condition`
/// (of the orientations; large = too alike). Raises `PosesError` for too
/// few (fewer than 3) or too alike orientations.
#[pyfunction]
#[pyo3(signature = (orientations, wrenches, gravity = None))]
pub(crate) fn identify_tool<'py>(
    py: Python<'py>,
    orientations: &Bound<'py, PyAny>,
    wrenches: &Bound<'py, PyAny>,
    gravity: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let q = read_rows::<4>("orientations", orientations)?;
    let w = read_rows::<6>("wrenches", wrenches)?;
    let g = match gravity {
        Some(g) => read_fixed::<3>("gravity", g)?,
        None => [0.0, 0.0, -9.81],
    };
    let e = fdcc::identify_tool(&q, &w, g).or_raise()?;
    let d = PyDict::new(py);
    d.set_item("mass", e.mass)?;
    d.set_item("com", out(py, &e.com))?;
    d.set_item("force_bias", out(py, &e.force_bias))?;
    d.set_item("torque_bias", out(py, &e.torque_bias))?;
    d.set_item("residual_force", e.residual_force)?;
    d.set_item("residual_torque", e.residual_torque)?;
    d.set_item("condition", e.condition)?;
    Ok(d)
}
