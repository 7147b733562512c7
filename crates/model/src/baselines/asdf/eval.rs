//! Evaluation of the A-SDF-style baseline beside ours under A-SDF's protocol (`kinediff eval
//! asdf`): every test view is put in the canonical frame with its ground-truth pose; A-SDF fits
//! a code (with the true joint state, and with the joint state fitted too), ours completes a
//! KA-VAE latent with the diffusion model. Each is meshed at the view's state (reconstruction)
//! and at a held-out state of the same instance (generation) and compared with the ground truth:
//! CD-w for A-SDF (one SDF, no parts), CD-w/s/m for ours (x1000, unit sphere).

use crate::baselines::asdf::inference::TrainedAsdf;
use crate::error::{ModelError, Result};
use crate::eval::metrics::{Cd, Truth, compare_mesh, mean, mean_cd, read_truth};
use crate::latent::inference::{Sampler, TrainedLatent};
use crate::latent::preprocess::canonicalise;
use crate::pose::data::{PoseDataset, PoseSelection};
use crate::shape_prior::inference::TrainedVae;
use kinediff_data::dataset::{Manifest, Progress, derive_seed};
use kinediff_geom::{JointKind, Vec3};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::PathBuf;
use std::time::Instant;

/// Settings of an evaluation.
#[derive(Clone, Debug)]
pub struct EvalAsdfOptions {
    /// Dataset folder (the KA-VAE's, with its held-out states).
    pub data: PathBuf,
    /// At most this many test views, evenly spread (`None`: all).
    pub max_views: Option<usize>,
    /// Points sampled on each mesh for the Chamfer distances.
    pub mesh_samples: usize,
    /// Seed.
    pub seed: u64,
}

/// One view under one method.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ViewAsdfEval {
    /// View id.
    pub id: String,
    /// Visible ratio.
    pub visible_ratio: f32,
    /// Reconstruction at the view's state: CD-w, CD-s, CD-m (`None`: empty mesh or no parts).
    pub reconstruction: [Option<Cd>; 3],
    /// The held-out state decoded for generation (`None`: the instance has none besides the view's).
    pub generation_state: Option<usize>,
    /// Generation at that state: CD-w, CD-s, CD-m.
    pub generation: [Option<Cd>; 3],
    /// Joint-state error of the fitted state per joint (degrees / metres; empty when given).
    pub joint_state_error: Vec<f32>,
    /// Time to fit or sample the shape (ms).
    pub fit_ms: f64,
    /// Time to mesh both shapes (ms).
    pub mesh_ms: f64,
}

/// Mean figures of one method.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AsdfRow {
    /// Method and protocol.
    pub method: String,
    /// Views.
    pub views: usize,
    /// Mean reconstruction CD-w, CD-s, CD-m.
    pub reconstruction: [Option<Cd>; 3],
    /// Generation shapes.
    pub generation_views: usize,
    /// Mean generation CD-w, CD-s, CD-m.
    pub generation: [Option<Cd>; 3],
    /// Views whose reconstruction mesh came out empty (not averaged).
    pub empty: usize,
    /// Mean revolute joint-state error (degrees) of fitted states.
    pub joint_state_deg: Option<f64>,
    /// Mean prismatic joint-state error (cm) of fitted states.
    pub joint_state_cm: Option<f64>,
    /// Mean fitting / sampling time (ms).
    pub fit_ms: f64,
    /// Mean meshing time of one shape (ms).
    pub mesh_ms: f64,
    /// The process's peak resident memory while this method ran (MB; the loaded models and
    /// the test views included, so an upper bound for one reconstruction); `None` off Linux
    /// and in reports from before it was measured.
    #[serde(default)]
    pub peak_rss_mb: Option<f64>,
    /// Every view.
    pub per_view: Vec<ViewAsdfEval>,
}

/// `kinediff eval asdf`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EvalAsdfReport {
    /// Category.
    pub category: String,
    /// The A-SDF checkpoint.
    pub asdf: PathBuf,
    /// Dataset folder.
    pub data: PathBuf,
    /// Test views evaluated.
    pub views: usize,
    /// The rows.
    pub rows: Vec<AsdfRow>,
}

