//! The KA-VAE training objective (paper Eq. KA_Loss) with the design's additions:
//!
//! `L = lambda_1 L1(SDF_k, clamped) + lambda_2 CE(S) + lambda_3 L1(A) + lambda_j L1(l, d)
//!      + beta_t KL(N(mu, sigma^2) || N(0, s^2))`
//!
//! - every part's own SDF is supervised against its own ground truth, both clamped to
//!   `[-delta, delta]` (DeepSDF; or, with `sdf_clamp_mode = "one_sided"`, the prediction only
//!   where the truth is clamped on the same side), with an optional extra weight where the
//!   signs disagree and Curriculum DeepSDF's optional hard-sample weight;
//! - CE over the segmentation logits against the sample's part label;
//! - L1 of the normalised joint states and of the joint parameters (origins of revolute joints
//!   only, axes of all joints, on the head's unnormalised output);
//! - KL to the N(0, 0.25^2) prior, summed over latent dimensions and averaged over the batch,
//!   guarded against posterior collapse by a linear warm-up of beta and/or free bits (each
//!   dimension's batch-mean KL counts at least `free_bits` nats).

use crate::shape_prior::config::{SdfClampMode, TrainConfig};
use crate::shape_prior::data::BatchTensors;
use crate::shape_prior::ka_vae::VaeOutput;
use crate::training::train_loop::LossTerms;
use burn::prelude::*;
use burn::tensor::activation::log_softmax;
use serde::{Deserialize, Serialize};

/// The loss settings of a run (a view of [`TrainConfig`]).
#[derive(Clone, Debug, PartialEq)]
pub struct LossSettings {
    /// lambda_1.
    pub lambda_sdf: f32,
    /// lambda_2.
    pub lambda_seg: f32,
    /// lambda_3.
    pub lambda_joint_state: f32,
    /// Weight of the joint-parameter L1.
    pub lambda_joint_params: f32,
    /// beta.
    pub beta: f32,
    /// Prior standard deviation s.
    pub prior_std: f32,
    /// Steps of the linear beta warm-up (0: none).
    pub kl_warmup_steps: usize,
    /// Free bits per latent dimension (nats, 0: off).
    pub free_bits: f32,
    /// SDF clamp delta.
    pub sdf_clamp: f32,
    /// Extra L1 weight where predicted and true SDF signs differ.
    pub sign_weight: f32,
    /// Where the clamp applies.
    pub sdf_clamp_mode: SdfClampMode,
    /// Weight of the size head's L1 (size-normalised models only).
    pub lambda_size: f32,
    /// Hard-sample weight lambda after its ramp (0: off).
    pub hard_sample_weight: f32,
    /// Steps of its linear ramp from 0 (0: none).
    pub hard_sample_ramp_steps: usize,
}

impl From<&TrainConfig> for LossSettings {
    fn from(t: &TrainConfig) -> Self {
        Self {
            lambda_sdf: t.lambda_sdf,
            lambda_seg: t.lambda_seg,
            lambda_joint_state: t.lambda_joint_state,
            lambda_joint_params: t.lambda_joint_params,
            beta: t.beta,
            prior_std: t.prior_std,
            kl_warmup_steps: t.kl_warmup_steps,
            free_bits: t.free_bits,
            sdf_clamp: t.sdf_clamp,
            sign_weight: t.sign_weight,
            sdf_clamp_mode: t.sdf_clamp_mode,
            lambda_size: t.lambda_size,
            hard_sample_weight: t.hard_sample_weight,
            hard_sample_ramp_steps: t.hard_sample_ramp_steps,
        }
    }
}

impl LossSettings {
    /// beta at `step` (linear warm-up from 0 when `kl_warmup_steps > 0`).
    pub fn beta_at(&self, step: usize) -> f32 {
        if self.kl_warmup_steps == 0 {
            self.beta
        } else {
            self.beta * ((step + 1) as f32 / self.kl_warmup_steps as f32).min(1.0)
        }
    }

    /// The hard-sample lambda at `step` (linear ramp from 0 when `hard_sample_ramp_steps > 0`).
    pub fn hard_sample_lambda_at(&self, step: usize) -> f32 {
        if self.hard_sample_ramp_steps == 0 {
            self.hard_sample_weight
        } else {
            self.hard_sample_weight * ((step + 1) as f32 / self.hard_sample_ramp_steps as f32).min(1.0)
        }
    }
}

