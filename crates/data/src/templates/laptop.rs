//! TODO: procedural template.
use crate::error::Result;
use crate::object::ArticulatedObject;
use rand_chacha::ChaCha8Rng;

/// Normalisation scale s_cat (metres).
pub const SCALE: f32 = 1.0;
/// Viewing azimuth range (degrees, 0 = front).
pub const AZIMUTH_DEG: [f32; 2] = [-60.0, 60.0];

/// Draws one instance.
pub fn build(_rng: &mut ChaCha8Rng) -> Result<ArticulatedObject> {
    Err(crate::DataError::Invalid("template not written yet".into()))
}
