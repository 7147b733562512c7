//! Typed configuration of the KA-VAE shape prior: its network sizes (`[model]`), its training
//! settings and loss weights (`[train]`) and the meshing of decoded shapes (`[mesh]`), each
//! checked by its own `validate`. The whole run config that holds them is
//! [`crate::training::run_config::RunConfig`].

use crate::training::device::DeviceChoice;
use kinediff_geom::isosurface::Extractor;
use serde::{Deserialize, Serialize};

/// Network sizes of the KA-VAE (PointNet Phi, Theta_enc, Psi, Theta_dec, Omega).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelConfig {
    /// Widths of PointNet's shared per-point MLP; the last one is the global feature size `d`.
    pub pointnet_widths: Vec<usize>,
    /// Hidden width of Theta_enc (F_g -> mu, log sigma^2).
    pub enc_hidden: usize,
    /// Latent size D_z.
    pub latent_dim: usize,
    /// Initial bias of the log-variance outputs of Theta_enc: `2 ln(prior_std)` starts the
    /// posterior at the prior's spread (no KL shock at step 0, little noise on Z); 0 starts at 1.
    pub logvar_init: f32,
    /// Hidden width of Psi (normalised joint states -> alpha in R^{D_z}).
    pub psi_hidden: usize,
    /// Hidden width of Theta_dec (concat(Z, alpha) -> F_kg).
    pub dec_hidden: usize,
    /// Size of the kinematic-aware feature F_kg.
    pub feature_dim: usize,
    /// Hidden width of the per-part SDF MLP of Omega.
    pub sdf_hidden: usize,
    /// Number of hidden layers of the per-part SDF MLP (at least 1).
    pub sdf_layers: usize,
    /// Number of Gaussian Fourier frequencies of the query point (0: raw coordinates only).
    pub fourier_features: usize,
    /// Standard deviation of the Fourier frequencies (cycles per unit-sphere unit).
    pub fourier_sigma: f32,
    /// Hidden width of the joint-state and joint-parameter heads.
    pub head_hidden: usize,
    /// Initial temperature of the segmentation logits `-sdf_k / T` (unit-sphere units).
    pub seg_temperature: f32,
    /// F_kg and the part code bias every hidden layer of the SDF MLP, not the first only
    /// (default false; left out of the config fingerprint when false, so older checkpoints
    /// still match).
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub latent_every_layer: bool,
    /// Omega decodes rest-frame points divided by the object's aspect, its box predicted from Z
    /// ([`crate::shape_prior::size_frame`]; default false, left out of the fingerprint when false).
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub size_normalised: bool,
}

/// Where the SDF L1's clamp `[-delta, delta]` applies.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SdfClampMode {
    /// DeepSDF: prediction and target are both clamped, so a prediction beyond delta gets no
    /// gradient, even where the truth lies inside the band (a part decoded far too positive
    /// near its own surface stays there).
    #[default]
    Deepsdf,
    /// The prediction is clamped only where the target is clamped on the same side; elsewhere
    /// its full error counts and always has a gradient.
    OneSided,
}

impl SdfClampMode {
    /// Whether this is the default (DeepSDF) clamp.
    pub fn is_deepsdf(&self) -> bool {
        *self == Self::Deepsdf
    }
}