/// Every term of one step's loss, for logging (unweighted terms, plus the weighted total).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct VaeTerms {
    /// The weighted total that was minimised.
    pub total: f32,
    /// Per-part SDF L1 (clamped, sign-weighted).
    pub sdf: f32,
    /// Segmentation cross-entropy.
    pub seg: f32,
    /// Joint-state L1 (normalised).
    pub joint_state: f32,
    /// Joint-parameter L1 (normalised canonical origins, unit axes).
    pub joint_params: f32,
    /// KL divergence to the prior (nats, summed over dimensions, without free bits).
    pub kl: f32,
    /// The KL term as optimised (with free bits).
    pub kl_objective: f32,
    /// beta at this step.
    pub beta: f32,
    /// Spread of the posterior means over the batch (mean over dimensions of their standard
    /// deviation): near zero means the latent ignores the instance (posterior collapse).
    pub mu_std: f32,
    /// Mean posterior standard deviation sigma over the batch and dimensions.
    pub sigma_mean: f32,
    /// Active latent dimensions: those whose posterior mean varies over the batch by more than
    /// a tenth of the prior's spread (variance > 0.01 s^2; Burda et al.'s active units).
    pub active_dims: f32,
    /// L1 of the size head against the rest-frame box (0 for a model without one).
    pub size: f32,
}

impl LossTerms for VaeTerms {
    fn total(&self) -> f32 {
        self.total
    }
    fn series() -> Vec<(&'static str, fn(&Self) -> f32)> {
        vec![
            ("total", |t| t.total),
            ("sdf L1", |t| t.sdf),
            ("seg CE", |t| t.seg),
            ("joint state L1", |t| t.joint_state),
            ("joint params L1", |t| t.joint_params),
            ("KL", |t| t.kl),
        ]
    }
    fn message(&self) -> String {
        format!("loss {:.4} sdf {:.4} kl {:.2}", self.total, self.sdf, self.kl)
    }
}

/// L1 between the axis head's raw output and the unit target axes, `[B, J, 3]` each.
///
/// On the raw output, not the normalised axis: through the normalisation, per-component L1 has
/// a local minimum at the antipode (any start more than 135 degrees from the target ends there),
/// which left the scissors' pivot axis at -y, its moving blade turning the wrong way.
pub fn joint_axis_l1(raw: Tensor<3>, target: Tensor<3>) -> Tensor<1> {
    (raw - target).abs().mean()
}

/// The prediction as the SDF L1 sees it under `mode` (see [`SdfClampMode`]).
pub fn clamp_prediction(pred: Tensor<3>, target: &Tensor<3>, d: f32, mode: SdfClampMode) -> Tensor<3> {
    match mode {
        SdfClampMode::Deepsdf => pred.clamp(-d, d),
        SdfClampMode::OneSided => {
            let above = target.clone().greater_equal_elem(d);
            let below = target.clone().lower_equal_elem(-d);
            let p = pred.clone().mask_where(above, pred.clamp_max(d));
            p.clone().mask_where(below, p.clamp_min(-d))
        }
    }
}

/// Curriculum DeepSDF's weight of each query, `1 + lambda * sign(gt) * sign(gt - pred)`, on the
/// clamped values: a prediction between its truth and the other sign (a sign error in the making,
/// which thins or holes a thin wall) weighs `1 + lambda`, one beyond its truth `1 - lambda`, one
/// on it 1.
///
/// # Shapes
/// - `pred`, `gt`: `[B, K, Q]`
/// - returns `[B, K, Q]`
pub fn hard_sample_weight(pred: Tensor<3>, gt: Tensor<3>, lambda: f32) -> Tensor<3> {
    (gt.clone().sign() * (gt - pred).sign()).mul_scalar(lambda).add_scalar(1.0)
}

