"""The depth-image path: metres or millimetres, intrinsics as numbers or K, an object mask."""

import numpy as np
import pytest

import kinediff


def backproject(depth, intrinsics, mask):
    fx, fy, cx, cy = intrinsics
    v, u = np.nonzero(mask & (depth > 0))
    z = depth[v, u]
    return np.stack([(u - cx) * z / fx, (v - cy) * z / fy, z], axis=1)


def test_depth_and_mask_reconstruct_the_masked_pixels(reconstructor, view_paths):
    view = kinediff.data.load_view(view_paths[0])
    depth, k = view["depth"], view["intrinsics"]
    object_mask = view["label_image"] != 255
    # Keep the left half of the object only: the mask decides which pixels count.
    cols = np.nonzero(object_mask.any(axis=0))[0]
    half = object_mask.copy()
    half[:, (cols.min() + cols.max()) // 2 :] = False

    r = reconstructor.reconstruct(depth=depth, intrinsics=k, mask=half)
    want = backproject(depth, k, half)
    assert r.points.shape == want.shape and r.points.dtype == np.float32
    np.testing.assert_allclose(r.points, want, atol=1e-6)
    assert r.base_pose.shape == (4, 4) and np.isfinite(r.base_pose).all()

    # Millimetres (uint16) and metres give the same cloud, so the same reconstruction; a 3x3 K
    # is the same camera as (fx, fy, cx, cy); an integer mask is non-zero = object.
    mm = np.round(depth * 1000).astype(np.uint16)
    fx, fy, cx, cy = k
    kmat = np.array([[fx, 0, cx], [0, fy, cy], [0, 0, 1]])
    r_mm = reconstructor.reconstruct(depth=mm, intrinsics=kmat, mask=half.astype(np.uint8) * 255)
    np.testing.assert_array_equal(r_mm.points, r.points)
    np.testing.assert_array_equal(r_mm.base_pose, r.base_pose)


def test_the_whole_object_is_found_near_its_true_pose(reconstructor, view_paths):
    view = kinediff.data.load_view(view_paths[0])
    r = reconstructor.reconstruct(depth=view["depth"], intrinsics=view["intrinsics"], mask=view["label_image"] != 255)
    true = view["base_pose"]
    cos = (np.trace(r.base_pose[:3, :3] @ true[:3, :3].T) - 1) / 2
    angle = np.degrees(np.arccos(np.clip(cos, -1, 1)))
    assert angle < 20, f"base rotation {angle:.1f} deg from the truth"
    assert np.linalg.norm(r.base_pose[:3, 3] - true[:3, 3]) < 0.05


def test_a_mask_of_another_size_or_no_valid_pixel_is_refused(reconstructor, view_paths):
    view = kinediff.data.load_view(view_paths[0])
    depth, k = view["depth"], view["intrinsics"]
    with pytest.raises(ValueError, match="mask has shape"):
        reconstructor.reconstruct(depth=depth, intrinsics=k, mask=np.ones((3, 3), bool))
    with pytest.raises(ValueError, match="no valid pixel"):
        reconstructor.reconstruct(depth=depth, intrinsics=k, mask=np.zeros(depth.shape, bool))
    with pytest.raises(ValueError, match="intrinsics"):
        reconstructor.reconstruct(depth=depth)
    with pytest.raises(ValueError, match="intrinsics"):
        reconstructor.reconstruct(depth=depth, intrinsics=(0, 615, 320, 240))
    with pytest.raises(ValueError, match="float metres or uint16"):
        reconstructor.reconstruct(depth=depth.astype(np.int32), intrinsics=k)
