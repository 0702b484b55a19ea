//! Errors and the exit codes they map to (docs/ssprun.md lists them).

use std::fmt;

/// Why a command failed.
#[derive(Debug)]
pub enum Error {
    /// A bad command line: an unknown `--set` target, a value of the wrong type (exit 2).
    Usage(String),
    /// The SSP, an SSV or a model description is unreadable or inconsistent, a binding names a
    /// variable the FMU lacks, or the system has an algebraic loop (exit 3).
    Model(String),
    /// An FMU refused a call (exit 4).
    Fmu(FmuFailure),
    /// Reading or writing a file failed (exit 5).
    Io(String),
    /// A `--limit` was exceeded: the run stopped there, the rows up to that point written (exit 6).
    Limit(String),
}

impl Error {
    /// The process exit code of this error.
    pub fn exit_code(&self) -> i32 {
        match self {
            Error::Usage(_) => 2,
            Error::Model(_) => 3,
            Error::Fmu(_) => 4,
            Error::Io(_) => 5,
            Error::Limit(_) => 6,
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Usage(m) | Error::Model(m) | Error::Io(m) | Error::Limit(m) => f.write_str(m),
            Error::Fmu(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for Error {}

/// An FMU call that did not return OK (or Warning), with what the FMU logged last.
#[derive(Debug, Clone)]
pub struct FmuFailure {
    pub instance: String,
    pub call: &'static str,
    pub time: f64,
    pub status: String,
    pub last_log: Option<String>,
}

impl fmt::Display for FmuFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}: {} at t = {} s returned {}",
            self.instance, self.call, self.time, self.status
        )?;
        match &self.last_log {
            Some(m) => write!(f, "; the FMU logged: {m}"),
            None => write!(f, "; the FMU logged nothing"),
        }
    }
}

pub(crate) fn io(what: impl fmt::Display, e: impl fmt::Display) -> Error {
    Error::Io(format!("{what}: {e}"))
}
