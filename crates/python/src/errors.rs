//! The exception hierarchy: one base `ahv.AhvError`, subclasses per kind of failure, and the
//! single mapping from each crate's `Error` to them.

use pyo3::create_exception;
use pyo3::exceptions::PyException;
use pyo3::prelude::*;

create_exception!(
    _ahv,
    AhvError,
    PyException,
    "Base class of every error raised by ahv."
);
create_exception!(
    _ahv,
    ConfigError,
    AhvError,
    "A vehicle configuration is invalid (field, value, allowed range)."
);
create_exception!(
    _ahv,
    InputError,
    AhvError,
    "An argument or input file is invalid."
);

/// Adds the exception classes to the module.
pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("AhvError", py.get_type::<AhvError>())?;
    m.add("ConfigError", py.get_type::<ConfigError>())?;
    m.add("InputError", py.get_type::<InputError>())?;
    Ok(())
}

/// `ahv-gas` errors (bad input only) → `InputError`.
pub(crate) fn gas_error(e: ahv::gas::Error) -> PyErr {
    InputError::new_err(e.to_string())
}

/// An unknown pressure-method name → `InputError`.
pub(crate) fn method_error(e: ahv::aero::methods::UnknownMethod) -> PyErr {
    InputError::new_err(e.to_string())
}

/// `ahv-geometry` errors: invalid or unparsable configurations → `ConfigError` (every problem
/// in the message), unreadable STL → `InputError`.
pub(crate) fn geometry_error(e: ahv::geometry::Error) -> PyErr {
    match e {
        ahv::geometry::Error::Invalid(_) | ahv::geometry::Error::Toml(_) => {
            ConfigError::new_err(e.to_string())
        }
        other => InputError::new_err(other.to_string()),
    }
}

/// Maps an `ahv-fit` error: bad input (terms, values, files) → `InputError`, the rest → `AhvError`.
pub(crate) fn fit_error(e: ahv::fit::Error) -> PyErr {
    if e.is_input() {
        InputError::new_err(e.to_string())
    } else {
        AhvError::new_err(e.to_string())
    }
}

/// `ahv-aero` errors: bad input (flight conditions, axes, methods) → `InputError`; geometry
/// errors as [`geometry_error`].
pub(crate) fn aero_error(e: ahv::aero::Error) -> PyErr {
    match e {
        ahv::aero::Error::Geometry(g) => geometry_error(g),
        other => InputError::new_err(other.to_string()),
    }
}

/// `ahv-scramjet` errors: bad configuration → `ConfigError`, everything else → `InputError`.
pub(crate) fn scramjet_error(e: ahv::scramjet::Error) -> PyErr {
    match e {
        ahv::scramjet::Error::Config(_) => ConfigError::new_err(e.to_string()),
        e if e.is_input() => InputError::new_err(e.to_string()),
        e => AhvError::new_err(e.to_string()),
    }
}

/// Whole-file configuration errors (`ahv::config`) → `ConfigError`.
pub(crate) fn config_error(e: ahv::config::Error) -> PyErr {
    ConfigError::new_err(e.to_string())
}

/// `ahv::pipeline` errors (they name their step): bad input → `InputError`, the rest →
/// `AhvError`.
pub(crate) fn pipeline_error(e: ahv::pipeline::Error) -> PyErr {
    if e.is_input() {
        InputError::new_err(e.to_string())
    } else {
        AhvError::new_err(e.to_string())
    }
}

/// A library front-end error (`anyhow`, as `ahv::request` and `ahv::reproduce` return): bad
/// input (an `ahv::error::InputError` in its chain) → `InputError`, the rest → `AhvError`; the
/// message is the whole chain.
pub(crate) fn anyhow_error(e: anyhow::Error) -> PyErr {
    if ahv::error::is_input(&e) {
        InputError::new_err(format!("{e:#}"))
    } else {
        AhvError::new_err(format!("{e:#}"))
    }
}
