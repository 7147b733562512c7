"""Synthetic datasets (as ``kinediff data generate`` writes them) and their files as arrays.

A dataset folder holds ``manifest.json``, ``objects/``, ``samples/iNNNN_sMM.*`` (per instance
and joint state: SDF samples, the complete surface) and ``views/iNNNN_sMM_vKK.*`` (per single
depth view: points, depth and label images, ground truth). Formats, frames and units:
docs/data-format.md. The same seed gives a byte-identical dataset.
"""

import os
import sys
from typing import Any, Callable, Dict, Optional, Sequence, Union

import numpy as np

from . import _kinediff
from .errors import InputError

PathLike = Union[str, "os.PathLike[str]"]


def _bar(category: str) -> Callable[[int, int], None]:
    """Progress on stderr: one line redrawn on a terminal, a line per tenth of the jobs in a log."""
    tty = sys.stderr.isatty()
    shown = [-1]

    def show(done: int, total: int) -> None:
        tenth = done * 10 // max(total, 1)
        if not tty and tenth == shown[0]:
            return
        shown[0] = tenth
        line = f"generating {category}: {done}/{total} (instance, state) jobs"
        sys.stderr.write(f"\r{line}" + ("\n" if done >= total else "") if tty else line + "\n")
        sys.stderr.flush()

    return show


def generate(
    category: str,
    out: PathLike,
    *,
    instances: int = 10,
    states: int = 8,
    views: int = 2,
    seed: int = 0,
    noise: bool = False,
    sdf_samples: int = 100_000,
    sdf_near_fraction: float = 0.95,
    surface_samples: int = 30_000,
    test_fraction: float = 0.2,
    urdf: Optional[Sequence[PathLike]] = None,
    overwrite: bool = False,
    resume: bool = False,
    threads: Optional[int] = None,
    progress: Union[bool, Callable[[int, int], None]] = True,
) -> Dict[str, Any]:
    """Generates a synthetic single-view dataset into ``out``, as ``kinediff data generate``.

    category: one of kinediff.categories() (with ``urdf``: any name for the imported objects).
    out: the dataset folder (created; a non-empty one raises kinediff.ExistsError unless
        ``overwrite`` or ``resume``).
    instances: object instances (the last ``round(instances * test_fraction)`` are the test split).
    states: joint states per instance (a share drawn from held-out bands of the joint range).
    views: single depth views per (instance, state).
    seed: master seed; the same seed gives a byte-identical dataset.
    noise: apply the Kinect-like depth noise model to the views (axial noise, edge dropout,
        1 mm quantisation).
    sdf_samples: SDF samples per (instance, state), normalised canonical frame.
    sdf_near_fraction: share of the SDF samples drawn near the surface.
    surface_samples: ground-truth surface samples per (instance, state), canonical metres.
    test_fraction: share of the instances held out as the test split.
    urdf: PartNet-Mobility URDF files to import instead of procedural objects (one instance each).
    overwrite: replace kinediff's files in a non-empty ``out``.
    resume: finish an interrupted run with the same settings, keeping the finished states.
    threads: worker threads (default: all cores).
    progress: True draws a progress line on stderr, False is silent, a callable is called as
        ``progress(done, total)`` after each (instance, state) job.

    Returns the dataset's manifest (``manifest.json`` as a dict: instances, states, views and
    their files). The GIL is released while it runs.
    """
    if overwrite and resume:
        raise InputError("overwrite and resume exclude each other")
    existing = "overwrite" if overwrite else "resume" if resume else "refuse"
    callback = _bar(category) if progress is True else (progress or None)
    files = [os.fspath(p) for p in (urdf or [])]
    return _kinediff.generate(
        category, os.fspath(out), instances, states, views, seed, noise, sdf_samples, sdf_near_fraction,
        surface_samples, test_fraction, files, existing, threads, callback,
    )


def load_view(path: PathLike) -> Dict[str, Any]:
    """One single view of a dataset, ``views/iNNNN_sMM_vKK`` (any of its files, or the stem).

    Returns a dict:

    - ``points`` (N, 3) float32: the back-projected pixels, camera frame (OpenCV axes), metres;
      ``labels`` (N,) uint8: each point's part;
    - ``depth`` (H, W) float32 metres (0 = no measurement), ``label_image`` (H, W) uint8
      (255 = background); ``intrinsics`` (4,) float64 ``(fx, fy, cx, cy)`` pixels,
      ``image_size`` ``(width, height)``;
    - the ground truth: ``base_pose`` (4, 4) canonical -> camera, ``part_poses`` (K, 4, 4),
      ``joints`` (dicts of name, type, parent, child (part indices), axis, origin (camera frame),
      state, limits), ``joint_states`` (J,), ``visible_ratio``, ``noisy``, ``instance``, ``state``,
      ``viewpoint`` ``(azimuth_deg, elevation_deg, distance_m)``, ``id``.

    Raises kinediff.NotFoundError when one of the view's four files is missing.
    """
    return _kinediff.load_view(os.fspath(path))


def load_sample(path: PathLike) -> Dict[str, Any]:
    """One (instance, state) sample of a dataset, ``samples/iNNNN_sMM`` (any of its files, or the stem).

    Returns a dict:

    - ``points``, ``normals`` (N, 3) float32 and ``labels`` (N,) uint8: the complete surface,
      canonical frame, metres;
    - ``sdf_pos``, ``sdf_neg`` (rows ``[x, y, z, sdf, part]``, float32) and ``sdf_pos_parts``,
      ``sdf_neg_parts`` (every part's own SDF at those rows): SDF samples in the normalised
      canonical frame (canonical metres divided by the category scale);
    - ``joint_states`` (J,) float64, ``heldout`` (drawn from the held-out bands), ``views`` (the
      ids of its views), ``id``.

    Raises kinediff.NotFoundError when one of the sample's three files is missing.
    """
    return _kinediff.load_sample(os.fspath(path))


def read_image(path: PathLike) -> "np.ndarray":
    """A PNG image as an array, e.g. a depth camera's files for Reconstructor.reconstruct().

    16-bit grey (a depth PNG in millimetres) -> (H, W) uint16, which reconstruct(depth=...) takes
    as millimetres; 8-bit grey (a mask, a label image) -> (H, W) uint8; colour -> (H, W, 3) or
    (H, W, 4) uint8. Raises kinediff.NotFoundError for a missing file, kinediff.InputError for
    one that is not a readable image.
    """
    return _kinediff.read_image(os.fspath(path))


__all__ = ["generate", "load_view", "load_sample", "read_image"]
