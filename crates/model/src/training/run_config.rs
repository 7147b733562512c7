//! The whole run configuration (`configs/*.toml`): the KA-VAE's `[model]`, `[train]` and
//! `[mesh]` sections ([`crate::shape_prior::config`]), and the optional sections of the other
//! components, each owned by its component: `[pose.*]` ([`crate::pose::config`]), `[latent.*]`
//! ([`crate::latent::config`]) and `[asdf.*]` ([`crate::baselines::asdf::config`]).
//!
//! Files live in `configs/` (`tiny.toml` for tests, `cpu.toml` the default, `gpu.toml`). Every
//! field must be present and known (typos are refused with the field's name); [`RunConfig::validate`]
//! checks ranges. [`RunConfig::identity_hash`] fingerprints everything that shapes the KA-VAE or
//! its training trajectory, and [`config_hash_for`] the section of any checkpoint kind, so that a
//! checkpoint is never resumed or loaded under another config.

use crate::baselines::asdf::config::AsdfConfig;
use crate::error::{ModelError, Result};
use crate::latent::config::LatentConfig;
use crate::pose::config::{PoseConfig, Preconditioning};
use crate::shape_prior::config::{MeshConfig, ModelConfig, TrainConfig};
use crate::training::device::DeviceChoice;
use crate::training::fingerprint::fingerprint;
use crate::training::model_kind::{
    ASDF_KIND, LATENT_DIFFUSION_KIND, LATENT_REGRESSION_KIND, POSE_REGRESSION_KIND, POSE_SCORE_KIND,
};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::Path;

/// A whole run configuration (`configs/*.toml`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunConfig {
    /// Network sizes.
    pub model: ModelConfig,
    /// Training settings.
    pub train: TrainConfig,
    /// Meshing of decoded shapes (optional section; not part of the identity hash).
    #[serde(default)]
    pub mesh: MeshConfig,
    /// The pose and joint module (optional section; its own identity hash).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pose: Option<PoseConfig>,
    /// The latent diffusion module (optional section; its own identity hash).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub latent: Option<LatentConfig>,
    /// The A-SDF-style baseline (optional section; its own identity hash).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub asdf: Option<AsdfConfig>,
    /// Per-category changes to `[model]`, `[train]` and `[latent.train]` (`[category.box.model]`,
    /// `[category.box.train]`, `[category.box.latent_train]`), applied by
    /// [`RunConfig::for_category`] when a KA-VAE of that category is trained; empty by default.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub category: BTreeMap<String, CategoryOverride>,
}

/// What one category changes in a run config.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CategoryOverride {
    /// `[model]` keys and their values for this category.
    #[serde(default)]
    pub model: toml::Table,
    /// `[train]` keys and their values for this category (the KA-VAE's training only).
    #[serde(default, skip_serializing_if = "toml::Table::is_empty")]
    pub train: toml::Table,
    /// `[latent.train]` keys and their values for this category (`[category.drawer.latent_train]`;
    /// the latent model's training only).
    #[serde(default, skip_serializing_if = "toml::Table::is_empty")]
    pub latent_train: toml::Table,
}

impl RunConfig {
    /// Reads and validates a TOML config, naming the file and the field at fault.
    pub fn load(path: &Path) -> Result<Self> {
        let text = std::fs::read_to_string(path).map_err(|e| ModelError::io(path, e))?;
        Self::from_toml(&text, path)
    }

    /// Parses and validates TOML text; `path` is only used in messages.
    pub fn from_toml(text: &str, path: &Path) -> Result<Self> {
        let cfg: RunConfig = toml::from_str(text).map_err(|e| ModelError::config(path, e.to_string()))?;
        cfg.validate().map_err(|what| ModelError::config(path, what))?;
        // Every override must apply, so that a typo is refused here, not at training time.
        for cat in cfg.category.keys() {
            cfg.apply_category(cat).map_err(|what| ModelError::config(path, what))?;
        }
        Ok(cfg)
    }

    /// The config a model of `category` trains with: `[category.<category>.model]`, `.train`
    /// and `.latent_train` applied over `[model]`, `[train]` and `[latent.train]`, and the
    /// per-category tables dropped (so the fingerprint is that of the
    /// resolved config alone; a category without an override keeps the config's own).
    pub fn for_category(&self, category: &str) -> Result<Self> {
        self.apply_category(category).map_err(|what| ModelError::config("<config>", what))
    }

