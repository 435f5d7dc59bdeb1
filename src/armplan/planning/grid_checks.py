"""State and motion validity looked up on an explicit, conservative C-space grid.

:func:`~armplan.planning.grid.conservative_grid` marks a cell blocked unless no configuration
of the closed cell collides. A state is free when every closed cell holding it is free (one
cell, or the two to eight cells meeting where it lies on their boundaries); a motion is free
when every closed cell its straight joint-space segment meets is free: the segment's
supercover, found exactly from the parameters where it crosses grid lines (at each crossing
the cells on both sides of every line through that point — corners included — and the cells
of its ends), the short way round on wrapping joints. So a lookup answer "free" is a proof for
the continuous space, with no collision call at query time; "blocked" may be conservative.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from .checks import CheckCounts, Checker
from .grid import PlanningGrid
from .space import JointSpace

__all__ = ["GridChecker", "supercover"]

EDGE_TOL = 1e-9  # [cells] a coordinate this close to a grid line lies on it


def supercover(
    grid: PlanningGrid, a: NDArray[np.float64], step: NDArray[np.float64]
) -> NDArray[np.intp]:
    """Every closed cell (m, dof) the segment a → a + ``step`` meets (cells may repeat)."""
    x0 = (np.asarray(a, dtype=np.float64) - grid.lower) / grid.cell  # in cells
    dx = np.asarray(step, dtype=np.float64) / grid.cell
    ts = [np.array([0.0, 1.0])]
    for j in range(len(x0)):
        if dx[j] != 0.0:
            lo, hi = sorted((x0[j], x0[j] + dx[j]))
            lines = np.arange(np.ceil(lo), np.floor(hi) + 1)
            ts.append((lines - x0[j]) / dx[j])
    t = np.unique(np.clip(np.concatenate(ts), 0.0, 1.0))
    points = x0 + t[:, None] * dx  # (k, dof) the ends and every crossing
    low = np.floor(points - EDGE_TOL).astype(np.intp)
    high = np.floor(points + EDGE_TOL).astype(np.intp)
    corners = np.array(list(itertools.product((0, 1), repeat=len(x0))), dtype=np.intp)
    cells = (low[:, None, :] + corners[None, :, :] * (high - low)[:, None, :]).reshape(-1, len(x0))
    return _fold(grid, cells)


def _fold(grid: PlanningGrid, cells: NDArray[np.intp]) -> NDArray[np.intp]:
    """Cells wrapped on wrapping axes, clipped into the grid on the others."""
    shape = np.asarray(grid.shape)
    wrap = np.asarray(grid.wrap)
    return np.where(wrap, np.mod(cells, shape), np.clip(cells, 0, shape - 1))


@dataclass
class GridChecker(Checker):
    """Validity by lookup on ``grid`` (see the module doc); ``counts.configurations`` counts
    the cells looked up."""

    grid: PlanningGrid
    space: JointSpace
    counts: CheckCounts = field(default_factory=CheckCounts)

    def state_free(self, q: NDArray[np.float64]) -> bool:
        self.counts.states += 1
        self.counts.configurations += 1
        cells = supercover(self.grid, q, np.zeros_like(q))
        return not bool(self.grid.blocked[tuple(cells.T)].any())

    def motion_free(self, a: NDArray[np.float64], b: NDArray[np.float64]) -> bool:
        self.counts.motions += 1
        cells = supercover(self.grid, a, self.space.difference(a, b))
        self.counts.configurations += len(cells)
        return not bool(self.grid.blocked[tuple(cells.T)].any())
