"""Load a scene file and query the collision world: collisions, signed distance, batches.

Run:  python examples/04_collision_scene.py [--headless] [--scene FILE]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from armplan.collision import load_scene

DEFAULT_SCENE = Path(__file__).parent / "scenes" / "five_obstacles.yaml"


def free_fraction(scene_path: str | Path, n: int = 20_000, seed: int = 0) -> dict[str, object]:
    """Fraction of random configurations that are collision-free, and the batch speed."""
    scene = load_scene(scene_path)
    Q = scene.robot.random_configurations(n, seed)
    start = time.perf_counter()
    hits = scene.world.in_collision_batch(Q)
    seconds = time.perf_counter() - start
    return {"scene": scene, "free": float(1.0 - hits.mean()), "us_per_check": 1e6 * seconds / n}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--headless", action="store_true", help="no windows (nothing to show)")
    parser.add_argument("--scene", default=str(DEFAULT_SCENE))
    parser.add_argument("--n", type=int, default=20_000)
    args = parser.parse_args(argv)
    out = free_fraction(args.scene, args.n)
    scene = out["scene"]
    print(
        f"{scene.world}: {100 * out['free']:.1f} % of {args.n} random configurations free, "
        f"{out['us_per_check']:.1f} µs per check (batched)"
    )
    for q_deg in ([0, 0], [20, 30], [90, -45], [180, 10]):
        q = np.deg2rad(q_deg)
        d = scene.world.distance(q)
        state = "collision" if scene.world.in_collision(q) else "free"
        print(f"  q = {q_deg} deg: {state:9s} closest {d.pair[1]} at {d.distance:+.4f} m")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