/// Training settings and the loss of the paper (Eq. KA_Loss).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrainConfig {
    /// Number of optimiser steps.
    pub steps: usize,
    /// Shapes (cross-articulation pairs) per step.
    pub batch_size: usize,
    /// Points of each input surface cloud (P).
    pub points_per_cloud: usize,
    /// SDF query points per shape (half outside, half inside).
    pub queries_per_shape: usize,
    /// Adam learning rate.
    pub lr: f64,
    /// The learning rate is multiplied by `lr_decay` every `lr_decay_every` steps (0: never).
    pub lr_decay_every: usize,
    /// Step decay factor of the learning rate.
    pub lr_decay: f64,
    /// lambda_1: weight of the per-part SDF L1.
    pub lambda_sdf: f32,
    /// lambda_2: weight of the segmentation cross-entropy.
    pub lambda_seg: f32,
    /// lambda_3: weight of the joint-state L1.
    pub lambda_joint_state: f32,
    /// Weight of the joint-parameter (origin, axis) L1.
    pub lambda_joint_params: f32,
    /// beta: weight of the KL divergence.
    pub beta: f32,
    /// Standard deviation of the Gaussian prior N(0, s^2) (paper: 0.25).
    pub prior_std: f32,
    /// KL warm-up: beta ramps linearly from 0 over this many steps (0: no warm-up).
    pub kl_warmup_steps: usize,
    /// Free bits: each latent dimension's batch-mean KL counts at least this many nats (0: off).
    pub free_bits: f32,
    /// SDF values are clamped to [-delta, delta] before the L1 (DeepSDF).
    pub sdf_clamp: f32,
    /// Extra weight of the L1 where the predicted and true signs differ (0: plain L1).
    pub sign_weight: f32,
    /// Which side of the SDF L1 the clamp applies to (default `deepsdf`; left out of the
    /// config fingerprint when default, so older checkpoints still match).
    #[serde(default, skip_serializing_if = "SdfClampMode::is_deepsdf")]
    pub sdf_clamp_mode: SdfClampMode,
    /// Weight of the size head's L1 (centre and log-aspect of the rest-frame box) of a
    /// size-normalised model (default 1; left out of the fingerprint when 1).
    #[serde(default = "default_lambda_size", skip_serializing_if = "is_default_lambda_size")]
    pub lambda_size: f32,
    /// Every training pair scaled by a factor drawn log-uniformly from `[lo, hi]` (points, SDF
    /// values, joint origins and slides scale alike, so the targets stay exact): objects smaller
    /// or larger than the training instances are then in range. Default none (left out of the
    /// fingerprint).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scale_augmentation: Option<[f32; 2]>,
    /// Curriculum DeepSDF's hard-sample weight lambda, in `[0, 1)`: each query's SDF L1 weighs
    /// `1 + lambda * sign(gt) * sign(gt - pred)` (default 0: off; left out of the fingerprint).
    #[serde(default, skip_serializing_if = "is_default")]
    pub hard_sample_weight: f32,
    /// Steps over which that lambda ramps linearly from 0 (default 0: from the first step; left
    /// out of the fingerprint).
    #[serde(default, skip_serializing_if = "is_default")]
    pub hard_sample_ramp_steps: usize,
    /// A checkpoint is written every this many steps (and at the end).
    pub checkpoint_every: usize,
    /// A loss line is appended to the JSONL log every this many steps.
    pub log_every: usize,
    /// Seed of initialisation, batches and the reparameterisation noise.
    pub seed: u64,
    /// Compute device.
    pub device: DeviceChoice,
}

fn default_lambda_size() -> f32 {
    1.0
}

fn is_default_lambda_size(v: &f32) -> bool {
    *v == default_lambda_size()
}

fn is_default<T: Default + PartialEq>(v: &T) -> bool {
    *v == T::default()
}

