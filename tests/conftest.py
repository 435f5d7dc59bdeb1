"""Shared fixtures: each robot is loaded once per test session."""

from __future__ import annotations

import pytest
from hypothesis import settings

import armplan

settings.register_profile("armplan", deadline=None, derandomize=True, max_examples=200)
settings.load_profile("armplan")


@pytest.fixture(scope="session")
def irb120() -> armplan.Robot:
    return armplan.load_robot("irb120")


@pytest.fixture(scope="session")
def ur5() -> armplan.Robot:
    return armplan.load_robot("ur5")


@pytest.fixture(scope="session")
def panda() -> armplan.Robot:
    return armplan.load_robot("panda")


@pytest.fixture(scope="session")
def planar2r() -> armplan.Robot:
    return armplan.load_robot("planar2r")


@pytest.fixture(scope="session")
def planar3r() -> armplan.Robot:
    return armplan.load_robot("planar3r")


@pytest.fixture(scope="session")
def robots(irb120, ur5, panda, planar2r, planar3r) -> dict[str, armplan.Robot]:
    return {
        "irb120": irb120,
        "ur5": ur5,
        "panda": panda,
        "planar2r": planar2r,
        "planar3r": planar3r,
    }
