"""Plan every query of a scene with several planners; print what each found and what it cost.

A* on the explicit (conservative) C-space and OMPL's RRTConnect side by side, each path
re-checked state by state and motion by motion (a motion the query's checker certified already
by its certificate). With ``--png`` the 2R arm's paths are drawn in
the workspace and the C-space: a path short in joint space is not straight for the tool.

Run:  python examples/06_plan_queries.py [--headless] [--scene FILE] [--png FILE] [--time S]
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from armplan.collision import load_scene
from armplan.planning import plan

DEFAULT_SCENE = Path(__file__).parent / "scenes" / "five_obstacles.yaml"


def plan_queries(
    scene_path: str | Path,
    planners: tuple[str, ...] = ("astar", "RRTConnect"),
    time_limit: float = 1.0,
) -> list[dict[str, Any]]:
    """One row per (query, planner): status, time, length, explored states, the path. Each
    plan stops when it has a path, or after ``time_limit`` [s]."""
    scene = load_scene(scene_path)
    rows = []
    for query in scene.queries:
        for name in planners:
            result = plan(
                scene.world, query.start, query.goal, planner=name, simplify=True,
                time_limit=time_limit,
            )  # fmt: skip
            rows.append({"query": query.name, "planner": name, "result": result})
    return rows


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--headless", action="store_true", help="no windows (nothing to show)")
    parser.add_argument("--scene", default=str(DEFAULT_SCENE))
    parser.add_argument("--png", help="workspace | C-space figure of the first query (2R arm)")
    parser.add_argument("--time", type=float, default=1.0, help="time limit of each plan [s]")
    args = parser.parse_args(argv)
    rows = plan_queries(args.scene, time_limit=args.time)
    for row in rows:
        r = row["result"]
        print(
            f"{row['query']:>4} {row['planner']:>10}: {r.status}, {1e3 * r.time_s:7.1f} ms, "
            f"length {r.length:.3f} rad, {r.explored} states explored, "
            f"{r.configurations_checked} configurations checked"
        )
    if args.png:
        from armplan.plots.cspace import save_cspace_figure

        scene = load_scene(args.scene)
        first = [row for row in rows if row["query"] == rows[0]["query"]]
        paths = {row["planner"]: row["result"].path for row in first if row["result"].solved}
        print(
            f"figure: {save_cspace_figure(scene, args.png, q=scene.queries[0].start, paths=paths)}"
        )
    return 0 if all(row["result"].solved for row in rows) else 1


if __name__ == "__main__":
    raise SystemExit(main())
