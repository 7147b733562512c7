//! Evaluation of the latent module on a dataset's test views (`kinediff eval latent`): each
//! view is canonicalised with its ground-truth pose, completed into a KA-VAE latent, decoded at
//! the view's joint state (joints read from the latent), meshed and compared with the state's
//! ground-truth surface — CD-w, CD-s, CD-m in both conventions (x1000, unit sphere), by the
//! paper's visible-ratio buckets (0-40 / 40-80 / 80-100 %).
//!
//! Rows: KA-VAE autoencoding (the encoder's latent of the complete surface cloud: the reference a
//! one-shot completion aims at, not a bound, since the end-to-end rounds, which keep the latent
//! that fits the view best, can beat it), the diffusion model with the full ancestral sampler and with the strided
//! sampler, and the one-shot regression baseline; each with its sampling and meshing time.

use crate::error::{ModelError, Result};
use crate::eval::metrics::{Cd, Truth, compare_mesh, mean, mean_cd, read_truth};
use crate::latent::data::LatentDataset;
use crate::latent::inference::{Sampler, TrainedLatent};
use crate::latent::preprocess::canonicalise;
use crate::pose::data::PoseSelection;
use crate::shape_prior::inference::TrainedVae;
use kinediff_data::dataset::{Manifest, Progress, derive_seed};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::PathBuf;
use std::time::Instant;

/// The paper's visible-ratio buckets.
pub const BUCKETS: [[f32; 2]; 3] = [[0.0, 0.4], [0.4, 0.8], [0.8, 1.0]];

/// Settings of an evaluation.
#[derive(Clone, Debug)]
pub struct EvalLatentOptions {
    /// Dataset folder.
    pub data: PathBuf,
    /// At most this many test views, evenly spread (`None`: all).
    pub max_views: Option<usize>,
    /// Samples per view of the diffusion model (their mean latent is decoded).
    pub samples: usize,
    /// Steps of the strided sampler (`None`: skip it).
    pub strided_steps: Option<usize>,
    /// Run the full ancestral sampler.
    pub full: bool,
    /// Points sampled on each mesh for the Chamfer distances.
    pub mesh_samples: usize,
    /// Seed.
    pub seed: u64,
}

/// One view under one method.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ViewLatentEval {
    /// View id.
    pub id: String,
    /// Visible ratio.
    pub visible_ratio: f32,
    /// CD-w (None: empty mesh).
    pub cd_w: Option<Cd>,
    /// CD-s.
    pub cd_s: Option<Cd>,
    /// CD-m.
    pub cd_m: Option<Cd>,
    /// Time to produce the latent (ms).
    pub latent_ms: f64,
    /// Time to decode and mesh (ms).
    pub mesh_ms: f64,
    /// Denoiser calls.
    pub nfe: usize,
}

/// Figures of one visible-ratio bucket.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BucketSummary {
    /// Visible-ratio range.
    pub range: [f32; 2],
    /// Views in it.
    pub views: usize,
    /// Views whose mesh came out empty (not averaged).
    pub empty: usize,
    /// Mean CD-w.
    pub cd_w: Option<Cd>,
    /// Mean CD-s.
    pub cd_s: Option<Cd>,
    /// Mean CD-m.
    pub cd_m: Option<Cd>,
}

/// One row of the table.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LatentRow {
    /// What produced the latents.
    pub method: String,
    /// All views.
    pub all: BucketSummary,
    /// Per visible-ratio bucket.
    pub buckets: Vec<BucketSummary>,
    /// Mean time to produce a latent (ms).
    pub latent_ms: f64,
    /// Mean time to decode and mesh (ms).
    pub mesh_ms: f64,
    /// Mean denoiser calls.
    pub nfe: f64,
    /// Every view.
    pub per_view: Vec<ViewLatentEval>,
}

/// `kinediff eval latent`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EvalLatentReport {
    /// Category.
    pub category: String,
    /// The KA-VAE checkpoint.
    pub vae: PathBuf,
    /// Dataset folder.
    pub data: PathBuf,
    /// Test views evaluated.
    pub views: usize,
    /// Samples per view of the diffusion model.
    pub samples: usize,
    /// Mesh lattice nodes per side.
    pub mesh_nodes: u64,
    /// The rows.
    pub rows: Vec<LatentRow>,
}

