//! A model set's own inference settings, `DIR/inference.toml`: what was measured to work best
//! with its three models, and the defaults `kinediff reconstruct`, `eval recon` and the Python
//! package start from (their flags override them). Absent, every setting takes its default:
//! 5 refinement rounds, 2 pose modes, an unbounded refinement, no latent fit, the KA-VAE's own
//! meshing, the latent run's sampler.

use crate::error::{ReconError, Result};
use kinediff_model::shape_prior::inference::LatentFit;
use kinediff_model::{MeshConfig, MeshOverrides};
use serde::{Deserialize, Deserializer, Serialize, de::Error as _};
use std::path::Path;

/// The file of a model set's inference settings.
pub const INFERENCE_FILE: &str = "inference.toml";

/// The latent fit of a refinement round where a setting is not given: off, and where switched
/// on, 512 observed points (a quarter of the KA-VAE eval's 2048: the fit runs in every round of
/// every view, within the 1 s budget) at learning rate 0.05 (measured on the box: 0.02 and 0.1
/// fit worse; docs/RESULTS.md "Fitting Z in the rounds").
pub const ROUND_FIT: LatentFit = LatentFit { iterations: 0, lr: 0.05, points: 512, pull: 0.001 };

/// Refinement rounds where a set does not say: those of every report written before a set could
/// say (docs/RESULTS.md "Rounds per model set").
pub const DEFAULT_ROUNDS: usize = 5;

/// Pose modes where a set does not say: the densest and, for a nearly symmetric object seen end
/// on, its flip (docs/history/results-2026.md, "Two pose modes").
pub const DEFAULT_POSE_MODES: usize = 2;

/// Inference settings stored beside a model set's modules.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct InferenceSettings {
    /// Refinement rounds (0: the modules' first answer).
    pub rounds: usize,
    /// Pose modes reconstructed, the best fit kept ([`crate::ReconConfig::pose_modes`]; at least 1).
    pub pose_modes: usize,
    /// The refinement's trust region (degrees; [`crate::refine::RefineConfig::max_rotation_deg`]):
    /// none, unbounded.
    pub max_rotation_deg: Option<f32>,
    /// The latent fit of every refinement round (`iterations = 0`: none); keys not given take
    /// [`ROUND_FIT`]'s values.
    #[serde(deserialize_with = "over_round_fit")]
    pub latent_fit: LatentFit,
    /// Meshing settings over the KA-VAE run config's `[mesh]` (e.g. `closed_parts = true`).
    pub mesh: MeshOverrides,
    /// The latent sampler over the latent run config's `[latent.sample]`.
    pub latent_sample: LatentSampleOverrides,
}

/// Some of the latent sampler's settings over the latent run's; a key not given keeps the run's.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct LatentSampleOverrides {
    /// Latent samples drawn per completion, their mean decoded (at least 1).
    pub samples: Option<usize>,
    /// Steps of the strided sampler (at least 1).
    pub strided_steps: Option<usize>,
}

impl Default for InferenceSettings {
    fn default() -> Self {
        Self {
            rounds: DEFAULT_ROUNDS,
            pose_modes: DEFAULT_POSE_MODES,
            max_rotation_deg: None,
            latent_fit: ROUND_FIT,
            mesh: MeshOverrides::default(),
            latent_sample: LatentSampleOverrides::default(),
        }
    }
}

/// The keys given, over [`ROUND_FIT`].
fn over_round_fit<'de, D: Deserializer<'de>>(d: D) -> std::result::Result<LatentFit, D::Error> {
    let given = toml::Table::deserialize(d)?;
    let mut merged = toml::Table::try_from(ROUND_FIT).map_err(D::Error::custom)?;
    merged.extend(given);
    merged.try_into().map_err(D::Error::custom)
}

