"""The Line-Of-Sight planners beside A* and RRTConnect, and the thesis's LOS figures.

Prints, per query, what each planner found and what it cost (time, collision checks, states
explored). With ``--png FILE``: A* beside LOS on the 2R arm's C-space, the explored cells
against the rotated sight lines (the thesis's figures 6.4 and 6.22), in FILE; beside it
``<FILE>_map.png`` (the I-shaped map) and ``<FILE>_trap.png`` (figure 6.21: published LOS
failing where a path exists, LOS+RRTConnect and A* solving it).

Run:  python examples/07_los_figures.py [--headless] [--png FILE]
"""

from __future__ import annotations

import argparse
from pathlib import Path

from armplan.collision import load_scene
from armplan.planning import plan
from armplan.plots.planning import save_plan_figure

SCENES = Path(__file__).parent / "scenes"
FIGURES = (  # (suffix, scene, query, planners, validity)
    ("", "five_obstacles.yaml", "q2", ("astar", "LOS"), "grid"),
    ("_map", "map_i_shape.yaml", "long_positive", ("astar", "LOS", "LOS*"), "world"),
    ("_trap", "map_trap.yaml", "zigzag", ("LOS", "LOS+RRTConnect", "astar"), "world"),
)


def compare(scene_file: str, query: str, planners: tuple[str, ...], validity: str) -> dict:
    """Each planner on one query: label → PlanResult."""
    scene = load_scene(SCENES / scene_file)
    q = scene.query(query)
    return {
        name: plan(scene.world, q.start, q.goal, planner=name, validity=validity, seed=1)
        for name in planners
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--headless", action="store_true", help="no windows (nothing to show)")
    parser.add_argument("--png", help="A* beside LOS on the C-space; _map and _trap beside it")
    args = parser.parse_args(argv)
    for suffix, scene_file, query, planners, validity in FIGURES:
        results = compare(scene_file, query, planners, validity)
        print(f"{scene_file} {query} ({validity} validity):")
        for name, r in results.items():
            stop = r.exploration.get("stop")
            why = f"  LOS stopped: {stop} ({r.exploration['reason']})" if stop else ""
            print(
                f"  {name:15s} {r.status:12s} {1e3 * r.time_s:7.1f} ms  "
                f"{r.configurations_checked:8d} checks  {r.explored:6d} explored{why}"
            )
        if args.png:
            target = Path(args.png)
            target = target.with_name(f"{target.stem}{suffix}{target.suffix}")
            scene = load_scene(SCENES / scene_file)
            q = scene.query(query)
            print(f"  figure: {save_plan_figure(scene, results, target, q.start, q.goal)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
