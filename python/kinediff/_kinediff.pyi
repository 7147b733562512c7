"""Type stubs of the native module (kinediff/_kinediff.*.so, built from python/src)."""

import os
import pathlib
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str

_Path = Union[str, "os.PathLike[str]"]
Mesh = Tuple[npt.NDArray[np.float32], npt.NDArray[np.int32]]

class Reconstructor:
    """Reconstructs articulated objects of one category from a single camera-frame view."""

    def __init__(
        self,
        category: str,
        models: Optional[_Path] = None,
        *,
        rounds: Optional[int] = None,
        pose_modes: Optional[int] = None,
        seed: int = 0,
        fit_latent: Optional[int] = None,
    ) -> None: ...
    def reconstruct(
        self,
        points: Optional[npt.ArrayLike] = None,
        *,
        depth: Optional[npt.ArrayLike] = None,
        intrinsics: Optional[npt.ArrayLike] = None,
        mask: Optional[npt.ArrayLike] = None,
    ) -> "Reconstruction": ...
    @property
    def category(self) -> str: ...
    @property
    def models(self) -> pathlib.Path: ...
    @property
    def part_names(self) -> List[str]: ...
    @property
    def joint_names(self) -> List[str]: ...
    @property
    def rounds(self) -> int: ...
    @property
    def pose_modes(self) -> int: ...
    @property
    def fit_latent(self) -> int: ...
    @property
    def seed(self) -> int: ...
    @property
    def load_ms(self) -> float: ...

class Reconstruction:
    """One reconstructed object: pose, joints, shape code and meshes, in the camera frame."""

    @property
    def category(self) -> str: ...
    @property
    def base_pose(self) -> npt.NDArray[np.float64]: ...
    @property
    def part_poses(self) -> npt.NDArray[np.float64]: ...
    @property
    def part_names(self) -> List[str]: ...
    @property
    def joints(self) -> List[Dict[str, Any]]: ...
    @property
    def joint_states(self) -> npt.NDArray[np.float64]: ...
    @property
    def latent(self) -> npt.NDArray[np.float32]: ...
    @property
    def spread(self) -> Optional[Dict[str, Any]]: ...
    @property
    def times_ms(self) -> Dict[str, float]: ...
    @property
    def objective(self) -> float: ...
    @property
    def points(self) -> npt.NDArray[np.float32]: ...
    def point_labels(self) -> npt.NDArray[np.int32]: ...
    def meshes(self) -> List[Mesh]: ...
    def articulate(self, states: npt.ArrayLike) -> Union[List[Mesh], List[List[Mesh]]]: ...
    def save(
        self,
        dir: _Path,
        *,
        joint_states: Optional[npt.ArrayLike] = None,
        density: Optional[float] = None,
        max_faces: Optional[int] = None,
        collision_pieces: int = 16,
    ) -> None: ...
    def to_dict(self) -> Dict[str, Any]: ...

def categories() -> List[str]: ...
def default_models_dir(category: str) -> pathlib.Path: ...
def generate(
    category: str,
    out: str,
    instances: int,
    states: int,
    views: int,
    seed: int,
    noise: bool,
    sdf_samples: int,
    sdf_near_fraction: float,
    surface_samples: int,
    test_fraction: float,
    urdf: Sequence[str],
    existing: str,
    threads: Optional[int],
    progress: Optional[Callable[[int, int], None]],
) -> Dict[str, Any]: ...
def load_view(path: str) -> Dict[str, Any]: ...
def load_sample(path: str) -> Dict[str, Any]: ...
def read_image(path: str) -> npt.NDArray[Any]: ...
def chamfer(a: npt.ArrayLike, b: npt.ArrayLike, unit_sphere: bool) -> Tuple[float, float]: ...
