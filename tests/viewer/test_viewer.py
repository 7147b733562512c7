"""`kinediff view` in a real browser: headless Chromium (the Debian package, driven by
playwright-python without a browser download of its own) opens the page from file://, a joint's
slider is dragged with the mouse, and the two screenshots differ where the part moved and
nowhere else. docs/twin.md "Viewer" says how to run it; .ci/run runs it after the Rust tests.
"""

import io
import os
import shutil
import subprocess
import time
from pathlib import Path

import pytest
from PIL import Image, ImageChops, ImageDraw
from playwright.sync_api import sync_playwright

REPO = Path(__file__).resolve().parents[2]
# WebGL without a GPU: ANGLE on SwiftShader, named explicitly rather than left to Chromium's
# fallback (which Chromium stopped doing on its own for WebGL).
WEBGL_FLAGS = ["--use-angle=swiftshader", "--enable-unsafe-swiftshader"]
VIEWPORT = {"width": 1000, "height": 700}
# Pixels around the moved part's projected box that may change too (antialiased edges, the
# arrowhead of a point-sized vertex).
MARGIN = 3


def kinediff_bin():
    path = Path(os.environ.get("KINEDIFF_BIN", REPO / "target" / "debug" / "kinediff"))
    if not path.is_file():
        pytest.fail(f"no kinediff binary at {path} (build it: cargo build -p kinediff, or set KINEDIFF_BIN)")
    return path


def chromium_path():
    path = os.environ.get("KINEDIFF_CHROMIUM") or shutil.which("chromium")
    if not path:
        message = "no chromium (apt-get install -y chromium, or set KINEDIFF_CHROMIUM)"
        if os.environ.get("CI"):
            pytest.fail(message)
        pytest.skip(message)
    return path


def run(*args):
    done = subprocess.run([str(kinediff_bin()), *map(str, args)], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, f"kinediff {' '.join(map(str, args))}:\n{done.stdout}{done.stderr}"
    return done.stdout


@pytest.fixture(scope="module")
def page_file(tmp_path_factory):
    """The demo's laptop reconstruction (the committed models, seconds) and its viewer.html."""
    demo = tmp_path_factory.mktemp("viewer") / "demo"
    start = time.monotonic()
    run("demo", "--out", demo)
    rec = demo / "reconstruction"
    printed = run("view", rec).strip()
    assert Path(printed) == rec / "viewer.html"
    print(f"demo and view: {time.monotonic() - start:.1f} s")
    return rec / "viewer.html"


@pytest.fixture(scope="module")
def browser():
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=chromium_path(), args=WEBGL_FLAGS)
        yield b
        b.close()


@pytest.fixture
def page(browser, page_file):
    page = browser.new_page(viewport=VIEWPORT, device_scale_factor=1)
    errors = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.goto(page_file.as_uri())
    page.wait_for_function("window.kinediff && (window.kinediff.ready || window.kinediff.error)", timeout=60_000)
    state = page.evaluate("({ ready: window.kinediff.ready, error: window.kinediff.error })")
    assert state["ready"], f"the viewer failed: {state['error']} {errors}"
    yield page
    assert not errors, errors
    page.close()


def canvas_shot(page):
    return Image.open(io.BytesIO(page.locator("#view canvas").screenshot())).convert("RGB")


def part_box(page, name):
    return page.evaluate("(n) => window.kinediff.partScreenBox(n)", name)


