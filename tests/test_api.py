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
