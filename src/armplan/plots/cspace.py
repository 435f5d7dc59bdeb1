"""Workspace | C-space figures of a planar 2R scene, obstacles in matching colours."""

from __future__ import annotations

import itertools
import math
import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from ..angles import TWO_PI, wrap_angle
from ..collision.obstacles import Box, ConvexMesh, Point, Polygon, Segment
from ..collision.scene import Scene
from ..collision.world import CollisionWorld
from ..cspace.scene_cspace import build_cspace, cspace_grid
from ..pose import Pose
from ._mpl import pyplot, save

__all__ = ["cspace_image", "densify", "draw_obstacle", "save_cspace_figure", "seam_pieces"]


def draw_obstacle(ax: Any, obstacle: Any, frame: Pose, color: Any) -> None:
    """``obstacle`` (placed in ``frame``) in the x-y plane of ``ax``."""
    T = frame @ obstacle.pose
    if isinstance(obstacle, Point):
        p = T.transform_points(obstacle.position)
        ax.plot(p[0], p[1], "o", color=color, ms=6)
    elif isinstance(obstacle, Segment):
        p = T.transform_points(obstacle.points)
        ax.plot(p[:, 0], p[:, 1], "-", color=color, lw=3)
    elif isinstance(obstacle, Polygon):
        v = T.transform_points(np.c_[obstacle.vertices, np.zeros(len(obstacle.vertices))])
        ax.fill(v[:, 0], v[:, 1], color=color, alpha=0.8)
    elif isinstance(obstacle, Box | ConvexMesh):
        from ..cspace.section import plane_section

        section = plane_section(obstacle, T)
        if section is not None:
            ax.fill(section[:, 0], section[:, 1], color=color, alpha=0.8)


def densify(path: Any, dense: int = 24) -> np.ndarray:
    """A joint path (k, 2) [rad] with ``dense`` points per segment, each the short way round."""
    pieces = [path[:1]]
    for a, b in itertools.pairwise(path):
        pieces.append(a + np.linspace(0, 1, dense)[1:, None] * wrap_angle(b - a))
    return np.concatenate(pieces)


def seam_pieces(Q: Any, lo: Any) -> list[np.ndarray]:
    """Configurations (m, 2) [rad] as polylines in degrees on the C-space grid from ``lo``,
    split where they cross a seam."""
    wrapped = np.degrees(lo + (np.asarray(Q) - lo) % TWO_PI)
    jumps = np.flatnonzero(np.abs(np.diff(wrapped, axis=0)).max(axis=1) > 180) + 1
    return [piece for piece in np.split(wrapped, jumps) if len(piece)]


def _draw_path(
    ax_w: Any, ax_c: Any, scene: Scene, path: Any, lo: Any, label: str, style: str
) -> None:
    """A joint path in the C-space (densified, split at the seams) and its tool trace."""
    Q = densify(path)
    tool = scene.robot.fk_batch(Q).position
    ax_w.plot(tool[:, 0], tool[:, 1], style, color="k", lw=1.5, label=label)
    for k, piece in enumerate(seam_pieces(Q, lo)):
        ax_c.plot(
            piece[:, 0], piece[:, 1], style, color="k", lw=1.8, label=label if k == 0 else None
        )
    ends = seam_pieces(Q[[0, -1]], lo)
    ax_c.plot(*ends[0][0], "ko", ms=6)
    ax_c.plot(*ends[-1][-1], "ks", ms=6)


def cspace_image(
    scene: Scene, colors: Any, method: str, resolution_deg: float, radius: float | None
) -> tuple[np.ndarray, np.ndarray, np.ndarray, Any]:
    """The 2R scene's C-space as an RGBA image (n1, n2, 4), each C-obstacle in its
    obstacle's colour; the grid's lower and upper corners [rad] and the grid."""
    grid = cspace_grid(scene.robot, resolution_deg)
    image = np.ones((*grid.shape, 4))
    for obstacle, color in zip(scene.obstacles, colors, strict=False):
        sub = Scene(
            scene.robot,
            CollisionWorld(scene.robot, [obstacle], scene.frames, link_radius=radius),
            (obstacle,),
            scene.frames,
            scene.link_radius,
            scene.source,
        )
        image[build_cspace(sub, method, resolution_deg).occupied] = color
    lo = np.asarray(grid.origin, dtype=float)
    hi = lo + grid.cell_size() * np.asarray(grid.shape)
    return image, lo, hi, grid


