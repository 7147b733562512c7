//! Adam on a host vector, for test-time fits of a few dozen unknowns (a code, a latent, joint
//! states) where an optimiser over module parameters does not apply.

/// Adam on a host vector (a few dozen unknowns: no tensors needed).
pub(crate) struct HostAdam {
    m: Vec<f32>,
    v: Vec<f32>,
    t: i32,
    lr: f32,
}

impl HostAdam {
    /// Zero moments, learning rate `lr`.
    pub(crate) fn new(n: usize, lr: f32) -> Self {
        Self { m: vec![0.0; n], v: vec![0.0; n], t: 0, lr }
    }

    /// One Adam step of `x` along the gradient `g`.
    pub(crate) fn step(&mut self, x: &mut [f32], g: &[f32]) {
        let (b1, b2, eps) = (0.9f32, 0.999f32, 1e-8f32);
        self.t += 1;
        let (c1, c2) = (1.0 - b1.powi(self.t), 1.0 - b2.powi(self.t));
        for i in 0..x.len().min(g.len()) {
            self.m[i] = b1 * self.m[i] + (1.0 - b1) * g[i];
            self.v[i] = b2 * self.v[i] + (1.0 - b2) * g[i] * g[i];
            x[i] -= self.lr * (self.m[i] / c1) / ((self.v[i] / c2).sqrt() + eps);
        }
    }
}
