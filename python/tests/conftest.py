"""Shared fixtures: one tiny synthetic laptop dataset, the committed laptop models, the CLI."""

import os
import shutil
from pathlib import Path

import pytest

import kinediff

REPO = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def dataset(tmp_path_factory):
    """Two instances of a laptop, one joint state, two views each (seconds to generate)."""
    out = tmp_path_factory.mktemp("data") / "laptop"
    manifest = kinediff.data.generate(
        "laptop", out, instances=2, states=1, views=2, seed=11, sdf_samples=1000, surface_samples=2000, progress=False
    )
    return out, manifest


@pytest.fixture(scope="session")
def view_paths(dataset):
    """The dataset's view files (.npz), in manifest order."""
    out, manifest = dataset
    return [out / v["npz"] for i in manifest["instances"] for s in i["states"] for v in s["views"]]


@pytest.fixture(scope="session")
def reconstructor():
    """The committed laptop models with one refinement round and the densest pose mode (fast)."""
    return kinediff.Reconstructor("laptop", rounds=1, pose_modes=1, seed=0)


@pytest.fixture(scope="session")
def cli():
    """The `kinediff` binary: $KINEDIFF_BIN, else the newest of target/{release,debug}/kinediff."""
    given = os.environ.get("KINEDIFF_BIN")
    if given:
        assert Path(given).is_file(), f"KINEDIFF_BIN={given} is not a file"
        return given
    built = [p for p in (REPO / "target/release/kinediff", REPO / "target/debug/kinediff") if p.is_file()]
    if built:
        return str(max(built, key=lambda p: p.stat().st_mtime))
    on_path = shutil.which("kinediff")
    if on_path:
        return on_path
    pytest.skip("no kinediff binary (cargo build, or set KINEDIFF_BIN)")