def test_dragging_a_slider_moves_its_part_and_nothing_else(page):
    start = time.monotonic()
    joints = page.evaluate("window.kinediff.joints")
    assert [j["name"] for j in joints] == ["lid_hinge"] and joints[0]["child"] == "lid"
    joint = joints[0]
    renderer = page.evaluate(
        "(() => { const g = document.createElement('canvas').getContext('webgl2');"
        " const d = g.getExtension('WEBGL_debug_renderer_info'); return g.getParameter(d.UNMASKED_RENDERER_WEBGL); })()"
    )
    assert "SwiftShader" in renderer, renderer
    before = canvas_shot(page)
    box_before = part_box(page, "lid")
    # The page renders on demand: an unchanged scene gives the same pixels.
    assert ImageChops.difference(before, canvas_shot(page)).getbbox() is None

    # Drag the slider's thumb from the estimated state to the other side of its range.
    slider = page.locator(f'input[type=range][data-joint="{joint["name"]}"]')
    r = slider.bounding_box()
    lo, hi = joint["lower"], joint["upper"]
    frac = (joint["state"] - lo) / (hi - lo)
    target = 0.2 if frac > 0.5 else 0.8
    y = r["y"] + r["height"] / 2
    # The thumb's centre travels between half a thumb (about 8 px) from either end.
    x_of = lambda f: r["x"] + 8 + f * (r["width"] - 16)
    page.mouse.move(x_of(frac), y)
    page.mouse.down()
    page.mouse.move(x_of(target), y, steps=8)
    page.mouse.up()
    moved = page.evaluate("window.kinediff.joints[0].value")
    assert abs(moved - (lo + target * (hi - lo))) < 0.05 * (hi - lo), (moved, target)
    assert abs(float(slider.input_value()) - moved) < 1e-6
    label = page.locator("#joint-0-value").inner_text()
    assert label == f"{moved * 180 / 3.141592653589793:.1f}°", label

    after = canvas_shot(page)
    box_after = part_box(page, "lid")
    diff = ImageChops.difference(before, after).convert("L").point(lambda v: 255 if v else 0)
    changed = diff.getbbox()
    assert changed is not None, "dragging the slider changed nothing on screen"
    n_changed = sum(diff.histogram()[1:])
    assert n_changed > 500, f"only {n_changed} pixels changed"
    # Every changed pixel lies where the lid was or is now.
    left = min(box_before["left"], box_after["left"]) - MARGIN
    top = min(box_before["top"], box_after["top"]) - MARGIN
    right = max(box_before["right"], box_after["right"]) + MARGIN
    bottom = max(box_before["bottom"], box_after["bottom"]) + MARGIN
    shots = os.environ.get("KINEDIFF_VIEWER_SHOTS")
    if shots:
        # For looking at a failure: the two screenshots and what changed, with the allowed box.
        Path(shots).mkdir(parents=True, exist_ok=True)
        before.save(Path(shots) / "before.png")
        after.save(Path(shots) / "after.png")
        marked = diff.convert("RGB")
        ImageDraw.Draw(marked).rectangle([left, top, right, bottom], outline=(255, 0, 0))
        marked.save(Path(shots) / "diff.png")
    outside = diff.copy()
    ImageDraw.Draw(outside).rectangle([left, top, right, bottom], fill=0)
    assert outside.getbbox() is None, (
        f"pixels changed outside the lid's boxes {[left, top, right, bottom]}: {outside.getbbox()}"
    )
    # And the base's own box is not wholly inside the lid's: the check above means something.
    base = part_box(page, "base")
    assert base["left"] < left or base["right"] > right or base["top"] < top or base["bottom"] > bottom

    # The keyboard reaches the limits and no further.
    slider.focus()
    page.keyboard.press("End")
    page.keyboard.press("ArrowRight")
    assert page.evaluate("window.kinediff.joints[0].value") == pytest.approx(hi, abs=1e-6)
    page.keyboard.press("Home")
    assert page.evaluate("window.kinediff.joints[0].value") == pytest.approx(lo, abs=1e-6)
    print(f"browser part: {time.monotonic() - start:.1f} s")


def test_the_page_is_self_contained(page_file, browser):
    """Nothing but the file itself is fetched (the page works from a copied folder, offline)."""
    page = browser.new_page(viewport=VIEWPORT)
    requests = []
    page.on("request", lambda r: requests.append(r.url))
    page.goto(page_file.as_uri())
    page.wait_for_function("window.kinediff && window.kinediff.ready", timeout=60_000)
    assert requests == [page_file.as_uri()], requests
    page.close()
