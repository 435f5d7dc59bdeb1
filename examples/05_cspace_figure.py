"""Workspace | C-space figure of a planar 2R scene (analytic construction, checked by coal).

Run:  python examples/05_cspace_figure.py [--headless] [--scene FILE] [--png out/cspace.png]
      python examples/05_cspace_figure.py --all out/figures   # the six figure scenes
"""

from __future__ import annotations

import argparse
from pathlib import Path

from armplan.bench.cspace import FIGURE_SCENES
from armplan.collision import load_scene
from armplan.cspace import build_cspace
from armplan.cspace.scene_cspace import iou, reference_cspace
from armplan.plots.cspace import save_cspace_figure

DEFAULT_SCENE = Path(__file__).parent / "scenes" / "five_obstacles.yaml"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--headless", action="store_true", help="no windows (figure to file)")
    parser.add_argument("--scene", default=str(DEFAULT_SCENE))
    parser.add_argument("--png", default="out/05_cspace.png")
    parser.add_argument("--resolution", type=float, default=1.0)
    parser.add_argument("--all", metavar="DIR", help="a figure per figure scene, into DIR")
    args = parser.parse_args(argv)
    if args.all:
        for name in FIGURE_SCENES:
            png = Path(args.all) / f"{name}.png"
            figure(DEFAULT_SCENE.parent / f"{name}.yaml", png, args.resolution)
        return 0
    figure(args.scene, args.png, args.resolution)
    return 0


def figure(scene_file: str | Path, png: str | Path, resolution: float) -> None:
    """Build the scene's C-space both ways, print the comparison, save the figure."""
    scene = load_scene(scene_file)
    analytic = build_cspace(scene, "analytic", resolution)
    # coal's answer: every cell centre, plus the cells the point obstacles' curves pass through
    reference = reference_cspace(scene, resolution)
    sampled = reference.sampled
    print(
        f"{Path(scene_file).stem}: analytic {1e3 * analytic.time_s:.1f} ms, {analytic.checks} "
        f"checks; sampled: "
        f"{1e3 * sampled.time_s:.1f} ms, {sampled.checks} checks "
        f"(+ {reference.touched.sum()} curve cells in {reference.touched_s:.2f} s); IoU "
        f"{iou(analytic.occupied, reference.occupied):.4f}"
    )
    print(f"figure: {save_cspace_figure(scene, png, 'analytic', resolution)}")


if __name__ == "__main__":
    raise SystemExit(main())
