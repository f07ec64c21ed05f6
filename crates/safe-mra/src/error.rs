//! The one error type of the library. Every variant names what is wrong and where.

use std::fmt;

/// An error a user can cause (bad input) or a planning stage that provably cannot succeed.
#[derive(Clone, Debug, PartialEq)]
pub enum Error {
    /// A value is malformed: `field` names it (a JSON/TOML path such as `robot.links[2]`).
    Invalid {
        /// Where the bad value is.
        field: String,
        /// What is wrong with it.
        problem: String,
    },
    /// A planning stage found no solution; `stage` names it, `message` says where and why.
    Planning {
        /// Which stage (`regions`, `route`, `transition`).
        stage: &'static str,
        /// What could not be done, with coordinates.
        message: String,
    },
}

impl Error {
    /// Shorthand for [`Error::Invalid`].
    pub fn invalid(field: impl Into<String>, problem: impl Into<String>) -> Self {
        Error::Invalid {
            field: field.into(),
            problem: problem.into(),
        }
    }

    /// Shorthand for [`Error::Planning`].
    pub fn planning(stage: &'static str, message: impl Into<String>) -> Self {
        Error::Planning {
            stage,
            message: message.into(),
        }
    }

    /// The same error with `prefix.` put before its field (for nested input).
    pub fn within(self, prefix: &str) -> Self {
        match self {
            Error::Invalid { field, problem } => {
                let field = if field.is_empty() {
                    prefix.to_string()
                } else if field.starts_with('[') {
                    format!("{prefix}{field}")
                } else {
                    format!("{prefix}.{field}")
                };
                Error::Invalid { field, problem }
            }
            other => other,
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Invalid { field, problem } => write!(f, "{field}: {problem}"),
            Error::Planning { stage, message } => write!(f, "{stage}: {message}"),
        }
    }
}

impl std::error::Error for Error {}

/// Result with the library's [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

/// Checks that every entry of `v` is finite.
pub fn check_finite(field: &str, v: &[f64]) -> Result<()> {
    match v.iter().position(|x| !x.is_finite()) {
        Some(i) => Err(Error::invalid(
            format!("{field}[{i}]"),
            "must be a finite number",
        )),
        None => Ok(()),
    }
}

/// Checks `v.len() == n`.
pub fn check_len(field: &str, got: usize, n: usize) -> Result<()> {
    if got != n {
        Err(Error::invalid(
            field,
            format!("has {got} entries, expected {n}"),
        ))
    } else {
        Ok(())
    }
}
