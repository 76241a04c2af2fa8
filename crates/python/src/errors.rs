//! The exception hierarchy: one base `ahv.AhvError`, subclasses per kind of failure, and the
//! single mapping from each crate's `Error` to them.

use pyo3::create_exception;
use pyo3::exceptions::PyException;
use pyo3::prelude::*;

create_exception!(_ahv, AhvError, PyException, "Base class of every error raised by ahv.");
create_exception!(_ahv, ConfigError, AhvError, "A vehicle configuration is invalid (field, value, allowed range).");
create_exception!(_ahv, InputError, AhvError, "An argument or input file is invalid.");

/// Adds the exception classes to the module.
pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("AhvError", py.get_type::<AhvError>())?;
    m.add("ConfigError", py.get_type::<ConfigError>())?;
    m.add("InputError", py.get_type::<InputError>())?;
    Ok(())
}

/// Maps an `ahv-fit` error: bad input (terms, values, files) → `InputError`, the rest → `AhvError`.
pub(crate) fn fit_error(e: ahv::fit::Error) -> PyErr {
    if e.is_input_error() {
        InputError::new_err(e.to_string())
    } else {
        AhvError::new_err(e.to_string())
    }
}
