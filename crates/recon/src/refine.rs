//! Joint-centric refinement (the paper's "Iterative Optimization via Joint Centric Chamfer
//! Alignment", step 1): the base pose and the joint states are moved to fit the observed points
//! to the decoded surface, with every child part placed by the kinematic chain.
//!
//! The objective is the observed-to-surface half of the per-part Chamfer distance, measured
//! through the decoded SDF: an observed point `o` in the camera goes into the canonical frame
//! by the base pose, `x = T_base^-1 o`, and its distance to part `k`'s surface is `|f_k(x, q)|`,
//! `k` the segmentation head's label there (the argmin of the part SDFs). The decoder places
//! each child part by its joint at state `q`, so a joint change moves exactly that part's
//! surface and the chain holds by construction. The objective is `sum_k mean_{o in O_k} f^2`
//! (m^2), residuals beyond `outlier_m` are truncated. Why not a Chamfer against the mesh: one
//! view shows one side, and the mesh-to-points half pulls hidden surfaces toward the camera
//! (docs/design.md "Models"); the SDF half needs no mesh, so a round costs decoder calls, not a
//! meshing.
//!
//! The minimiser is damped Gauss-Newton (Levenberg-Marquardt) on the gradient of that sum:
//! a handful of parameters (6 pose + one per joint) and residuals that are nearly linear in
//! them near the estimate, where it converges in a few steps that plain gradient descent takes
//! hundreds for. Steps that do not lower the objective are refused, so it never rises.
//! Gradients are forward differences of the decoded field (the decoder on the inference
//! device has no autodiff graph).

use crate::error::{ReconError, Result};
use glam::{Mat3, Vec3};
use kinediff_geom::Pose;
use kinediff_model::Kinematics;
use serde::{Deserialize, Serialize};

/// A shape whose part SDFs can be evaluated at any joint state (canonical metres).
pub trait ArticulatedField {
    /// Number of parts K.
    fn n_parts(&self) -> usize;
    /// Object SDF (metres) and argmin part label at canonical points `x` (metres), state `q`.
    fn sdf_labels(&self, q: &[f32], x: &[Vec3]) -> Result<(Vec<f32>, Vec<u32>)>;
    /// Part `k`'s SDF (metres) at `x`, state `q`.
    fn part_sdf(&self, q: &[f32], x: &[Vec3], k: usize) -> Result<Vec<f32>>;
}

/// Settings of one refinement (one round's pose step).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RefineConfig {
    /// Observed points used (a fixed subsample).
    pub points: usize,
    /// Gauss-Newton iterations per round.
    pub iterations: usize,
    /// Residuals beyond this distance (metres) count as this distance and get no gradient.
    pub outlier_m: f32,
    /// Finite-difference step in space (metres).
    pub step_m: f32,
    /// Finite-difference step of revolute joints (radians); prismatic ones use `step_m`.
    pub step_rad: f32,
    /// Initial Levenberg-Marquardt damping (relative to the diagonal).
    pub damping: f32,
    /// Refine the joint states as well as the base pose.
    pub joints: bool,
    /// A trust region: the refined base rotation stays within this angle (degrees) of the pose
    /// the rounds started from (the pose module's estimate); a step beyond it is shortened back
    /// into it, or refused. `None`
    /// (the default): unbounded. Where the decoded shape is wrong (the drawer's cabinet), the fit
    /// turns a right pose to suit it (docs/history/results-2026.md, "A trust region for the
    /// refinement").
    pub max_rotation_deg: Option<f32>,
}

impl Default for RefineConfig {
    fn default() -> Self {
        Self { points: 512, iterations: 6, outlier_m: 0.05, step_m: 1e-3, step_rad: 1e-2, damping: 1e-3, joints: true, max_rotation_deg: None }
    }
}

impl RefineConfig {
    /// Refuses unusable numbers.
    pub fn validate(&self) -> Result<()> {
        let ok = self.points > 0
            && self.outlier_m > 0.0
            && self.step_m > 0.0
            && self.step_rad > 0.0
            && self.damping >= 0.0
            && self.max_rotation_deg.is_none_or(|m| m.is_finite() && m >= 0.0)
            && [self.outlier_m, self.step_m, self.step_rad, self.damping].iter().all(|v| v.is_finite());
        if ok { Ok(()) } else { Err(ReconError::Invalid(format!("unusable refinement settings {self:?}"))) }
    }
}

