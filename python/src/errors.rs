//! Rust errors as the package's exceptions: every one derives from `kinediff.Error`; bad input is
//! also a `ValueError`, a missing file or folder a `FileNotFoundError`, any other file failure an
//! `OSError`, a model that fails to run a `RuntimeError` (`kinediff/errors.py` defines them).

use kinediff_data::DataError;
use kinediff_geom::GeomError;
use kinediff_model::ModelError;
use kinediff_recon::ReconError;
use pyo3::prelude::*;
use std::io::ErrorKind;

/// Which exception class of `kinediff.errors` an error becomes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// `InputError` (`ValueError`): an argument, array or file content that cannot be used.
    Input,
    /// `NotFoundError` (`FileNotFoundError`): a file or folder that is not there.
    NotFound,
    /// `ExistsError` (`FileExistsError`): an output folder that already holds files.
    Exists,
    /// `FileError` (`OSError`): a file that could not be read or written.
    File,
    /// `ModelError` (`RuntimeError`): a model that failed to run.
    Model,
}

impl Kind {
    fn class_name(self) -> &'static str {
        match self {
            Kind::Input => "InputError",
            Kind::NotFound => "NotFoundError",
            Kind::Exists => "ExistsError",
            Kind::File => "FileError",
            Kind::Model => "ModelError",
        }
    }

    /// The exception of this kind with `message`.
    pub fn err(self, message: impl Into<String>) -> PyErr {
        let message = message.into();
        Python::attach(|py| {
            let class = py.import("kinediff.errors").and_then(|m| m.getattr(self.class_name()));
            match class.and_then(|c| c.call1((message.clone(),))) {
                Ok(e) => PyErr::from_value(e),
                // Only when the package is broken: still an exception, never an abort.
                Err(e) => pyo3::exceptions::PyRuntimeError::new_err(format!("{message} (and kinediff.errors: {e})")),
            }
        })
    }
}

fn io_kind(e: &std::io::Error) -> Kind {
    if e.kind() == ErrorKind::NotFound { Kind::NotFound } else { Kind::File }
}

/// The kind of a reconstruction error.
pub fn recon_kind(e: &ReconError) -> Kind {
    match e {
        ReconError::Model(m) => model_kind(m),
        ReconError::Data(d) => data_kind(d),
        ReconError::Geom(g) => geom_kind(g),
        ReconError::Input { path, .. } if !path.exists() => Kind::NotFound,
        ReconError::Input { .. } | ReconError::Invalid(_) => Kind::Input,
        ReconError::NoModels { .. } => Kind::NotFound,
        ReconError::Io { source, .. } => io_kind(source),
    }
}

fn model_kind(e: &ModelError) -> Kind {
    match e {
        ModelError::Data(d) => data_kind(d),
        ModelError::Io { source, .. } => io_kind(source),
        ModelError::Device(_) => Kind::Model,
        _ => Kind::Input,
    }
}

fn data_kind(e: &DataError) -> Kind {
    match e {
        DataError::Io { source, .. } => io_kind(source),
        DataError::Geom(g) => geom_kind(g),
        _ => Kind::Input,
    }
}

fn geom_kind(e: &GeomError) -> Kind {
    match e {
        GeomError::Io { source, .. } => io_kind(source),
        _ => Kind::Input,
    }
}

/// A reconstruction error as a Python exception.
pub fn recon_err(e: ReconError) -> PyErr {
    recon_kind(&e).err(e.to_string())
}

/// A data error as a Python exception.
pub fn data_err(e: DataError) -> PyErr {
    data_kind(&e).err(e.to_string())
}

/// A geometry error as a Python exception.
pub fn geom_err(e: GeomError) -> PyErr {
    geom_kind(&e).err(e.to_string())
}

/// An `InputError` (`ValueError`).
pub fn input(message: impl Into<String>) -> PyErr {
    Kind::Input.err(message)
}
