//! `fdcc.Params`: the controller's parameters by the parameter table's
//! paths (docs/parameters.md), the same YAML as the ROS controllers and the
//! `fdcc` program.

use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::config;
use crate::errors::{InvalidParamError, OrRaise, UnknownParamError};

/// The parameters of a controller, starting from the defaults. Read and set
/// them by path: `params["stiffness/trans_x"] = 500.0` (N/m); flags are 0.0
/// or 1.0; `Params.paths()` lists every path, `Params.info(path)` its unit,
/// range and meaning. A value out of range raises `InvalidParamError`, an
/// unknown path `UnknownParamError`.
#[pyclass(module = "fdcc", skip_from_py_object)]
#[derive(Clone)]
pub struct Params {
    pub(crate) inner: fdcc::Params,
    /// The links a YAML named (`robot_base_link`, `end_effector_link`,
    /// `compliance_ref_link`, `ft_sensor_ref_link`).
    links: config::Links,
}

impl Params {
    /// The defaults.
    pub(crate) fn default_params() -> Self {
        Self::of(fdcc::Params::default())
    }

    /// These parameters, no links.
    pub(crate) fn of(inner: fdcc::Params) -> Self {
        Self {
            inner,
            links: config::Links::default(),
        }
    }

    /// The links the YAML named.
    pub(crate) fn yaml_links(&self) -> &config::Links {
        &self.links
    }
}

/// An unknown path, with the nearest known one as the YAML reader and the
/// ROS adapters name it.
fn unknown(path: &str) -> PyErr {
    let hint = fdcc::params::nearest(path)
        .map(|n| format!("did you mean `{n}`? "))
        .unwrap_or_default();
    UnknownParamError::new_err(format!(
        "unknown parameter path `{path}` ({hint}not in the parameter table; Params.paths() lists them)"
    ))
}

#[pymethods]
impl Params {
    /// The defaults, then the paths of `values` (a dict), if given.
    #[new]
    #[pyo3(signature = (values = None))]
    fn new(values: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let mut p = Self {
            inner: fdcc::Params::default(),
            links: config::Links::default(),
        };
        if let Some(values) = values {
            for (k, v) in values.iter() {
                let path: String = k.extract()?;
                p.__setitem__(&path, v.extract()?)?;
            }
        }
        Ok(p)
    }

    /// Parameters from a YAML file's path or from YAML text: the ROS
    /// controllers' names (the FZI `cartesian_controllers` names plus the
    /// FDCC additions), at the top level or inside one controller namespace;
    /// `controller` names the namespace to read in a file of several (the
    /// shipped `ur10_controllers.yaml`). Unknown keys and values out of range
    /// raise `InvalidParamError` naming them.
    #[staticmethod]
    #[pyo3(signature = (path_or_text, controller = None))]
    fn from_yaml(path_or_text: &Bound<'_, PyAny>, controller: Option<&str>) -> PyResult<Self> {
        // A str is a path if a file is there, or if it reads like one (one
        // line ending in .yaml or .yml: a typo in a path is then "no such
        // file", not a YAML error about its text); other str are YAML.
        let text: Option<String> = path_or_text.extract().ok();
        let looks_like_path = text
            .as_deref()
            .is_none_or(|t| !t.contains('\n') && (t.ends_with(".yaml") || t.ends_with(".yml")));
        let path: Option<std::path::PathBuf> = path_or_text.extract().ok();
        let text = match (path, text) {
            (Some(path), _) if path.is_file() => std::fs::read_to_string(&path).map_err(|e| {
                InvalidParamError::new_err(format!("cannot read {}: {e}", path.display()))
            })?,
            (Some(path), _) if looks_like_path => {
                return Err(InvalidParamError::new_err(format!(
                    "no such file: {}",
                    path.display()
                )));
            }
            (_, Some(text)) => text,
            _ => path_or_text.extract::<String>()?,
        };
        let (inner, links) =
            config::parse_controller(&text, controller).map_err(InvalidParamError::new_err)?;
        Ok(Self { inner, links })
    }

    /// Every parameter path of the table, in its order.
    #[staticmethod]
    fn paths() -> Vec<&'static str> {
        fdcc::params::table::rows().map(|r| r.path).collect()
    }

    /// `{"unit", "doc", "min", "max", "default", "live"}` of a path.
    #[staticmethod]
    fn info<'py>(py: Python<'py>, path: &str) -> PyResult<Bound<'py, PyDict>> {
        let row = fdcc::params::table::find(path).ok_or_else(|| unknown(path))?;
        let d = PyDict::new(py);
        d.set_item("path", row.path)?;
        d.set_item("unit", row.unit)?;
        d.set_item("doc", row.doc)?;
        d.set_item("min", row.min)?;
        d.set_item("max", row.max)?;
        d.set_item("default", row.get(&fdcc::Params::default()))?;
        d.set_item("live", row.live)?;
        Ok(d)
    }

    fn __getitem__(&self, path: &str) -> PyResult<f64> {
        self.inner.get(path).map_err(|_| unknown(path))
    }

    fn __setitem__(&mut self, path: &str, value: f64) -> PyResult<()> {
        if fdcc::params::table::find(path).is_none() {
            return Err(unknown(path));
        }
        self.inner.set(path, value).or_raise()
    }

    fn __contains__(&self, path: &str) -> bool {
        fdcc::params::table::find(path).is_some()
    }

    fn __len__(&self) -> usize {
        fdcc::params::table::rows().count()
    }

    fn __iter__(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        let paths = pyo3::types::PyList::new(py, Self::paths())?;
        Ok(paths.call_method0("__iter__")?.unbind())
    }

    /// The paths and values.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for row in fdcc::params::table::rows() {
            d.set_item(row.path, row.get(&self.inner))?;
        }
        Ok(d)
    }

    /// A copy.
    fn copy(&self) -> Self {
        self.clone()
    }

    /// A copy as a force controller's parameters (the ROS
    /// `CartesianForceController`'s): no spring, the rest kept, as
    /// `fdcc_params_force_control`.
    fn force_control(&self) -> Self {
        Self {
            inner: self.inner.force_control(),
            links: self.links.clone(),
        }
    }

    /// The links a YAML named, or None: `base` (`robot_base_link`), `tip`
    /// (`end_effector_link`), `compliance` (`compliance_ref_link`),
    /// `sensor` (`ft_sensor_ref_link`).
    #[getter]
    fn links<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        d.set_item("base", self.links.base.clone())?;
        d.set_item("tip", self.links.tip.clone())?;
        d.set_item("compliance", self.links.compliance.clone())?;
        d.set_item("sensor", self.links.sensor.clone())?;
        Ok(d)
    }

    fn __eq__(&self, other: &Self) -> bool {
        fdcc::params::table::rows()
            .all(|r| r.get(&self.inner).to_bits() == r.get(&other.inner).to_bits())
    }

    fn __repr__(&self) -> String {
        let defaults = fdcc::Params::default();
        let changed: Vec<String> = fdcc::params::table::rows()
            .filter(|r| r.get(&self.inner).to_bits() != r.get(&defaults).to_bits())
            .map(|r| format!("'{}': {}", r.path, r.get(&self.inner)))
            .collect();
        format!("fdcc.Params({{{}}})", changed.join(", "))
    }
}
