//! numpy float64 arrays in and out. Inputs are any array-like (numpy arrays
//! of any float or int dtype, lists, tuples): a float64 array is read in
//! place, anything else is converted once. Wrong shapes raise `SizeError`
//! with the message the engine gives a wrong length.

use numpy::{AllowTypeChange, PyArray1, PyArray2, PyArrayLikeDyn, PyUntypedArrayMethods};
use pyo3::prelude::*;

use crate::errors::{SizeError, engine};

/// Reads a 1-D array-like of exactly `out.len()` values into `out`.
pub(crate) fn read_into(
    what: &'static str,
    obj: &Bound<'_, PyAny>,
    out: &mut [f64],
) -> PyResult<()> {
    let array: PyArrayLikeDyn<'_, f64, AllowTypeChange> = obj.extract().map_err(|_| {
        SizeError::new_err(format!(
            "{what}: expected an array of {} numbers",
            out.len()
        ))
    })?;
    if array.ndim() != 1 {
        return Err(SizeError::new_err(format!(
            "{what}: expected a 1-D array of {} numbers, got shape {:?}",
            out.len(),
            array.shape()
        )));
    }
    let view = array.as_array();
    if view.len() != out.len() {
        return Err(engine(fdcc::Error::Dimension {
            what,
            expected: out.len(),
            got: view.len(),
        }));
    }
    for (o, v) in out.iter_mut().zip(view.iter()) {
        *o = *v;
    }
    Ok(())
}

/// A 1-D array-like of `n` values.
pub(crate) fn read(what: &'static str, obj: &Bound<'_, PyAny>, n: usize) -> PyResult<Vec<f64>> {
    let mut v = vec![0.0; n];
    read_into(what, obj, &mut v)?;
    Ok(v)
}

/// A 1-D array-like of `N` values.
pub(crate) fn read_fixed<const N: usize>(
    what: &'static str,
    obj: &Bound<'_, PyAny>,
) -> PyResult<[f64; N]> {
    let mut v = [0.0; N];
    read_into(what, obj, &mut v)?;
    Ok(v)
}

/// A 2-D array-like of shape `(n, N)`: its rows.
pub(crate) fn read_rows<const N: usize>(
    what: &'static str,
    obj: &Bound<'_, PyAny>,
) -> PyResult<Vec<[f64; N]>> {
    let array: PyArrayLikeDyn<'_, f64, AllowTypeChange> = obj.extract().map_err(|_| {
        SizeError::new_err(format!("{what}: expected an (n, {N}) array of numbers"))
    })?;
    let shape = array.shape();
    if array.ndim() != 2 || shape[1] != N {
        return Err(SizeError::new_err(format!(
            "{what}: expected an (n, {N}) array, got shape {shape:?}"
        )));
    }
    let view = array.as_array();
    Ok(view
        .outer_iter()
        .map(|row| std::array::from_fn(|i| row[i]))
        .collect())
}

/// A new 1-D float64 array.
pub(crate) fn out<'py>(py: Python<'py>, v: &[f64]) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_slice(py, v)
}

/// A new 2-D float64 array from a column-major nalgebra matrix.
pub(crate) fn out_matrix<
    'py,
    R: nalgebra::Dim,
    C: nalgebra::Dim,
    S: nalgebra::RawStorage<f64, R, C>,
>(
    py: Python<'py>,
    m: &nalgebra::Matrix<f64, R, C, S>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let rows: Vec<Vec<f64>> = (0..m.nrows())
        .map(|r| (0..m.ncols()).map(|c| m[(r, c)]).collect())
        .collect();
    Ok(PyArray2::from_vec2(py, &rows)?)
}
