//! Seeded linear layers and plain ReLU MLPs (deterministic initialisation from an explicit RNG,
//! never from a backend's global generator).

use burn::module::Param;
use burn::nn::Linear;
use burn::prelude::*;
use rand::Rng;
use rand_chacha::ChaCha8Rng;

/// A linear layer `d_in -> d_out` with Burn's default bounds `U(-1/sqrt(d_in), 1/sqrt(d_in))`,
/// drawn from `rng`; `bias = false` leaves the bias out.
pub fn seeded_linear(d_in: usize, d_out: usize, bias: bool, rng: &mut ChaCha8Rng, device: &Device) -> Linear {
    let k = (1.0 / d_in.max(1) as f32).sqrt();
    let w: Vec<f32> = (0..d_in * d_out).map(|_| rng.random_range(-k..=k)).collect();
    let weight = Param::from_tensor(Tensor::<2>::from_data(TensorData::new(w, [d_in, d_out]), device));
    let bias = bias.then(|| {
        let b: Vec<f32> = (0..d_out).map(|_| rng.random_range(-k..=k)).collect();
        Param::from_tensor(Tensor::<1>::from_data(TensorData::new(b, [d_out]), device))
    });
    Linear { weight, bias }
}

/// Linear layers with ReLU between them (none after the last).
#[derive(Module, Debug)]
pub struct Mlp {
    layers: Vec<Linear>,
}

impl Mlp {
    /// An MLP through the given widths: `widths = [in, h1, ..., out]` (at least two entries).
    pub fn new(widths: &[usize], rng: &mut ChaCha8Rng, device: &Device) -> Self {
        let layers = widths.windows(2).map(|w| seeded_linear(w[0], w[1], true, rng, device)).collect();
        Self { layers }
    }

    /// Adds `value` to the output bias of the last layer at outputs `start..end` (used to start
    /// a log-variance head at a chosen value); outputs outside the layer are ignored.
    pub fn shift_output_bias(mut self, start: usize, end: usize, value: f32) -> Self {
        if let Some(last) = self.layers.last_mut()
            && let Some(bias) = last.bias.take()
        {
            let b = bias.val();
            let device = b.device();
            let mut v: Vec<f32> = b.try_into_vec_as().unwrap_or_default();
            let n = v.len();
            for x in &mut v[start.min(n)..end.min(n)] {
                *x += value;
            }
            last.bias = Some(Param::from_tensor(Tensor::<1>::from_data(TensorData::new(v, [n]), &device)));
        }
        self
    }

    /// Applies the layers to the last axis of `x`.
    ///
    /// # Shapes
    ///
    /// - x: `[..., widths[0]]`
    /// - output: `[..., widths[last]]`
    pub fn forward<const D: usize>(&self, mut x: Tensor<D>) -> Tensor<D> {
        let n = self.layers.len();
        for (i, l) in self.layers.iter().enumerate() {
            x = l.forward(x);
            if i + 1 < n {
                x = burn::tensor::activation::relu(x);
            }
        }
        x
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn mlp_maps_the_last_axis_of_any_rank() {
        let device = Device::flex();
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let mlp = Mlp::new(&[3, 8, 5], &mut rng, &device);
        let y = mlp.forward(Tensor::<3>::ones([2, 4, 3], &device));
        assert_eq!(y.dims(), [2, 4, 5]);
        let v: Vec<f32> = y.try_into_vec_as().unwrap();
        assert!(v.iter().all(|x| x.is_finite()));
        assert_eq!(mlp.forward(Tensor::<2>::ones([2, 3], &device)).dims(), [2, 5]);
        let lin = seeded_linear(3, 7, false, &mut rng, &device);
        assert!(lin.bias.is_none());
        assert_eq!(lin.forward(Tensor::<2>::ones([2, 3], &device)).dims(), [2, 7]);
    }
}