    /// [`Self::for_category`], the message naming the table at fault.
    fn apply_category(&self, category: &str) -> std::result::Result<Self, String> {
        let mut out = self.clone();
        out.category.clear();
        let Some(over) = self.category.get(category) else { return Ok(out) };
        // An unknown key is refused by each section's own deny_unknown_fields, with its name.
        let at = format!("category.{category}.model");
        out.model = merged(&self.model, &over.model, &at)?;
        out.validate().map_err(|what| format!("{at}: {what}"))?;
        if !over.train.is_empty() {
            let at = format!("category.{category}.train");
            out.train = merged(&self.train, &over.train, &at)?;
            out.validate().map_err(|what| format!("{at}: {what}"))?;
        }
        if !over.latent_train.is_empty() {
            let at = format!("category.{category}.latent_train");
            let latent = out.latent.as_mut().ok_or_else(|| format!("{at}: the config has no [latent] section"))?;
            latent.train = merged(&latent.train, &over.latent_train, &at)?;
            out.validate().map_err(|what| format!("{at}: {what}"))?;
        }
        Ok(out)
    }

    /// The config as TOML text (what is written beside checkpoints).
    pub fn to_toml(&self) -> Result<String> {
        toml::to_string(self).map_err(|e| ModelError::Invalid(format!("cannot write config as TOML: {e}")))
    }

    /// Checks every range; the message names the field at fault.
    pub fn validate(&self) -> std::result::Result<(), String> {
        self.mesh.validate()?;
        if let Some(p) = &self.pose {
            p.validate()?;
        }
        if let Some(l) = &self.latent {
            l.validate()?;
        }
        if let Some(a) = &self.asdf {
            a.validate()?;
        }
        self.model.validate()?;
        self.train.validate()
    }

    /// FNV-1a fingerprint of everything that shapes the model or the training trajectory:
    /// the model and train sections except `train.steps`, `train.checkpoint_every`,
    /// `train.log_every` and `train.device` (so a run may be extended or moved to another device
    /// and resumed); `[mesh]` changes no weight and is left out.
    pub fn identity_hash(&self) -> String {
        let mut c = self.clone();
        c.train.steps = 0;
        c.train.checkpoint_every = 0;
        c.train.log_every = 0;
        c.train.device = DeviceChoice::Cpu;
        // The same text as a config without a `[mesh]` section, so older checkpoints still match.
        #[derive(Serialize)]
        struct Hashed<'a> {
            model: &'a ModelConfig,
            train: &'a TrainConfig,
        }
        let text = serde_json::to_string(&Hashed { model: &c.model, train: &c.train }).unwrap_or_default();
        fingerprint(text.as_bytes())
    }
}

/// The config fingerprint a checkpoint of `kind` carries: the KA-VAE's sections, or the
/// `[pose]` section with the kind (a score run never resumes as a baseline).
pub fn config_hash_for(kind: &str, config: &RunConfig) -> String {
    match kind {
        POSE_SCORE_KIND | POSE_REGRESSION_KIND => match &config.pose {
            Some(p) => {
                let mut p = p.clone();
                if kind == POSE_REGRESSION_KIND {
                    // The baseline has no score to parameterise: the same weights either way.
                    p.model.preconditioning = Preconditioning::Epsilon;
                }
                fingerprint(format!("{kind}:{}", p.identity_hash()).as_bytes())
            }
            None => "no-pose-section".into(),
        },
        LATENT_DIFFUSION_KIND | LATENT_REGRESSION_KIND => match &config.latent {
            Some(l) => fingerprint(format!("{kind}:{}", l.identity_hash()).as_bytes()),
            None => "no-latent-section".into(),
        },
        ASDF_KIND => match &config.asdf {
            Some(a) => fingerprint(format!("{kind}:{}", a.identity_hash()).as_bytes()),
            None => "no-asdf-section".into(),
        },
        _ => config.identity_hash(),
    }
}

/// `base` with the keys of `keys` replaced, as the section `at` names them in messages.
fn merged<T: Serialize + serde::de::DeserializeOwned>(base: &T, keys: &toml::Table, at: &str) -> std::result::Result<T, String> {
    let mut table = toml::Table::try_from(base).map_err(|e| format!("{at}: {e}"))?;
    table.extend(keys.clone());
    table.try_into().map_err(|e| format!("{at}: {e}"))
}
