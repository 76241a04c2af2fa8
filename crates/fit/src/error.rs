//! The one error type of `ahv-fit`.

/// Everything that can go wrong in `ahv-fit`. Each variant says when it occurs and carries the
/// data needed for a message that names the field, the value and what is allowed.
///
/// Physics outcomes are not errors: a fit whose design is rank-deficient returns a solution with
/// a warning, a constrained fit the solver cannot finish returns a status value.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A term of the `--terms` language does not parse: `term` is the offending term text,
    /// `position` the 1-based character position inside it.
    #[error("term {index} {term:?}, position {position}: {message}")]
    Parse {
        /// 1-based index of the term in its list.
        index: usize,
        /// The text of the term.
        term: String,
        /// 1-based character position of the problem inside `term`.
        position: usize,
        /// What was expected or found.
        message: String,
    },
    /// A term names a variable that the table or model does not have.
    #[error("term {term:?}: unknown variable {name:?} (known: {known})")]
    UnknownVariable {
        /// The text of the term.
        term: String,
        /// The unknown name.
        name: String,
        /// The known names, comma separated.
        known: String,
    },
    /// A value is outside what is allowed (not finite, wrong length, empty, ...).
    #[error("{field} = {value}: {allowed}")]
    Invalid {
        /// The field, column or argument.
        field: String,
        /// The value found (as text).
        value: String,
        /// What is allowed.
        allowed: String,
    },
    /// A model file is not valid `ahv-model/1` JSON.
    #[error("model file: {0}")]
    Json(#[from] serde_json::Error),
    /// A term-list (fits) file is not valid TOML.
    #[error("fits file: {0}")]
    Toml(#[from] toml::de::Error),
    /// Reading or writing a file failed.
    #[error("{path}: {source}")]
    Io {
        /// The path involved.
        path: String,
        /// The I/O error.
        #[source]
        source: std::io::Error,
    },
    /// The linear algebra failed to converge (SVD), which does not happen for finite input.
    #[error("linear algebra: {0}")]
    Numerical(String),
}

/// `Result` with [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    /// Shorthand for [`Error::Invalid`].
    pub fn invalid(
        field: impl Into<String>,
        value: impl std::fmt::Display,
        allowed: impl Into<String>,
    ) -> Self {
        Error::Invalid {
            field: field.into(),
            value: value.to_string(),
            allowed: allowed.into(),
        }
    }

    /// True when the error is bad input (parse errors, unknown names, invalid values, a file
    /// that cannot be read: the crate reads only files the user names): the CLI maps these to
    /// exit code 2, the wheel to `ahv.InputError`. A numerical failure is the tool's.
    pub fn is_input(&self) -> bool {
        !matches!(self, Error::Numerical(_))
    }
}