def save_cspace_figure(
    scene: Scene,
    path: str | os.PathLike[str],
    method: str = "analytic",
    resolution_deg: float = 1.0,
    q: ArrayLike | None = None,
    link_radius: float | None = None,
    paths: Mapping[str, ArrayLike] | None = None,
) -> Path:
    """Workspace (obstacles, the arm at ``q`` [rad]) beside the C-space (each obstacle's
    C-obstacle in its colour, ``q`` marked), written atomically as PNG; ``link_radius``
    [m] overrides the scene's (thick links). ``paths`` (label → (k, 2) [rad]) are drawn in
    both: joint-space segments in the C-space (split where they wrap), the tool's trace in the
    workspace."""
    radius = scene.world.link_radius if link_radius is None else link_radius
    plt = pyplot()
    q = np.array([0.6, -0.9]) if q is None else np.asarray(q, dtype=float)
    colors = plt.cm.tab10(np.arange(max(len(scene.obstacles), 1)) % 10)
    fig, (ax_w, ax_c) = plt.subplots(1, 2, figsize=(12, 5.6))
    reach = sum(
        float(np.linalg.norm(j.placement_translation)) for j in scene.robot.chain.joints[1:]
    ) + float(
        np.linalg.norm(scene.robot.model.frames[scene.robot.ee_frame_id].placement.translation)
    )
    ax_w.add_patch(plt.Circle((0, 0), reach, fill=False, ls="--", color="0.7"))
    for obstacle, color in zip(scene.obstacles, colors, strict=False):
        frame = scene.frames.get(obstacle.frame, Pose.identity())
        draw_obstacle(ax_w, obstacle, frame, color)
    frames = scene.robot.fk_frames(q)
    pts = np.array(
        [[0.0, 0.0]]
        + [frames[n].position[:2] for n in scene.robot.joint_names[1:]]
        + [frames[scene.robot.ee_frame].position[:2]]
    )
    width = 3 if not radius else max(3.0, 2 * radius * 72 * 5.6 / (2.2 * reach))
    ax_w.plot(pts[:, 0], pts[:, 1], "-o", color="k", lw=width, ms=5, solid_capstyle="round")
    ax_w.set_aspect("equal")
    ax_w.set_xlim(-reach * 1.1, reach * 1.1)
    ax_w.set_ylim(-reach * 1.1, reach * 1.1)
    ax_w.set_title(f"workspace, q = ({math.degrees(q[0]):.0f}°, {math.degrees(q[1]):.0f}°)")
    ax_w.set_xlabel("x [m]")
    ax_w.set_ylabel("y [m]")
    image, lo, hi, grid = cspace_image(scene, colors, method, resolution_deg, radius)
    ax_c.imshow(
        np.transpose(image, (1, 0, 2)),
        origin="lower",
        extent=(*np.degrees(lo[:1]), *np.degrees(hi[:1]), *np.degrees(lo[1:]), *np.degrees(hi[1:])),
        interpolation="nearest",
    )
    ax_c.plot(*np.degrees(lo + (np.asarray(q) - lo) % TWO_PI), "k*", ms=14)
    styles = ("-", "--", ":", "-.")
    for (label, joint_path), style in zip((paths or {}).items(), styles, strict=False):
        _draw_path(ax_w, ax_c, scene, np.asarray(joint_path, dtype=float), lo, label, style)
    if paths:
        ax_c.legend(loc="upper right", fontsize=8)
    ax_c.set_xlabel("θ1 [deg]")
    ax_c.set_ylabel("θ2 [deg]")
    thick = f", links r = {radius:g} m" if radius else ""
    kind = "torus" if grid.torus else "joint limits"
    ax_c.set_title(f"C-space ({method}, {resolution_deg:g}° cells, {kind}{thick})")
    fig.tight_layout()
    try:
        return save(fig, path, 100)
    finally:
        plt.close(fig)
