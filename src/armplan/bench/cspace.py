"""``armplan bench cspace``: analytic vs sampled C-spaces and thick links (collision-check
rates are ``armplan bench collision``'s).

* per figure scene and resolution: the analytic construction time (median of ``repeats``
  after one warm-up), the sampled one (cell centres, median of ``sampled_repeats`` after one
  warm-up, which builds coal's thread pool) and the speed-up; the IoU of the
  analytic grid with the reference (the sampled grid plus the cells coal finds on the curves of
  point obstacles, :func:`armplan.cspace.scene_cspace.reference_cspace`) and, for the record,
  with the sampled grid alone;
* thick links: for each link radius r, the coal ground truth (c, capsule links) against
  (a) the zero-thickness analytic C-space dilated uniformly by k cells: the smallest k that
  covers it, the free space it then wastes, and two predictions of k — the simple one
  ``ceil(asin(r / ρ) / res)`` with ρ the distance from the base of the nearest obstacle point
  (link 1's lever), and the first-order relation of :func:`first_order_k`: a configuration
  whose thin arm clears the obstacles by σ ≤ r lies σ / ‖∇σ‖₁ (Chebyshev) from the thin
  C-obstacle, so k = max σ / (‖∇σ‖₁ · res) over the cells only thick links hit (at a link-2
  contact ‖∇σ‖₁ = |p·u2| + s, p's projection on link 2 plus its lever from the elbow; at a tip
  on the obstacle the tip's retraction speed) — a huge value flags contacts the thin arm never
  makes, where no uniform dilation is local; and (b) the analytic C-space of the obstacles
  grown by r (:mod:`armplan.cspace.thick`, exact): IoU and misses.
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..collision import CollisionWorld, load_scene
from ..collision.scene import Scene, shipped_folder
from ..cspace.analytic import analytic_cspace
from ..cspace.grid import CGrid
from ..cspace.morphology import dilate
from ..cspace.scene_cspace import build_cspace, iou, planar_lengths, reference_cspace
from ..cspace.thick import grow_obstacles
from ..pose import Pose
from .report import format_table, run_interruptible, run_metadata

__all__ = ["FIGURE_SCENES", "CSpaceBenchConfig", "format_cspace_report", "run_cspace_benchmark"]

FIGURE_SCENES = ("point", "segment", "triangle", "rectangle", "nonconvex", "five_obstacles")


def default_scene_dir() -> Path:
    """The shipped scenes (package data: found installed as in a checkout)."""
    folder = shipped_folder()
    return folder if folder is not None else Path("examples/scenes")


@dataclass(frozen=True)
class CSpaceBenchConfig:
    scene_dir: str = ""
    scenes: Sequence[str] = FIGURE_SCENES
    resolutions: Sequence[float] = (1.0, 0.5)
    repeats: int = 5
    sampled_repeats: int = 3
    radii: Sequence[float] = (0.02, 0.05, 0.1)
    thick_resolution: float = 1.0
    extra: dict[str, Any] = field(default_factory=dict)


def _median_time(fn: Any, repeats: int) -> tuple[Any, float]:
    out = fn()
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return out, float(np.median(times))


def _nearest_obstacle_distance(scene: Scene, samples: int = 200) -> float:
    """Distance from the base of the nearest obstacle point in the arm's plane."""
    from ..cspace.section import Disk, planar_shape

    best = math.inf
    for obstacle in scene.obstacles:
        shape = planar_shape(obstacle, scene.frames.get(obstacle.frame, Pose.identity()))
        if isinstance(shape, np.ndarray):
            best = min(best, float(np.hypot(*shape)))
            continue
        if isinstance(shape, Disk):
            best = min(best, max(0.0, float(np.hypot(*shape.centre)) - shape.radius))
            continue
        for a, b in shape:
            t = np.linspace(0, 1, samples)[:, None]
            best = min(best, float(np.min(np.linalg.norm(a + t * (b - a), axis=1))))
    return best


def first_order_k(
    thin: CollisionWorld, Q: NDArray[np.float64], res_rad: float, h: float = 1e-6
) -> int | None:
    """The dilation (cells) the relation predicts for the configurations Q (m, 2) that collide
    only with thick links: the thin arm's clearance σ(q) [m] over the 1-norm of its gradient
    (central differences, coal distances) is, to first order, the Chebyshev distance [rad] from
    q to the thin C-obstacle (the dual of the Chebyshev norm is the 1-norm); the largest over
    Q, in cells. None where the gradient vanishes (a contact the thin arm never makes)."""

    def clearance(q: NDArray[np.float64]) -> float:
        return float(np.min(thin.pair_distances(q)))

    worst = 0.0
    for q in Q:
        sigma = clearance(q)
        grad = [(clearance(q + h * e) - clearance(q - h * e)) / (2 * h) for e in np.eye(2)]
        norm = abs(grad[0]) + abs(grad[1])
        if norm < 1e-9:
            return None
        worst = max(worst, sigma / norm)
    return math.ceil(worst / res_rad - 1e-9)


def _scene_row(scene: Scene, name: str, res: float, config: CSpaceBenchConfig) -> dict[str, Any]:
    """Analytic vs sampled on one figure scene at one resolution."""
    analytic, t_a = _median_time(lambda: build_cspace(scene, "analytic", res), config.repeats)
    sampled, t_s = _median_time(lambda: build_cspace(scene, "sampled", res), config.sampled_repeats)
    reference = reference_cspace(scene, res, sampled=sampled)
    return {
        "scene": name,
        "resolution_deg": res,
        "analytic_s": t_a,
        "sampled_s": t_s,
        "speedup": t_s / t_a,
        "iou": iou(analytic.occupied, reference.occupied),
        "iou_centres_only": iou(analytic.occupied, sampled.occupied),
        "touched_cells": int(np.count_nonzero(reference.touched)),
        "touched_s": reference.touched_s,
        "occupied_fraction": analytic.occupied_fraction,
        "analytic_checks": analytic.checks,
        "sampled_checks": sampled.checks,
    }


