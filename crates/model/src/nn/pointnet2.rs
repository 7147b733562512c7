//! The lightweight PointNet++ encoder Gamma of the latent module (Qi et al. 2017): set
//! abstraction layers (farthest point sampling of centres, ball-query groups, a shared MLP on
//! the centred group points and the previous layer's features, max-pool over the group). Its
//! output is the last layer's set-abstraction tokens, the keys and values of the denoiser's
//! cross-attention.
//!
//! Sampling and grouping are index computations on the host ([`kinediff_geom::point_grouping`]):
//! they carry no gradient. Features of the previous layer are gathered on the device.

use crate::nn::mlp::Mlp;
use burn::prelude::*;
use burn::tensor::activation::relu;
use kinediff_geom::Vec3;
use kinediff_geom::point_grouping::{ball_query, farthest_point_sampling};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

/// One set-abstraction layer's settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SetAbstractionConfig {
    /// Centres kept (farthest point sampling).
    pub centres: usize,
    /// Ball-query radius (normalised canonical units).
    pub radius: f32,
    /// Points per group.
    pub group: usize,
    /// Widths of the shared MLP (the last is the token size).
    pub widths: Vec<usize>,
}

/// One set-abstraction layer.
#[derive(Module, Debug)]
pub struct SetAbstraction {
    mlp: Mlp,
    #[module(skip)]
    cfg: SetAbstractionConfig,
}

/// Centres and groups of one layer for a batch, computed on the host.
#[derive(Clone, Debug)]
pub struct Grouping {
    /// Centre positions per cloud.
    pub centres: Vec<Vec<Vec3>>,
    /// Indices into the layer's input points, `[B][M][S]`.
    pub groups: Vec<Vec<Vec<usize>>>,
}

impl SetAbstraction {
    /// A layer reading `in_features` features per input point (0 for raw points).
    pub fn new(cfg: &SetAbstractionConfig, in_features: usize, rng: &mut ChaCha8Rng, device: &Device) -> Self {
        let mut w = vec![3 + in_features];
        w.extend_from_slice(&cfg.widths);
        Self { mlp: Mlp::new(&w, rng, device), cfg: cfg.clone() }
    }

    /// Token size.
    pub fn out_dim(&self) -> usize {
        self.cfg.widths.last().copied().unwrap_or(3)
    }

    /// Centres and ball-query groups of every cloud (`points[b]` all of one length).
    ///
    /// # Shapes
    ///
    /// - points: `batch` clouds of `n_points` each
    /// - output: `centres` `[batch][n_centres]`, `groups` `[batch][n_centres][group]`, with
    ///   `n_centres = min(centres, n_points)`
    pub fn group(&self, points: &[Vec<Vec3>]) -> Grouping {
        let mut centres = Vec::with_capacity(points.len());
        let mut groups = Vec::with_capacity(points.len());
        for p in points {
            let c: Vec<Vec3> = farthest_point_sampling(p, self.cfg.centres, 0).into_iter().map(|i| p[i]).collect();
            // The centres are input points, so every ball holds at least its centre.
            let g = ball_query(p, &c, self.cfg.radius, self.cfg.group)
                .unwrap_or_else(|_| vec![vec![0; self.cfg.group]; c.len()]);
            centres.push(c);
            groups.push(g);
        }
        Grouping { centres, groups }
    }

    /// Tokens `[B, M, C']` of clouds `points` with optional per-point features `[B, N, C]`.
    ///
    /// # Shapes
    ///
    /// - points: `batch` clouds of `n_points` each
    /// - features: `[batch, n_points, in_features]` (`None` where `in_features` is 0)
    /// - output: `(tokens [batch, n_centres, out_dim], centres [batch][n_centres])`, with
    ///   `n_centres = min(centres, n_points)`
    pub fn forward(&self, points: &[Vec<Vec3>], features: Option<Tensor<3>>, device: &Device) -> (Tensor<3>, Vec<Vec<Vec3>>) {
        let g = self.group(points);
        let b = points.len();
        let m = g.centres.first().map_or(0, |c| c.len());
        let s = self.cfg.group;
        let r = self.cfg.radius;
        let mut rel = Vec::with_capacity(b * m * s * 3);
        let mut flat_idx = Vec::with_capacity(b * m * s);
        for (bi, (cs, gs)) in g.centres.iter().zip(&g.groups).enumerate() {
            let n = points[bi].len();
            for (c, grp) in cs.iter().zip(gs) {
                for &i in grp {
                    rel.extend(((points[bi][i] - *c) / r).to_array());
                    flat_idx.push((bi * n + i) as i64);
                }
            }
        }
        let rel = Tensor::<4>::from_data(TensorData::new(rel, [b, m, s, 3]), device);
        let input = match features {
            Some(f) => {
                let [fb, fn_, fc] = f.dims();
                let idx = Tensor::<1, Int>::from_data(TensorData::new(flat_idx, [b * m * s]), device);
                let gathered = f.reshape([fb * fn_, fc]).select(0, idx).reshape([b, m, s, fc]);
                Tensor::cat(vec![rel, gathered], 3)
            }
            None => rel,
        };
        let h = relu(self.mlp.forward(input));
        let c = self.out_dim();
        (h.max_dim(2).reshape([b, m, c]), g.centres)
    }
}

