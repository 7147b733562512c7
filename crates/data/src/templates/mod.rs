//! Procedural templates: one file per category, each drawing a varied, realistic instance from a
//! seed. Parameter ranges are documented in each file and in `docs/categories.md`.

use crate::error::{DataError, Result};
use crate::object::ArticulatedObject;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

mod box_lid;
mod cutter;
mod dishwasher;
mod drawer;
mod eyeglasses;
mod kit;
mod laptop;
mod scissors;
mod stapler;

/// The object categories kinediff knows (ArtImage and ReArtMix).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Category {
    /// Base + lid, revolute rear hinge.
    Laptop,
    /// Front frame + two temples, revolute at the outer corners.
    Eyeglasses,
    /// Body + door, revolute at the door's bottom edge.
    Dishwasher,
    /// Two blades with handles, revolute at the pivot.
    Scissors,
    /// Cabinet + three prismatic drawers.
    Drawer,
    /// Body + lid, revolute at the rear top edge.
    Box,
    /// Base + arm, revolute at the rear.
    Stapler,
    /// Handle + prismatic blade.
    Cutter,
}

impl Category {
    /// Every category, in a fixed order.
    pub const ALL: [Category; 8] = [
        Category::Laptop,
        Category::Eyeglasses,
        Category::Dishwasher,
        Category::Scissors,
        Category::Drawer,
        Category::Box,
        Category::Stapler,
        Category::Cutter,
    ];

    /// The lowercase name used on the command line and in files.
    pub fn name(&self) -> &'static str {
        match self {
            Category::Laptop => "laptop",
            Category::Eyeglasses => "eyeglasses",
            Category::Dishwasher => "dishwasher",
            Category::Scissors => "scissors",
            Category::Drawer => "drawer",
            Category::Box => "box",
            Category::Stapler => "stapler",
            Category::Cutter => "cutter",
        }
    }

    /// Parses a category name, listing the valid ones on failure.
    pub fn parse(s: &str) -> Result<Category> {
        Self::ALL.iter().copied().find(|c| c.name() == s.trim().to_lowercase()).ok_or_else(|| {
            DataError::UnknownCategory {
                given: s.to_string(),
                valid: Self::ALL.iter().map(|c| c.name()).collect::<Vec<_>>().join(", "),
            }
        })
    }

    /// The fixed normalisation scale `s_cat` (metres): every instance at every joint state lies
    /// within this radius of the canonical origin.
    pub fn scale(&self) -> f32 {
        match self {
            Category::Laptop => laptop::SCALE,
            Category::Eyeglasses => eyeglasses::SCALE,
            Category::Dishwasher => dishwasher::SCALE,
            Category::Scissors => scissors::SCALE,
            Category::Drawer => drawer::SCALE,
            Category::Box => box_lid::SCALE,
            Category::Stapler => stapler::SCALE,
            Category::Cutter => cutter::SCALE,
        }
    }

    /// Camera azimuth range in degrees around the canonical +y axis, 0 = looking at the front
    /// (+z) face: the half-space from which such an object is usually seen.
    pub fn azimuth_range_deg(&self) -> [f32; 2] {
        match self {
            Category::Laptop => laptop::AZIMUTH_DEG,
            Category::Eyeglasses => eyeglasses::AZIMUTH_DEG,
            Category::Dishwasher => dishwasher::AZIMUTH_DEG,
            Category::Scissors => scissors::AZIMUTH_DEG,
            Category::Drawer => drawer::AZIMUTH_DEG,
            Category::Box => box_lid::AZIMUTH_DEG,
            Category::Stapler => stapler::AZIMUTH_DEG,
            Category::Cutter => cutter::AZIMUTH_DEG,
        }
    }

    /// Camera elevation range in degrees: flat objects on a table are seen from above, tall
    /// appliances and furniture from nearer the horizontal.
    pub fn elevation_range_deg(&self) -> [f32; 2] {
        match self {
            Category::Laptop | Category::Eyeglasses => [15.0, 60.0],
            Category::Dishwasher | Category::Drawer => [5.0, 45.0],
            Category::Scissors | Category::Cutter => [35.0, 85.0],
            Category::Box | Category::Stapler => [20.0, 70.0],
        }
    }

    /// The viewing half-space of this category.
    pub fn view_range(&self) -> crate::camera::ViewRange {
        crate::camera::ViewRange { azimuth_deg: self.azimuth_range_deg(), elevation_deg: self.elevation_range_deg() }
    }

    /// Draws instance `seed` of this category (the same seed always gives the same object).
    pub fn instance(&self, seed: u64) -> Result<ArticulatedObject> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed ^ (*self as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15));
        match self {
            Category::Laptop => laptop::build(&mut rng),
            Category::Eyeglasses => eyeglasses::build(&mut rng),
            Category::Dishwasher => dishwasher::build(&mut rng),
            Category::Scissors => scissors::build(&mut rng),
            Category::Drawer => drawer::build(&mut rng),
            Category::Box => box_lid::build(&mut rng),
            Category::Stapler => stapler::build(&mut rng),
            Category::Cutter => cutter::build(&mut rng),
        }
    }
}

impl std::fmt::Display for Category {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for Category {
    type Err = DataError;
    fn from_str(s: &str) -> Result<Self> {
        Self::parse(s)
    }
}