def _thick_row(scene: Scene, name: str, r: float, config: CSpaceBenchConfig) -> dict[str, Any]:
    """Thick links of radius r on one figure scene: (a) dilation k, (b) Minkowski, (c) coal."""
    res_rad = math.radians(config.thick_resolution)
    grid = CGrid(config.thick_resolution)
    base = build_cspace(scene, "analytic", config.thick_resolution).occupied
    rho = _nearest_obstacle_distance(scene)
    world = CollisionWorld(scene.robot, scene.obstacles, scene.frames, link_radius=r)
    truth = build_cspace(scene, "sampled", config.thick_resolution, world).occupied
    k, cover = 0, base
    while not np.all(cover | ~truth) and k < 180:
        k += 1
        cover = dilate(cover, 1)
    free = np.count_nonzero(~truth)
    waste = np.count_nonzero(cover & ~truth) / free if free else 0.0
    predicted = math.ceil(math.asin(min(1.0, r / rho)) / res_rad) if rho > 0 else None
    only_thick = grid.configurations()[(truth & ~base).ravel()]
    t0 = time.perf_counter()
    grown = grow_obstacles(scene.obstacles, dict(scene.frames), r)
    minkowski = analytic_cspace(grown, *planar_lengths(scene.robot), grid)
    t_b = time.perf_counter() - t0
    return {
        "scene": name,
        "radius_m": r,
        "k_cells": k,
        "wasted_free_fraction": waste,
        "nearest_obstacle_m": rho,
        "k_predicted_link1": predicted,
        "k_first_order": first_order_k(scene.world, only_thick, res_rad),
        "iou_minkowski_vs_coal": iou(minkowski, truth),
        "minkowski_misses": int(np.count_nonzero(truth & ~minkowski)),
        "minkowski_s": t_b,
    }


def run_cspace_benchmark(config: CSpaceBenchConfig, progress: bool = False) -> dict[str, Any]:
    """All three parts; progress on stderr, and on Ctrl-C the finished rows are returned
    (``interrupted: true``)."""
    folder = Path(config.scene_dir) if config.scene_dir else default_scene_dir()
    scenes = {name: load_scene(folder / f"{name}.yaml") for name in config.scenes}
    tasks = [("scene", n, res) for n in config.scenes for res in config.resolutions]
    tasks += [("thick", n, r) for n in config.scenes for r in config.radii]
    rows: list[dict[str, Any]] = []
    thick: list[dict[str, Any]] = []

    def run(task: tuple[str, str, float]) -> None:
        kind, name, value = task
        if kind == "scene":
            rows.append(_scene_row(scenes[name], name, value, config))
        else:
            thick.append(_thick_row(scenes[name], name, value, config))

    interrupted = run_interruptible(tasks, run, "bench cspace", progress)
    return {
        "benchmark": "cspace",
        "inputs": {
            "scenes": list(config.scenes),
            "resolutions": list(config.resolutions),
            "repeats": config.repeats,
            "sampled_repeats": config.sampled_repeats,
            "radii": list(config.radii),
        },
        "interrupted": interrupted,
        "scenes": rows,
        "thick_links": thick,
        **run_metadata(),
    }


def format_cspace_report(record: dict[str, Any]) -> str:
    rows = [
        [
            r["scene"],
            r["resolution_deg"],
            1e3 * r["analytic_s"],
            1e3 * r["sampled_s"],
            f"{r['speedup']:.1f}x",
            f"{r['iou']:.4f}",
            r["touched_cells"],
            f"{100 * r['occupied_fraction']:.2f}%",
        ]
        for r in record["scenes"]
    ]
    out = [
        "C-space benchmark (medians after a warm-up; sampled: cell centres; IoU "
        "against the sampled grid plus the cells coal finds on point obstacles' curves; "
        "zero-thickness links)",
        format_table(
            rows,
            [
                "scene",
                "res deg",
                "analytic ms",
                "sampled ms",
                "speed-up",
                "IoU",
                "curve cells",
                "occupied",
            ],
        ),
    ]
    thick = [
        [
            t["scene"],
            t["radius_m"],
            t["k_cells"],
            f"{100 * t['wasted_free_fraction']:.1f}%",
            f"{t['nearest_obstacle_m']:.3f}",
            t["k_predicted_link1"],
            "-" if t["k_first_order"] is None else t["k_first_order"],
            f"{t['iou_minkowski_vs_coal']:.5f}",
            t["minkowski_misses"],
        ]
        for t in record["thick_links"]
    ]
    out += [
        "Thick links vs coal capsules (c): (a) the zero-thickness analytic C-space dilated by "
        "k cells; (b) the analytic C-space of the obstacles grown by r",
        format_table(
            thick,
            [
                "scene",
                "r m",
                "(a) k",
                "(a) free wasted",
                "nearest ρ m",
                "asin(r/ρ)/res",
                "σ/|∇σ|₁/res",
                "(b) IoU",
                "(b) misses",
            ],
        ),
    ]
    if record["interrupted"]:
        out.append("(interrupted: the rows above are the finished ones)")
    return "\n".join(out)
