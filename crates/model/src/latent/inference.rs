//! A trained latent model loaded for inference: a canonicalised partial cloud in, KA-VAE
//! latents out — several samples per view in one batch, by the full ancestral DDPM or the
//! strided deterministic sampler, or the baseline's one-shot estimate.

use crate::baselines::latent_regression::LatentRegressionNet;
use crate::error::{ModelError, Result};
use crate::latent::config::LatentConfig;
use crate::latent::data::ZStats;
use crate::latent::ddpm::Ddpm;
use crate::latent::model::LatentDiffusionNet;
use crate::latent::train::{LatentMethod, VaeReference, latent_section, read_stats, read_vae_reference};
use crate::pose::preprocess::subsample;
use crate::shape_prior::inference::TrainedVae;
use crate::training::checkpoint::{CheckpointInfo, load_weights, read_checkpoint_info, resolve_checkpoint};
use crate::training::device::DeviceChoice;
use crate::training::device::{host, inference_device};
use crate::training::model_kind::{LATENT_DIFFUSION_KIND, LATENT_REGRESSION_KIND};
use burn::prelude::*;
use kinediff_geom::Vec3;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use std::path::Path;
use std::time::Instant;

/// How latents are drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Sampler {
    /// The full ancestral DDPM over all T steps.
    Full,
    /// The deterministic strided sampler with this many steps.
    Strided(usize),
}

#[derive(Debug)]
enum LatentNet {
    Diffusion(LatentDiffusionNet),
    Regression(LatentRegressionNet),
}

/// A latent checkpoint on the inference device.
#[derive(Debug)]
pub struct TrainedLatent {
    net: LatentNet,
    /// The checkpoint's header and config.
    pub info: CheckpointInfo,
    cfg: LatentConfig,
    stats: ZStats,
    /// The KA-VAE it was trained against.
    pub vae: VaeReference,
    ddpm: Ddpm,
    device: Device,
}

/// Latents of one view.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LatentSamples {
    /// Every sample (raw KA-VAE latents).
    pub samples: Vec<Vec<f32>>,
    /// Their mean (what is decoded).
    pub mean: Vec<f32>,
    /// Denoiser calls.
    pub nfe: usize,
    /// Wall time (ms).
    pub ms: f64,
}

impl TrainedLatent {
    /// Loads a latent run folder's latest checkpoint, or the checkpoint folder `path` itself.
    pub fn load(path: &Path) -> Result<Self> {
        let dir = resolve_checkpoint(path, "kinediff train latent")?;
        let info = read_checkpoint_info(&dir, &[LATENT_DIFFUSION_KIND, LATENT_REGRESSION_KIND])?;
        let cfg = latent_section(&info.config)?.clone();
        let stats = read_stats(&dir)?;
        let vae = read_vae_reference(&dir)?;
        let device = inference_device(cfg.train.device).or_else(|_| inference_device(DeviceChoice::Cpu))?;
        let d = stats.mean.len();
        let net = if info.header.model == LATENT_DIFFUSION_KIND {
            LatentNet::Diffusion(load_weights(&dir, LatentDiffusionNet::new(&cfg.model, d, cfg.train.seed, &device))?)
        } else {
            LatentNet::Regression(load_weights(&dir, LatentRegressionNet::new(&cfg.model, d, cfg.train.seed, &device))?)
        };
        let ddpm = cfg.schedule();
        Ok(Self { net, info, cfg, stats, vae, ddpm, device })
    }

    /// Diffusion or baseline.
    pub fn method(&self) -> LatentMethod {
        match self.net {
            LatentNet::Diffusion(_) => LatentMethod::Diffusion,
            LatentNet::Regression(_) => LatentMethod::Regression,
        }
    }

    /// The latent config of the run.
    pub fn config(&self) -> &LatentConfig {
        &self.cfg
    }

    /// Refuses a KA-VAE other than the one the model was trained against (category and config).
    pub fn check_vae(&self, vae: &TrainedVae) -> Result<()> {
        if vae.category() != self.info.header.category || vae.info.header.config_hash != self.vae.config_hash {
            return Err(ModelError::Mismatch {
                path: self.info.dir.clone(),
                field: "KA-VAE (category, config hash)".into(),
                found: format!("{} {}", self.info.header.category, self.vae.config_hash),
                expected: format!("{} {}", vae.category(), vae.info.header.config_hash),
            });
        }
        if vae.latent_dim() != self.stats.mean.len() {
            return Err(ModelError::Invalid(format!(
                "the KA-VAE's latents have {} values, the latent model's {}",
                vae.latent_dim(),
                self.stats.mean.len()
            )));
        }
        Ok(())
    }

    /// Latents for a canonicalised partial cloud (normalised canonical frame): `n` samples of
    /// the diffusion model in one batch, or the baseline's estimate.
    pub fn complete(&self, canonical: &[Vec3], sampler: Sampler, n: usize, seed: u64) -> Result<LatentSamples> {
        if canonical.is_empty() {
            return Err(ModelError::Invalid("the canonicalised cloud is empty".into()));
        }
        if let Some(i) = canonical.iter().position(|p| !p.is_finite()) {
            return Err(ModelError::Invalid(format!("point {i} of the cloud is not finite ({})", canonical[i])));
        }
        let t0 = Instant::now();
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let cloud = subsample(canonical, self.cfg.model.points, &mut rng);
        let d = self.stats.mean.len();
        let (raw, nfe) = match &self.net {
            LatentNet::Regression(net) => {
                let v: Vec<f32> = host(net.forward(&[cloud], &self.device))?;
                (vec![v], 1)
            }
            LatentNet::Diffusion(net) => {
                let n = n.max(1);
                let tokens = net.tokens(&[cloud], &self.device);
                let [_, m, c] = tokens.dims();
                let tokens = tokens.expand([n, m, c]);
                let mut calls = 0;
                let mut denoise = |z: &[f32], t: usize| -> Vec<f32> {
                    calls += 1;
                    let zt = Tensor::<2>::from_data(TensorData::new(z.to_vec(), [n, d]), &self.device);
                    net.denoise(zt, &vec![t; n], tokens.clone()).try_into_vec_as().unwrap_or_else(|_| vec![0.0; n * d])
                };
                let z = match sampler {
                    Sampler::Full => self.ddpm.sample_ancestral(n, d, &mut denoise, &mut rng),
                    Sampler::Strided(k) => self.ddpm.sample_strided(n, d, k, &mut denoise, &mut rng),
                };
                (z.chunks_exact(d).map(|c| c.to_vec()).collect(), calls)
            }
        };
        let samples: Vec<Vec<f32>> = raw.iter().map(|z| self.stats.denormalise(z)).collect();
        let k = samples.len().max(1) as f32;
        let mean = (0..d).map(|i| samples.iter().map(|z| z[i]).sum::<f32>() / k).collect();
        Ok(LatentSamples { samples, mean, nfe, ms: t0.elapsed().as_secs_f64() * 1e3 })
    }
}

