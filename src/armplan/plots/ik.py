"""IK figures: the SIR filter's uncertainty per level, and all solutions as ghost arms."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import numpy as np

from ..ik.base import IKResult
from ..robot.model import Robot
from ._mpl import pyplot, save

__all__ = ["plot_ghost_arms", "plot_uncertainty", "save_ik_figure"]


def _stages(result: IKResult) -> list[list[Any]]:
    """The filter levels split where the level index restarts (arm, then wrist filter)."""
    stages: list[list[Any]] = []
    for level in result.levels:
        if level.level == 0:
            stages.append([])
        stages[-1].append(level)
    return stages


def plot_uncertainty(result: IKResult, ax: Any = None) -> Any:
    """Fraction of the search volume still alive after each level (log scale), per filter."""
    plt = pyplot()
    ax = ax or plt.figure().add_subplot()
    names = ["joints 1-3 (wrist centre)", "joints 4-6 (orientation)"]
    stages = _stages(result)
    for k, stage in enumerate(stages):
        label = names[k] if len(stages) == 2 else "all joints"
        ax.semilogy([1.0, *[s.volume_fraction for s in stage]], "o-", label=label)
    ax.set_xlabel("filter level (0 = before the first weighting)")
    ax.set_ylabel("fraction of joint-space volume alive")
    ax.set_title("SIR uncertainty of the solution location")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    return ax


def _skeleton(robot: Robot, q: np.ndarray) -> np.ndarray:
    """Points (m, 3): base, each joint origin, the end effector."""
    frames = robot.fk_frames(q)
    pts = [np.zeros(3)] + [frames[name].position for name in robot.joint_names]
    pts.append(frames[robot.ee_frame].position)
    return np.array(pts)


def plot_ghost_arms(robot: Robot, result: IKResult, ax: Any = None, highlight: int = 0) -> Any:
    """Every solution drawn as a translucent stick arm; solution ``highlight`` drawn solid."""
    plt = pyplot()
    ax = ax or plt.figure().add_subplot(projection="3d")
    colors = plt.cm.viridis(np.linspace(0, 1, max(len(result), 1)))
    for i, q in enumerate(result.solutions):
        pts = _skeleton(robot, q)
        solid = i == highlight
        label = result.labels[i] if result.labels else f"solution {i}"
        ax.plot(
            pts[:, 0],
            pts[:, 1],
            pts[:, 2],
            "-o",
            color=colors[i],
            alpha=1.0 if solid else 0.35,
            lw=3 if solid else 1.5,
            ms=3,
            label=label if i < 12 else None,
        )
    p = result.target.position
    ax.scatter([p[0]], [p[1]], [p[2]], marker="*", s=150, color="red", label="target")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    ax.set_title(f"{robot.name}: {len(result)} IK solutions ({result.solver})")
    ax.legend(fontsize=6, loc="upper left")
    return ax


def save_ik_figure(robot: Robot, result: IKResult, path: str | os.PathLike[str]) -> Path:
    """Ghost arms and (for SIR) the uncertainty plot side by side, written atomically as PNG."""
    plt = pyplot()
    fig = plt.figure(figsize=(12, 5))
    plot_ghost_arms(robot, result, fig.add_subplot(1, 2, 1, projection="3d"))
    if result.levels:
        plot_uncertainty(result, fig.add_subplot(1, 2, 2))
    fig.tight_layout()
    try:
        return save(fig, path, 110)
    finally:
        plt.close(fig)
