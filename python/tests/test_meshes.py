"""meshes() and articulate(): per-part camera-frame meshes, moved rigidly about the joints."""

import numpy as np
import pytest

import kinediff


@pytest.fixture(scope="module")
def laptop(reconstructor, view_paths):
    return reconstructor.reconstruct(kinediff.data.load_view(view_paths[0])["points"])


def rotation(axis, angle):
    """Rodrigues: the rotation by `angle` radians about the unit `axis`."""
    x, y, z = axis
    k = np.array([[0, -z, y], [z, 0, -x], [-y, x, 0]])
    return np.eye(3) + np.sin(angle) * k + (1 - np.cos(angle)) * k @ k


def test_one_mesh_per_part_in_the_camera_frame_over_the_observed_points(laptop):
    meshes = laptop.meshes()
    assert len(meshes) == len(laptop.part_names) == len(laptop.part_poses) == 2
    for v, f in meshes:
        assert v.dtype == np.float32 and v.ndim == 2 and v.shape[1] == 3 and len(v) > 100
        assert f.dtype == np.int32 and f.shape[1] == 3 and 0 <= f.min() and f.max() < len(v)
    # The observed points lie on the reconstructed surface: a few millimetres on average.
    everything = np.concatenate([v for v, _ in meshes])
    d = kinediff.metrics.chamfer(laptop.points, everything, unit_sphere=False)
    assert d.l1 < 0.02, d
    labels = laptop.point_labels()
    assert labels.shape == (len(laptop.points),) and set(np.unique(labels)) <= {0, 1}


def test_articulate_moves_the_lid_about_its_camera_frame_axis(laptop):
    q = laptop.joint_states
    (base, _), (lid, _) = laptop.meshes()
    np.testing.assert_array_equal(laptop.articulate(q)[1][0], lid)
    joint = laptop.joints[0]
    assert joint["type"] == "revolute" and joint["child"] == laptop.part_names[1]
    lo, hi = joint["limits"]
    other = np.array([lo + 0.25 * (hi - lo)])
    (base2, _), (lid2, _) = laptop.articulate(other)
    np.testing.assert_allclose(base2, base, atol=1e-6)
    r = rotation(joint["axis"], other[0] - q[0])
    o = joint["origin"]
    np.testing.assert_allclose(lid2, (lid - o) @ r.T + o, atol=2e-4)
    # Several states at once: one list of meshes per row.
    rows = laptop.articulate(np.array([[lo], [hi]]))
    assert len(rows) == 2 and all(len(meshes) == 2 for meshes in rows)


def test_articulate_refuses_states_it_cannot_use(laptop):
    hi = laptop.joints[0]["limits"][1]
    with pytest.raises(kinediff.InputError, match="outside its limits"):
        laptop.articulate([hi + 1.0])
    with pytest.raises(ValueError, match="one value per joint"):
        laptop.articulate([0.1, 0.2])
    with pytest.raises(ValueError, match="not finite"):
        laptop.articulate([np.nan])


def test_poses_joints_and_times_are_arrays_with_their_units(laptop):
    assert laptop.base_pose.shape == (4, 4) and laptop.base_pose.dtype == np.float64
    r = laptop.base_pose[:3, :3]
    np.testing.assert_allclose(r @ r.T, np.eye(3), atol=1e-5)
    np.testing.assert_array_equal(laptop.part_poses[0], laptop.base_pose)
    assert laptop.joint_states.shape == (1,) and laptop.latent.dtype == np.float32
    assert 0 < laptop.spread["mode_fraction"] <= 1
    t = laptop.times_ms
    assert t["reconstruction"] == pytest.approx(t["pose"] + t["latent"] + t["refine"] + t["mesh"])
    assert np.linalg.norm(laptop.joints[0]["axis"]) == pytest.approx(1, abs=1e-5)
    assert "laptop" in repr(laptop)
