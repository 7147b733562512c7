//! Typed errors of the data crate.

use std::path::PathBuf;

/// Errors raised while building objects, rendering, sampling or reading and writing datasets.
#[derive(Debug, thiserror::Error)]
pub enum DataError {
    /// A geometry operation failed.
    #[error(transparent)]
    Geom(#[from] kinediff_geom::GeomError),
    /// A file could not be read or written.
    #[error("{path}: {source}")]
    Io { path: PathBuf, source: std::io::Error },
    /// A file's content is malformed; `what` names the field or element at fault.
    #[error("{path}: {what}")]
    Format { path: PathBuf, what: String },
    /// A file contradicts itself (a manifest's instance list against its config, ...).
    #[error("{path}: field '{field}' {what}")]
    Inconsistent { path: PathBuf, field: String, what: String },
    /// A category name that is not one of ours.
    #[error("unknown category '{given}'; valid categories: {valid}")]
    UnknownCategory { given: String, valid: String },
    /// An output folder kinediff will not write or replace; `why` says why and what to do.
    #[error("{path}: {why}")]
    OutputRefused { path: PathBuf, why: String },
    /// A request that cannot be satisfied (zero counts, states out of limits, ...).
    #[error("{0}")]
    Invalid(String),
}

impl DataError {
    /// An I/O error tagged with the file at fault.
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Self::Io { path: path.into(), source }
    }
    /// A contradiction in `path`'s `field`.
    pub fn inconsistent(path: impl Into<PathBuf>, field: impl Into<String>, what: impl Into<String>) -> Self {
        Self::Inconsistent { path: path.into(), field: field.into(), what: what.into() }
    }
    /// A format error tagged with the file and field at fault.
    pub fn format(path: impl Into<PathBuf>, what: impl Into<String>) -> Self {
        Self::Format { path: path.into(), what: what.into() }
    }
}

/// Result alias of the data crate.
pub type Result<T, E = DataError> = std::result::Result<T, E>;