/// Coarse-to-fine meshing of a decoded shape: the fine lattice has `coarse * 2^levels + 1`
/// nodes along the longest side of the box `[-bound, bound]^3` (normalised canonical units).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MeshConfig {
    /// Cells along each side at the coarsest level (every node is decoded).
    pub coarse: u32,
    /// Halvings of the cells near the surface (only their new nodes are decoded).
    pub levels: u32,
    /// Half extent of the meshing box (a little over `clip_radius`, so the clipped surface
    /// stays inside the lattice).
    pub bound: f32,
    /// Radius of the ball the field is intersected with: every training shape lies in the unit
    /// sphere and no SDF sample supervises the space outside it.
    pub clip_radius: f32,
    /// Query points per decoder call (bounds memory).
    pub chunk: usize,
    /// Pieces of the mesh smaller than this fraction of the area of the largest piece of the
    /// same part are dropped (floating blobs of a learned SDF); 0 keeps everything.
    pub min_component: f32,
    /// Assumed Lipschitz constant of each part's SDF: from the coarse lattice's per-part values
    /// it bounds every part in each cell, and a part that cannot be the nearest is not decoded
    /// there (the mesh is unchanged while the bound holds); 0 decodes every part everywhere.
    pub lipschitz: f32,
    /// How the lattice becomes triangles (`surface_nets`, the default: lighter, non-manifold at
    /// walls thinner than a cell; `marching_tetrahedra`: watertight and manifold).
    pub extractor: Extractor,
    /// Mesh every part from its own SDF into its own closed mesh (the object mesh of the metrics
    /// is then the parts' faces outside every other part); `false`, the default, meshes the
    /// object's SDF once and splits its faces by part (open part meshes).
    pub closed_parts: bool,
    /// The level (in fine cells, outside the decoded surface) every surface is meshed at before
    /// its vertices go back along their normals by as much: walls the decoder draws thinner than
    /// that, or holed, come out closed at about their place (default 0; closed parts still try
    /// half a cell and a cell for a part that comes out in pieces; left out of a config when 0).
    #[serde(skip_serializing_if = "is_default")]
    pub dilation: f32,
}

impl Default for MeshConfig {
    fn default() -> Self {
        Self {
            coarse: 32,
            levels: 2,
            bound: 1.05,
            clip_radius: 1.0,
            chunk: 16384,
            min_component: 0.02,
            lipschitz: 2.0,
            extractor: Extractor::SurfaceNets,
            closed_parts: false,
            dilation: 0.0,
        }
    }
}

impl MeshConfig {
    /// Closed part meshes: every part meshed by marching tetrahedra from its own SDF into its
    /// own watertight mesh (what a simulator wants; not the default, see docs/ka-vae.md
    /// "Meshing" for what it costs the eyeglasses).
    pub fn closed() -> Self {
        Self { extractor: Extractor::MarchingTetrahedra, closed_parts: true, ..Self::default() }
    }
}

/// Some meshing settings over a base (a model set's `[mesh]` in its inference.toml, or the
/// `--mesh-*` flags); a key not given keeps the base's value.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MeshOverrides {
    /// [`MeshConfig::coarse`].
    pub coarse: Option<u32>,
    /// [`MeshConfig::levels`].
    pub levels: Option<u32>,
    /// [`MeshConfig::min_component`].
    pub min_component: Option<f32>,
    /// [`MeshConfig::lipschitz`].
    pub lipschitz: Option<f32>,
    /// [`MeshConfig::extractor`].
    pub extractor: Option<Extractor>,
    /// [`MeshConfig::closed_parts`]; given without `extractor`, it takes the extractor it is
    /// measured with: marching tetrahedra for closed parts, surface nets for the split object.
    pub closed_parts: Option<bool>,
    /// [`MeshConfig::dilation`].
    pub dilation: Option<f32>,
}

impl MeshOverrides {
    /// `base` with the given keys replaced.
    pub fn over(&self, base: &MeshConfig) -> MeshConfig {
        let mut cfg = base.clone();
        cfg.coarse = self.coarse.unwrap_or(cfg.coarse);
        cfg.levels = self.levels.unwrap_or(cfg.levels);
        cfg.min_component = self.min_component.unwrap_or(cfg.min_component);
        cfg.lipschitz = self.lipschitz.unwrap_or(cfg.lipschitz);
        if let Some(closed) = self.closed_parts {
            cfg.closed_parts = closed;
            cfg.extractor = if closed { Extractor::MarchingTetrahedra } else { Extractor::SurfaceNets };
        }
        cfg.extractor = self.extractor.unwrap_or(cfg.extractor);
        cfg.dilation = self.dilation.unwrap_or(cfg.dilation);
        cfg
    }
}

