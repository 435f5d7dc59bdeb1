"""Plan to a pose and show it: every IK solution of the goal, the collision-free ones, a plan to
all of them at once, a TOPP-RA trajectory, the meshcat viewer.

The IRB 120 reaches past a crate that blocks the IK solution nearest its start: planning to
the nearest solution only (what one IK answer gives) cannot succeed, planning to the whole
free set does. Without ``--headless`` the viewer stays up (its URL is printed; Ctrl-C ends);
``--html`` saves the page, ``--png`` the joints over time.

Run:  python examples/08_plan_to_pose.py [--headless] [--html FILE] [--png FILE] [--time S]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from armplan.collision import load_scene
from armplan.pipeline import plan_to_pose

SCENE = Path(__file__).parent / "scenes" / "irb120_pick.yaml"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--headless", action="store_true", help="no live viewer")
    parser.add_argument("--html", help="save the viewer page here")
    parser.add_argument("--png", help="save the joint positions and velocities here")
    parser.add_argument("--time", type=float, default=5.0, help="time limit of the plan [s]")
    args = parser.parse_args(argv)
    scene = load_scene(SCENE)
    query = scene.query("pick")
    goal = scene.robot.fk(query.goal)
    result = plan_to_pose(scene, goal, query.start, time_limit=args.time)
    print(result.summary())
    nearest = min(result.solutions, key=lambda s: float(abs(s.q - query.start).sum()))
    print(f"the IK solution nearest the start: {nearest.describe()}")
    if args.png:
        from armplan.plots.pipeline import save_pipeline_figure

        print(f"figure: {save_pipeline_figure(scene, result, args.png)}")
    if args.html or not args.headless:
        from armplan.viz import view_result

        with view_result(scene, result) as view:
            if args.html:
                print(f"page: {view.save_html(args.html)}")
            if not args.headless:
                print(f"viewer: {view.url} (Ctrl-C to stop)")
                try:
                    while True:
                        time.sleep(3600)
                except KeyboardInterrupt:
                    pass
    return 0 if result.solved else 1


if __name__ == "__main__":
    raise SystemExit(main())