/// Computes the loss of a forward pass at `step`; returns the differentiable total and every
/// term read back to the host.
pub fn ka_vae_loss(out: &VaeOutput, batch: &BatchTensors, s: &LossSettings, step: usize) -> (Tensor<1>, VaeTerms) {
    let d = s.sdf_clamp;
    let pred = clamp_prediction(out.decoded.part_sdf.clone(), &batch.part_sdf, d, s.sdf_clamp_mode);
    let gt = batch.part_sdf.clone().clamp(-d, d);
    let mut l1 = (pred.clone() - gt.clone()).abs();
    if s.sign_weight > 0.0 {
        let wrong_sign = (out.decoded.part_sdf.clone() * batch.part_sdf.clone()).lower_elem(0.0).float();
        l1 = l1 * wrong_sign.mul_scalar(s.sign_weight).add_scalar(1.0);
    }
    let lambda = s.hard_sample_lambda_at(step);
    if lambda > 0.0 {
        l1 = l1 * hard_sample_weight(pred.clone(), gt.clone(), lambda);
    }
    let sdf = l1.mean();

    let seg = (log_softmax(out.decoded.seg_logits.clone(), 2) * batch.labels.clone()).sum_dim(2).mean().neg();
    let joint_state = (out.state.clone() - batch.state_norm.clone()).abs().mean();

    let [b, j] = batch.revolute.dims();
    let rev = batch.revolute.clone().reshape([b, j, 1]).expand([b, j, 3]);
    let origin_l1 = ((out.joint_origin.clone() - batch.params.origin.clone()).abs() * rev.clone()).sum()
        / rev.sum().add_scalar(1e-6);
    let axis_l1 = joint_axis_l1(out.joint_axis_raw.clone(), batch.params.axis.clone());
    let joint_params = origin_l1 + axis_l1;
    let size = match &out.size {
        Some(pred) => (pred.packed.clone() - batch.size.clone()).abs().mean(),
        None => Tensor::<1>::zeros([1], &batch.size.device()),
    };

    // KL(N(mu, sigma^2) || N(0, s^2)) per dimension.
    let s2 = s.prior_std * s.prior_std;
    let kl_dim = (out.logvar.clone().neg().add_scalar(s2.ln()).mul_scalar(0.5)
        + (out.logvar.clone().exp() + out.mu.clone().powi_scalar(2)).div_scalar(2.0 * s2))
    .sub_scalar(0.5)
    .mean_dim(0);
    let kl = kl_dim.clone().sum();
    let kl_objective = if s.free_bits > 0.0 { kl_dim.clamp_min(s.free_bits).sum() } else { kl.clone() };
    let beta = s.beta_at(step);

    let total = sdf.clone().mul_scalar(s.lambda_sdf)
        + seg.clone().mul_scalar(s.lambda_seg)
        + joint_state.clone().mul_scalar(s.lambda_joint_state)
        + joint_params.clone().mul_scalar(s.lambda_joint_params)
        + size.clone().mul_scalar(s.lambda_size)
        + kl_objective.clone().mul_scalar(beta);

    let mu_var = out.mu.clone().detach().var_bias(0);
    let mu_std = mu_var.clone().sqrt().mean();
    let active = mu_var.greater_elem(0.01 * s2).float().sum();
    let sigma_mean = out.logvar.clone().detach().mul_scalar(0.5).exp().mean();
    let all = Tensor::cat(
        vec![total.clone(), sdf, seg, joint_state, joint_params, kl, kl_objective, mu_std, sigma_mean, active, size],
        0,
    )
    .detach();
    let v: Vec<f32> = all.try_into_vec_as().unwrap_or_else(|_| vec![f32::NAN; 11]);
    let at = |i: usize| v.get(i).copied().unwrap_or(f32::NAN);
    let terms = VaeTerms {
        total: at(0),
        sdf: at(1),
        seg: at(2),
        joint_state: at(3),
        joint_params: at(4),
        kl: at(5),
        kl_objective: at(6),
        beta,
        mu_std: at(7),
        sigma_mean: at(8),
        active_dims: at(9),
        size: at(10),
    };
    (total, terms)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_query_toward_the_other_sign_weighs_more_than_one_beyond_its_truth() {
        let device = Device::flex();
        let t = |v: Vec<f32>| Tensor::<3>::from_data(TensorData::new(v, [1, 2, 3]), &device);
        let gt = t(vec![0.05, 0.05, 0.05, -0.05, -0.05, -0.05]);
        // Toward zero, beyond, on the truth; the same on the inside.
        let pred = t(vec![0.01, 0.08, 0.05, -0.01, -0.08, -0.05]);
        let w = hard_sample_weight(pred, gt, 0.5);
        assert_eq!(w.dims(), [1, 2, 3]);
        assert_eq!(w.try_into_vec_as::<f32>().unwrap(), vec![1.5, 0.5, 1.0, 1.5, 0.5, 1.0]);
    }

    #[test]
    fn the_hard_sample_lambda_ramps_linearly_then_holds() {
        let mut s = LossSettings {
            lambda_sdf: 1.0,
            lambda_seg: 0.1,
            lambda_joint_state: 0.1,
            lambda_joint_params: 0.1,
            beta: 1e-5,
            prior_std: 0.25,
            kl_warmup_steps: 0,
            free_bits: 0.0,
            sdf_clamp: 0.1,
            sign_weight: 1.0,
            sdf_clamp_mode: SdfClampMode::Deepsdf,
            lambda_size: 1.0,
            hard_sample_weight: 0.0,
            hard_sample_ramp_steps: 0,
        };
        assert_eq!(s.hard_sample_lambda_at(0), 0.0, "off");
        s.hard_sample_weight = 0.5;
        assert_eq!(s.hard_sample_lambda_at(7), 0.5, "no ramp: at once");
        s.hard_sample_ramp_steps = 100;
        assert!((s.hard_sample_lambda_at(49) - 0.25).abs() < 1e-6);
        assert_eq!(s.hard_sample_lambda_at(99), 0.5);
        assert_eq!(s.hard_sample_lambda_at(5000), 0.5);
    }
}
