"""The reconstruction's GLB passes the Khronos glTF validator with one animation per joint."""

import json
import pathlib
import shutil
import subprocess

import pytest

HERE = pathlib.Path(__file__).resolve().parent


def test_the_glb_validates_with_one_animation_per_joint(laptop):
    folder, result = laptop
    if shutil.which("node") is None or not (HERE / "node_modules" / "gltf-validator").is_dir():
        pytest.fail("the glTF validator is not installed: run `npm ci` in tests/twin (node 18 or later)")
    out = subprocess.run(["node", str(HERE / "validate_gltf.mjs"), str(folder / "object.glb")], check=True, capture_output=True, text=True)
    report = json.loads(out.stdout)
    issues = report["issues"]
    assert issues["numErrors"] == 0 and issues["numWarnings"] == 0, issues["messages"]
    assert report["info"]["animationCount"] == len(result["joints"])
