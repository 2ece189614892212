//! The `fdcc` Python module (`fdcc._fdcc`, re-exported by
//! `python/fdcc/__init__.py`): the engine's `Model`, `Params` and
//! `Controller` over numpy float64 arrays, with the C ABI's behaviour
//! (docs/python.md). Errors are Python exceptions, one class per C ABI
//! status, carrying the engine's message.

use pyo3::prelude::*;

mod arrays;
#[allow(dead_code)] // `Links` is read by the fdcc program only.
#[path = "../../fdcc-cli/src/config.rs"]
mod config;
mod controller;
mod errors;
mod model;
mod params;
mod tool;

/// The native module.
#[pymodule]
fn _fdcc(m: &Bound<'_, PyModule>) -> PyResult<()> {
    errors::register(m)?;
    m.add_class::<model::Model>()?;
    m.add_class::<params::Params>()?;
    m.add_class::<controller::Controller>()?;
    m.add_class::<controller::State>()?;
    m.add_function(wrap_pyfunction!(tool::identify_tool, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