/// Ours for the comparison: the KA-VAE and its latent diffusion model.
pub struct Ours<'a> {
    /// The KA-VAE.
    pub vae: &'a TrainedVae,
    /// The latent model.
    pub latent: &'a TrainedLatent,
    /// Its sampler.
    pub sampler: Sampler,
    /// Samples per view (their mean is decoded).
    pub samples: usize,
}

/// Evaluates `asdf` (and `ours`, when given) on the test views of `opts.data`.
pub fn eval_asdf(asdf: &TrainedAsdf, ours: Option<&Ours<'_>>, opts: &EvalAsdfOptions, progress: &dyn Progress) -> Result<EvalAsdfReport> {
    if let Some(o) = ours {
        o.latent.check_vae(o.vae)?;
        if o.vae.category() != asdf.category() {
            return Err(ModelError::Invalid(format!(
                "the KA-VAE is for '{}', the A-SDF model for '{}'",
                o.vae.category(),
                asdf.category()
            )));
        }
    }
    let data = PoseDataset::load(&opts.data, PoseSelection::Test, 16)?;
    if data.category != asdf.category() {
        return Err(ModelError::Mismatch {
            path: asdf.info.dir.clone(),
            field: "category".into(),
            found: asdf.category().into(),
            expected: data.category.clone(),
        });
    }
    let manifest = Manifest::load(&opts.data)?;
    let picks = data.spread(opts.max_views);
    let mut truths: BTreeMap<(usize, usize), Truth> = BTreeMap::new();
    let mut targets: BTreeMap<(usize, usize), Option<usize>> = BTreeMap::new();
    for &i in &picks {
        let s = &data.samples[i];
        let inst = manifest
            .instances
            .iter()
            .find(|e| e.id == s.instance)
            .ok_or_else(|| ModelError::Invalid(format!("view {} has no instance entry", s.id)))?;
        let target = inst.states.iter().find(|st| st.heldout && st.index != s.state).map(|st| st.index);
        targets.insert((s.instance, s.state), target);
        for st in std::iter::once(s.state).chain(target) {
            if let std::collections::btree_map::Entry::Vacant(e) = truths.entry((s.instance, st)) {
                let entry = manifest
                    .state(s.instance, st)
                    .ok_or_else(|| ModelError::Invalid(format!("instance {} has no state {st}", s.instance)))?;
                e.insert(read_truth(&opts.data, entry)?);
            }
        }
    }
    #[derive(Clone, Copy)]
    enum Method {
        AsdfKnownState,
        AsdfFitted,
        Ours,
    }
    let mut methods = vec![
        ("A-SDF, code fitted (true pose and joint state)".to_string(), Method::AsdfKnownState),
        ("A-SDF, code and joint state fitted (true pose)".to_string(), Method::AsdfFitted),
    ];
    if let Some(o) = ours {
        let s = match o.sampler {
            Sampler::Full => "full".to_string(),
            Sampler::Strided(k) => format!("strided {k}"),
        };
        methods.push((format!("ours: latent diffusion ({s}, true pose and joint state)"), Method::Ours));
    }
    let kinds: Vec<JointKind> = asdf.kinematics().joints.iter().map(|j| j.kind).collect();
    progress.start(picks.len() * methods.len(), 0);
    let mut rows = Vec::new();
    for (name, method) in &methods {
        // Each method's own peak, not the one before it.
        crate::training::peak_memory::reset_peak_rss();
        let mut per_view = Vec::with_capacity(picks.len());
        for (k, &i) in picks.iter().enumerate() {
            let s = &data.samples[i];
            let seed = derive_seed(opts.seed, &[0xA5DF, k as u64]);
            let scale = data.scale;
            let canonical = canonicalise(&s.points, &s.truth.base, scale);
            let camera = s.truth.base.inverse().apply(Vec3::ZERO) / scale;
            let target = targets[&(s.instance, s.state)];
            let target_q = target.and_then(|g| manifest.state(s.instance, g)).map(|st| st.q.clone());
            let t = Instant::now();
            let compare = |meshes: &crate::shape_prior::meshing::PartMeshes, state: usize, parts: bool| -> Result<[Option<Cd>; 3]> {
                let (w, st, m) = compare_mesh(meshes, &truths[&(s.instance, state)], opts.mesh_samples, seed)?;
                Ok(if parts { [w, st, m] } else { [w, None, None] })
            };
            let (recon, generation, joint_err, fit_ms, mesh_ms) = match method {
                Method::AsdfKnownState | Method::AsdfFitted => {
                    let known = matches!(method, Method::AsdfKnownState).then_some(s.truth.q.as_slice());
                    let fit = asdf.fit(&canonical, camera, known, seed)?;
                    let t = Instant::now();
                    let recon = compare(&asdf.mesh(&asdf.field(&fit.code, &fit.q)?)?, s.state, false)?;
                    let generation = match (&target, &target_q) {
                        // Generation decodes the fitted code at the target state, as A-SDF does.
                        (Some(g), Some(q)) => compare(&asdf.mesh(&asdf.field(&fit.code, q)?)?, *g, false)?,
                        _ => [None, None, None],
                    };
                    let err = if known.is_some() {
                        Vec::new()
                    } else {
                        fit.q
                            .iter()
                            .zip(&s.truth.q)
                            .zip(&kinds)
                            .map(|((a, b), k)| match k {
                                JointKind::Revolute => (a - b).abs().to_degrees(),
                                JointKind::Prismatic => (a - b).abs(),
                            })
                            .collect()
                    };
                    (recon, generation, err, fit.ms, t.elapsed().as_secs_f64() * 1e3)
                }
                Method::Ours => {
                    let o = ours.ok_or_else(|| ModelError::Invalid("internal: no model of ours".into()))?;
                    let z = o.latent.complete(&canonical, o.sampler, o.samples, seed)?;
                    let fit_ms = t.elapsed().as_secs_f64() * 1e3;
                    let t = Instant::now();
                    let tree = o.vae.joints_from_latent(&z.mean)?;
                    let recon = compare(&o.vae.mesh(&o.vae.field(&z.mean, &s.truth.q, &tree)?)?, s.state, true)?;
                    let generation = match (&target, &target_q) {
                        (Some(g), Some(q)) => compare(&o.vae.mesh(&o.vae.field(&z.mean, q, &tree)?)?, *g, true)?,
                        _ => [None, None, None],
                    };
                    (recon, generation, Vec::new(), fit_ms, t.elapsed().as_secs_f64() * 1e3)
                }
            };
            per_view.push(ViewAsdfEval {
                id: s.id.clone(),
                visible_ratio: s.visible_ratio,
                reconstruction: recon,
                generation_state: target,
                generation,
                joint_state_error: joint_err,
                fit_ms,
                mesh_ms,
            });
            progress.tick();
        }
        rows.push(summarise(name, &per_view, &kinds, crate::training::peak_memory::peak_rss_mb()));
    }
    Ok(EvalAsdfReport {
        category: data.category.clone(),
        asdf: asdf.info.dir.clone(),
        data: opts.data.clone(),
        views: picks.len(),
        rows,
    })
}

