//! URDF + OBJ import (placeholder until the importer lands).
use crate::error::Result;
use crate::object::ArticulatedObject;
use std::path::Path;

/// Loads a PartNet-Mobility URDF object.
pub fn load_urdf(path: &Path, _category: Option<&str>) -> Result<ArticulatedObject> {
    Err(crate::DataError::Invalid(format!("{}: URDF import not written yet", path.display())))
}
