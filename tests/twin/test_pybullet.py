"""The reconstructed laptop in PyBullet: it loads with its joints, limits and masses, comes to rest
when dropped on a plane, and its lid, left open, falls shut under gravity within its limits."""

import math

import pybullet as pb
import pytest

from conftest import urdf_of

HZ = 240


@pytest.fixture
def sim():
    cid = pb.connect(pb.DIRECT)
    pb.setGravity(0, 0, -9.81, physicsClientId=cid)
    pb.setTimeStep(1.0 / HZ, physicsClientId=cid)
    plane = pb.createCollisionShape(pb.GEOM_PLANE, physicsClientId=cid)
    pb.createMultiBody(0, plane, physicsClientId=cid)
    yield cid
    pb.disconnect(cid)


def load(sim, folder, result):
    body = pb.loadURDF(str(urdf_of(folder, result)), basePosition=[0, 0, 0.2], flags=pb.URDF_USE_INERTIA_FROM_FILE, physicsClientId=sim)
    joints = {}
    for j in range(pb.getNumJoints(body, physicsClientId=sim)):
        info = pb.getJointInfo(body, j, physicsClientId=sim)
        joints[info[1].decode()] = (j, info)
    return body, joints


def test_the_urdf_loads_with_its_joints_limits_and_plausible_masses(sim, laptop):
    folder, result = laptop
    body, joints = load(sim, folder, result)
    for jr in result["joints"]:
        j, info = joints[jr["name"]]
        assert info[2] == pb.JOINT_REVOLUTE
        assert math.isclose(info[8], jr["limits"][0], abs_tol=1e-5) and math.isclose(info[9], jr["limits"][1], abs_tol=1e-5)
    links = [-1] + [j for j, _ in joints.values()]
    masses = [pb.getDynamicsInfo(body, link, physicsClientId=sim)[0] for link in links]
    total = sum(masses)
    assert 1.0 <= total <= 4.0, f"laptop of {total:.2f} kg"
    assert math.isclose(total, result["twin"]["total_mass_kg"] + 1e-3, rel_tol=1e-3)
    # No link is left at PyBullet's default of 1 kg with unit inertia.
    for link in links:
        inertia = pb.getDynamicsInfo(body, link, physicsClientId=sim)[2]
        assert max(inertia) < 0.1, f"link {link}: inertia {inertia}"


def test_dropped_it_comes_to_rest_and_the_lid_falls_shut_within_its_limits(sim, laptop):
    folder, result = laptop
    body, joints = load(sim, folder, result)
    hinge = result["joints"][0]
    j = joints[hinge["name"]][0]
    lo, hi = hinge["limits"]
    open_angle = min(hi, math.radians(60))
    pb.resetJointState(body, j, open_angle, physicsClientId=sim)
    # Free the joint: PyBullet holds every joint with a velocity motor by default.
    pb.setJointMotorControl2(body, j, pb.VELOCITY_CONTROL, force=0, physicsClientId=sim)
    fastest, states = 0.0, []
    for _ in range(4 * HZ):
        pb.stepSimulation(physicsClientId=sim)
        v, w = pb.getBaseVelocity(body, physicsClientId=sim)
        fastest = max(fastest, math.hypot(*v), math.hypot(*w) * 0.2)
        states.append(pb.getJointState(body, j, physicsClientId=sim)[0])
    pos, orn = pb.getBasePositionAndOrientation(body, physicsClientId=sim)
    v, w = pb.getBaseVelocity(body, physicsClientId=sim)
    assert all(math.isfinite(x) for x in (*pos, *orn, *states))
    assert fastest < 5.0, f"it exploded: {fastest:.1f} m/s"
    assert 0.0 <= pos[2] < 0.3 and math.hypot(*v) < 0.05 and math.hypot(*w) < 0.2, f"not at rest: {pos} {v} {w}"
    # It lies on its base: the canonical +y (up) is the URDF's +z.
    up = pb.getMatrixFromQuaternion(orn)[8]
    assert up > 0.95, f"tipped over: up {up:.2f}"
    assert min(states) >= lo - 0.05 and max(states) <= hi + 0.05, f"left its limits [{lo}, {hi}]"
    assert states[-1] < open_angle - 0.5 and abs(states[-1] - lo) < 0.1, f"the lid stayed at {states[-1]:.2f} rad"