/// One refinement's outcome.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Refined {
    /// Refined base pose (canonical -> camera).
    pub base: Pose,
    /// Refined joint states.
    pub q: Vec<f32>,
    /// Objective before (m^2).
    pub objective_before: f32,
    /// Objective after (m^2); never above `objective_before`.
    pub objective: f32,
    /// Accepted steps.
    pub accepted: usize,
    /// Field evaluations (points x parts decoded).
    pub evaluations: usize,
}

/// The objective and its per-point pieces at one state.
struct Fit {
    objective: f32,
    x: Vec<Vec3>,
    f: Vec<f32>,
    labels: Vec<u32>,
    /// Per-point weight `1 / (|O_k|)`, 0 for truncated points.
    w: Vec<f32>,
}

/// The per-part observed-to-surface objective of `points` (camera) at `(base, q)` (m^2).
pub fn objective(field: &dyn ArticulatedField, points: &[Vec3], base: &Pose, q: &[f32], outlier_m: f32) -> Result<f32> {
    Ok(fit(field, points, base, q, outlier_m)?.objective)
}

fn fit(field: &dyn ArticulatedField, points: &[Vec3], base: &Pose, q: &[f32], outlier_m: f32) -> Result<Fit> {
    let inv = base.inverse();
    let x: Vec<Vec3> = points.iter().map(|p| inv.apply(*p)).collect();
    let (f, labels) = field.sdf_labels(q, &x)?;
    let k = field.n_parts();
    let mut count = vec![0usize; k];
    for &l in &labels {
        count[l as usize] += 1;
    }
    let mut per_part = vec![0f64; k];
    let mut w = vec![0f32; x.len()];
    for i in 0..x.len() {
        let l = labels[i] as usize;
        let r = f[i].abs().min(outlier_m);
        per_part[l] += (r * r) as f64 / count[l] as f64;
        if f[i].abs() < outlier_m {
            w[i] = 1.0 / count[l] as f32;
        }
    }
    Ok(Fit { objective: per_part.iter().sum::<f64>() as f32, x, f, labels, w })
}

/// The base pose moved by `delta = [w (3), v (3)]` in its own (canonical) frame:
/// `R' = R exp([w]x)`, `t' = t + R v`.
fn moved(base: &Pose, delta: &[f32]) -> Pose {
    let w = Vec3::new(delta[0], delta[1], delta[2]);
    let v = Vec3::new(delta[3], delta[4], delta[5]);
    let r = if w.length() > 0.0 { Mat3::from_axis_angle(w.normalize(), w.length()) } else { Mat3::IDENTITY };
    Pose::new(base.rot * r, base.trans + base.rot * v)
}

