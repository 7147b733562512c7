//! Typed errors of the model crate.

use std::path::PathBuf;

/// Errors raised while reading configs and datasets, training, and saving or loading checkpoints.
#[derive(Debug, thiserror::Error)]
pub enum ModelError {
    /// A dataset file could not be read or is malformed.
    #[error(transparent)]
    Data(#[from] kinediff_data::DataError),
    /// A file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file at fault.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// A run configuration is malformed or out of range; `what` names the field at fault.
    #[error("{path}: {what}")]
    Config {
        /// The config file (or `<config>` for an in-memory one).
        path: PathBuf,
        /// What is wrong, with the field name.
        what: String,
    },
    /// A checkpoint's content is malformed or unreadable.
    #[error("checkpoint {path}: {what}")]
    Checkpoint {
        /// The checkpoint folder or file at fault.
        path: PathBuf,
        /// What is wrong.
        what: String,
    },
    /// A checkpoint was written for another category, kinematic structure or config.
    #[error(
        "checkpoint {path} was trained for {field} = {found}, but this run has {field} = {expected}; \
         use a checkpoint of the same category and config (or a new --out folder)"
    )]
    Mismatch {
        /// The checkpoint folder.
        path: PathBuf,
        /// The field that differs (category, parts, joints, scale, config hash).
        field: String,
        /// The checkpoint's value.
        found: String,
        /// This run's value.
        expected: String,
    },
    /// A file contradicts itself or the files beside it (a checkpoint header's part count
    /// against its part names, `z_stats.json`'s lengths, ...).
    #[error("{path}: field '{field}' {what}")]
    Inconsistent {
        /// The file at fault.
        path: PathBuf,
        /// The field that disagrees.
        field: String,
        /// With what, and how.
        what: String,
    },
    /// The requested compute device is not available in this build or on this machine.
    #[error("device: {0}")]
    Device(String),
    /// A request that cannot be satisfied (bad shapes, empty data, refused output folder, ...).
    #[error("{0}")]
    Invalid(String),
}

impl ModelError {
    /// An I/O error tagged with the file at fault.
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Self::Io { path: path.into(), source }
    }
    /// A config error tagged with the file and field at fault.
    pub fn config(path: impl Into<PathBuf>, what: impl Into<String>) -> Self {
        Self::Config { path: path.into(), what: what.into() }
    }
    /// A contradiction in `path`'s `field`.
    pub fn inconsistent(path: impl Into<PathBuf>, field: &str, what: impl Into<String>) -> Self {
        Self::Inconsistent { path: path.into(), field: field.into(), what: what.into() }
    }
    /// A checkpoint error tagged with the folder or file at fault.
    pub fn checkpoint(path: impl Into<PathBuf>, what: impl Into<String>) -> Self {
        Self::Checkpoint { path: path.into(), what: what.into() }
    }
}

/// Result alias of the model crate.
pub type Result<T, E = ModelError> = std::result::Result<T, E>;
