"""kinediff: category-level reconstruction of articulated objects from one depth view.

A Python interface over the kinediff Rust crates (an implementation of KineDiff3D): from a
camera-frame point cloud or depth image of a laptop, eyeglasses, dishwasher, scissors, drawer,
box, stapler or cutter, recover the object's pose, its joints and a complete part-segmented mesh,
and the same object at any other joint state.

    >>> import kinediff
    >>> rec = kinediff.Reconstructor("laptop")            # the committed pretrained models
    >>> r = rec.reconstruct(depth=depth_m, intrinsics=(fx, fy, cx, cy), mask=mask)
    >>> r.base_pose, r.joint_states                         # (4, 4) and (J,): camera frame
    >>> vertices, faces = r.meshes()[1]                     # part 1, camera frame, metres
    >>> r.save("out/rec")                                   # as `kinediff reconstruct --out`

Conventions: metres and radians everywhere; the camera frame has OpenCV axes (x right, y down,
z forward); the canonical frame is the object's own (+y up, +z towards its front, at the zero
joint state); a pose maps canonical (or part rest) coordinates to the camera, p_cam = R p + t.

Modules: :mod:`kinediff.data` (synthetic datasets, views and samples as arrays),
:mod:`kinediff.metrics` (Chamfer distances as the evaluation reports them),
:mod:`kinediff.errors` (the exceptions; all derive from :class:`kinediff.Error`).
"""

from . import errors
from ._kinediff import Reconstruction, Reconstructor, __version__
from ._kinediff import categories as _categories
from ._kinediff import default_models_dir as _default_models_dir
from .errors import Error, ExistsError, FileError, InputError, ModelError, NotFoundError

import os as _os
from typing import List as _List


def categories() -> _List[str]:
    """The procedural categories with committed pretrained models, in the paper's order."""
    return list(_categories())


def default_models_dir(category: str) -> str:
    """The folder ``Reconstructor(category)`` loads when ``models`` is not given.

    ``$KINEDIFF_MODELS/<category>`` when that variable is set, else ``models/<category>`` of the
    source tree the package was built from (the committed models), else ``models/<category>``
    under the working directory. It may not exist (then the Reconstructor raises
    :class:`NotFoundError`).
    """
    return _os.fspath(_default_models_dir(category))


from . import data, metrics  # noqa: E402  (they use the names above)

__all__ = [
    "Reconstructor",
    "Reconstruction",
    "categories",
    "default_models_dir",
    "data",
    "metrics",
    "errors",
    "Error",
    "InputError",
    "NotFoundError",
    "ExistsError",
    "FileError",
    "ModelError",
    "__version__",
]
