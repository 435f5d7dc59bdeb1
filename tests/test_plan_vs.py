"""``armplan bench plan --vs roboplan``: roboplan sees armplan's world, the comparison runs on
budgets of runs and re-checks every path, bad input is one line."""

from __future__ import annotations

import json

import numpy as np
import pytest

from armplan.cli import main
from armplan.collision import CollisionWorld, load_scene
from armplan.collision.obstacles import Capsule
from armplan.errors import InvalidArgumentError
from armplan.planning import plan
from armplan.pose import Pose
from budgets import NO_CLOCK

pytest.importorskip("roboplan")

from armplan.bench.plan_vs import (
    PlanVsConfig,
    recheck,
    roboplan_scene,
    run_plan_vs_roboplan,
)


@pytest.mark.parametrize("name", ["panda_pyroboplan", "irb120_opening", "irb120_pick"])
def test_roboplan_sees_the_world_armplan_checks(name):
    """roboplan's verdict (its own Pinocchio and coal) equals coal's through armplan on
    random configurations: the same robot, obstacles, placements and checked pairs."""
    scene = load_scene(f"examples/scenes/{name}.yaml")
    world = scene.world
    rscene, names, full = roboplan_scene(world)
    assert names == list(scene.robot.joint_names)
    Q = scene.robot.random_configurations(400, np.random.default_rng(3))
    mine = world.exact_in_collision_batch(Q)
    rscene.setJointPositions(full)
    theirs = np.array([rscene.hasCollisions(rscene.toFullJointPositions("arm", q)) for q in Q])
    assert 0.1 < mine.mean() < 0.9  # both verdicts occur
    assert np.array_equal(mine, theirs)


def test_a_world_roboplan_cannot_see_is_refused():
    scene = load_scene("examples/scenes/irb120_table.yaml")
    with pytest.raises(InvalidArgumentError, match="margin"):
        roboplan_scene(scene.world.expanded(0.01))


def test_a_shape_roboplan_lacks_is_named():
    scene = load_scene("examples/scenes/irb120_table.yaml")
    rod = Capsule(name="rod", radius=0.02, length=0.3, pose=Pose.from_rpy([0.6, 0, 0.5], [0, 0, 0]))
    world = CollisionWorld(scene.robot, [rod])
    with pytest.raises(InvalidArgumentError, match="obstacle:rod#0.*Capsule"):
        roboplan_scene(world)


def test_the_recheck_finds_a_clipped_corner():
    """A straight path whose ends are free but which crosses the table collides on the
    re-check; a path plan() certified between the same ends does not."""
    scene = load_scene("examples/scenes/irb120_table.yaml")
    world = scene.world
    rng = np.random.default_rng(5)
    Q = scene.robot.random_configurations(400, rng)
    free = Q[~world.exact_in_collision_batch(Q)]
    for a, b in zip(free[::2], free[1::2], strict=False):
        mid = (a + b) / 2
        if world.exact_in_collision(mid):
            break
    else:
        pytest.fail("no free pair whose midpoint collides")
    assert recheck(world, np.stack([a, b]), 1e-3)
    certified = plan(world, a, b, seed=0, **NO_CLOCK)
    assert certified.solved and not recheck(world, certified.path, 1e-3)


def test_the_comparison_reports_every_planner_and_rechecks_armplans_paths(tmp_path, capsys):
    """One query, one seed: a row per planner (armplan and roboplan at both steps) with its
    whole-call time; every path armplan returns re-checks clean (its guarantee); the JSON
    holds the runs and the summary."""
    config = PlanVsConfig(suite=("examples/scenes/irb120_table.yaml",), runs=1, time_limit=2.0)
    record = run_plan_vs_roboplan(config)
    assert record["planners"] == [
        "armplan RRTC", "armplan RRTConnect", "roboplan 0.05 rad", "roboplan 0.005 rad",
    ]  # fmt: skip
    queries = len(load_scene("examples/scenes/irb120_table.yaml").queries)
    assert len(record["runs"]) == 4 * queries
    mine = [r for r in record["runs"] if r["planner"].startswith("armplan") and r["solved"]]
    assert not any(r["collides"] for r in mine)  # solved or not within the limit: never bad
    assert {r["scene"] for r in record["summary"]} == {"irb120_table", "all"}
    out = tmp_path / "vs"
    code = main(
        [
            "bench", "plan", "--vs", "roboplan", "--suite", "examples/scenes/irb120_table.yaml",
            "--runs", "1", "--time", "2", "--out", str(out), "--quiet",
        ]
    )  # fmt: skip
    text = capsys.readouterr().out
    assert code == 0 and "roboplan 0.05 rad" in text and "armplan / it" in text
    saved = json.loads((out / "vs_roboplan.json").read_text())
    assert saved["benchmark"] == "plan_vs_roboplan" and len(saved["runs"]) == 4 * queries


def test_options_of_the_other_benchmark_are_refused(capsys):
    code = main(["bench", "plan", "--vs", "roboplan", "--validity", "grid"])
    err = capsys.readouterr().err
    assert code != 0 and "--validity" in err and "--runs" in err
    with pytest.raises(InvalidArgumentError, match="runs and pairs"):
        PlanVsConfig(runs=0)
    with pytest.raises(InvalidArgumentError, match="available: .*RRTConnect"):
        PlanVsConfig(planners=("RRTConect",))
    code = main(["bench", "plan", "--pairs", "3"])
    assert code != 0 and "--pairs go with --vs roboplan only" in capsys.readouterr().err
