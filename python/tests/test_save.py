"""save() writes the CLI's folder; every file reads back; nothing is overwritten."""

import json
import struct
import xml.etree.ElementTree as ET

import numpy as np
import pytest

import kinediff


@pytest.fixture(scope="module")
def laptop(reconstructor, view_paths):
    return reconstructor.reconstruct(kinediff.data.load_view(view_paths[1])["points"])


def ply_counts(path):
    """Element counts of a PLY file's header."""
    counts = {}
    with open(path, "rb") as f:
        assert f.readline().strip() == b"ply"
        for line in f:
            words = line.split()
            if words[:1] == [b"element"]:
                counts[words[1].decode()] = int(words[2])
            if words[:1] == [b"end_header"]:
                return counts
    raise AssertionError(f"{path}: no end_header")


def test_saved_files_load_back_and_match_the_reconstruction(laptop, tmp_path):
    out = tmp_path / "rec"
    laptop.save(out, joint_states=[[0.3], [1.2]])

    result = json.loads((out / "result.json").read_text())
    np.testing.assert_allclose(result["base_pose"]["rotation"], laptop.base_pose[:3, :3], atol=1e-6)
    np.testing.assert_allclose(result["base_pose"]["translation"], laptop.base_pose[:3, 3], atol=1e-6)
    as_dict = laptop.to_dict()
    for volatile in ("times_ms", "peak_rss_mb", "files"):
        result.pop(volatile), as_dict.pop(volatile)
    # The twin is computed with the URDF, when saving.
    twin = result.pop("twin")
    assert "twin" not in as_dict and 1.0 < twin["total_mass_kg"] < 4.0
    assert result == as_dict

    config = json.loads((out / "config.json").read_text())
    assert config["command"] == "reconstruct" and config["args"]["interface"] == "python"

    for k, name in enumerate(laptop.part_names):
        v, f = laptop.meshes()[k]
        assert ply_counts(out / "parts" / f"{name}.ply") == {"vertex": len(v), "face": len(f)}
        v2, _ = laptop.articulate([1.2])[k]
        assert ply_counts(out / "articulated/state_01" / f"{name}.ply")["vertex"] == len(v2)
    assert ply_counts(out / "observed.ply")["vertex"] == len(laptop.points)

    glb = (out / "object.glb").read_bytes()
    magic, version, length = struct.unpack("<4sII", glb[:12])
    assert (magic, version, length) == (b"glTF", 2, len(glb))
    chunk_len, chunk_type = struct.unpack("<I4s", glb[12:20])
    gltf = json.loads(glb[20 : 20 + chunk_len])
    assert chunk_type == b"JSON" and {n["name"] for n in gltf["nodes"]} >= set(laptop.part_names)

    robot = ET.parse(out / "urdf/laptop.urdf").getroot()
    links = {link.get("name") for link in robot.iter("link")}
    assert set(laptop.part_names) <= links
    assert [j.get("type") for j in robot.iter("joint") if j.get("type") != "fixed"] == ["revolute"]
    for mesh in robot.iter("mesh"):
        assert (out / "urdf" / mesh.get("filename")).is_file()

    # The twin's settings reach the URDF.
    light = tmp_path / "light"
    laptop.save(light, density=100.0, max_faces=300, collision_pieces=2)
    links = json.loads((light / "result.json").read_text())["twin"]["links"]
    assert all(link["visual_faces"] <= 300 and link["collision_pieces"] <= 2 for link in links)
    assert sum(link["mass_kg"] for link in links) < twin["total_mass_kg"] / 4
    with pytest.raises(kinediff.InputError):
        laptop.save(tmp_path / "bad", density=-1.0)
    assert not (tmp_path / "bad").exists()

    assert (out / "preview.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert (out / "articulated/sweep.png").is_file()


def test_a_folder_with_files_is_never_overwritten(laptop, tmp_path):
    out = tmp_path / "mine"
    out.mkdir()
    (out / "notes.txt").write_text("not kinediff's")
    with pytest.raises(FileExistsError) as e:
        laptop.save(out)
    assert isinstance(e.value, kinediff.Error)
    assert [p.name for p in out.iterdir()] == ["notes.txt"]
    empty = tmp_path / "empty"
    empty.mkdir()
    laptop.save(empty)
    assert (empty / "result.json").is_file()
    with pytest.raises(ValueError, match="one value per joint"):
        laptop.save(tmp_path / "bad", joint_states=[1.0, 2.0])
    assert not (tmp_path / "bad").exists()
