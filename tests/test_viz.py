"""The meshcat viewer: a self-contained page, and a headless-Chromium screenshot showing the
robot where it stands (skipped, saying why, where Chromium is missing)."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from armplan.collision import load_scene
from armplan.viz import COLOURS, SceneView, chromium, screenshot

SCENES = Path(__file__).resolve().parents[1] / "examples" / "scenes"


@pytest.fixture(scope="module")
def boxes():
    return load_scene(SCENES / "irb120_boxes.yaml")


def _robot_pixels(png: Path) -> np.ndarray:
    """Mask of the pixels of the robot's colour (orange) in a screenshot."""
    import matplotlib.image

    image = (matplotlib.image.imread(png)[:, :, :3] * 255).astype(int)
    r, g, b, _ = COLOURS["robot"]
    near = np.abs(image - np.array([r, g, b])).max(axis=2) < 60
    return near & (image[:, :, 0] > 150) & (image[:, :, 2] < 90)


def test_the_page_is_self_contained_and_holds_the_scene(boxes, tmp_path):
    with SceneView(boxes) as view:
        view.show(np.deg2rad([30, 20, -15, 40, 50, -60]))
        page = view.save_html(tmp_path / "scene.html").read_text()
    assert not re.search(r"<script[^>]+src=[\"']https?://", page)  # no CDN
    assert "<script" in page and len(page) > 100_000  # three.js inlined
    assert not list(tmp_path.glob(".scene.html.*"))  # the atomic write left nothing


def test_a_screenshot_shows_the_robot_where_it_stands(boxes, tmp_path):
    if chromium() is None:
        pytest.skip("Chromium is not installed (Debian: apt-get install chromium; .ci/run does)")
    masks = []
    for k, q in enumerate(([0.0, 0.0, 0.0, 0.0, 0.0, 0.0], [1.6, 0.6, -0.4, 0.0, 1.0, 0.0])):
        with SceneView(boxes) as view:
            view.show(q)
            page = view.save_html(tmp_path / f"q{k}.html")
        masks.append(_robot_pixels(screenshot(page, tmp_path / f"q{k}.png")))
    for mask in masks:
        h, w = mask.shape
        assert mask.sum() > 2000  # the robot is visible ...
        rows, cols = np.nonzero(mask)
        assert h / 5 < rows.mean() < 4 * h / 5 and w / 5 < cols.mean() < 4 * w / 5  # ... centred
    moved = (masks[0] ^ masks[1]).sum()
    assert moved > 0.3 * min(masks[0].sum(), masks[1].sum())  # two configurations, two pictures
