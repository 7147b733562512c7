//! Differentiable mapping of query points into every part's own rest frame (the kinematics
//! constraint of the articulation decoder).
//!
//! A part's motion is its parent's motion composed with its own joint, `M_c = M_p J_c`
//! (docs/design.md "Conventions": revolute `J = Tr(l) Rot(d, theta) Tr(-l)`, prismatic `J = Tr(theta d)`), so a
//! query `x` of the articulated object sits in the child's rest frame at
//! `M_c^{-1} x = J_c^{-1}(M_p^{-1} x)`: the inverse joint applied to the parent's rest-frame
//! point. Everything is in the normalised canonical frame (canonical metres / scale): origins
//! and prismatic states are divided by the scale, angles are unchanged.

use crate::error::{ModelError, Result};
use crate::nn::kinematics::Kinematics;
use burn::prelude::*;
use kinediff_geom::{JointKind, KinematicTree};

/// Joint parameters of a batch in the normalised canonical frame.
#[derive(Clone, Debug)]
pub struct JointParams {
    /// Points on the axes `l / scale`, `[B, J, 3]` (ignored for prismatic joints).
    pub origin: Tensor<3>,
    /// Axis directions `d`, `[B, J, 3]` (normalised inside the mapping).
    pub axis: Tensor<3>,
    /// Joint states, `[B, J]`: radians (revolute) or metres / scale (prismatic).
    pub state: Tensor<2>,
}

impl JointParams {
    /// Parameters of `trees[b]` at states `q[b]` (radians / metres), normalised by `scale`.
    ///
    /// # Shapes
    ///
    /// - trees: `batch` trees of `n_joints` joints each; q: `batch` vectors of `n_joints` states
    /// - output: origin and axis `[batch, n_joints, 3]`, state `[batch, n_joints]`
    pub fn from_trees(trees: &[&KinematicTree], q: &[Vec<f32>], scale: f32, device: &Device) -> Result<Self> {
        let b = trees.len();
        if b == 0 || q.len() != b {
            return Err(ModelError::Invalid(format!("{} trees but {} joint-state vectors", b, q.len())));
        }
        let nj = trees[0].joints.len();
        let (mut origin, mut axis, mut state) = (Vec::new(), Vec::new(), Vec::new());
        for (t, qs) in trees.iter().zip(q) {
            if t.joints.len() != nj || qs.len() != nj {
                return Err(ModelError::Invalid(format!(
                    "expected {nj} joints, got a tree with {} and {} states",
                    t.joints.len(),
                    qs.len()
                )));
            }
            for (j, &v) in t.joints.iter().zip(qs) {
                origin.extend_from_slice(&(j.origin / scale).to_array());
                axis.extend_from_slice(&j.axis.to_array());
                state.push(match j.kind {
                    JointKind::Revolute => v,
                    JointKind::Prismatic => v / scale,
                });
            }
        }
        Ok(Self {
            origin: Tensor::from_data(TensorData::new(origin, [b, nj, 3]), device),
            axis: Tensor::from_data(TensorData::new(axis, [b, nj, 3]), device),
            state: Tensor::from_data(TensorData::new(state, [b, nj]), device),
        })
    }
}

/// Query points `[B, Q, 3]` of the articulated object -> the same points in each part's rest
/// frame, one `[B, Q, 3]` tensor per part (part 0, the base, is the identity).
///
/// # Shapes
///
/// - queries: `[batch, n_queries, 3]`
/// - params: origin and axis `[batch, n_joints, 3]`, state `[batch, n_joints]`
/// - output: `n_parts` tensors `[batch, n_queries, 3]`, in part order
pub fn part_frames(queries: Tensor<3>, params: &JointParams, kin: &Kinematics) -> Vec<Tensor<3>> {
    let [b, q, _] = queries.dims();
    let mut frames: Vec<Option<Tensor<3>>> = vec![None; kin.n_parts];
    frames[0] = Some(queries.clone());
    for (j, slot) in kin.joints.iter().enumerate() {
        let x = frames[slot.parent].clone().unwrap_or_else(|| queries.clone());
        let d = params.axis.clone().narrow(1, j, 1);
        let d = d.clone() / d.powi_scalar(2).sum_dim(2).add_scalar(1e-12).sqrt();
        let d = d.expand([b, q, 3]);
        let theta = params.state.clone().narrow(1, j, 1).reshape([b, 1, 1]);
        let child = match slot.kind {
            JointKind::Revolute => {
                let l = params.origin.clone().narrow(1, j, 1).expand([b, q, 3]);
                let y = x - l.clone();
                let (cos, sin) = (theta.clone().cos().expand([b, q, 3]), theta.sin().expand([b, q, 3]));
                // Rot(d, -theta) y = y cos - (d x y) sin + d (d . y)(1 - cos)
                let dot = (d.clone() * y.clone()).sum_dim(2).expand([b, q, 3]);
                let cross = d.clone().cross(y.clone(), 2);
                let one_minus_cos = cos.clone().neg().add_scalar(1.0);
                y * cos - cross * sin + d * dot * one_minus_cos + l
            }
            JointKind::Prismatic => x - d * theta.expand([b, q, 3]),
        };
        frames[slot.child] = Some(child);
    }
    frames.into_iter().map(|f| f.unwrap_or_else(|| queries.clone())).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::nn::kinematics::JointSlot;

    #[test]
    fn part_frames_gives_one_rest_frame_cloud_per_part() {
        let device = Device::flex();
        let kin = Kinematics {
            n_parts: 3,
            joints: vec![
                JointSlot { name: "hinge".into(), kind: JointKind::Revolute, parent: 0, child: 1, limits: [0.0, 2.0] },
                JointSlot { name: "slide".into(), kind: JointKind::Prismatic, parent: 0, child: 2, limits: [0.0, 1.0] },
            ],
        };
        let (b, q) = (2, 3);
        // Revolute about z (given unnormalised) through the origin by 90 degrees; prismatic along x by 0.5.
        let per_item = |v: [f32; 6]| -> Vec<f32> { (0..b).flat_map(|_| v).collect() };
        let params = JointParams {
            origin: Tensor::from_data(TensorData::new(per_item([0.0; 6]), [b, 2, 3]), &device),
            axis: Tensor::from_data(TensorData::new(per_item([0.0, 0.0, 2.0, 1.0, 0.0, 0.0]), [b, 2, 3]), &device),
            state: Tensor::from_data(
                TensorData::new((0..b).flat_map(|_| [std::f32::consts::FRAC_PI_2, 0.5]).collect::<Vec<f32>>(), [b, 2]),
                &device,
            ),
        };
        let queries = Tensor::<3>::from_data(
            TensorData::new((0..b * q).flat_map(|_| [1.0f32, 0.0, 0.0]).collect::<Vec<f32>>(), [b, q, 3]),
            &device,
        );
        let frames = part_frames(queries, &params, &kin);
        assert_eq!(frames.len(), 3);
        let want = [[1.0f32, 0.0, 0.0], [0.0, -1.0, 0.0], [0.5, 0.0, 0.0]];
        for (f, w) in frames.into_iter().zip(want) {
            assert_eq!(f.dims(), [b, q, 3]);
            let v: Vec<f32> = f.try_into_vec_as().unwrap();
            for p in v.chunks(3) {
                assert!(p.iter().zip(w).all(|(x, y)| (x - y).abs() < 1e-5), "{p:?} against {w:?}");
            }
        }
    }
}