/// Evaluates the latent `models` (diffusion and/or regression) against the KA-VAE encoder's latent.
pub fn eval_latent(
    vae: &TrainedVae,
    models: &[&TrainedLatent],
    opts: &EvalLatentOptions,
    progress: &dyn Progress,
) -> Result<EvalLatentReport> {
    for m in models {
        m.check_vae(vae)?;
    }
    let data = LatentDataset::load(&opts.data, PoseSelection::Test, 16, vae)?;
    let picks = data.views.spread(opts.max_views);
    let manifest = Manifest::load(&opts.data)?;
    let mut truths: BTreeMap<(usize, usize), Truth> = BTreeMap::new();
    for &i in &picks {
        let s = &data.views.samples[i];
        if let std::collections::btree_map::Entry::Vacant(e) = truths.entry((s.instance, s.state)) {
            let st = manifest
                .state(s.instance, s.state)
                .ok_or_else(|| ModelError::Invalid(format!("view {} has no state entry", s.id)))?;
            e.insert(read_truth(&opts.data, st)?);
        }
    }
    // (method name, latent source)
    enum Source<'a> {
        Bound,
        Model(&'a TrainedLatent, Sampler),
    }
    let mut sources = vec![("ka-vae encoder (complete cloud)".to_string(), Source::Bound)];
    for m in models {
        match m.method() {
            crate::latent::train::LatentMethod::Diffusion => {
                if opts.full {
                    let t = m.config().train.diffusion_steps;
                    sources.push((format!("diffusion, full ({t} steps)"), Source::Model(m, Sampler::Full)));
                }
                if let Some(k) = opts.strided_steps {
                    sources.push((format!("diffusion, strided ({k} steps)"), Source::Model(m, Sampler::Strided(k))));
                }
            }
            crate::latent::train::LatentMethod::Regression => {
                sources.push(("regression (one shot)".into(), Source::Model(m, Sampler::Full)))
            }
        }
    }
    progress.start(picks.len() * sources.len(), 0);
    let mut rows = Vec::new();
    for (name, src) in &sources {
        let mut per_view = Vec::with_capacity(picks.len());
        for (k, &i) in picks.iter().enumerate() {
            let s = &data.views.samples[i];
            let seed = derive_seed(opts.seed, &[0x1A9, k as u64]);
            let (z, latent_ms, nfe) = match src {
                Source::Bound => (data.targets[&(s.instance, s.state)].clone(), 0.0, 0),
                Source::Model(m, sampler) => {
                    let c = canonicalise(&s.points, &s.truth.base, data.views.scale);
                    let out = m.complete(&c, *sampler, opts.samples, seed)?;
                    (out.mean, out.ms, out.nfe)
                }
            };
            let t = Instant::now();
            let tree = vae.joints_from_latent(&z)?;
            let field = vae.field(&z, &s.truth.q, &tree)?;
            let meshes = vae.mesh(&field)?;
            let (cd_w, cd_s, cd_m) = compare_mesh(&meshes, &truths[&(s.instance, s.state)], opts.mesh_samples, seed)?;
            per_view.push(ViewLatentEval {
                id: s.id.clone(),
                visible_ratio: s.visible_ratio,
                cd_w,
                cd_s,
                cd_m,
                latent_ms,
                mesh_ms: t.elapsed().as_secs_f64() * 1e3,
                nfe,
            });
            progress.tick();
        }
        let bucket = |range: [f32; 2], last: bool| {
            let v: Vec<&ViewLatentEval> = per_view
                .iter()
                .filter(|e| e.visible_ratio >= range[0] && (e.visible_ratio < range[1] || (last && e.visible_ratio <= range[1])))
                .collect();
            BucketSummary {
                range,
                views: v.len(),
                empty: v.iter().filter(|e| e.cd_w.is_none()).count(),
                cd_w: mean_cd(v.iter().filter_map(|e| e.cd_w.as_ref())),
                cd_s: mean_cd(v.iter().filter_map(|e| e.cd_s.as_ref())),
                cd_m: mean_cd(v.iter().filter_map(|e| e.cd_m.as_ref())),
            }
        };
        rows.push(LatentRow {
            method: name.clone(),
            all: bucket([0.0, 1.0], true),
            buckets: BUCKETS.iter().enumerate().map(|(i, r)| bucket(*r, i + 1 == BUCKETS.len())).collect(),
            latent_ms: mean(per_view.iter().map(|e| e.latent_ms)).unwrap_or(0.0),
            mesh_ms: mean(per_view.iter().map(|e| e.mesh_ms)).unwrap_or(0.0),
            nfe: mean(per_view.iter().map(|e| e.nfe as f64)).unwrap_or(0.0),
            per_view,
        });
    }
    Ok(EvalLatentReport {
        category: data.views.category.clone(),
        vae: vae.info.dir.clone(),
        data: opts.data.clone(),
        views: picks.len(),
        samples: opts.samples,
        mesh_nodes: vae.mesh_config().fine_nodes(),
        rows,
    })
}