/// Refines `(base, q)` against `field` for the camera-frame `points` (already subsampled).
/// `kinematics` gives the joint kinds and limits; the states stay within the limits, and the
/// rotation within `cfg.max_rotation_deg` of `anchor`'s.
pub fn refine(
    field: &dyn ArticulatedField,
    kinematics: &Kinematics,
    points: &[Vec3],
    base: Pose,
    q: &[f32],
    anchor: &Pose,
    cfg: &RefineConfig,
) -> Result<Refined> {
    cfg.validate()?;
    if points.is_empty() {
        return Err(ReconError::Invalid("refinement needs observed points".into()));
    }
    let nj = if cfg.joints { q.len() } else { 0 };
    let np = 6 + nj;
    let n = points.len();
    let parts = field.n_parts();
    let mut evaluations = 0;
    let mut cur = fit(field, points, &base, q, cfg.outlier_m)?;
    evaluations += n * parts;
    let before = cur.objective;
    let (mut base, mut q) = (base, q.to_vec());
    let mut lambda = cfg.damping;
    let mut accepted = 0;
    for _ in 0..cfg.iterations {
        // Jacobian rows: d f_i / d [w, v, q].
        let mut jac = vec![0f32; n * np];
        for k in 0..parts {
            let idx: Vec<usize> = (0..n).filter(|&i| cur.labels[i] as usize == k && cur.w[i] > 0.0).collect();
            if idx.is_empty() {
                continue;
            }
            let xs: Vec<Vec3> = idx.iter().map(|&i| cur.x[i]).collect();
            let f0: Vec<f32> = idx.iter().map(|&i| cur.f[i]).collect();
            let mut grad = vec![Vec3::ZERO; idx.len()];
            for a in 0..3 {
                let mut e = Vec3::ZERO;
                e[a] = cfg.step_m;
                let shifted: Vec<Vec3> = xs.iter().map(|x| *x + e).collect();
                let fa = field.part_sdf(&q, &shifted, k)?;
                evaluations += xs.len();
                for (g, (fa, f0)) in grad.iter_mut().zip(fa.iter().zip(&f0)) {
                    g[a] = (fa - f0) / cfg.step_m;
                }
            }
            for (m, &i) in idx.iter().enumerate() {
                let (g, x) = (grad[m], xs[m]);
                let dw = g.cross(x);
                let row = &mut jac[i * np..(i + 1) * np];
                row[..3].copy_from_slice(&dw.to_array());
                row[3..6].copy_from_slice(&(-g).to_array());
            }
            for j in 0..nj {
                let h = match kinematics.joints[j].kind {
                    kinediff_geom::JointKind::Revolute => cfg.step_rad,
                    kinediff_geom::JointKind::Prismatic => cfg.step_m,
                };
                let lim = kinematics.joints[j].limits;
                // Step away from the nearer limit so the probe stays inside.
                let h = if q[j] + h > lim[1] { -h } else { h };
                let mut qh = q.clone();
                qh[j] += h;
                let fq = field.part_sdf(&qh, &xs, k)?;
                evaluations += xs.len();
                for (m, &i) in idx.iter().enumerate() {
                    jac[i * np + 6 + j] = (fq[m] - f0[m]) / h;
                }
            }
        }
        // Normal equations of sum_i w_i (f_i + J_i d)^2.
        let mut a = vec![0f64; np * np];
        let mut b = vec![0f64; np];
        for i in 0..n {
            let wi = cur.w[i] as f64;
            if wi == 0.0 {
                continue;
            }
            let row = &jac[i * np..(i + 1) * np];
            for r in 0..np {
                b[r] += wi * row[r] as f64 * cur.f[i] as f64;
                for c in 0..np {
                    a[r * np + c] += wi * row[r] as f64 * row[c] as f64;
                }
            }
        }
        let mut improved = false;
        for _ in 0..4 {
            let mut damped = a.clone();
            for r in 0..np {
                damped[r * np + r] += lambda as f64 * a[r * np + r] + 1e-12;
            }
            let Some(step) = solve(&mut damped, &b.iter().map(|v| -v).collect::<Vec<_>>(), np) else {
                lambda = lambda.max(1e-3) * 10.0;
                continue;
            };
            let mut step: Vec<f32> = step.iter().map(|v| *v as f32).collect();
            let mut nb = moved(&base, &step[..6]);
            if let Some(m) = cfg.max_rotation_deg {
                // Outside the trust region: halve the step back toward the current pose, which
                // is inside; refused if 12 halvings do not get there (it sits on the boundary).
                let outside = |p: &Pose| p.rotation_angle_to(anchor).to_degrees() > m;
                for _ in 0..12 {
                    if !outside(&nb) {
                        break;
                    }
                    step.iter_mut().for_each(|v| *v *= 0.5);
                    nb = moved(&base, &step[..6]);
                }
                if outside(&nb) {
                    lambda = lambda.max(1e-3) * 10.0;
                    continue;
                }
            }
            let mut nq = q.clone();
            for j in 0..nj {
                let lim = kinematics.joints[j].limits;
                nq[j] = (q[j] + step[6 + j]).clamp(lim[0], lim[1]);
            }
            let trial = fit(field, points, &nb, &nq, cfg.outlier_m)?;
            evaluations += n * parts;
            if trial.objective < cur.objective {
                (base, q, cur) = (nb, nq, trial);
                lambda = (lambda / 3.0).max(1e-6);
                accepted += 1;
                improved = true;
                break;
            }
            lambda = lambda.max(1e-3) * 10.0;
        }
        if !improved {
            break;
        }
    }
    Ok(Refined { base, q, objective_before: before, objective: cur.objective, accepted, evaluations })
}