impl InferenceSettings {
    /// Reads `dir/inference.toml`, or the defaults where there is none; refuses unknown keys and
    /// unusable values, naming the file.
    pub fn load(dir: &Path) -> Result<Self> {
        let path = dir.join(INFERENCE_FILE);
        if !path.exists() {
            return Ok(Self::default());
        }
        let text = std::fs::read_to_string(&path).map_err(|e| ReconError::io(&path, e))?;
        let settings: Self = toml::from_str(&text).map_err(|e| ReconError::input(&path, e.to_string()))?;
        let f = &settings.latent_fit;
        if !f.is_usable() {
            return Err(ReconError::input(
                &path,
                format!("latent_fit: lr must be positive, pull at least 0 and points at least 1 (got {f:?})"),
            ));
        }
        if settings.pose_modes == 0 {
            return Err(ReconError::input(&path, "pose_modes: expected at least 1 (1: the densest mode only)"));
        }
        if settings.max_rotation_deg.is_some_and(|d| !(d.is_finite() && d >= 0.0)) {
            return Err(ReconError::input(&path, format!("max_rotation_deg: expected an angle of 0 degrees or more (got {:?})", settings.max_rotation_deg)));
        }
        settings.mesh.over(&MeshConfig::default()).validate().map_err(|what| ReconError::input(&path, what))?;
        let l = &settings.latent_sample;
        if l.samples == Some(0) || l.strided_steps == Some(0) {
            return Err(ReconError::input(&path, "latent_sample: samples and strided_steps must be at least 1"));
        }
        Ok(settings)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn load(text: Option<&str>) -> Result<InferenceSettings> {
        let dir = tempfile::tempdir().unwrap();
        if let Some(t) = text {
            std::fs::write(dir.path().join(INFERENCE_FILE), t).unwrap();
        }
        InferenceSettings::load(dir.path())
    }

    #[test]
    fn absent_settings_fit_nothing_and_given_ones_override_the_round_defaults() {
        assert_eq!(
            load(None).unwrap(),
            InferenceSettings {
                rounds: DEFAULT_ROUNDS,
                pose_modes: DEFAULT_POSE_MODES,
                max_rotation_deg: None,
                latent_fit: ROUND_FIT,
                mesh: MeshOverrides::default(),
                latent_sample: LatentSampleOverrides::default(),
            }
        );
        assert_eq!(load(Some("")).unwrap(), InferenceSettings::default());
        assert_eq!(load(Some("rounds = 3\n")).unwrap(), InferenceSettings { rounds: 3, ..Default::default() });
        assert_eq!(load(Some("max_rotation_deg = 2.0\n")).unwrap().max_rotation_deg, Some(2.0));
        assert_eq!(load(Some("pose_modes = 1\n")).unwrap(), InferenceSettings { pose_modes: 1, ..Default::default() });
        let s = load(Some("[latent_fit]\niterations = 20\npull = 0.01\n")).unwrap().latent_fit;
        assert_eq!(s, LatentFit { iterations: 20, pull: 0.01, ..ROUND_FIT });
        let m = load(Some("[mesh]\nclosed_parts = true\n")).unwrap().mesh;
        assert_eq!(m, MeshOverrides { closed_parts: Some(true), ..Default::default() });
        let l = load(Some("[latent_sample]\nsamples = 8\n")).unwrap().latent_sample;
        assert_eq!(l, LatentSampleOverrides { samples: Some(8), strided_steps: None });
    }

    #[test]
    fn unknown_keys_and_bad_values_are_refused_with_the_file_named() {
        for bad in [
            "[latent_fit]\nsteps = 20\n",
            "[latent_fit]\nlr = 0.0\n",
            "[latent_fit]\npull = -1.0\n",
            "rounds = -1\n",
            "rounds = 2.5\n",
            "pose_modes = 0\n",
            "pose_modes = -1\n",
            "[rounds]\n",
            "max_rotation_deg = -1.0\n",
            "max_rotation_deg = nan\n",
            "[latent_fit\n",
            "[mesh]\nclosed = true\n",
            "[mesh]\nlevels = 9\n",
            "[mesh]\nmin_component = 2.0\n",
            "[mesh]\ndilation = 9.0\n",
            "[latent_sample]\nsamples = 0\n",
            "[latent_sample]\nstrided_steps = 0\n",
            "[latent_sample]\nsteps = 50\n",
        ] {
            let e = load(Some(bad)).unwrap_err().to_string();
            assert!(e.contains(INFERENCE_FILE), "{bad:?}: {e}");
        }
    }
}