fn summarise(name: &str, v: &[ViewAsdfEval], kinds: &[JointKind], peak_rss_mb: Option<f64>) -> AsdfRow {
    let recon_col = |c: usize| mean_cd(v.iter().filter_map(move |e| e.reconstruction[c].as_ref()));
    let gen_col = |c: usize| mean_cd(v.iter().filter_map(move |e| e.generation[c].as_ref()));
    let joint = |kind: JointKind, unit: f64| {
        mean(v.iter().flat_map(|e| e.joint_state_error.iter().zip(kinds).filter(move |(_, k)| **k == kind).map(move |(x, _)| *x as f64 * unit)))
    };
    let meshes = v.iter().map(|e| 1 + usize::from(e.generation_state.is_some())).sum::<usize>().max(1);
    AsdfRow {
        method: name.to_string(),
        views: v.len(),
        reconstruction: [recon_col(0), recon_col(1), recon_col(2)],
        generation_views: v.iter().filter(|e| e.generation[0].is_some()).count(),
        generation: [gen_col(0), gen_col(1), gen_col(2)],
        empty: v.iter().filter(|e| e.reconstruction[0].is_none()).count(),
        joint_state_deg: joint(JointKind::Revolute, 1.0),
        joint_state_cm: joint(JointKind::Prismatic, 100.0),
        fit_ms: mean(v.iter().map(|e| e.fit_ms)).unwrap_or(0.0),
        mesh_ms: v.iter().map(|e| e.mesh_ms).sum::<f64>() / meshes as f64,
        peak_rss_mb,
        per_view: v.to_vec(),
    }
}