/// Solves the small dense system `a x = b` (`n x n`, row-major) by Gaussian elimination with
/// partial pivoting; `None` when singular. Hand-written: a 6-10 unknown solve does not warrant
/// a linear-algebra dependency.
fn solve(a: &mut [f64], b: &[f64], n: usize) -> Option<Vec<f64>> {
    let mut x = b.to_vec();
    for c in 0..n {
        let p = (c..n).max_by(|&i, &j| a[i * n + c].abs().total_cmp(&a[j * n + c].abs()))?;
        if a[p * n + c].abs() < 1e-18 {
            return None;
        }
        if p != c {
            for k in 0..n {
                a.swap(p * n + k, c * n + k);
            }
            x.swap(p, c);
        }
        for r in c + 1..n {
            let m = a[r * n + c] / a[c * n + c];
            for k in c..n {
                a[r * n + k] -= m * a[c * n + k];
            }
            x[r] -= m * x[c];
        }
    }
    for c in (0..n).rev() {
        let s: f64 = (c + 1..n).map(|k| a[c * n + k] * x[k]).sum();
        x[c] = (x[c] - s) / a[c * n + c];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}

#[cfg(test)]
mod tests {
    use super::*;
    use kinediff_geom::{Joint, JointKind, KinematicTree};

    /// A box base with a box lid hinged at its back edge (x axis through (0, 0.01, -0.1)).
    struct Hinged {
        tree: KinematicTree,
    }

    fn box_sdf(p: Vec3, half: Vec3) -> f32 {
        let d = p.abs() - half;
        d.max(Vec3::ZERO).length() + d.x.max(d.y).max(d.z).min(0.0)
    }

    impl Hinged {
        fn new() -> Self {
            let j = Joint {
                name: "hinge".into(),
                kind: JointKind::Revolute,
                parent: 0,
                child: 1,
                axis: Vec3::X,
                origin: Vec3::new(0.0, 0.01, -0.1),
                limits: [0.0, 2.5],
            };
            Self { tree: KinematicTree::new(2, vec![j]).unwrap() }
        }
        fn part(&self, q: &[f32], p: Vec3, k: usize) -> f32 {
            if k == 0 {
                return box_sdf(p - Vec3::new(0.0, 0.0, 0.0), Vec3::new(0.15, 0.01, 0.1));
            }
            // Lid at rest lies along -z from the hinge... rotate p back into the lid's rest frame.
            let m = self.tree.part_motions_unchecked(q)[1].inverse();
            box_sdf(m.apply(p) - Vec3::new(0.0, 0.03, -0.1), Vec3::new(0.14, 0.004, 0.09))
        }
    }

    impl ArticulatedField for Hinged {
        fn n_parts(&self) -> usize {
            2
        }
        fn sdf_labels(&self, q: &[f32], x: &[Vec3]) -> Result<(Vec<f32>, Vec<u32>)> {
            Ok(x.iter()
                .map(|p| {
                    let (a, b) = (self.part(q, *p, 0), self.part(q, *p, 1));
                    if a <= b { (a, 0) } else { (b, 1) }
                })
                .unzip())
        }
        fn part_sdf(&self, q: &[f32], x: &[Vec3], k: usize) -> Result<Vec<f32>> {
            Ok(x.iter().map(|p| self.part(q, *p, k)).collect())
        }
    }

    /// Points on the object's surface at state `q` seen through `base` (camera frame): a
    /// projection of a grid onto the zero level set by a few Newton steps.
    fn surface_points(field: &Hinged, q: &[f32], base: &Pose) -> Vec<Vec3> {
        let mut pts = Vec::new();
        for i in 0..12 {
            for j in 0..12 {
                for l in 0..4 {
                    let mut p = Vec3::new(-0.16 + 0.32 * i as f32 / 11.0, -0.02 + 0.2 * l as f32 / 3.0, -0.2 + 0.32 * j as f32 / 11.0);
                    for _ in 0..20 {
                        let (f, _) = field.sdf_labels(q, &[p]).unwrap();
                        let h = 1e-4;
                        let g = Vec3::new(
                            field.sdf_labels(q, &[p + Vec3::X * h]).unwrap().0[0] - f[0],
                            field.sdf_labels(q, &[p + Vec3::Y * h]).unwrap().0[0] - f[0],
                            field.sdf_labels(q, &[p + Vec3::Z * h]).unwrap().0[0] - f[0],
                        ) / h;
                        p -= g.normalize_or_zero() * f[0];
                    }
                    if field.sdf_labels(q, &[p]).unwrap().0[0].abs() < 1e-4 {
                        pts.push(base.apply(p));
                    }
                }
            }
        }
        pts
    }

    #[test]
    fn refinement_recovers_a_perturbed_pose_and_joint_state() {
        let field = Hinged::new();
        let kin = Kinematics::from_tree(&field.tree);
        let truth = Pose::new(Mat3::from_rotation_y(0.4) * Mat3::from_rotation_x(-0.3), Vec3::new(0.05, -0.02, 0.8));
        let q_true = [1.2f32];
        let pts = surface_points(&field, &q_true, &truth);
        assert!(pts.len() > 200, "{} surface points", pts.len());
        let start = moved(&truth, &[0.06, -0.04, 0.05, 0.01, -0.008, 0.012]);
        let q0 = [1.05f32];
        let cfg = RefineConfig { iterations: 20, ..Default::default() };
        let r = refine(&field, &kin, &pts, start, &q0, &start, &cfg).unwrap();
        let rot_err = r.base.rotation_angle_to(&truth).to_degrees();
        let trans_err = (r.base.trans - truth.trans).length();
        assert!(r.objective < r.objective_before * 1e-2, "objective {} -> {}", r.objective_before, r.objective);
        assert!(rot_err < 0.5, "rotation error {rot_err} deg (start {})", start.rotation_angle_to(&truth).to_degrees());
        assert!(trans_err < 2e-3, "translation error {trans_err} m");
        assert!((r.q[0] - q_true[0]).abs() < 0.02, "joint state {} vs {}", r.q[0], q_true[0]);
    }

    #[test]
    fn refinement_never_raises_the_objective_and_keeps_limits() {
        let field = Hinged::new();
        let kin = Kinematics::from_tree(&field.tree);
        let truth = Pose::from_translation(Vec3::new(0.0, 0.0, 0.7));
        let pts = surface_points(&field, &[2.5], &truth);
        // Started far away (outside the outlier distance for most points): no step may raise it.
        let start = moved(&truth, &[0.9, 0.3, -0.5, 0.08, 0.05, 0.1]);
        let r = refine(&field, &kin, &pts, start, &[2.4], &start, &RefineConfig::default()).unwrap();
        assert!(r.objective <= r.objective_before);
        assert!(r.q[0] <= 2.5 && r.q[0] >= 0.0);
        assert!(refine(&field, &kin, &[], start, &[2.4], &start, &RefineConfig::default()).is_err());
        let bad = RefineConfig { outlier_m: f32::NAN, ..Default::default() };
        assert!(refine(&field, &kin, &pts, start, &[2.4], &start, &bad).is_err());
    }

    #[test]
    fn the_trust_region_holds_the_rotation_near_the_anchor() {
        let field = Hinged::new();
        let kin = Kinematics::from_tree(&field.tree);
        let truth = Pose::new(Mat3::from_rotation_y(0.4), Vec3::new(0.0, 0.0, 0.8));
        let pts = surface_points(&field, &[1.2], &truth);
        // 7.3 degrees off the truth; a 2-degree region stops the fit short of it.
        let start = moved(&truth, &[0.1, -0.05, 0.06, 0.0, 0.0, 0.0]);
        let cfg = RefineConfig { iterations: 20, max_rotation_deg: Some(2.0), ..Default::default() };
        let bounded = refine(&field, &kin, &pts, start, &[1.2], &start, &cfg).unwrap();
        let moved_deg = bounded.base.rotation_angle_to(&start).to_degrees();
        assert!(moved_deg <= 2.0 + 1e-3, "moved {moved_deg} deg");
        assert!(bounded.objective < bounded.objective_before, "it still fits within the region");
        let free = refine(&field, &kin, &pts, start, &[1.2], &start, &RefineConfig { max_rotation_deg: None, ..cfg.clone() }).unwrap();
        assert!(free.base.rotation_angle_to(&truth).to_degrees() < 0.5);
        assert!(free.objective < bounded.objective);
        let bad = RefineConfig { max_rotation_deg: Some(-1.0), ..Default::default() };
        assert!(bad.validate().is_err());
    }

    #[test]
    fn small_dense_solve() {
        let mut a = vec![4.0, 1.0, 0.0, 1.0, 3.0, 1.0, 0.0, 1.0, 2.0];
        let x = solve(&mut a, &[1.0, 2.0, 3.0], 3).unwrap();
        let a0 = [4.0, 1.0, 0.0, 1.0, 3.0, 1.0, 0.0, 1.0, 2.0];
        for r in 0..3 {
            let s: f64 = (0..3).map(|c| a0[r * 3 + c] * x[c]).sum();
            assert!((s - [1.0, 2.0, 3.0][r]).abs() < 1e-12);
        }
        assert!(solve(&mut [1.0, 2.0, 2.0, 4.0], &[1.0, 1.0], 2).is_none());
    }
}
