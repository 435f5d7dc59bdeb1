"""The scene families (armplan.bench.families): the shipped problems are what the generator
draws, every one of them is solved and re-validated, and every fourth path is free by coal
every millimetre."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from armplan.bench.families import FAMILIES, draw_problem, write_family
from armplan.cli import main
from armplan.collision import load_scene
from armplan.errors import InvalidArgumentError
from armplan.planning import plan
from budgets import NO_CLOCK
from oracles import collides_densely

SHIPPED = Path(__file__).resolve().parent.parent / "examples" / "scenes" / "families"
ROBOTS = ("panda", "irb120")
PROBLEMS = sorted(SHIPPED.glob("*/*.yaml"))


def test_every_robot_ships_twenty_problems_of_every_family():
    for robot in ROBOTS:
        for family in FAMILIES:
            assert len(list((SHIPPED / robot).glob(f"{family}_[0-9][0-9].yaml"))) == 20


@pytest.mark.parametrize("robot", ROBOTS)
def test_the_shipped_problems_are_the_generators(robot):
    """Problem 3 of each family, drawn again from its seed, is the shipped file: same
    obstacles, same start and goal."""
    for family in FAMILIES:
        drawn = draw_problem(robot, family, 3, seed=0)
        shipped = yaml.safe_load((SHIPPED / robot / f"{family}_03.yaml").read_text())
        assert drawn["obstacles"] == shipped["obstacles"]
        for key in ("start", "goal"):
            assert np.allclose(drawn["queries"][0][key], shipped["queries"][0][key], atol=1e-9)


@pytest.mark.parametrize("path", PROBLEMS, ids=lambda p: f"{p.parent.name}/{p.stem}")
def test_every_problem_is_solved_and_its_path_is_free(path):
    """RRTConnect on a budget of checks (never the clock) solves it; the path re-validated by
    plan(), and for every fourth problem checked by coal alone every millimetre."""
    scene = load_scene(path)
    query = scene.queries[0]
    result = plan(scene.world, query.start, query.goal, seed=1, **NO_CLOCK)
    assert result.solved, result.status
    if int(path.stem[-2:]) % 4 == 0:
        assert not collides_densely(scene.world, result.path).any()


def test_write_family_writes_loadable_problems_and_refuses_bad_input(tmp_path, capsys):
    written = write_family(tmp_path / "box", "irb120", "box", n=2, seed=4)
    assert [p.name for p in written] == ["box_00.yaml", "box_01.yaml"]
    assert all(len(load_scene(p).queries) == 1 for p in written)
    with pytest.raises(InvalidArgumentError, match="unknown scene family 'attic'"):
        draw_problem("irb120", "attic", 0)
    with pytest.raises(InvalidArgumentError, match="no scene family layout for 'ur5'"):
        draw_problem("ur5", "box", 0)
    code = main(["families", "--robot", "irb120", "--family", "attic", "--out", str(tmp_path)])
    assert code != 0 and "unknown families ['attic']" in capsys.readouterr().err
