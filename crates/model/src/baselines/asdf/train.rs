//! Training of the A-SDF-style baseline (`kinediff train asdf`): the auto-decoder's network and
//! one code per training instance, fitted jointly to the object SDF (the minimum over parts) of
//! every (instance, state) with DeepSDF's clamped L1 and a code prior. The same data, batches
//! and run conventions as the KA-VAE; every checkpoint carries `codes.json` (which instance each
//! code row belongs to).

use crate::baselines::asdf::config::AsdfConfig;
use crate::baselines::asdf::net::AsdfNet;
use crate::error::{ModelError, Result};
use crate::shape_prior::data::{Selection, VaeDataset};
use crate::training::checkpoint::{CheckpointHeader, RunIdentity};
use crate::training::device::training_device;
use crate::training::model_kind::ASDF_KIND;
use crate::training::run_config::RunConfig;
use crate::training::run_config::config_hash_for;
use crate::training::run_folder::prepare_run_folder;
use crate::training::train_loop::{LogLine, LoopSpec, LossTerms, run_loop};
use burn::prelude::*;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::PathBuf;

/// What `kinediff train asdf` asks for.
#[derive(Clone, Debug)]
pub struct AsdfTrainOptions {
    /// Dataset folder (the KA-VAE's).
    pub data: PathBuf,
    /// Run folder.
    pub out: PathBuf,
    /// The run config (its `[asdf]` section is used).
    pub config: RunConfig,
    /// Continue from the last checkpoint.
    pub resume: bool,
    /// Draw a progress bar on stderr (a line per checkpoint where stderr is not a terminal).
    pub progress: bool,
    /// Stop after this many steps (`None`: `asdf.train.steps`).
    pub stop_after: Option<usize>,
}

/// Loss of one step.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct AsdfTerms {
    /// The optimised total.
    pub total: f32,
    /// Clamped SDF L1.
    pub sdf: f32,
    /// Mean squared code norm of the batch.
    pub code: f32,
}

impl LossTerms for AsdfTerms {
    fn total(&self) -> f32 {
        self.total
    }
    fn series() -> Vec<(&'static str, fn(&Self) -> f32)> {
        vec![("total", |t| t.total), ("SDF L1", |t| t.sdf)]
    }
    fn message(&self) -> String {
        format!("loss {:.4} sdf {:.4}", self.total, self.sdf)
    }
}

/// One line of an A-SDF run's `loss.jsonl`.
pub type AsdfLogLine = LogLine<AsdfTerms>;

/// Which training instance each code row belongs to (`codes.json` of every checkpoint).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CodeRows {
    /// Instance id of every row.
    pub instances: Vec<usize>,
}

/// What an A-SDF training call did.
#[derive(Clone, Debug)]
pub struct AsdfTrainSummary {
    /// Step the session started from.
    pub start_step: usize,
    /// Steps done.
    pub end_step: usize,
    /// Last loss.
    pub last: AsdfTerms,
    /// Median step time (seconds).
    pub median_step_s: f64,
    /// Last checkpoint.
    pub checkpoint: Option<PathBuf>,
    /// Training instances (codes).
    pub n_instances: usize,
    /// Training (instance, state) shapes.
    pub n_states: usize,
}

/// The `[asdf]` section of a config, or a message naming what is missing.
pub fn asdf_section(config: &RunConfig) -> Result<&AsdfConfig> {
    config.asdf.as_ref().ok_or_else(|| {
        ModelError::config("<config>", "has no [asdf.model] / [asdf.train] section (see configs/cpu.toml)")
    })
}

/// Trains (or resumes) the baseline. Inputs, output folder and checkpoint are checked first.
pub fn train_asdf(opts: &AsdfTrainOptions) -> Result<AsdfTrainSummary> {
    let cfg = &opts.config;
    cfg.validate().map_err(|what| ModelError::config("<config>", what))?;
    let a = asdf_section(cfg)?;
    let data = VaeDataset::load(&opts.data, Selection::Training)?;
    let kin = &data.kinematics;
    let identity = RunIdentity {
        category: data.category.clone(),
        n_parts: kin.n_parts,
        n_joints: kin.n_joints(),
        scale: data.scale,
        config_hash: Some(config_hash_for(ASDF_KIND, cfg)),
    };
    let device = training_device(a.train.device)?;
    let resume_from = prepare_run_folder(&opts.out, opts.resume, &identity, ASDF_KIND)?;
    let ids = data.instance_ids();
    let rows: BTreeMap<usize, usize> = ids.iter().enumerate().map(|(r, &id)| (id, r)).collect();
    let t = &a.train;
    let codes = serde_json::to_vec_pretty(&CodeRows { instances: ids.clone() }).map_err(|e| ModelError::Invalid(e.to_string()))?;
    let spec = LoopSpec {
        out: &opts.out,
        config: cfg,
        kind: ASDF_KIND,
        label: ASDF_KIND,
        header: CheckpointHeader::for_run(ASDF_KIND, &data.category, &data.part_names, kin, data.scale, cfg),
        steps: t.steps,
        stop_after: opts.stop_after,
        lr: (t.lr, t.lr_decay, t.lr_decay_every),
        checkpoint_every: t.checkpoint_every,
        log_every: t.log_every,
        title: format!("A-SDF {} ({} instances, {} states)", data.category, data.n_instances(), data.n_states()),
        progress: opts.progress,
        extra: vec![("codes.json", codes)],
    };
    let fresh = AsdfNet::new(&a.model, ids.len(), kin.n_joints(), t.seed, &device);
    let s = run_loop(spec, resume_from, fresh, |net, step| {
        // One input point per pair: the auto-decoder has no encoder.
        let host = data.batch(t.seed, step as u64, t.batch_size, 1, t.queries_per_shape);
        let code_rows: Vec<usize> = host.pairs.iter().map(|(id, _, _)| rows.get(id).copied().unwrap_or(0)).collect();
        let b = host.to_tensors(&device);
        asdf_loss(net, b.query, b.part_sdf, b.state_norm, &code_rows, t.sdf_clamp, t.code_reg)
    })?;
    Ok(AsdfTrainSummary {
        start_step: s.start_step,
        end_step: s.end_step,
        last: s.last,
        median_step_s: s.median_step_s,
        checkpoint: s.checkpoint,
        n_instances: data.n_instances(),
        n_states: data.n_states(),
    })
}

/// DeepSDF's loss on the object SDF (the minimum of the part SDFs `[B, K, Q]`): clamped L1 plus
/// `code_reg` times the batch codes' mean squared norm.
pub fn asdf_loss(
    net: &AsdfNet,
    query: Tensor<3>,
    part_sdf: Tensor<3>,
    state_norm: Tensor<2>,
    code_rows: &[usize],
    clamp: f32,
    code_reg: f32,
) -> (Tensor<1>, AsdfTerms) {
    let [b, _, q] = part_sdf.dims();
    let target = part_sdf.min_dim(1).reshape([b, q]).clamp(-clamp, clamp);
    let code = net.codes_of(code_rows);
    let pred = net.forward(query, code.clone(), state_norm).clamp(-clamp, clamp);
    let sdf = (pred - target).abs().mean();
    let code_term = code.powi_scalar(2).sum_dim(1).mean();
    let total = sdf.clone() + code_term.clone().mul_scalar(code_reg);
    let scalar = |t: Tensor<1>| t.detach().try_into_vec_as::<f32>().ok().and_then(|v| v.first().copied()).unwrap_or(f32::NAN);
    let terms = AsdfTerms { total: scalar(total.clone()), sdf: scalar(sdf), code: scalar(code_term) };
    (total, terms)
}
