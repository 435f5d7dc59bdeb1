"""``make demo`` / ``armplan demo``: FK and IK of the IRB 120 on built-in defaults.

Later issues grow this into the full pipeline (all IK solutions, collision filtering,
planning, the viewer).
"""

from __future__ import annotations

import numpy as np

from . import ik
from .robot import load_robot

__all__ = ["DEMO_Q_DEG", "run_demo"]

DEMO_Q_DEG = (30.0, 20.0, -15.0, 40.0, 50.0, -60.0)


def run_demo(seed: int = 0) -> str:
    """Run the demo and return its report as text."""
    robot = load_robot("irb120")
    q = np.deg2rad(DEMO_Q_DEG)
    pose = robot.fk(q)
    lines = [
        f"{robot.name}: {robot.dof} joints, end effector {robot.ee_frame}",
        f"FK at q = {list(DEMO_Q_DEG)} deg",
        f"  position [m]            {np.array2string(pose.position, precision=6)}",
        f"  quaternion (w, x, y, z) {np.array2string(pose.quaternion_wxyz, precision=6)}",
    ]
    sir = ik.solve(robot, pose, solver="sir", seed=seed)
    opw = ik.solve(robot, pose, solver="opw")
    lines.append(
        f"IK (sir, no initial guess): {sir.status}, all {len(sir)} solutions in "
        f"{1e3 * sir.stats.time_s:.2f} ms; the analytic OPW oracle has {len(opw)}"
    )
    for sol, label in zip(sir.solutions, sir.labels, strict=True):
        deg = ", ".join(f"{v:9.4f}" for v in np.rad2deg(sol))
        lines.append(f"  q = [{deg}] deg  {label}")
    result = ik.solve(robot, pose, solver="clik", seed=seed)
    lines.append(
        f"IK (clik, seed {seed}): {result.status}, {len(result)} solution(s), "
        f"{1e3 * result.stats.time_s:.2f} ms, {result.stats.iterations} iterations"
    )
    for sol, pe, re in zip(
        result.solutions, result.position_errors, result.rotation_errors, strict=True
    ):
        deg = ", ".join(f"{v:.4f}" for v in np.rad2deg(sol))
        lines.append(f"  q = [{deg}] deg  |dp| = {pe:.1e} m  |dR| = {re:.1e} rad")
        lines.append(f"  reproduces the target pose: {robot.fk(sol).isclose(pose)}")
    return "\n".join(lines)
