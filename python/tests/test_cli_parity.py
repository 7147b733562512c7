"""The package and `kinediff reconstruct` on the same input and seed give the same result."""

import json
import subprocess
from pathlib import Path

import numpy as np

import kinediff


def run_cli(cli, *args):
    done = subprocess.run([cli, "reconstruct", *map(str, args)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    return done


def pose_of(p):
    """A result.json pose as a 4x4 matrix."""
    m = np.eye(4)
    m[:3, :3] = np.array(p["rotation"])
    m[:3, 3] = p["translation"]
    return m


def files_under(root: Path):
    return sorted(str(p.relative_to(root)) for p in root.rglob("*") if p.is_file())


def test_a_cloud_gives_the_cli_pose_joints_and_files(cli, view_paths, tmp_path):
    view = view_paths[0]
    rec = kinediff.Reconstructor("laptop", seed=3)  # the CLI's defaults: the set's rounds, 2 pose modes
    r = rec.reconstruct(kinediff.data.load_view(view)["points"])
    run_cli(cli, "--category", "laptop", "--input", view, "--seed", 3, "--joints", "0.5", "--out", tmp_path / "cli")
    want = json.loads((tmp_path / "cli/result.json").read_text())

    np.testing.assert_allclose(r.base_pose, pose_of(want["base_pose"]), atol=1e-4)
    np.testing.assert_allclose(r.joint_states, [j["state"] for j in want["joints"]], atol=1e-4)
    for k, part in enumerate(want["parts"]):
        np.testing.assert_allclose(r.part_poses[k], pose_of(part["pose"]), atol=1e-4)
    for j, wj in zip(r.joints, want["joints"]):
        np.testing.assert_allclose(j["axis"], wj["axis_camera"], atol=1e-4)
        np.testing.assert_allclose(j["origin"], wj["origin_camera"], atol=1e-4)
    np.testing.assert_allclose(r.latent, want["latent"], atol=1e-4)
    untimed = lambda rounds: [{k: v for k, v in r.items() if k != "ms"} for r in rounds]  # noqa: E731
    assert untimed(r.to_dict()["rounds"]) == untimed(want["rounds"])

    # save() writes the same files as --out (with --joints: articulated/).
    r.save(tmp_path / "py", joint_states=[0.5])
    assert files_under(tmp_path / "py") == files_under(tmp_path / "cli")
    got = json.loads((tmp_path / "py/result.json").read_text())
    assert got.keys() == want.keys()
    for g, w in zip(got["parts"], want["parts"]):
        for key in ("name", "mesh", "faces", "observed_points"):
            assert g[key] == w[key], (key, g[key], w[key])
    assert got["files"] == want["files"]


def test_a_depth_image_gives_the_cli_result(cli, view_paths, tmp_path):
    view = kinediff.data.load_view(view_paths[1])
    stem = str(view_paths[1])[: -len(".npz")]
    fx, fy, cx, cy = view["intrinsics"]
    rec = kinediff.Reconstructor("laptop", rounds=2, pose_modes=1, seed=5)
    # The PNG's millimetres, as a sensor gives them.
    depth_mm = np.round(view["depth"] * 1000).astype(np.uint16)
    r = rec.reconstruct(depth=depth_mm, intrinsics=(fx, fy, cx, cy))
    run_cli(
        cli, "--category", "laptop", "--input", stem + ".depth.png", "--intrinsics", f"{fx},{fy},{cx},{cy}",
        "--rounds", 2, "--pose-modes", 1, "--seed", 5, "--out", tmp_path / "cli",
    )
    want = json.loads((tmp_path / "cli/result.json").read_text())
    assert want["n_points"] == len(r.points)
    np.testing.assert_allclose(r.base_pose, pose_of(want["base_pose"]), atol=1e-4)
    np.testing.assert_allclose(r.joint_states, [j["state"] for j in want["joints"]], atol=1e-4)
