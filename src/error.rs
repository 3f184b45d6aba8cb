//! Error type shared by every module, with the exit codes the CLI maps them to.
//!
//! * [`Error::Input`]: bad user input (scenario, profile, record, CLI value) → exit code 2.
//! * [`Error::Numerical`]: a solver failed (no convergence, NaN, contact lost beyond limits) → exit code 3.
//! * everything else (I/O, internal) → exit code 1.

use std::fmt;

/// Where in an input a problem was found (file, key path or line).
#[derive(Debug, Clone, Default)]
pub struct Location {
    /// File the input came from (or `<cli>` / `<builtin>`).
    pub file: String,
    /// Line/column, key path, or other locator inside the file; empty when not known.
    pub at: String,
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.at.is_empty() {
            write!(f, "{}", self.file)
        } else {
            write!(f, "{}: {}", self.file, self.at)
        }
    }
}

#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// Invalid input: names the file, the key/line and the expected form.
    #[error("{location}: {message}")]
    Input { location: Location, message: String },
    /// A numerical method failed; `time_s` is the simulated time (NaN when not time-stepping).
    #[error("numerical failure at t = {time_s:.6} s ({location}): {message}")]
    Numerical {
        time_s: f64,
        location: String,
        message: String,
    },
    #[error("I/O error on {path}: {source}")]
    Io {
        path: String,
        #[source]
        source: std::io::Error,
    },
    #[error("{0}")]
    Other(String),
}

impl Error {
    /// Input error helper: `Error::input("track.prw", "line 12", "expected two numbers `y z`")`.
    pub fn input(
        file: impl Into<String>,
        at: impl Into<String>,
        message: impl Into<String>,
    ) -> Self {
        Error::Input {
            location: Location {
                file: file.into(),
                at: at.into(),
            },
            message: message.into(),
        }
    }
    /// Numerical failure helper.
    pub fn numerical(time_s: f64, location: impl Into<String>, message: impl Into<String>) -> Self {
        Error::Numerical {
            time_s,
            location: location.into(),
            message: message.into(),
        }
    }
    /// I/O error on a path. A file that is not text where text was read (invalid UTF-8, e.g. a
    /// binary file given as a profile or record) is bad input, so it becomes an [`Error::Input`].
    pub fn io(path: impl AsRef<std::path::Path>, source: std::io::Error) -> Self {
        if source.kind() == std::io::ErrorKind::InvalidData {
            return Error::input(
                path.as_ref().display().to_string(),
                "",
                format!("expected a UTF-8 text file ({source})"),
            );
        }
        Error::Io {
            path: path.as_ref().display().to_string(),
            source,
        }
    }
    /// Process exit code for this error (2 input, 3 numerical, 1 other).
    pub fn exit_code(&self) -> i32 {
        match self {
            Error::Input { .. } => 2,
            Error::Numerical { .. } => 3,
            _ => 1,
        }
    }
}

pub type Result<T> = std::result::Result<T, Error>;
