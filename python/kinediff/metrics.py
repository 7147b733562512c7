"""Evaluation figures on NumPy point sets, computed by the same Rust code as ``kinediff eval``."""

from typing import NamedTuple

import numpy.typing as npt

from ._kinediff import chamfer as _chamfer


class Chamfer(NamedTuple):
    """Both Chamfer conventions of one pair of point sets (docs/design.md "Metrics")."""

    l1: float
    """CD-L1, the paper's text: the mean of the two directional mean Euclidean nearest-neighbour distances."""
    l2: float
    """CD-L2, A-SDF's code: the sum of the two directional mean squared nearest-neighbour distances."""


def chamfer(a: npt.ArrayLike, b: npt.ArrayLike, *, unit_sphere: bool = True) -> Chamfer:
    """Chamfer distance between the point sets ``a`` (prediction) and ``b`` (ground truth).

    a, b: (N, 3) and (M, 3) float arrays, in one frame and unit (e.g. camera-frame metres).
    unit_sphere: True (default) reports them as ``kinediff eval`` does: both sets mapped by the
        ground truth ``b``'s unit-sphere transform (centre of its bounding box, scaled so its
        farthest point is at 1), and the distances multiplied by 1000. False: the raw distances
        in the input's unit (l1 in metres, l2 in square metres for metre inputs).

    Returns ``Chamfer(l1, l2)``. Raises :class:`kinediff.InputError` for an empty set, a
    non-finite point or a wrong shape.
    """
    l1, l2 = _chamfer(a, b, unit_sphere)
    return Chamfer(l1, l2)


__all__ = ["Chamfer", "chamfer"]
