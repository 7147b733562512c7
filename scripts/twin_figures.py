#!/usr/bin/env python3
"""The twin figures of docs/RESULTS.md ("Simulator twin"), computed from what kinediff writes.

1. Every category: one procedural instance (seed --seed, never used in training) rendered from one
   view and reconstructed with the committed models; per part the mass, what it was computed on
   and the collision pieces, and the time the twin export adds (result.json times_ms.twin).
2. Cloud size: the first category's view resampled to 20k, 300k and 2M points (each point
   repeated with 0.5 mm jitter, deterministic), reconstructed; the whole command's wall time
   against its reconstruction time (times_ms.reconstruction) and its writing (times_ms.write).

    KINEDIFF_BIN=target/release/kinediff python3 scripts/twin_figures.py --out runs/twin

3. Where pybullet, mujoco and the glTF validator (tests/twin: npm ci) are installed: whether
   each category's URDF loads in both and its GLB validates.

Needs numpy. Re-running reuses the generated data and replaces the reconstructions.
"""

import argparse
import json
import os
import pathlib
import shutil
import subprocess
import time

import numpy as np

CATEGORIES = ["laptop", "eyeglasses", "dishwasher", "scissors", "drawer", "box", "stapler", "cutter"]


def run(cmd):
    subprocess.run([str(c) for c in cmd], check=True, stdout=subprocess.DEVNULL)


def reconstruct(kd, category, view, out):
    # An earlier run's folder is removed before the clock starts: replacing it is not the
    # command's own work.
    if (out / ".kinediff-output.json").is_file():
        shutil.rmtree(out)
    t = time.perf_counter()
    run([kd, "reconstruct", "--category", category, "--input", view, "--out", out])
    wall = (time.perf_counter() - t) * 1e3
    return wall, json.loads((out / "result.json").read_text())


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", type=pathlib.Path, default=pathlib.Path("runs/twin"))
    ap.add_argument("--seed", type=int, default=4242)
    ap.add_argument("--sizes", default="20000,300000,2000000")
    a = ap.parse_args()
    kd = pathlib.Path(os.environ.get("KINEDIFF_BIN", "target/release/kinediff"))
    a.out.mkdir(parents=True, exist_ok=True)

    print("| category | part | mass (kg) | mass from | volume (cm³) | collision pieces | visual faces | twin export (ms) | reconstruction (ms) |")
    print("|---|---|---|---|---|---|---|---|---|")
    views = {}
    for c in CATEGORIES:
        data = a.out / f"{c}-data"
        if not (data / "manifest.json").is_file():
            run([kd, "data", "generate", "--category", c, "--instances", "1", "--states", "1", "--views", "1", "--seed", a.seed, "--out", data, "--force"])
        view = sorted((data / "views").glob("*.npz"))[0]
        views[c] = view
        _, r = reconstruct(kd, c, view, a.out / c)
        t = r["times_ms"]
        for k, link in enumerate(r["twin"]["links"]):
            first = k == 0
            print(
                f"| {c if first else ''} | {link['part']} | {link['mass_kg']:.3f} | {link['mass_from']} | {link['volume_m3'] * 1e6:.0f} | "
                f"{link['collision_pieces']} | {link['visual_faces']} | {t['twin']:.0f} | {t['reconstruction']:.0f} |"
                if first
                else f"| | {link['part']} | {link['mass_kg']:.3f} | {link['mass_from']} | {link['volume_m3'] * 1e6:.0f} | {link['collision_pieces']} | {link['visual_faces']} | | |"
            )

    clients(a.out)
    print()
    print("| points | command wall (ms) | reconstruction (ms) | write (ms) | of which twin (ms) | wall / reconstruction |")
    print("|---|---|---|---|---|---|")
    c = CATEGORIES[0]
    with np.load(views[c]) as z:
        pts = z["points"].astype(np.float32)
    rng = np.random.default_rng(0)
    for n in [int(s) for s in a.sizes.split(",")]:
        idx = np.arange(n) % len(pts)
        cloud = pts[idx] + rng.normal(0, 5e-4, (n, 3)).astype(np.float32) * (np.arange(n) >= len(pts))[:, None]
        path = a.out / f"{c}-{n}.npy"
        np.save(path, cloud)
        wall, r = reconstruct(kd, c, path, a.out / f"{c}-{n}")
        t = r["times_ms"]
        print(f"| {n:,} | {wall:.0f} | {t['reconstruction']:.0f} | {t['write']:.0f} | {t['twin']:.0f} | {wall / t['reconstruction']:.2f} |")


def clients(out):
    """One row a category: its URDF in PyBullet and MuJoCo, its GLB through the validator."""
    try:
        import mujoco
        import pybullet as pb
    except ImportError:
        print("\n(pybullet or mujoco not installed: no client check)")
        return
    validator = pathlib.Path(__file__).resolve().parents[1] / "tests" / "twin" / "validate_gltf.mjs"
    print()
    print("| category | PyBullet joints | MuJoCo joints, mass (kg) | glTF validator errors / warnings / animations |")
    print("|---|---|---|---|")
    for c in CATEGORIES:
        urdf = next((out / c / "urdf").glob("*.urdf"))
        cid = pb.connect(pb.DIRECT)
        body = pb.loadURDF(str(urdf), flags=pb.URDF_USE_INERTIA_FROM_FILE, physicsClientId=cid)
        joints = sum(pb.getJointInfo(body, j, physicsClientId=cid)[2] != pb.JOINT_FIXED for j in range(pb.getNumJoints(body, physicsClientId=cid)))
        pb.disconnect(cid)
        model = mujoco.MjModel.from_xml_path(str(urdf))
        r = json.loads(subprocess.run(["node", str(validator), str(out / c / "object.glb")], check=True, capture_output=True, text=True).stdout)
        i = r["issues"]
        print(f"| {c} | {joints} | {model.njnt}, {model.body_mass.sum():.2f} | {i['numErrors']} / {i['numWarnings']} / {r['info'].get('animationCount', 0)} |")


if __name__ == "__main__":
    main()
