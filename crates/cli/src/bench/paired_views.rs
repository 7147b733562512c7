//! Two end-to-end evaluations compared view by view: the mean of the per-view differences and its
//! standard error, so that a gap between two methods can be read against the spread of the views.

use kinediff_recon::eval_recon::EvalReconReport;
use std::collections::HashMap;

/// `a − b` over views that both reconstructed (CD-w L2, x1000).
#[derive(Debug, PartialEq)]
pub struct PairedDifference {
    /// Views paired (both meshes non-empty).
    pub views: usize,
    /// Mean of `a − b`.
    pub mean: f64,
    /// Standard error of that mean (sample standard deviation / sqrt(views)); `None` under 2 views.
    pub standard_error: Option<f64>,
    /// Views where `a` is lower (better) than `b`.
    pub a_better: usize,
}

impl PairedDifference {
    /// The statistics of `(a, b)` pairs; `None` when there are none.
    pub fn of(pairs: &[(f64, f64)]) -> Option<Self> {
        let n = pairs.len();
        if n == 0 {
            return None;
        }
        let d: Vec<f64> = pairs.iter().map(|(a, b)| a - b).collect();
        let mean = d.iter().sum::<f64>() / n as f64;
        let standard_error = (n > 1).then(|| (d.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64 / n as f64).sqrt());
        Some(Self { views: n, mean, standard_error, a_better: d.iter().filter(|x| **x < 0.0).count() })
    }

    /// `a`'s and `b`'s CD-w L2 after `round` rounds, paired by view id.
    pub fn cd_w_l2(a: &EvalReconReport, b: &EvalReconReport, round: usize) -> Option<Self> {
        let at = |r: &EvalReconReport| -> HashMap<String, f64> {
            r.per_view.iter().filter_map(|v| Some((v.id.clone(), v.rounds.iter().find(|e| e.round == round)?.cd_w?.l2))).collect()
        };
        let (a, b) = (at(a), at(b));
        let mut pairs: Vec<(String, (f64, f64))> = a.into_iter().filter_map(|(id, x)| Some((id.clone(), (x, *b.get(&id)?)))).collect();
        // Sum in view order, so that the figures do not depend on the map's order.
        pairs.sort_by(|x, y| x.0.cmp(&y.0));
        Self::of(&pairs.into_iter().map(|(_, p)| p).collect::<Vec<_>>())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Differences 1, 3, -1: mean 1, sample sd 2, standard error 2 / sqrt(3); one view favours `a`.
    #[test]
    fn mean_standard_error_and_count_of_the_differences() {
        let p = PairedDifference::of(&[(2.0, 1.0), (4.0, 1.0), (0.0, 1.0)]).unwrap();
        assert_eq!((p.views, p.a_better), (3, 1));
        assert!((p.mean - 1.0).abs() < 1e-12);
        assert!((p.standard_error.unwrap() - 2.0 / 3f64.sqrt()).abs() < 1e-12);
        assert_eq!(PairedDifference::of(&[(1.0, 2.0)]).unwrap().standard_error, None);
        assert_eq!(PairedDifference::of(&[]), None);
    }
}
