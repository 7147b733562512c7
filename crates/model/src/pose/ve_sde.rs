//! The variance-exploding SDE of Song et al. (2021), as GenPose uses it: `dx = sqrt(d sigma^2/dt) dW`
//! with `sigma(t) = sigma_min (sigma_max / sigma_min)^t`, so `x(t) ~ N(x(0), sigma(t)^2 I)`.

/// A VE SDE's noise schedule.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VeSde {
    /// sigma at t = 0.
    pub sigma_min: f64,
    /// sigma at t = 1.
    pub sigma_max: f64,
}

impl VeSde {
    /// The schedule between two noise levels (`0 < sigma_min < sigma_max`).
    pub fn new(sigma_min: f64, sigma_max: f64) -> Self {
        Self { sigma_min, sigma_max }
    }

    /// Noise level sigma(t).
    pub fn sigma(&self, t: f64) -> f64 {
        self.sigma_min * (self.sigma_max / self.sigma_min).powf(t)
    }

    /// `ln(sigma_max / sigma_min)`, so that `d sigma / dt = sigma(t) * log_ratio()`.
    pub fn log_ratio(&self) -> f64 {
        (self.sigma_max / self.sigma_min).ln()
    }

    /// The probability-flow drift factor: `dx/dt = -sigma(t) sigma'(t) score = drift_scale(t) * score`.
    pub fn drift_scale(&self, t: f64) -> f64 {
        let s = self.sigma(t);
        -s * s * self.log_ratio()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn schedule_ends_and_derivative() {
        let sde = VeSde::new(0.01, 50.0);
        assert!((sde.sigma(0.0) - 0.01).abs() < 1e-12);
        assert!((sde.sigma(1.0) - 50.0).abs() < 1e-9);
        let (t, h) = (0.37, 1e-6);
        let numeric = (sde.sigma(t + h) - sde.sigma(t - h)) / (2.0 * h);
        assert!((numeric - sde.sigma(t) * sde.log_ratio()).abs() < 1e-6 * numeric.abs());
    }
}
