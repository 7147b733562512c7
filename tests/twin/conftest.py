"""Fixtures of the twin tests: one laptop reconstructed by the CLI (its demo: an unseen laptop
rendered from a tabletop depth camera, reconstructed with the committed models)."""

import json
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def kinediff_bin():
    path = pathlib.Path(os.environ.get("KINEDIFF_BIN", ROOT / "target" / "debug" / "kinediff"))
    if not path.is_file():
        pytest.fail(f"no kinediff binary at {path}: build it (cargo build) or set KINEDIFF_BIN")
    return path


@pytest.fixture(scope="session")
def laptop(kinediff_bin, tmp_path_factory):
    """The reconstruction folder of the demo laptop and its result.json."""
    out = tmp_path_factory.mktemp("demo") / "demo"
    subprocess.run([str(kinediff_bin), "demo", "--out", str(out)], check=True, capture_output=True, cwd=ROOT)
    folder = out / "reconstruction"
    result = json.loads((folder / "result.json").read_text())
    return folder, result


def urdf_of(folder, result):
    return folder / result["files"]["urdf"]
