"""The time of a reconstruction through Python against `kinediff reconstruct` on the same views.

    python python/benchmarks/overhead.py --cli target/release/kinediff --views 16 --out overhead.json

Generates (once) a small laptop dataset, then per view, the two in alternating order so that
load on the machine falls on both alike: the CLI (`kinediff reconstruct --input VIEW.npz --out DIR`,
its result.json's times_ms.reconstruction: pose, latent, refinement and meshing) and
`Reconstructor.reconstruct(points)` timed around the call from Python (array conversion, GIL
release and return included). The overhead is the Python wall time over the CLI's own figure.
Also reported: each side's whole job (the CLI process from start to exit: load, read,
reconstruct, write; Python: reconstruct() and save()).
"""

import argparse
import json
import statistics
import subprocess
import tempfile
import time
from pathlib import Path

import kinediff


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cli", required=True, help="the kinediff binary (build both with the same profile)")
    ap.add_argument("--category", default="laptop")
    ap.add_argument("--views", type=int, default=16)
    ap.add_argument("--data", type=Path, default=Path("runs/python-overhead/data"))
    ap.add_argument("--out", type=Path, help="write the figures as JSON here")
    a = ap.parse_args()

    if not (a.data / "manifest.json").is_file():
        kinediff.data.generate(a.category, a.data, instances=4, states=2, views=(a.views + 7) // 8,
                               seed=27, sdf_samples=1000, surface_samples=2000)
    manifest = json.loads((a.data / "manifest.json").read_text())
    views = [a.data / v["npz"] for i in manifest["instances"] for s in i["states"] for v in s["views"]][: a.views]

    t = time.perf_counter()
    rec = kinediff.Reconstructor(a.category)
    load_ms = (time.perf_counter() - t) * 1e3
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for k, view in enumerate(views):
            points = kinediff.data.load_view(view)["points"]
            def run_cli():
                out = Path(tmp) / f"cli{k}"
                t = time.perf_counter()
                cmd = [a.cli, "reconstruct", "--category", a.category, "--input", str(view), "--out", str(out)]
                subprocess.run(cmd, check=True, capture_output=True)
                job = (time.perf_counter() - t) * 1e3
                return json.loads((out / "result.json").read_text())["times_ms"]["reconstruction"], job

            def run_python():
                t = time.perf_counter()
                r = rec.reconstruct(points)
                ms = (time.perf_counter() - t) * 1e3
                r.save(Path(tmp) / f"py{k}")
                return r, ms, (time.perf_counter() - t) * 1e3

            # Alternate which runs first, so neither always meets the other's cache and load.
            if k % 2 == 0:
                cli_ms, cli_job = run_cli()
                r, py_ms, py_job = run_python()
            else:
                r, py_ms, py_job = run_python()
                cli_ms, cli_job = run_cli()
            rows.append({
                "view": view.stem, "points": len(points), "cli_ms": cli_ms, "python_ms": py_ms,
                "python_inner_ms": r.times_ms["reconstruction"], "cli_job_ms": cli_job, "python_job_ms": py_job,
            })
            print(f"{view.stem}: CLI {cli_ms:7.0f} ms, Python {py_ms:7.0f} ms ({py_ms / cli_ms - 1:+.1%})", flush=True)

    mean = lambda key: statistics.fmean(r[key] for r in rows)  # noqa: E731
    summary = {
        "category": a.category,
        "views": len(rows),
        "cli_reconstruction_ms": mean("cli_ms"),
        "python_reconstruction_ms": mean("python_ms"),
        "overhead": mean("python_ms") / mean("cli_ms") - 1,
        "python_binding_ms": mean("python_ms") - mean("python_inner_ms"),
        "cli_job_ms": mean("cli_job_ms"),
        "python_job_ms": mean("python_job_ms"),
        "python_load_models_ms": load_ms,
        "rows": rows,
    }
    print(
        f"mean over {len(rows)} views: CLI {summary['cli_reconstruction_ms']:.0f} ms, Python "
        f"{summary['python_reconstruction_ms']:.0f} ms: overhead {summary['overhead']:+.1%} (binding "
        f"{summary['python_binding_ms']:.2f} ms a call); whole job: CLI process {summary['cli_job_ms']:.0f} ms, "
        f"Python reconstruct + save {summary['python_job_ms']:.0f} ms (models loaded once, {load_ms:.0f} ms)"
    )
    if a.out:
        a.out.write_text(json.dumps(summary, indent=1) + "\n")


if __name__ == "__main__":
    main()
