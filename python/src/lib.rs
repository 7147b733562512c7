//! `kinediff._kinediff`: the native module of the `kinediff` Python package. It links the
//! workspace crates and only converts between them and Python: NumPy arrays in and out, errors
//! as the package's exception classes (`kinediff/errors.py`), the GIL released while Rust works.
#![warn(missing_docs)]

mod arrays;
mod data;
mod errors;
mod metrics;
mod reconstruction;
mod reconstructor;

use pyo3::prelude::*;

/// Native half of the `kinediff` package (import `kinediff`, not this module).
#[pymodule]
fn _kinediff(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_class::<reconstructor::Reconstructor>()?;
    m.add_class::<reconstruction::Reconstruction>()?;
    m.add_function(wrap_pyfunction!(data::categories, m)?)?;
    m.add_function(wrap_pyfunction!(data::default_models_dir, m)?)?;
    m.add_function(wrap_pyfunction!(data::generate, m)?)?;
    m.add_function(wrap_pyfunction!(data::load_view, m)?)?;
    m.add_function(wrap_pyfunction!(data::load_sample, m)?)?;
    m.add_function(wrap_pyfunction!(data::read_image, m)?)?;
    m.add_function(wrap_pyfunction!(metrics::chamfer, m)?)?;
    Ok(())
}
