//! The three trained modules of one category, loaded together and checked against each other:
//! `DIR/pose` (score model or baseline), `DIR/vae` (KA-VAE) and `DIR/latent` (latent model
//! trained against that KA-VAE). Each may be a run folder or a checkpoint folder. Beside them,
//! `DIR/inference.toml` may hold the set's inference settings ([`crate::inference_settings`]).

use crate::error::{ReconError, Result};
use crate::inference_settings::InferenceSettings;
use kinediff_model::TrainedVae;
use kinediff_model::latent::inference::TrainedLatent;
use kinediff_model::pose::inference::TrainedPose;
use std::path::{Path, PathBuf};

/// Sub-folders of a model set.
pub const POSE_DIR: &str = "pose";
/// The KA-VAE's sub-folder.
pub const VAE_DIR: &str = "vae";
/// The latent model's sub-folder.
pub const LATENT_DIR: &str = "latent";

/// Pose, KA-VAE and latent model of one category.
#[derive(Debug)]
pub struct ModelSet {
    /// Pose and joint estimator.
    pub pose: TrainedPose,
    /// Shape prior (decoder and meshing).
    pub vae: TrainedVae,
    /// Latent completion.
    pub latent: TrainedLatent,
    /// Where they were loaded from.
    pub dir: PathBuf,
    /// The set's own inference settings (`DIR/inference.toml`; the defaults for a set assembled
    /// by [`Self::from_dirs`]).
    pub inference: InferenceSettings,
}

impl ModelSet {
    /// Loads `dir/{pose,vae,latent}`; refuses a set whose modules disagree on the category, or
    /// a latent model trained against another KA-VAE.
    pub fn load(dir: &Path) -> Result<Self> {
        if !dir.is_dir() {
            return Err(ReconError::input(dir, "no such model folder (it should hold pose/, vae/ and latent/)"));
        }
        let sub = |name: &str| -> Result<PathBuf> {
            let p = dir.join(name);
            if p.is_dir() {
                Ok(p)
            } else {
                Err(ReconError::input(dir, format!("no '{name}/' model in this folder (a model set holds pose/, vae/ and latent/)")))
            }
        };
        let mut set = Self::from_dirs(&sub(POSE_DIR)?, &sub(VAE_DIR)?, &sub(LATENT_DIR)?)?;
        set.dir = dir.to_path_buf();
        set.set_inference(InferenceSettings::load(dir)?)?;
        Ok(set)
    }

    /// Takes `settings` as the set's own, their `[mesh]` over the KA-VAE's meshing.
    pub fn set_inference(&mut self, settings: InferenceSettings) -> Result<()> {
        self.vae.set_mesh_config(settings.mesh.over(self.vae.mesh_config()))?;
        self.inference = settings;
        Ok(())
    }

    /// Loads the three modules from their own run or checkpoint folders (e.g. a baseline in place
    /// of a module), with the same checks as [`Self::load`]; `dir` is the pose model's parent.
    pub fn from_dirs(pose: &Path, vae: &Path, latent: &Path) -> Result<Self> {
        let dir = pose.parent().unwrap_or(Path::new(".")).to_path_buf();
        let pose = TrainedPose::load(pose)?;
        let vae = TrainedVae::load(vae)?;
        let latent = TrainedLatent::load(latent)?;
        if pose.category() != vae.category() {
            return Err(ReconError::Invalid(format!(
                "{}: the pose model is for '{}' but the KA-VAE for '{}'",
                dir.display(),
                pose.category(),
                vae.category()
            )));
        }
        if vae.kinematics().joints.len() != pose.layout().kinematics.joints.len()
            || vae.kinematics().n_parts != pose.layout().kinematics.n_parts
        {
            return Err(ReconError::Invalid(format!(
                "{}: the pose model and the KA-VAE describe different kinematic trees",
                dir.display()
            )));
        }
        latent.check_vae(&vae)?;
        Ok(Self { pose, vae, latent, dir, inference: InferenceSettings::default() })
    }

    /// The models of `category`: those in `dir`, else the committed ones ([`default_models_dir`],
    /// [`ReconError::NoModels`] where there are none); refuses a set of another category.
    pub fn for_category(category: &str, dir: Option<&Path>) -> Result<Self> {
        let path = dir.map(Path::to_path_buf).unwrap_or_else(|| default_models_dir(category));
        if dir.is_none() && !path.is_dir() {
            return Err(ReconError::NoModels { category: category.to_string(), dir: path });
        }
        let set = Self::load(&path)?;
        set.check_category(category)?;
        Ok(set)
    }

    /// The category of the set.
    pub fn category(&self) -> &str {
        self.vae.category()
    }

    /// Refuses a set of another category than `expected`.
    pub fn check_category(&self, expected: &str) -> Result<()> {
        if self.category() == expected {
            Ok(())
        } else {
            Err(ReconError::Invalid(format!(
                "the models in {} are for '{}', not '{expected}'",
                self.dir.display(),
                self.category()
            )))
        }
    }
}

/// The pretrained models committed with the sources for `category`: `$KINEDIFF_MODELS/<category>`
/// when that variable is set, else `models/<category>` of the source tree this binary was built
/// from, else `models/<category>` under the working directory.
pub fn default_models_dir(category: &str) -> PathBuf {
    if let Some(root) = std::env::var_os("KINEDIFF_MODELS") {
        return PathBuf::from(root).join(category);
    }
    let built = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../models").join(category);
    if built.is_dir() { built } else { Path::new("models").join(category) }
}
