//! The effective density of each category: a typical mass over the volume that its reconstructed
//! parts enclose (docs/twin.md, "Mass"), so that a twin's masses are plausible without knowing
//! what an object is made of or how hollow it is.

/// Kilograms per cubic metre of enclosed part volume, by category.
const DENSITIES: &[(&str, f32)] = &[
    ("laptop", 800.0),
    ("eyeglasses", 1300.0),
    ("dishwasher", 400.0),
    ("scissors", 1200.0),
    ("drawer", 160.0),
    ("box", 550.0),
    ("stapler", 1600.0),
    ("cutter", 1500.0),
];

/// Used for a category not in the table (a user's own): water's density.
pub const FALLBACK_DENSITY: f32 = 1000.0;

/// The effective density of `category`, kg/m³ (case-insensitive; [`FALLBACK_DENSITY`] if unknown).
pub fn category_density(category: &str) -> f32 {
    DENSITIES.iter().find(|(c, _)| c.eq_ignore_ascii_case(category)).map_or(FALLBACK_DENSITY, |(_, d)| *d)
}

/// Every category with its density, in table order.
pub fn densities() -> &'static [(&'static str, f32)] {
    DENSITIES
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_category_has_a_positive_density_and_unknown_ones_fall_back() {
        for c in kinediff_data::templates::Category::ALL {
            let d = category_density(c.name());
            assert!(d > 0.0 && d != FALLBACK_DENSITY, "{}", c.name());
        }
        assert_eq!(category_density("Laptop"), 800.0);
        assert_eq!(category_density("kettle"), FALLBACK_DENSITY);
    }
}
