//! PointNet encoder Phi: a shared per-point MLP followed by a max-pool over the points
//! (Qi et al. 2017), `P [B, N, 3] -> F_g [B, d]`.

use crate::nn::mlp::Mlp;
use burn::prelude::*;
use rand_chacha::ChaCha8Rng;

/// PointNet Phi.
#[derive(Module, Debug)]
pub struct PointNet {
    mlp: Mlp,
    out_dim: usize,
}

impl PointNet {
    /// A PointNet whose shared MLP goes `3 -> widths[0] -> ... -> widths[last]` (= `d`).
    pub fn new(widths: &[usize], rng: &mut ChaCha8Rng, device: &Device) -> Self {
        let mut all = vec![3];
        all.extend_from_slice(widths);
        Self { mlp: Mlp::new(&all, rng, device), out_dim: *all.last().unwrap_or(&3) }
    }

    /// Size `d` of the global feature.
    pub fn out_dim(&self) -> usize {
        self.out_dim
    }

    /// Points `[B, N, 3]` -> global feature `[B, d]` (max over the points).
    ///
    /// # Shapes
    ///
    /// - points: `[batch, n_points, 3]`
    /// - output: `[batch, out_dim]` (`out_dim = widths[last]`)
    pub fn forward(&self, points: Tensor<3>) -> Tensor<2> {
        let [b, _, _] = points.dims();
        self.mlp.forward(points).max_dim(1).reshape([b, self.out_dim])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use burn::tensor::Distribution;
    use rand::SeedableRng;

    #[test]
    fn pointnet_pools_points_into_one_feature_per_cloud() {
        let device = Device::flex();
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let net = PointNet::new(&[8, 16], &mut rng, &device);
        assert_eq!(net.out_dim(), 16);
        let points = Tensor::<3>::random([2, 5, 3], Distribution::Uniform(-1.0, 1.0), &device);
        let f = net.forward(points);
        assert_eq!(f.dims(), [2, 16]);
        let v: Vec<f32> = f.try_into_vec_as().unwrap();
        assert!(v.iter().all(|x| x.is_finite()));
    }
}
