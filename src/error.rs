//! The errors of the front-end helpers (`ahv::outputs`, `ahv::reproduce`): they return
//! [`anyhow::Error`] chains, and a cause that is an [`InputError`] marks bad input from the
//! user (a flag value, a file): exit code 2 in the CLI, `ahv.InputError` in Python. Every other
//! failure is the tool's (exit code 1, `ahv.AhvError`).

/// Bad input from the user (a file, a flag value, an argument), as opposed to a failure of the
/// computation.
#[derive(Debug)]
pub struct InputError(pub String);

impl std::fmt::Display for InputError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for InputError {}

/// Wraps a message as bad input.
pub fn input_error(msg: impl Into<String>) -> anyhow::Error {
    anyhow::Error::new(InputError(msg.into()))
}

/// Whether any cause in the chain of `err` is an [`InputError`].
pub fn is_input(err: &anyhow::Error) -> bool {
    err.chain()
        .any(|c| c.downcast_ref::<InputError>().is_some())
}

/// Maps a pipeline error to bad input when its input was bad, to a failure otherwise; the
/// message names the step.
pub fn pipeline_error(e: crate::pipeline::Error) -> anyhow::Error {
    if e.is_input() {
        input_error(e.to_string())
    } else {
        anyhow::Error::new(e)
    }
}

/// Maps a dynamics error: invalid options, atmosphere out of range and a non-physical inertia
/// are bad input, the rest failures.
pub fn dynamics_error(e: ahv_dynamics::Error) -> anyhow::Error {
    if e.is_input() {
        input_error(e.to_string())
    } else {
        anyhow::Error::new(e)
    }
}

/// Maps a fit error: bad input (a term, a value, a file that cannot be read) or a failure
/// (numerical), as [`ahv_fit::Error::is_input`] says.
pub fn fit_error(e: ahv_fit::Error) -> anyhow::Error {
    if e.is_input() {
        input_error(e.to_string())
    } else {
        anyhow::Error::new(e)
    }
}
