"""Forward and inverse kinematics of the ABB IRB 120.

Run:  python examples/01_fk_ik.py [--headless]

Shows the conventions: SI units, quaternions (w, x, y, z), poses in the base frame.
"""

from __future__ import annotations

import argparse

import numpy as np

import armplan


def fk_ik_round_trip(seed: int = 0) -> dict[str, object]:
    """FK of a configuration, the same pose given as a quaternion, IK back, the check."""
    robot = armplan.load_robot("irb120")
    q = np.deg2rad([20.0, -10.0, 30.0, 45.0, -60.0, 90.0])
    pose = robot.fk(q)
    # a controller would send position [m] + quaternion (w, x, y, z)
    target = armplan.Pose.from_quaternion(pose.position, pose.quaternion_wxyz)
    result = armplan.ik.solve(robot, target, solver="clik", seed=seed)
    solution = result.nearest(q)
    return {"robot": robot, "q": q, "pose": target, "result": result, "solution": solution}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--headless", action="store_true", help="no windows (nothing to show)")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    out = fk_ik_round_trip(args.seed)
    pose, result = out["pose"], out["result"]
    print(f"tool0 position [m]: {np.round(pose.position, 6)}")
    print(f"tool0 quaternion (w, x, y, z): {np.round(pose.quaternion_wxyz, 6)}")
    print(f"IK: {result.status}, {len(result)} solution(s) in {1e3 * result.stats.time_s:.2f} ms")
    if out["solution"] is not None:
        err = out["robot"].fk(out["solution"]).error(pose)
        print(f"solution [deg]: {np.round(np.rad2deg(out['solution']), 4)}")
        print(f"error: {err.position_m:.1e} m, {err.rotation_rad:.1e} rad")
    return 0 if result.success else 1


if __name__ == "__main__":
    raise SystemExit(main())
