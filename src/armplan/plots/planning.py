"""Planning figures: the path of each planner on the space it planned in, with what it explored.

For a point robot the space is its map; for the planar 2R arm, its C-space (degrees, each
C-obstacle in its obstacle's colour). On top, per planner: a grid search's expanded cells
(shaded), a LOS walk's candidate segments (free ones green, blocked ones red: the rotated sight
lines), the path (dashed when it stops short of the goal), start ○ and goal □. One panel per
planner, side by side: A* beside LOS on the same query (the thesis's figures 6.4 and 6.22), LOS
failing beside a planner that does not (figure 6.21).
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..collision.scene import Scene
from ..errors import InvalidArgumentError
from ..planning.plan import PlanResult
from ..pose import Pose
from ._mpl import pyplot, save
from .cspace import cspace_image, densify, draw_obstacle, seam_pieces

__all__ = ["figure_unsupported", "save_plan_figure"]

MAX_SEGMENTS = 4000  # candidate segments drawn per panel (evenly thinned beyond)


def save_plan_figure(
    scene: Scene,
    results: Mapping[str, PlanResult],
    path: str | os.PathLike[str],
    start: NDArray[np.float64] | None = None,
    goal: NDArray[np.float64] | None = None,
) -> Path:
    """One panel per ``results`` entry (label → result) on ``scene``'s space (see the module
    doc), written atomically as PNG. ``start`` / ``goal`` default to each path's ends.

    Raises:
        InvalidArgumentError: the scene's robot is neither a point robot nor a planar 2R arm.
    """
    robot = scene.robot
    why = figure_unsupported(robot)
    if why is not None:
        raise InvalidArgumentError(why)
    planar = robot.name == "planar2r"
    plt = pyplot()
    n = max(len(results), 1)
    fig, axes = plt.subplots(1, n, figsize=(5.6 * n, 5.4), squeeze=False)
    colors = plt.cm.tab10(np.arange(max(len(scene.obstacles), 1)) % 10)
    radius = scene.world.link_radius
    background = cspace_image(scene, colors, "analytic", 1.0, radius) if planar else None
    for ax, (label, result) in zip(axes[0], results.items(), strict=False):
        if background is not None:
            image, lo, hi, _ = background
            extent = (*np.degrees(lo[:1]), *np.degrees(hi[:1]), *np.degrees(lo[1:]),
                      *np.degrees(hi[1:]))  # fmt: skip
            ax.imshow(np.transpose(image, (1, 0, 2)), origin="lower", extent=extent,
                      interpolation="nearest")  # fmt: skip
            ax.set_xlabel("θ1 [deg]")
            ax.set_ylabel("θ2 [deg]")
        else:
            lo, hi = np.asarray(robot.lower, float), np.asarray(robot.upper, float)
            for obstacle, color in zip(scene.obstacles, colors, strict=False):
                draw_obstacle(ax, obstacle, scene.frames.get(obstacle.frame, Pose.identity()),
                              color)  # fmt: skip
            ax.set_xlim(lo[0], hi[0])
            ax.set_ylim(lo[1], hi[1])
            ax.set_xlabel("x [m]")
            ax.set_ylabel("y [m]")
        view = _View(planar, lo)
        _draw_exploration(ax, result.exploration, view)
        if len(result.path):
            style = "-" if result.solved else "--"
            for piece in view.polyline(result.path):
                ax.plot(piece[:, 0], piece[:, 1], style, color="k", lw=2)
        ends = [
            e
            for e in (
                start if start is not None else (result.path[0] if len(result.path) else None),
                goal if goal is not None else (result.path[-1] if len(result.path) else None),
            )
        ]
        for end, marker in zip(ends, ("o", "s"), strict=True):
            if end is not None:
                ax.plot(*view.point(np.asarray(end, float)), marker, color="k", ms=8, mfc="w")
        ax.set_aspect("equal")
        stop = result.exploration.get("stop")
        why = f", LOS stopped: {stop}" if stop and stop != "solved" else ""
        ax.set_title(
            f"{label}: {result.status}, {1e3 * result.time_s:.1f} ms, "
            f"{result.explored} explored{why}",
            fontsize=9,
        )
    fig.tight_layout()
    try:
        return save(fig, path, 100)
    finally:
        plt.close(fig)


def figure_unsupported(robot: Any) -> str | None:
    """Why :func:`save_plan_figure` cannot draw ``robot``'s scenes, or None when it can."""
    if robot.name == "point2d" or (robot.name == "planar2r" and robot.dof == 2):
        return None
    return (
        "planning figures draw a point robot's map or a planar 2R arm's C-space; this "
        f"scene's robot is {robot.name!r}"
    )


class _View:
    """Configurations to plot coordinates: metres for a map, wrapped degrees for the C-space
    (lines split where they cross a seam)."""

    def __init__(self, planar: bool, lower: NDArray[np.float64]) -> None:
        self.planar, self.lower = planar, lower

    def point(self, q: NDArray[np.float64]) -> NDArray[np.float64]:
        return seam_pieces(q[None], self.lower)[0][0] if self.planar else q

    def polyline(self, Q: NDArray[np.float64]) -> list[NDArray[np.float64]]:
        """``Q`` (k, 2) joined by straight joint-space segments, in plot coordinates."""
        return seam_pieces(densify(Q), self.lower) if self.planar else [Q]

    def segment(self, origin: NDArray[np.float64], move: NDArray[np.float64]) -> list[Any]:
        """origin → origin + move as given (a sight line may turn a joint by more than π)."""
        if not self.planar:
            return [np.array([origin, origin + move])]
        pieces = seam_pieces(origin + np.linspace(0, 1, 12)[:, None] * move, self.lower)
        return [p for p in pieces if len(p) > 1]


def _draw_exploration(ax: Any, exploration: Mapping[str, Any], view: _View) -> None:
    from matplotlib.collections import LineCollection

    expanded = exploration.get("expanded")
    if expanded is not None and len(expanded):
        pts = np.array([view.point(q) for q in np.asarray(expanded)])
        ax.scatter(pts[:, 0], pts[:, 1], s=2, color="tab:blue", alpha=0.25, lw=0,
                   label=f"expanded cells ({len(pts)})")  # fmt: skip
    origins = exploration.get("segment_origins")
    if origins is not None and len(origins):
        moves, free = exploration["segment_moves"], exploration["segment_free"]
        keep = np.unique(
            np.linspace(0, len(origins) - 1, min(len(origins), MAX_SEGMENTS)).astype(int)
        )
        for flag, color in ((False, "tab:red"), (True, "tab:green")):
            lines = [
                piece
                for i in keep
                if bool(free[i]) == flag
                for piece in view.segment(np.asarray(origins[i]), np.asarray(moves[i]))
            ]
            if lines:
                ax.add_collection(LineCollection(lines, colors=color, linewidths=0.4, alpha=0.35))
        points = exploration.get("points")
        if points is not None and len(points):
            pts = np.array([view.point(q) for q in np.asarray(points)])
            ax.plot(pts[:, 0], pts[:, 1], ".", color="k", ms=2)
