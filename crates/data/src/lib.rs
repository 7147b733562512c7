//! Articulated object data for kinediff: object models (procedural categories and URDF import),
//! single-view depth rendering, SDF and surface sampling, and the on-disk dataset.

pub mod camera;
pub mod cloud_io;
pub mod dataset;
pub mod error;
pub mod files;
pub mod inspect;
pub mod numpy;
pub mod object;
pub mod output_folder;
pub mod preview;
pub mod render;
pub mod sdf_samples;
pub mod sensor_noise;
pub mod surface;
pub mod templates;
pub mod urdf;
pub mod view;

pub use error::{DataError, Result};
pub use object::{ArticulatedObject, ObjectInfo, ObjectState, Part, PartShape};
pub use templates::Category;