/// The largest [`MeshConfig::dilation`]: past a few cells the moved-back surface no longer
/// follows the decoded one.
pub const MAX_DILATION_CELLS: f32 = 4.0;

impl MeshConfig {
    /// Nodes per side of the fine lattice.
    pub fn fine_nodes(&self) -> u64 {
        self.coarse as u64 * (1u64 << self.levels.min(16)) + 1
    }

    /// Side of a fine lattice cell (normalised units).
    pub fn fine_cell(&self) -> f32 {
        2.0 * self.bound / (self.fine_nodes() - 1) as f32
    }

    /// Checks the ranges; the message names the field at fault.
    pub fn validate(&self) -> std::result::Result<(), String> {
        if !(1..=1024).contains(&self.coarse) {
            return Err(format!("mesh.coarse = {} must be in 1..=1024", self.coarse));
        }
        if self.levels > 6 || self.fine_nodes() > 2049 {
            return Err(format!(
                "mesh.levels = {} gives {} nodes per side (at most 6 levels and 2049 nodes)",
                self.levels,
                self.fine_nodes()
            ));
        }
        if !(self.bound > 0.0 && self.bound.is_finite()) {
            return Err(format!("mesh.bound = {} must be a positive number", self.bound));
        }
        if !(self.clip_radius > 0.0 && self.clip_radius.is_finite()) {
            return Err(format!("mesh.clip_radius = {} must be a positive number", self.clip_radius));
        }
        if self.chunk == 0 {
            return Err("mesh.chunk must be at least 1".into());
        }
        if !(self.lipschitz >= 0.0 && self.lipschitz.is_finite()) {
            return Err(format!("mesh.lipschitz = {} must be a non-negative number", self.lipschitz));
        }
        if !(0.0..=1.0).contains(&self.min_component) {
            return Err(format!("mesh.min_component = {} must be in [0, 1]", self.min_component));
        }
        if !(0.0..=MAX_DILATION_CELLS).contains(&self.dilation) {
            return Err(format!("mesh.dilation = {} must be in [0, {MAX_DILATION_CELLS}] fine cells", self.dilation));
        }
        Ok(())
    }
}

impl ModelConfig {
    /// Checks the ranges; the message names the field at fault.
    pub fn validate(&self) -> std::result::Result<(), String> {
        let m = self;
        if m.pointnet_widths.is_empty() {
            return Err("model.pointnet_widths must list at least one width".into());
        }
        for (name, v) in [
            ("model.enc_hidden", m.enc_hidden),
            ("model.latent_dim", m.latent_dim),
            ("model.psi_hidden", m.psi_hidden),
            ("model.dec_hidden", m.dec_hidden),
            ("model.feature_dim", m.feature_dim),
            ("model.sdf_hidden", m.sdf_hidden),
            ("model.sdf_layers", m.sdf_layers),
            ("model.head_hidden", m.head_hidden),
        ] {
            if v == 0 {
                return Err(format!("{name} must be at least 1"));
            }
        }
        if m.pointnet_widths.contains(&0) {
            return Err("model.pointnet_widths must be positive".into());
        }
        if !(m.logvar_init.is_finite() && (-12.0..=6.0).contains(&m.logvar_init)) {
            return Err(format!("model.logvar_init = {} must be in [-12, 6]", m.logvar_init));
        }
        for (name, v) in
            [("model.fourier_sigma", m.fourier_sigma as f64), ("model.seg_temperature", m.seg_temperature as f64)]
        {
            if !(v > 0.0 && v.is_finite()) {
                return Err(format!("{name} = {v} must be a positive number"));
            }
        }
        Ok(())
    }
}

