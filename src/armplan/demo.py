"""``make demo`` / ``armplan demo``: the pose-to-trajectory pipeline on built-in defaults.

Two scenes, both built in (no file needed): a planar 2R arm reaching a point among three
obstacles (both elbow solutions, A* on its C-space), and the IRB 120 reaching past a crate
that blocks the IK solution nearest its start (the same scene as
``examples/scenes/irb120_pick.yaml``). For each: all IK solutions, the free ones, a plan to
them, a TOPP-RA trajectory; a summary table, the figures and the viewer pages under
``out/demo/``.
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

import numpy as np

from ._table import format_table
from .collision.scene import Scene, parse_scene
from .pipeline import PipelineResult, plan_to_pose

__all__ = ["IRB120_PICK", "PLANAR_2R", "run_demo"]

PLANAR_2R: dict[str, Any] = {
    "robot": {"name": "planar2r", "l1": 1.0, "l2": 0.8, "link_radius": 0.0},
    "obstacles": [
        {"type": "point", "position": [1.45, 0.35], "name": "pin"},
        {"type": "segment", "points": [[-0.4, 1.2], [0.5, 1.35]], "name": "rail"},
        {
            "type": "polygon",
            "vertices": [[0.9, -0.9], [1.4, -0.7], [1.0, -0.4]],
            "name": "triangle",
        },
    ],
    "queries": [{"name": "reach", "start": [-47.2, 4.1], "goal": [30.0, 60.0], "degrees": True}],
}
PLANAR_2R_GOAL = (0.9, 0.9)  # [m] a point: both elbow solutions reach it

IRB120_PICK: dict[str, Any] = {
    "robot": {"name": "irb120"},
    "obstacles": [
        {
            "type": "box",
            "name": "crate",
            "size": [0.188, 0.078, 0.072],
            "pose": {"position": [0.112, -0.164, 0.404]},
        }
    ],
    "queries": [
        {
            "name": "pick",
            "degrees": True,
            "start": [0.0, -20.0, 30.0, 0.0, 60.0, 0.0],
            "goal": [152.19, -86.61, -67.44, -42.37, -27.68, 82.95],
        }
    ],
}


def run_demo(seed: int = 0, out: str | Path = "out/demo", time_limit: float = 5.0) -> str:
    """Run both pipelines, write figures and pages under ``out``; the report as text.
    ``time_limit`` [s] bounds each plan (a planner stops when it has a path)."""
    from .plots.pipeline import save_pipeline_figure
    from .viz import view_result

    folder = Path(out)
    t0 = time.perf_counter()
    planar = parse_scene(PLANAR_2R, "<demo: planar 2R>")
    irb = parse_scene(IRB120_PICK, "<demo: IRB 120 and crate>")
    pick = irb.query("pick")
    runs: list[tuple[str, Scene, PipelineResult]] = [
        (
            "planar 2R → (0.9, 0.9)",
            planar,
            plan_to_pose(
                planar,
                PLANAR_2R_GOAL,
                planar.query("reach").start,
                planner="astar",
                seed=seed,
                time_limit=time_limit,
            ),
        ),
        (
            "IRB 120 past the crate",
            irb,
            plan_to_pose(
                irb, irb.robot.fk(pick.goal), pick.start, seed=seed, time_limit=time_limit
            ),
        ),
    ]
    files: list[Path] = []
    for (_, scene, result), stem in zip(runs, ("planar2r", "irb120"), strict=True):
        files.append(save_pipeline_figure(scene, result, folder / f"{stem}.png"))
        with view_result(scene, result) as view:
            files.append(view.save_html(folder / f"{stem}.html"))
    lines = [_table(runs), ""]
    for name, _, result in runs:
        lines.append(f"{name}: {result.message}")
    goal = irb.robot.fk(pick.goal)
    quaternion = " ".join(f"{v:.4f}" for v in goal.quaternion_wxyz)
    position = " ".join(f"{v:.4f}" for v in goal.position)
    lines += [
        "",
        "files:",
        *[f"  {f}" for f in files],
        "",
        "the commands below run in the venv (. .venv/bin/activate) or wherever armplan is",
        "installed; the live viewer (meshcat, in the browser; Ctrl-C stops it):",
        "  armplan view --scene examples/scenes/irb120_pick.yaml --query pick",
        "the IRB 120 goal from the shell:",
        f"  armplan plan-pose --scene examples/scenes/irb120_pick.yaml --goal-position {position}"
        f" --goal-quaternion {quaternion} --start 0 -20 30 0 60 0 --degrees",
        f"demo wall time {time.perf_counter() - t0:.1f} s",
    ]
    return "\n".join(lines)


def _table(runs: list[tuple[str, Scene, PipelineResult]]) -> str:
    rows = []
    for name, _, r in runs:
        c, plan = r.counts(), r.plan
        rows.append(
            [
                name,
                r.status,
                len(r.solutions),
                c["free"],
                f"{c['collision']} collide, {c['too_close']} close, {c['outside_limits']} limits",
                r.planner,
                f"{1e3 * plan.solve_time_s:.1f}" if plan is not None else "-",
                f"{1e3 * plan.simplify_time_s:.1f}" if plan is not None else "-",
                f"{plan.length:.3f}" if plan is not None and np.isfinite(plan.length) else "-",
                f"{r.trajectory.duration:.2f}" if r.trajectory is not None else "-",
            ]
        )
    header = ["scene", "status", "IK solutions", "free", "rejected", "planner", "plan ms",
              "simplify ms", "path length", "trajectory s"]  # fmt: skip
    return format_table(rows, header)