/// Gamma: stacked set-abstraction layers.
#[derive(Module, Debug)]
pub struct PointNet2 {
    layers: Vec<SetAbstraction>,
}

impl PointNet2 {
    /// An encoder with the given layers (at least one).
    pub fn new(cfgs: &[SetAbstractionConfig], rng: &mut ChaCha8Rng, device: &Device) -> Self {
        let mut layers = Vec::with_capacity(cfgs.len());
        let mut c = 0;
        for cfg in cfgs {
            let l = SetAbstraction::new(cfg, c, rng, device);
            c = l.out_dim();
            layers.push(l);
        }
        Self { layers }
    }

    /// Token size of the last layer.
    pub fn out_dim(&self) -> usize {
        self.layers.last().map_or(3, |l| l.out_dim())
    }

    /// Clouds (normalised canonical, one length) -> the last layer's tokens `[B, M, C]`.
    ///
    /// # Shapes
    ///
    /// - clouds: `batch` clouds of `n_points` each
    /// - output: `[batch, n_centres, out_dim]`, `n_centres` the last layer's centres (fewer where
    ///   a layer has fewer input points than centres; `[batch, 1, 3]` zeros without layers)
    pub fn forward(&self, clouds: &[Vec<Vec3>], device: &Device) -> Tensor<3> {
        let mut pts = clouds.to_vec();
        let mut feat: Option<Tensor<3>> = None;
        for l in &self.layers {
            let (tokens, centres) = l.forward(&pts, feat, device);
            feat = Some(tokens);
            pts = centres;
        }
        feat.unwrap_or_else(|| Tensor::zeros([clouds.len(), 1, 3], device))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    #[test]
    fn tokens_have_the_configured_shape_and_depend_on_the_cloud() {
        let device = Device::flex();
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let cfgs = vec![
            SetAbstractionConfig { centres: 32, radius: 0.3, group: 8, widths: vec![16, 32] },
            SetAbstractionConfig { centres: 8, radius: 0.6, group: 8, widths: vec![32, 48] },
        ];
        let net = PointNet2::new(&cfgs, &mut rng, &device);
        let cloud = |rng: &mut ChaCha8Rng| -> Vec<Vec3> {
            (0..200).map(|_| Vec3::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0), rng.random_range(-0.2..0.2))).collect()
        };
        let (a, b) = (cloud(&mut rng), cloud(&mut rng));
        let t = net.forward(&[a.clone(), b], &device);
        assert_eq!(t.dims(), [2, 8, 48]);
        let v: Vec<f32> = t.try_into_vec_as().unwrap();
        assert!(v.iter().all(|x| x.is_finite()));
        assert!(v[..8 * 48].iter().zip(&v[8 * 48..]).any(|(x, y)| (x - y).abs() > 1e-4));
        let again: Vec<f32> = net.forward(&[a], &device).try_into_vec_as().unwrap();
        assert_eq!(&again[..], &v[..8 * 48], "one cloud alone gives the same tokens");
    }

    #[test]
    fn set_abstraction_tokens_and_centres_have_the_configured_shape() {
        let device = Device::flex();
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        let first = SetAbstraction::new(
            &SetAbstractionConfig { centres: 4, radius: 0.5, group: 3, widths: vec![8, 12] },
            0,
            &mut rng,
            &device,
        );
        let second = SetAbstraction::new(
            &SetAbstractionConfig { centres: 8, radius: 1.0, group: 2, widths: vec![6] },
            first.out_dim(),
            &mut rng,
            &device,
        );
        let clouds: Vec<Vec<Vec3>> = (0..2)
            .map(|_| {
                (0..10).map(|_| Vec3::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0), 0.0)).collect()
            })
            .collect();
        let g = first.group(&clouds);
        assert_eq!(g.centres.len(), 2);
        assert!(g.centres.iter().all(|c| c.len() == 4));
        assert!(
            g.groups
                .iter()
                .all(|gs| gs.len() == 4 && gs.iter().all(|grp| grp.len() == 3 && grp.iter().all(|&i| i < 10)))
        );
        let (tokens, centres) = first.forward(&clouds, None, &device);
        assert_eq!(tokens.dims(), [2, 4, 12]);
        assert!(centres.iter().all(|c| c.len() == 4));
        // Fewer input points (4) than centres (8): every point is a centre.
        let (tokens2, centres2) = second.forward(&centres, Some(tokens), &device);
        assert_eq!(tokens2.dims(), [2, 4, 6]);
        assert!(centres2.iter().all(|c| c.len() == 4));
        let v: Vec<f32> = tokens2.try_into_vec_as().unwrap();
        assert!(v.iter().all(|x| x.is_finite()));
    }
}
