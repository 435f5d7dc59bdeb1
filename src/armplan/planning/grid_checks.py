"""State and motion validity looked up on an explicit, conservative C-space grid.

:func:`~armplan.planning.grid.conservative_grid` marks a cell blocked unless no configuration
of the closed cell collides. A state is free when every closed cell holding it is free (one
cell, or the two to eight cells meeting where it lies on their boundaries); a motion is free
when every closed cell its straight joint-space segment meets is free: the segment's
supercover, found exactly from the parameters where it crosses grid lines (at each crossing
the cells on both sides of every line through that point — corners included — and the cells
of its ends), the short way round on wrapping joints. So a lookup answer "free" is a proof for
the continuous space, with no collision call at query time; "blocked" may be conservative.

:meth:`GridChecker.segments_free` walks the same supercover in a numba kernel
(:func:`segment_free`, a DDA walk that jumps over free space by the grid's clearance and stops
at the first blocked cell): planners that test many segments per step (LOS) spend about a
microsecond per segment there instead of the ~50 µs numpy's :func:`supercover` needs to build
the whole cover; a test checks both give the same verdicts.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field

import numba
import numpy as np
from numpy.typing import NDArray

from .checks import CheckCounts, Checker, decided
from .grid import PlanningGrid
from .space import JointSpace

__all__ = ["GridChecker", "segment_free", "supercover"]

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
    _kernel_grid: tuple[NDArray[np.generic], ...] | None = field(default=None, repr=False)

    def __post_init__(self) -> None:
        # compile (or load from numba's cache) the lookup kernel now, not in a timed solve:
        # the first call takes seconds on a fresh install
        origin = np.zeros((1, len(self.grid.shape)))
        _segments_kernel(*self.kernel_grid(), origin, origin, False)  # type: ignore[call-arg]  # numba.Dispatcher stub

    def state_free(self, q: NDArray[np.float64]) -> bool:
        self.counts.states += 1
        self.counts.configurations += 1
        cells = supercover(self.grid, q, np.zeros_like(q))
        return not bool(self.grid.blocked[tuple(cells.T)].any())

    def motion_free(self, a: NDArray[np.float64], b: NDArray[np.float64]) -> bool:
        return bool(self.segments_free(a[None], self.space.difference(a, b)[None])[0])

    def segments_free(
        self, A: NDArray[np.float64], D: NDArray[np.float64], first: bool = False
    ) -> NDArray[np.bool_]:
        A = np.ascontiguousarray(np.atleast_2d(A), dtype=np.float64)
        D = np.ascontiguousarray(np.atleast_2d(D), dtype=np.float64)
        free, looked = _segments_kernel(*self.kernel_grid(), A, D, first)  # type: ignore[call-arg]  # numba.Dispatcher stub
        self.counts.motions += decided(free) if first else len(A)
        self.counts.configurations += int(looked)
        return free

    def kernel_grid(self) -> tuple[NDArray[np.generic], ...]:
        """The grid as :func:`segment_free` reads it: blocked flags and clearances (flat,
        row-major), shape, wrapping axes, lower corner and cell sizes."""
        if self._kernel_grid is None:
            grid = self.grid
            self._kernel_grid = (
                np.ascontiguousarray(grid.blocked).ravel(),
                np.ascontiguousarray(grid.clearance).ravel(),
                np.asarray(grid.shape, dtype=np.int64),
                np.asarray(grid.wrap, dtype=np.bool_),
                np.asarray(grid.lower, dtype=np.float64),
                np.asarray(grid.cell, dtype=np.float64),
            )
        return self._kernel_grid


@numba.njit(cache=True, nogil=True)
def _segments_kernel(blocked, clearance, shape, wrap, lower, cell, A, D, first):
    """:func:`segment_free` for each segment (its supercover walked from its start, jumping
    over free space by the clearance, until a blocked cell): the free flags (m,) (with
    ``first``, rows after the first free one read False) and the number of cells looked up.
    The crossing parameters are computed as in :func:`supercover`, so the verdicts are the
    same."""
    m, dof = A.shape
    free = np.zeros(m, np.bool_)
    looked = 0
    strides = grid_strides(shape)
    scratch = segment_scratch(dof)
    for i in range(m):
        free[i], n = segment_free(
            blocked, clearance, shape, wrap, lower, cell, strides, A[i], D[i], scratch
        )
        looked += n
        if free[i] and first:
            break
    return free, looked


@numba.njit(cache=True, nogil=True)
def grid_strides(shape):
    """Row-major strides (dof,) of a grid of ``shape``, for flat cell indices."""
    dof = len(shape)
    strides = np.ones(dof, np.int64)
    for j in range(dof - 2, -1, -1):
        strides[j] = strides[j + 1] * shape[j + 1]
    return strides


@numba.njit(cache=True, nogil=True)
def segment_scratch(dof):
    """Work arrays for :func:`segment_free` (allocated once per kernel call)."""
    return (
        np.empty(dof),  # x0: the start in cells
        np.empty(dof),  # dx: the displacement in cells
        np.empty(dof, np.int64),  # line: the next grid line each axis crosses
        np.empty(dof, np.int64),  # last: the last grid line each axis crosses
        np.zeros(dof, np.int64),  # sign: the direction along each axis
        np.empty(dof, np.int64),  # low, high: the cells holding a point
        np.empty(dof, np.int64),
    )


@numba.njit(cache=True, nogil=True)
def segment_free(blocked, clearance, shape, wrap, lower, cell, strides, a, d, scratch):
    """Whether every closed cell the segment ``a`` → ``a + d`` meets is free, and how many
    cells were looked up; numba kernels of other modules (the LOS walk) call it too.

    The segment's supercover is walked from its start, from one event to the next: its start,
    each grid-line crossing in the order the segment meets them (as a DDA does) and its end.
    At an event, the clearance c of the cell holding the point (:attr:`PlanningGrid.clearance`)
    decides: 0, blocked; 1, the cells on both sides of the lines through the point are looked
    up; 2 or more, they are free; 3 or more, the segment's next c − 2 cells (along its longest
    axis) are free too, and the walk jumps over them. So the verdict is the supercover's, cell
    for cell, at a few lookups per stretch of free space."""
    x0, dx, line, last, sign, low, high = scratch
    dof = len(a)
    reach = 0.0  # the largest displacement along an axis [cells]
    for j in range(dof):
        x0[j] = (a[j] - lower[j]) / cell[j]
        dx[j] = d[j] / cell[j]
        reach = max(reach, abs(dx[j]))
        if dx[j] > 0.0:
            sign[j], last[j] = 1, int(np.floor(x0[j] + dx[j]))
        elif dx[j] < 0.0:
            sign[j], last[j] = -1, int(np.ceil(x0[j] + dx[j]))
        else:
            sign[j] = 0
    _next_lines(x0, dx, 0.0, sign, line)
    t, looked = 0.0, 0
    while True:
        room = clearance[_flat_cell(shape, wrap, strides, x0, dx, t)]
        looked += 1
        if room == 0:
            return False, looked
        if room >= 3 and reach > 0.0:
            t += (room - 2) / reach
            if t >= 1.0:
                return True, looked
            _next_lines(x0, dx, t, sign, line)
            continue
        if room == 1:
            hit, n = _point_blocked(blocked, shape, wrap, strides, x0, dx, t, low, high)
            looked += n
            if hit:
                return False, looked
        if t >= 1.0:
            return True, looked
        t_next, axis = 1.0, -1
        for j in range(dof):
            if sign[j] != 0 and (line[j] - last[j]) * sign[j] <= 0:
                crossing = (line[j] - x0[j]) / dx[j]
                if crossing < t_next:
                    t_next, axis = crossing, j
        if axis >= 0:
            line[axis] += sign[axis]
        t = min(max(t_next, t), 1.0)


@numba.njit(cache=True, nogil=True)
def _next_lines(x0, dx, t, sign, line):
    """The next grid line (line,) each axis crosses from the point at ``t`` on."""
    for j in range(len(x0)):
        x = x0[j] + t * dx[j]
        if sign[j] > 0:
            line[j] = int(np.ceil(x))
        elif sign[j] < 0:
            line[j] = int(np.floor(x))


@numba.njit(cache=True, nogil=True)
def _flat_cell(shape, wrap, strides, x0, dx, t):
    """The flat index of the cell holding the point ``x0 + t·dx`` (in cells)."""
    flat = 0
    for j in range(len(x0)):
        c = int(np.floor(x0[j] + t * dx[j]))
        c = c % shape[j] if wrap[j] else min(max(c, 0), shape[j] - 1)
        flat += c * strides[j]
    return flat


@numba.njit(cache=True, nogil=True)
def _point_blocked(blocked, shape, wrap, strides, x0, dx, t, low, high):
    """Whether a closed cell holding the point ``x0 + t·dx`` (in cells) is blocked, and how
    many cells were looked up (each distinct cell once)."""
    dof = len(x0)
    for j in range(dof):
        x = x0[j] + t * dx[j]
        low[j] = int(np.floor(x - EDGE_TOL))
        high[j] = int(np.floor(x + EDGE_TOL))
    looked = 0
    for corner in range(1 << dof):
        repeat = False  # a corner that moves along an axis where low == high
        for j in range(dof):
            if (corner >> j) & 1 and high[j] == low[j]:
                repeat = True
        if repeat:
            continue
        flat = 0
        for j in range(dof):
            c = high[j] if (corner >> j) & 1 else low[j]
            if wrap[j]:
                c %= shape[j]
            else:
                c = min(max(c, 0), shape[j] - 1)
            flat += c * strides[j]
        looked += 1
        if blocked[flat]:
            return True, looked
    return False, looked


# every kernel above keyed by all kernel sources (armplan._kernel_cache)
from armplan._kernel_cache import stamp as _stamp  # noqa: E402

_stamp(globals())
