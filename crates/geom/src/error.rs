//! Typed errors of the geometry crate.

use std::path::PathBuf;

/// Errors raised by geometry operations and mesh I/O.
#[derive(Debug, thiserror::Error)]
pub enum GeomError {
    /// A file could not be read or written.
    #[error("{path}: {source}")]
    Io { path: PathBuf, source: std::io::Error },
    /// A file was read but its content is not what the format requires.
    #[error("{path}: {msg}")]
    Format { path: PathBuf, msg: String },
    /// A mesh, point set or parameter is unusable for the requested operation.
    #[error("invalid input: {0}")]
    Invalid(String),
}

impl GeomError {
    /// An I/O error tagged with the file at fault.
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Self::Io { path: path.into(), source }
    }
    /// A format error tagged with the file at fault.
    pub fn format(path: impl Into<PathBuf>, msg: impl Into<String>) -> Self {
        Self::Format { path: path.into(), msg: msg.into() }
    }
}
