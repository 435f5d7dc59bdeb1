"""Figures of a plan to a pose.

A planar 2R arm: the workspace beside the C-space (the thesis's figures 7.1–7.4): the
obstacles and their C-obstacles in matching colours, the arm at the start (black) and at each
IK solution of the goal (green where free, red where blocked), the planned path in both
spaces (the timed trajectory) — a path straight in the C-space is not straight in the
workspace. Other robots: joint
positions and velocities over the trajectory's time, with the limits dashed.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import numpy as np

from ..collision.scene import Scene
from ..pose import Pose
from ._mpl import pyplot, save
from .cspace import cspace_image, densify, draw_obstacle, seam_pieces

__all__ = ["save_pipeline_figure"]

GOAL_COLOURS = {"free": "tab:green", "collision": "tab:red", "too_close": "tab:orange"}


def save_pipeline_figure(scene: Scene, result: Any, path: str | os.PathLike[str]) -> Path:
    """The figure of ``result`` (a :class:`~armplan.pipeline.PipelineResult`) on ``scene``
    (see the module doc), written atomically as PNG."""
    plt = pyplot()
    planar = scene.robot.name == "planar2r" and scene.robot.dof == 2
    fig = _planar(plt, scene, result) if planar else _joints(plt, scene, result)
    fig.tight_layout()
    try:
        return save(fig, path, 100)
    finally:
        plt.close(fig)


def _planar(plt: Any, scene: Scene, result: Any) -> Any:
    robot = scene.robot
    fig, (ax_w, ax_c) = plt.subplots(1, 2, figsize=(12, 5.6))
    colors = plt.cm.tab10(np.arange(max(len(scene.obstacles), 1)) % 10)
    for obstacle, color in zip(scene.obstacles, colors, strict=False):
        draw_obstacle(ax_w, obstacle, scene.frames.get(obstacle.frame, Pose.identity()), color)
    image, lo, hi, _ = cspace_image(scene, colors, "analytic", 1.0, scene.world.link_radius)
    extent = (*np.degrees(lo[:1]), *np.degrees(hi[:1]), *np.degrees(lo[1:]), *np.degrees(hi[1:]))
    ax_c.imshow(np.transpose(image, (1, 0, 2)), origin="lower", extent=extent)
    arms = [(result.start, "k", "start")] + [
        (s.q, GOAL_COLOURS[s.status], f"goal IK #{i} ({s.status})")
        for i, s in enumerate(result.solutions)
        if s.status in GOAL_COLOURS
    ]
    for q, color, label in arms:
        pts = _skeleton(robot, q)
        ax_w.plot(pts[:, 0], pts[:, 1], "-o", color=color, lw=3, ms=4, label=label)
        ax_c.plot(*seam_pieces(np.asarray(q)[None], lo)[0][0], "o", color=color, ms=9, mfc="w")
    if result.trajectory is not None:  # what the robot does: the timed trajectory
        tool = result.tool_path
        ax_w.plot(tool[:, 0], tool[:, 1], "--", color="m", lw=1.8, label="tool path")
        for piece in seam_pieces(result.trajectory.positions, lo):
            ax_c.plot(piece[:, 0], piece[:, 1], "-", color="m", lw=2)
    elif result.plan is not None and len(result.plan.path):  # a path that was not timed
        for piece in seam_pieces(densify(result.plan.path), lo):
            ax_c.plot(piece[:, 0], piece[:, 1], "--", color="m", lw=2)
    goal = result.goal.position
    ax_w.plot(goal[0], goal[1], "*", color="m", ms=14, label="goal")
    reach = float(np.max(np.linalg.norm(_skeleton(robot, np.zeros(2))[:, :2], axis=1)))
    ax_w.set_xlim(-1.1 * reach, 1.1 * reach)
    ax_w.set_ylim(-1.1 * reach, 1.1 * reach)
    ax_w.set_aspect("equal")
    ax_w.legend(loc="lower left", fontsize=7)
    ax_w.set_title(f"workspace: {result.status}", fontsize=10)
    ax_w.set_xlabel("x [m]")
    ax_w.set_ylabel("y [m]")
    ax_c.set_xlabel("θ1 [deg]")
    ax_c.set_ylabel("θ2 [deg]")
    ax_c.set_title(f"C-space: {result.planner}, goals {result.choose}", fontsize=10)
    return fig


def _joints(plt: Any, scene: Scene, result: Any) -> Any:
    robot = scene.robot
    fig, (ax_q, ax_v) = plt.subplots(2, 1, figsize=(10, 7), sharex=True)
    traj = result.trajectory
    colors = plt.cm.tab10(np.arange(robot.dof) % 10)
    if traj is not None:
        for j, color in enumerate(colors):
            ax_q.plot(traj.times, traj.positions[:, j], color=color, label=f"θ{j + 1}")
            ax_q.axhline(robot.lower[j], color=color, ls=":", lw=0.8)
            ax_q.axhline(robot.upper[j], color=color, ls=":", lw=0.8)
            ax_v.plot(traj.times, traj.velocities[:, j], color=color)
            for sign in (-1, 1):
                ax_v.axhline(sign * traj.velocity_limits[j], color=color, ls="--", lw=0.8)
        ax_q.legend(loc="upper right", fontsize=8, ncol=robot.dof)
    ax_q.set_ylabel("joint position [rad]")
    ax_v.set_ylabel("joint velocity [rad/s]")
    ax_v.set_xlabel("time [s]")
    duration = f", {traj.duration:.2f} s ({traj.method})" if traj is not None else ""
    ax_q.set_title(f"{robot.name}: {result.status}{duration}", fontsize=10)
    return fig


def _skeleton(robot: Any, q: Any) -> np.ndarray:
    frames = robot.fk_frames(q)
    pts = [np.zeros(3)] + [frames[name].position for name in robot.joint_names]
    pts.append(frames[robot.ee_frame].position)
    return np.array(pts)
