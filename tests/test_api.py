"""The public API: every name in __all__ resolves; one version string."""

from __future__ import annotations

import importlib
from importlib import metadata

import pytest

import armplan

MODULES = [
    "armplan",
    "armplan.ik",
    "armplan.robot",
    "armplan.bench",
    "armplan.rotations",
    "armplan.pose",
    "armplan.errors",
    "armplan.planners",
    "armplan.planners.grid_search",
    "armplan.planning",
    "armplan.collision",
]


@pytest.mark.parametrize("name", MODULES)
def test_all_names_resolve(name):
    module = importlib.import_module(name)
    for attr in module.__all__:
        assert hasattr(module, attr), f"{name}.__all__ names missing {attr!r}"


def test_version_is_the_installed_one():
    assert armplan.__version__ == metadata.version("armplan")


def test_every_error_derives_from_armplan_error():
    from armplan import errors

    for attr in errors.__all__:
        assert issubclass(getattr(errors, attr), armplan.ArmplanError)


def test_planners_package_is_importable_from_its_folder():
    import armplan.planners

    assert armplan.planners.__file__.replace("\\", "/").endswith("planners/__init__.py")


def test_requires_python_is_the_floor_we_run_and_lint_for():
    import sys
    import tomllib
    from pathlib import Path

    meta = tomllib.loads((Path(__file__).parent.parent / "pyproject.toml").read_text())
    assert meta["project"]["requires-python"] == ">=3.11"
    assert meta["tool"]["ruff"]["target-version"] == "py311"
    assert meta["tool"]["mypy"]["python_version"] == "3.11"
    assert sys.version_info >= (3, 11)


def test_careless_api_calls_raise_our_errors(irb120):
    """Issue 13's foreign exceptions: each is now an ArmplanError (and a ValueError or
    LookupError where the kind says so) whose message names what was expected."""
    import numpy as np

    from armplan import Pose, ik
    from armplan.collision import Box, CollisionWorld, Sphere

    result = ik.solve(irb120, irb120.fk(irb120.neutral()), solver="sir")
    cases = [
        (lambda: armplan.load_robot(None), "a robot is a name, a URDF file path"),
        (lambda: armplan.load_robot(123), "got int"),
        (lambda: armplan.load_robot(b"<robot/>"), "got bytes"),
        (lambda: armplan.load_robot("x" * 5000), "neither a name nor a readable path"),
        (lambda: armplan.load_robot("~nouser/x.urdf"), "neither a name nor a readable path"),
        (lambda: result.nearest(irb120.neutral(), max_jump=[1, 2]), "max_jump must be one"),
        (lambda: CollisionWorld(irb120, Box(size=[0.1] * 3)), "wrap a single one in a list"),
        (lambda: CollisionWorld(irb120, [], frames={"camera": 5}), r"frames\['camera'\]"),
        (lambda: CollisionWorld(irb120, [], inflation=float("nan")), "inflation must be"),
        (lambda: Box(size=0.1), "box size needs 3 values"),
        (lambda: Sphere(radius="x"), "sphere radius must be a number"),
        (lambda: Pose.identity().error(np.eye(4)), "compares two Poses"),
        (lambda: Pose.identity().transform_points([1, 0]), r"\(3,\) or \(N, 3\)"),
    ]
    for call, message in cases:
        with pytest.raises(armplan.ArmplanError, match=message):
            call()
