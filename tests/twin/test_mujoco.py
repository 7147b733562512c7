"""The reconstructed laptop in MuJoCo: its URDF compiles (meshes, joints, limits, inertials), and
the lid left open falls under gravity within its limits until it rests on the base.

Unlike PyBullet, MuJoCo collides a child with a parent welded to the world, so the lid stops where
its collision pieces meet the base's, not at its lower limit: the demo laptop's reconstructed lid
sits a few millimetres into its base when closed (docs/twin.md, "MuJoCo")."""

import math

import mujoco
import numpy as np

from conftest import urdf_of


def test_the_urdf_compiles_and_the_lid_falls_shut_within_its_limits(laptop):
    folder, result = laptop
    model = mujoco.MjModel.from_xml_path(str(urdf_of(folder, result)))
    hinge = result["joints"][0]
    j = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, hinge["name"])
    assert j >= 0 and model.njnt == len(result["joints"])
    assert model.jnt_limited[j] and np.allclose(model.jnt_range[j], hinge["limits"], atol=1e-5)
    assert model.ngeom >= sum(link["collision_pieces"] for link in result["twin"]["links"])
    assert 1.0 <= model.body_mass.sum() <= 4.0, f"laptop of {model.body_mass.sum():.2f} kg"

    data = mujoco.MjData(model)
    lo, hi = hinge["limits"]
    open_angle = min(hi, math.radians(60))
    data.qpos[model.jnt_qposadr[j]] = open_angle
    states = []
    for _ in range(int(3.0 / model.opt.timestep)):
        mujoco.mj_step(model, data)
        states.append(float(data.qpos[model.jnt_qposadr[j]]))
    assert all(math.isfinite(s) for s in states)
    assert min(states) >= lo - 0.05 and max(states) <= hi + 0.05
    assert states[-1] < open_angle / 2, f"the lid stayed at {states[-1]:.2f} rad"
    # At rest: the last half second moves it by under a degree.
    tail = states[-int(0.5 / model.opt.timestep):]
    assert max(tail) - min(tail) < math.radians(1)
