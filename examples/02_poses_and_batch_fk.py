"""Pose representations and batched forward kinematics on example-robot-data's UR5.

Run:  python examples/02_poses_and_batch_fk.py [--headless] [--n N]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

import armplan


def workspace_samples(n: int, seed: int = 0) -> tuple[np.ndarray, float]:
    """Tool positions (n, 3) [m] of n random in-limit UR5 configurations, and the time [s]."""
    robot = armplan.load_robot("ur5")
    Q = robot.random_configurations(n, seed)
    start = time.perf_counter()
    batch = robot.fk_batch(Q)
    return batch.position, time.perf_counter() - start


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--headless", action="store_true", help="no windows (nothing to show)")
    parser.add_argument("--n", type=int, default=10_000)
    args = parser.parse_args(argv)
    pose = armplan.Pose.from_euler([0.4, 0.1, 0.3], np.deg2rad([90, 30, 0]), "ZYZ")
    print(f"ZYZ (90, 30, 0) deg -> quaternion (w, x, y, z) {np.round(pose.quaternion_wxyz, 6)}")
    print(f"                   -> rpy [deg] {np.round(np.rad2deg(pose.rpy), 6)}")
    print(f"                   -> 4x4 matrix\n{np.round(pose.matrix, 6)}")
    points, seconds = workspace_samples(args.n)
    reach = np.linalg.norm(points, axis=1)
    print(
        f"UR5 fk_batch: {args.n} configurations in {1e3 * seconds:.1f} ms; "
        f"tool distance from base {reach.min():.3f}..{reach.max():.3f} m"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
