"""kinediff.data (generation, views, samples), kinediff.metrics and the package's help."""

import inspect

import numpy as np
import pytest

import kinediff


def test_categories_are_the_eight_procedural_ones():
    want = ["laptop", "eyeglasses", "dishwasher", "scissors", "drawer", "box", "stapler", "cutter"]
    assert kinediff.categories() == want


def test_generated_views_and_samples_load_as_arrays(dataset):
    out, manifest = dataset
    assert manifest["category"] == "laptop" and len(manifest["instances"]) == 2
    entry = manifest["instances"][0]["states"][0]
    view = kinediff.data.load_view(out / entry["views"][0]["npz"])
    n = entry["views"][0]["n_points"]
    assert view["points"].shape == (n, 3) and view["points"].dtype == np.float32
    assert view["labels"].shape == (n,) and view["labels"].dtype == np.uint8
    w, h = view["image_size"]
    assert view["depth"].shape == view["label_image"].shape == (h, w)
    assert ((view["depth"] > 0) == (view["label_image"] != 255)).mean() > 0.99
    assert view["base_pose"].shape == (4, 4) and view["part_poses"].shape == (2, 4, 4)
    np.testing.assert_allclose(view["joint_states"], entry["q"], atol=1e-6)

    sample = kinediff.data.load_sample(out / entry["surface"])
    assert sample["points"].shape == (2000, 3) and sample["normals"].shape == (2000, 3)
    assert sample["sdf_pos"].shape[1] == 5 and sample["sdf_pos_parts"].shape[1] == 2
    assert len(sample["sdf_pos"]) + len(sample["sdf_neg"]) == 1000
    assert sample["views"] == [v["id"] for v in entry["views"]]


def test_generation_refuses_a_dataset_it_would_overwrite_and_resumes_one(dataset):
    out, manifest = dataset
    with pytest.raises(FileExistsError):
        kinediff.data.generate("laptop", out, instances=2, states=1, views=2, seed=11, progress=False)
    ticks = []
    again = kinediff.data.generate(
        "laptop", out, instances=2, states=1, views=2, seed=11, sdf_samples=1000, surface_samples=2000,
        resume=True, progress=lambda done, total: ticks.append((done, total)),
    )
    assert again == manifest and ticks[0] == (2, 2)


def test_chamfer_gives_both_conventions():
    a = np.array([[0.0, 0, 0], [1, 0, 0]])
    b = np.array([[0.0, 0, 0], [1, 0.5, 0]])
    raw = kinediff.metrics.chamfer(a, b, unit_sphere=False)
    assert raw.l1 == pytest.approx(0.25) and raw.l2 == pytest.approx(0.25)
    # b's unit sphere: centre (0.5, 0.25, 0), radius |(0.5, 0.25)|; x1000.
    s = 1 / np.hypot(0.5, 0.25)
    cd = kinediff.metrics.chamfer(a, b)
    assert cd.l1 == pytest.approx(250 * s) and cd.l2 == pytest.approx(250 * s * s)
    assert kinediff.metrics.chamfer(b, b) == (0.0, 0.0)


def test_help_explains_units_and_frames():
    doc = kinediff.Reconstructor.__doc__
    for word in ("camera frame", "metres", "models", "rounds", "pose_modes", "seed", "KINEDIFF_MODELS"):
        assert word in doc, word
    rdoc = kinediff.Reconstructor.reconstruct.__doc__
    for word in ("(N, 3)", "uint16 millimetres", "fx, fy, cx, cy", "mask"):
        assert word in rdoc, word
    assert "radians" in kinediff.Reconstruction.__doc__
    signature = "(self, /, points=None, *, depth=None, intrinsics=None, mask=None)"
    assert str(inspect.signature(kinediff.Reconstructor.reconstruct)) == signature