impl TrainConfig {
    /// Checks the ranges; the message names the field at fault.
    pub fn validate(&self) -> std::result::Result<(), String> {
        let t = self;
        for (name, v) in [
            ("train.steps", t.steps),
            ("train.batch_size", t.batch_size),
            ("train.points_per_cloud", t.points_per_cloud),
            ("train.checkpoint_every", t.checkpoint_every),
            ("train.log_every", t.log_every),
        ] {
            if v == 0 {
                return Err(format!("{name} must be at least 1"));
            }
        }
        if t.queries_per_shape < 2 {
            return Err("train.queries_per_shape must be at least 2 (half outside, half inside)".into());
        }
        let positive = [
            ("train.lr", t.lr),
            ("train.lr_decay", t.lr_decay),
            ("train.prior_std", t.prior_std as f64),
            ("train.sdf_clamp", t.sdf_clamp as f64),
        ];
        for (name, v) in positive {
            if !(v > 0.0 && v.is_finite()) {
                return Err(format!("{name} = {v} must be a positive number"));
            }
        }
        let non_negative = [
            ("train.lambda_sdf", t.lambda_sdf),
            ("train.lambda_seg", t.lambda_seg),
            ("train.lambda_joint_state", t.lambda_joint_state),
            ("train.lambda_joint_params", t.lambda_joint_params),
            ("train.beta", t.beta),
            ("train.free_bits", t.free_bits),
            ("train.sign_weight", t.sign_weight),
            ("train.lambda_size", t.lambda_size),
        ];
        for (name, v) in non_negative {
            if !(v >= 0.0 && v.is_finite()) {
                return Err(format!("{name} = {v} must be a non-negative number"));
            }
        }
        if let Some([lo, hi]) = t.scale_augmentation
            && !(lo > 0.0 && lo <= hi && hi.is_finite())
        {
            return Err(format!("train.scale_augmentation = [{lo}, {hi}] must be 0 < lo <= hi"));
        }
        // At 1 or more a query beyond its truth would weigh nothing or less.
        if !(0.0..1.0).contains(&t.hard_sample_weight) {
            return Err(format!("train.hard_sample_weight = {} must be in [0, 1)", t.hard_sample_weight));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn overrides_replace_only_their_keys_and_closed_parts_brings_its_extractor() {
        let base = MeshConfig { coarse: 24, ..MeshConfig::default() };
        assert_eq!(MeshOverrides::default().over(&base), base);
        let closed = MeshOverrides { closed_parts: Some(true), ..Default::default() }.over(&base);
        assert_eq!(closed, MeshConfig { coarse: 24, ..MeshConfig::closed() });
        let split = MeshOverrides { closed_parts: Some(false), levels: Some(3), ..Default::default() }.over(&closed);
        assert_eq!(split, MeshConfig { coarse: 24, levels: 3, ..MeshConfig::default() });
        let named = MeshOverrides { closed_parts: Some(true), extractor: Some(Extractor::SurfaceNets), ..Default::default() };
        let named = named.over(&base);
        assert!(named.closed_parts && named.extractor == Extractor::SurfaceNets);
        let parsed: MeshOverrides =
            toml::from_str("closed_parts = true\nmin_component = 0.1\ndilation = 0.25\n").unwrap();
        let want = MeshOverrides {
            closed_parts: Some(true),
            min_component: Some(0.1),
            dilation: Some(0.25),
            ..Default::default()
        };
        assert_eq!(parsed, want);
        assert_eq!(parsed.over(&base).dilation, 0.25);
        assert!(toml::from_str::<MeshOverrides>("bound = 2.0\n").is_err(), "keys outside the overridable ones are refused");
    }

    #[test]
    fn a_dilation_outside_zero_to_four_cells_is_refused_and_zero_stays_out_of_the_config() {
        for bad in [-0.5, 4.5, f32::NAN] {
            let err = MeshConfig { dilation: bad, ..MeshConfig::closed() }.validate().unwrap_err();
            assert!(err.contains("mesh.dilation"), "{err}");
        }
        assert!(MeshConfig { dilation: 4.0, ..MeshConfig::closed() }.validate().is_ok());
        let toml = toml::to_string(&MeshConfig::closed()).unwrap();
        assert!(!toml.contains("dilation"), "a zero dilation is left out, so older configs read the same: {toml}");
    }
}
