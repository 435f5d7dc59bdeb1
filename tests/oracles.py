"""Naive references the tests hold the library to (never imported by the library)."""

from __future__ import annotations

import itertools
import math

import numpy as np
from numpy.typing import NDArray

from armplan.collision import CollisionWorld
from armplan.planning import JointSpace
from armplan.robot.sweep import sweep_radii


def dense_path(
    world: CollisionWorld, path: NDArray[np.float64], step_m: float = 1e-3
) -> NDArray[np.float64]:
    """``path`` (k, dof) interpolated so that no robot point moves more than ``step_m`` [m]
    between two rows (the sweep bound), the short way round on circle joints."""
    space = JointSpace(world.robot)
    radii = sweep_radii(world.robot, world.geometry)
    rows = [path[:1]]
    for a, b in itertools.pairwise(path):
        sweep = float(np.abs(space.difference(a, b)) @ radii)
        rows.append(space.interpolate(a, b, max(1, math.ceil(sweep / step_m)))[1:])
    return np.vstack(rows)


def collides_densely(
    world: CollisionWorld, path: NDArray[np.float64], step_m: float = 1e-3
) -> NDArray[np.bool_]:
    """coal alone (no sphere kernel) on :func:`dense_path`: which dense rows collide."""
    return world.exact_in_collision_batch(dense_path(world, path, step_m))
