"""The examples of docs/python.md run as written (on temporary folders)."""

import re
import subprocess

import kinediff  # noqa: F401  (the examples import it themselves)

from conftest import REPO


def examples():
    text = (REPO / "docs/python.md").read_text()
    return re.findall(r"```python\n(.*?)```", text, re.S)


def test_the_depth_image_example_reconstructs_the_demo_input(cli, tmp_path):
    done = subprocess.run([cli, "demo", "--out", str(tmp_path / "demo")], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    code = examples()[0].replace("out/demo", str(tmp_path / "demo")).replace("out/py-rec", str(tmp_path / "rec"))
    exec(compile(code, "docs/python.md", "exec"), {})
    assert (tmp_path / "rec/result.json").is_file() and (tmp_path / "rec/urdf/laptop.urdf").is_file()


def test_the_data_example_runs(tmp_path, capsys):
    code = examples()[2].replace("runs/py-data", str(tmp_path / "data"))
    exec(compile(code, "docs/python.md", "exec"), {})
    assert "Chamfer(l1=" in capsys.readouterr().out
