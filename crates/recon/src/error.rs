//! Errors of the reconstruction pipeline, with the file or field at fault.

use std::path::PathBuf;
use thiserror::Error;

/// Result of the reconstruction crate.
pub type Result<T> = std::result::Result<T, ReconError>;

/// What went wrong.
#[derive(Debug, Error)]
pub enum ReconError {
    /// A model failed to load or run.
    #[error(transparent)]
    Model(#[from] kinediff_model::ModelError),
    /// Input data could not be read.
    #[error(transparent)]
    Data(#[from] kinediff_data::DataError),
    /// A geometric operation or mesh file failed.
    #[error(transparent)]
    Geom(#[from] kinediff_geom::GeomError),
    /// An input file is unusable.
    #[error("{path}: {msg}")]
    Input {
        /// The file at fault.
        path: PathBuf,
        /// What is wrong with it.
        msg: String,
    },
    /// No model folder was given and the category has no committed models at the default place.
    #[error("no pretrained models for '{category}' at {}", dir.display())]
    NoModels {
        /// The category asked for.
        category: String,
        /// Where they were looked for.
        dir: PathBuf,
    },
    /// The models do not fit together or the request does not fit them.
    #[error("{0}")]
    Invalid(String),
    /// A file could not be written or read.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
}

impl ReconError {
    /// An input-file error.
    pub fn input(path: impl Into<PathBuf>, msg: impl Into<String>) -> Self {
        Self::Input { path: path.into(), msg: msg.into() }
    }

    /// An I/O error on `path`.
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Self::Io { path: path.into(), source }
    }
}
