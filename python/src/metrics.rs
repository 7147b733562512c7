//! `kinediff.metrics`: the evaluation's figures on NumPy point sets.

use crate::arrays::points;
use crate::errors::geom_err;
use kinediff_geom::chamfer::{UnitSphereNormalizer, chamfer_both};
use pyo3::prelude::*;

/// Both Chamfer conventions `(l1, l2)` of `a` against `b` (the native half of
/// kinediff.metrics.chamfer): raw, or x1000 in `b`'s unit sphere as the evaluations report them.
#[pyfunction]
#[pyo3(signature = (a, b, unit_sphere))]
pub fn chamfer(py: Python<'_>, a: &Bound<'_, PyAny>, b: &Bound<'_, PyAny>, unit_sphere: bool) -> PyResult<(f64, f64)> {
    let (a, b) = (points(a, "a")?, points(b, "b")?);
    py.detach(|| {
        if unit_sphere {
            let n = UnitSphereNormalizer::from_points(&b)?;
            let c = chamfer_both(&n.apply(&a), &n.apply(&b))?;
            Ok((c.l1 * 1000.0, c.l2 * 1000.0))
        } else {
            chamfer_both(&a, &b).map(|c| (c.l1, c.l2))
        }
    })
    .map_err(geom_err)
}
