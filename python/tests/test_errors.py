"""Bad input raises a Python exception (never an abort), each a kinediff.Error."""

from pathlib import Path

import numpy as np
import pytest

import kinediff

REPO = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize(
    "points, message",
    [
        (np.zeros((0, 3), np.float32), "empty"),
        (np.array([[0.0, 0.0, 1.0], [np.nan, 0.0, 1.0]]), "not finite"),
        (np.array([[0.0, 0.0, 1.0], [np.inf, 0.0, 1.0]], np.float32), "not finite"),
        (np.zeros((10, 2), np.float32), r"shape \(N, 3\)"),
        (np.zeros((2, 10, 3), np.float32), r"shape \(N, 3\)"),
        (np.zeros((10, 3), np.int64), "float32 or float64"),
        ("a cloud", "float32 or float64"),
    ],
)
def test_unusable_points_raise_value_errors(reconstructor, points, message):
    with pytest.raises(ValueError, match=message) as e:
        reconstructor.reconstruct(points)
    assert isinstance(e.value, kinediff.InputError) and isinstance(e.value, kinediff.Error)


def test_unusable_calls_raise_value_errors(reconstructor):
    cloud = np.random.default_rng(0).normal([0, 0, 1], 0.05, (200, 3))
    with pytest.raises(ValueError, match="points=.* or depth="):
        reconstructor.reconstruct()
    with pytest.raises(ValueError, match="not both"):
        reconstructor.reconstruct(cloud, depth=np.ones((4, 4)))
    with pytest.raises(ValueError, match="go with depth"):
        reconstructor.reconstruct(cloud, intrinsics=(1, 1, 1, 1))


def test_unknown_categories_and_settings_raise_value_errors():
    with pytest.raises(ValueError, match="unknown category 'toaster'"):
        kinediff.Reconstructor("toaster")
    with pytest.raises(ValueError, match="rounds must be"):
        kinediff.Reconstructor("laptop", rounds=-1)
    with pytest.raises(ValueError, match="pose_modes must be"):
        kinediff.Reconstructor("laptop", pose_modes=0)
    with pytest.raises(ValueError, match="fit_latent must be"):
        kinediff.Reconstructor("laptop", fit_latent=-1)


def test_the_model_sets_inference_toml_gives_the_defaults_and_arguments_override_it(tmp_path):
    models = tmp_path / "laptop"
    models.mkdir()
    for module in ("pose", "vae", "latent"):
        (models / module).symlink_to(REPO / "models" / "laptop" / module)
    (models / "inference.toml").write_text("rounds = 2\n[latent_fit]\niterations = 7\n")
    rec = kinediff.Reconstructor("laptop", models=models)
    assert (rec.rounds, rec.pose_modes, rec.fit_latent) == (2, 2, 7)
    (models / "inference.toml").write_text("rounds = 2\npose_modes = 1\n[latent_fit]\niterations = 7\n")
    rec = kinediff.Reconstructor("laptop", models=models)
    assert (rec.rounds, rec.pose_modes, rec.fit_latent) == (2, 1, 7)
    rec = kinediff.Reconstructor("laptop", models=models, rounds=4, pose_modes=3, fit_latent=0)
    assert (rec.rounds, rec.pose_modes, rec.fit_latent) == (4, 3, 0)
    (models / "inference.toml").write_text("rounds = 2.5\n")
    with pytest.raises(ValueError, match="inference.toml"):
        kinediff.Reconstructor("laptop", models=models)


def test_a_missing_models_folder_raises_file_not_found(tmp_path, monkeypatch):
    with pytest.raises(FileNotFoundError, match="no such model folder") as e:
        kinediff.Reconstructor("laptop", models=tmp_path / "nowhere")
    assert isinstance(e.value, kinediff.NotFoundError)
    (tmp_path / "half").mkdir()
    with pytest.raises(ValueError, match="no 'pose/' model"):
        kinediff.Reconstructor("laptop", models=tmp_path / "half")
    monkeypatch.setenv("KINEDIFF_MODELS", str(tmp_path / "empty-root"))
    with pytest.raises(FileNotFoundError, match="no pretrained models for 'laptop'.*models=DIR"):
        kinediff.Reconstructor("laptop")


def test_models_of_another_category_are_refused():
    with pytest.raises(ValueError, match="are for 'eyeglasses', not 'laptop'"):
        kinediff.Reconstructor("laptop", models=kinediff.default_models_dir("eyeglasses"))


def test_data_and_metrics_refuse_bad_input(tmp_path):
    with pytest.raises(FileNotFoundError):
        kinediff.data.load_view(tmp_path / "views/i0000_s00_v00.npz")
    with pytest.raises(FileNotFoundError):
        kinediff.data.load_sample(tmp_path / "samples/i0000_s00")
    with pytest.raises(ValueError, match="unknown category"):
        kinediff.data.generate("toaster", tmp_path / "d", progress=False)
    with pytest.raises(ValueError, match="instances must be at least 1"):
        kinediff.data.generate("laptop", tmp_path / "d", instances=0, progress=False)
    with pytest.raises(ValueError, match="empty"):
        kinediff.metrics.chamfer(np.zeros((0, 3)), np.eye(3))
    with pytest.raises(ValueError, match="coincide"):
        kinediff.metrics.chamfer(np.eye(3), np.ones((4, 3)))
