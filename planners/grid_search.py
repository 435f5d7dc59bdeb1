"""Shortest paths on an explicit configuration-space grid, 2-D or 3-D, each axis optionally
wrapping (a torus of joint angles).

Conventions:

- A cell is an integer index ``(i1, i2[, i3])`` into ``occupied`` (True = blocked); paths are
  arrays of cells, ``(k, ndim)``.
- A wrapped axis joins cell ``n-1`` to cell ``0`` (θ = ±π on a grid of joint angles). An axis of
  one or two cells gains no neighbour by wrapping, so it is searched as unwrapped.
- A move goes to any of the ``3**ndim - 1`` neighbours (8-connected in 2-D, 26-connected in 3-D).
  A move by ``Δ ∈ {-1, 0, 1}^ndim`` costs ``‖Δ · spacing‖`` in the units of ``spacing`` (e.g.
  rad per cell); a path's cost is the sum of its moves.

The heuristic of ``astar`` and ``greedy`` is the exact obstacle-free distance for these moves,
the generalised octile distance. With the per-axis cell distances ``d_i`` (``min(|Δ_i|, n_i -
|Δ_i|)`` on a wrapped axis) sorted in decreasing order, the cheapest route makes ``d(ndim)``
moves along all axes, then ``d(k) - d(k+1)`` moves along the ``k`` axes of largest ``d`` for
``k = ndim-1, …, 1``, each at its ``‖Δ · spacing‖``. The axes are sorted by cell count, not by
length, and this stays exact with anisotropic spacing: the move cost ``sqrt(Σ_{i∈S}
spacing_i²)`` is submodular in the set ``S`` of axes moved, so any mix of moves can be uncrossed
into this nested one at no extra cost (and a move away from the goal on some axis never pays).
Being the shortest-path distance of the obstacle-free grid, it is admissible and consistent on
any grid with obstacles.

Why our own A*: ``scipy.sparse.csgraph`` has no A*, and its ``dijkstra`` cannot stop at a goal,
so it settles every free cell of the grid; A* with this heuristic settles little more than the
cells along the path. Its loop is compiled by numba (``_heap_kernel``; compiled on first use and
cached on disk, ~1.4 s once): a pure-Python loop over lists cost ~1.4 µs per expanded cell, the
kernel ~0.18 µs (a detour query on a 360×360 torus of 1° cells, 24,691 cells expanded: 33 ms in
Python, 4.5 ms compiled, same cells in the same order; csgraph's ``dijkstra``, which ``ucs``
uses, takes 20–30 ms for the whole grid). The per-grid tables (padded neighbour index, csgraph
matrix) are cached on the grid's shape, wrap, spacing and bytes.
"""

from __future__ import annotations

import functools
import heapq
import itertools
import math
import time
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numba
import numpy as np
from numpy.typing import ArrayLike, NDArray

from armplan._checks import as_array
from armplan.errors import InvalidArgumentError, ShapeError

__all__ = ["GRID_METHODS", "GridSearchResult", "grid_search"]

GRID_METHODS = ("astar", "ucs", "bfs", "greedy")

Shape = tuple[int, ...]
Cell = tuple[int, ...]
Wrap = tuple[bool, ...]
Spacing = tuple[float, ...]


@dataclass(frozen=True, eq=False)
class GridSearchResult:
    """The outcome of one grid query; ``status`` is "solved" or "no_path"."""

    method: str
    status: str
    path: NDArray[np.intp]
    """Cells ``(k, ndim)`` from start to goal inclusive; ``(0, ndim)`` when there is no path."""
    cost: float
    """Sum of the path's move lengths in the units of ``spacing``; ``inf`` when no path."""
    expanded: NDArray[np.intp]
    """Cells ``(m, ndim)`` in the order the method expanded them (the explored region)."""
    time_s: float
    """Wall time of the query [s], including per-grid tables when they were not cached."""

    def __post_init__(self) -> None:
        for name in ("path", "expanded"):
            cells = np.array(getattr(self, name), dtype=np.intp)
            cells.setflags(write=False)
            object.__setattr__(self, name, cells)

    @property
    def solved(self) -> bool:
        return self.status == "solved"


def grid_search(
    occupied: ArrayLike,
    start: Sequence[int],
    goal: Sequence[int],
    *,
    method: str = "astar",
    wrap: bool | Sequence[bool] = False,
    spacing: float | Sequence[float] | None = None,
) -> GridSearchResult:
    """Search ``occupied`` (``(n1, n2)`` or ``(n1, n2, n3)``, True = blocked) from ``start`` to
    ``goal`` with ``method`` (one of :data:`GRID_METHODS`); ``wrap`` and ``spacing`` are per
    axis, or one value for all axes (default: no wrap, spacing 1.0).

    Raises:
        ShapeError: ``occupied`` is not 2-D or 3-D, or start, goal, wrap or spacing have the
            wrong length.
        InvalidArgumentError: a value is not valid (the message says what is).
    """
    t0 = time.perf_counter()
    grid = _check_grid(occupied)
    shape: Shape = grid.shape
    ndim = grid.ndim
    if method not in GRID_METHODS:
        raise InvalidArgumentError(f"unknown method {method!r}; methods: {', '.join(GRID_METHODS)}")
    axes_wrap = _check_wrap(wrap, shape)
    step = (
        np.ones(ndim) if spacing is None else as_array(_per_axis(spacing, ndim), (ndim,), "spacing")
    )
    if (step <= 0).any():
        raise InvalidArgumentError(f"spacing must be > 0 on every axis, got {step.tolist()}")
    s, g = _check_cell(start, "start", grid), _check_cell(goal, "goal", grid)
    spacing_t = tuple(step.tolist())

    if s == g:
        path, expanded = np.array([s]), np.array([s])
    elif method in ("ucs", "bfs"):
        path, expanded = _csgraph_search(method == "ucs", grid, axes_wrap, spacing_t, s, g)
    else:
        path, expanded = _heap_search(method == "astar", grid, axes_wrap, spacing_t, s, g)
    return GridSearchResult(
        method=method,
        status="solved" if len(path) else "no_path",
        path=path,
        cost=_path_cost(path, shape, axes_wrap, step) if len(path) else math.inf,
        expanded=expanded,
        time_s=time.perf_counter() - t0,
    )


@functools.cache
def compile_kernels() -> None:
    """Compile (or load from numba's cache) the search kernel now, on a 2×2 grid: the first
    call takes seconds on a fresh install, and planners call this when they are made, so that
    it never lands inside a timed solve."""
    grid_search(np.zeros((2, 2), dtype=bool), (0, 0), (1, 1), method="astar")


def _check_grid(occupied: ArrayLike) -> NDArray[np.bool_]:
    arr = np.asarray(occupied)
    if arr.ndim not in (2, 3) or 0 in arr.shape:
        raise ShapeError(f"occupied must be a non-empty 2-D or 3-D grid, got shape {arr.shape}")
    if arr.dtype != np.bool_ and (arr.dtype.kind not in "iuf" or not np.isin(arr, (0, 1)).all()):
        raise InvalidArgumentError(f"occupied must be boolean (or 0/1), got dtype {arr.dtype}")
    return np.ascontiguousarray(arr, dtype=np.bool_)


def _per_axis(value: ArrayLike, ndim: int) -> NDArray[np.generic]:
    """``value`` as an array, one scalar repeated on all ``ndim`` axes."""
    arr = np.asarray(value)
    return np.full(ndim, arr) if arr.ndim == 0 else arr


def _check_wrap(wrap: bool | Sequence[bool], shape: Shape) -> Wrap:
    """Per-axis wrap; an axis of fewer than three cells gains no neighbour by wrapping, so it is
    reported unwrapped (no two moves then join the same pair of cells)."""
    arr = _per_axis(wrap, len(shape))
    if arr.shape != (len(shape),):
        raise ShapeError(f"wrap must be one bool or {len(shape)} bools, got shape {arr.shape}")
    if arr.dtype != np.bool_:
        raise InvalidArgumentError(f"wrap must hold bools, got {arr.tolist()}")
    return tuple(bool(w) and n >= 3 for w, n in zip(arr, shape, strict=True))


def _check_cell(cell: Sequence[int], name: str, grid: NDArray[np.bool_]) -> Cell:
    arr = np.asarray(cell)
    if arr.shape != (grid.ndim,):
        raise ShapeError(f"{name} must be {grid.ndim} cell indices, got shape {arr.shape}")
    if arr.dtype.kind not in "iu":
        raise InvalidArgumentError(f"{name} must be integer cell indices, got {arr.tolist()}")
    idx = tuple(int(i) for i in arr)
    if any(not 0 <= i < n for i, n in zip(idx, grid.shape, strict=True)):
        valid = ", ".join(f"0..{n - 1} on axis {a}" for a, n in enumerate(grid.shape))
        raise InvalidArgumentError(f"{name} {idx} is outside the grid; valid indices: {valid}")
    if grid[idx]:
        raise InvalidArgumentError(f"{name} cell {idx} is occupied")
    return idx


def _path_cost(
    path: NDArray[np.intp], shape: Shape, wrap: Wrap, step: NDArray[np.float64]
) -> float:
    """Sum of the move lengths along ``path`` ``(k, ndim)``."""
    delta = np.abs(np.diff(path, axis=0))
    delta = np.where(wrap, np.minimum(delta, np.array(shape) - delta), delta)
    return float(np.sqrt(((delta * step) ** 2).sum(axis=1)).sum())


def _heuristic(shape: Shape, wrap: Wrap, spacing: Spacing, goal: Cell) -> NDArray[np.float64]:
    """The generalised octile distance to ``goal`` of every cell, an array of ``shape``.

    Computed without a per-cell sort: over the axis orders, the largest of
    ``Σ_k d(π_k) · (c_k - c_{k-1})`` (``c_k`` the cost of a move along the first ``k`` axes of
    ``π``), which the sorted order attains (the greedy vertex of a submodular cost).
    """
    dist = []
    for axis, (n, w, gi) in enumerate(zip(shape, wrap, goal, strict=True)):
        d = np.abs(np.arange(n) - gi)
        d = np.minimum(d, n - d) if w else d
        dist.append(d.reshape([n if a == axis else 1 for a in range(len(shape))]))
    best = np.zeros(shape)
    for order in itertools.permutations(range(len(shape))):
        cost = np.sqrt(np.cumsum([spacing[a] ** 2 for a in order]))
        gain = np.diff(cost, prepend=0.0)
        best = np.maximum(best, sum(gain[k] * dist[a] for k, a in enumerate(order)))
    return best


@functools.lru_cache(maxsize=4)
def _tables(shape: Shape, wrap: Wrap, occupied: bytes) -> NDArray[np.intp]:
    """The grid padded by one cell per side, so that a move is a constant flat ``delta``: for
    each padded cell, the padded index of the free cell it stands for (its image across the seam
    on a wrapped axis), or -1 (off the grid or occupied)."""
    grid = np.frombuffer(occupied, dtype=np.bool_).reshape(shape)
    padded = tuple(n + 2 for n in shape)
    coords = np.indices(padded) - 1
    inside = np.ones(padded, dtype=np.bool_)
    for axis, (n, w) in enumerate(zip(shape, wrap, strict=True)):
        if w:
            coords[axis] %= n
        else:
            inside &= (coords[axis] >= 0) & (coords[axis] < n)
    free = np.zeros(padded, dtype=np.bool_)
    free[inside] = ~grid[tuple(c[inside] for c in coords)]
    canon = np.where(free, np.ravel_multi_index(tuple(coords + 1), padded, mode="clip"), -1)
    canon = np.ascontiguousarray(canon.ravel(), dtype=np.intp)
    canon.setflags(write=False)
    return canon


def _moves(shape: Shape, spacing: Spacing) -> tuple[NDArray[np.intp], NDArray[np.float64]]:
    """The padded flat delta ``(K,)`` and the cost ``(K,)`` of each of the ``3**ndim - 1`` moves."""
    offsets = np.array([m for m in itertools.product((-1, 0, 1), repeat=len(shape)) if any(m)])
    strides = np.cumprod([1, *[n + 2 for n in shape[:0:-1]]])[::-1]
    return offsets @ strides, np.sqrt(((offsets * np.array(spacing)) ** 2).sum(axis=1))


def _padded(cells: NDArray[np.intp], shape: Shape) -> NDArray[np.intp]:
    """Padded flat indices of ``cells`` ``(m, ndim)``."""
    return np.ravel_multi_index(tuple((cells + 1).T), tuple(n + 2 for n in shape))


def _heap_search(
    astar: bool, grid: NDArray[np.bool_], wrap: Wrap, spacing: Spacing, start: Cell, goal: Cell
) -> tuple[NDArray[np.intp], NDArray[np.intp]]:
    """A* (``astar``: on g + h, ties to the larger g) or greedy best-first (on h alone); the
    path and the expanded cells."""
    shape = grid.shape
    canon = _tables(shape, wrap, grid.tobytes())
    h = np.pad(_heuristic(shape, wrap, spacing, goal), 1).ravel()
    deltas, costs = _moves(shape, spacing)
    src, dst = _padded(np.array([start, goal]), shape).tolist()
    parent, order = _heap_kernel(canon, h, deltas, costs, src, dst, 1.0 if astar else 0.0)
    path = _trace(parent, dst) if len(order) and order[-1] == dst else []
    padded = tuple(n + 2 for n in shape)
    return _cells(path, padded) - 1, _cells(order, padded) - 1


@numba.njit(cache=True, nogil=True)
def _heap_kernel(canon, h, deltas, costs, src, dst, weight):
    """Best-first search on the padded grid from ``src`` until ``dst`` is expanded, on the
    priority ``weight·g + h`` (ties to the larger g, then to the smaller index): the parent
    of every reached cell (-1 elsewhere) and the expanded cells in order."""
    size = canon.size
    g = np.full(size, np.inf)
    parent = np.full(size, -1, np.int64)
    closed = np.zeros(size, np.bool_)
    order = np.empty(size, np.int64)
    n = 0
    g[src] = 0.0
    heap = [(h[src], 0.0, np.int64(src))]
    while len(heap):
        p = heapq.heappop(heap)[2]
        if closed[p]:
            continue
        closed[p] = True
        order[n] = p
        n += 1
        if p == dst:
            break
        gp = g[p]
        for k in range(deltas.size):
            q = canon[p + deltas[k]]
            if q >= 0 and not closed[q]:
                gq = gp + costs[k]
                if gq < g[q]:
                    g[q] = gq
                    parent[q] = p
                    heapq.heappush(heap, (weight * gq + h[q], -gq, q))
    return parent, order[:n]


@functools.lru_cache(maxsize=4)
def _graph(shape: Shape, wrap: Wrap, spacing: Spacing, occupied: bytes) -> Any:
    """The free-cell graph, nodes numbered by flat cell index (occupied cells have no edges).
    No two moves join the same pair of cells (see ``_check_wrap``): csr_matrix would add them."""
    canon = _tables(shape, wrap, occupied)
    cells = np.argwhere(~np.frombuffer(occupied, dtype=np.bool_).reshape(shape))
    src = np.asarray(np.ravel_multi_index(tuple(cells.T), shape), dtype=np.intp)
    from_padded = np.full(canon.size, -1, dtype=np.intp)
    padded = _padded(cells, shape)
    from_padded[padded] = src
    deltas, costs = _moves(shape, spacing)
    rows, cols, weights = [], [], []
    for delta, cost in zip(deltas, costs, strict=True):
        dst = canon[padded + delta]
        ok = dst >= 0
        rows.append(src[ok])
        cols.append(from_padded[dst[ok]])
        weights.append(np.full(int(ok.sum()), cost))
    n = math.prod(shape)
    edges = (np.concatenate(weights), (np.concatenate(rows), np.concatenate(cols)))
    from scipy.sparse import csr_matrix  # here: scipy.sparse costs every command ~0.15 s

    return csr_matrix(edges, shape=(n, n))


def _csgraph_search(
    ucs: bool, grid: NDArray[np.bool_], wrap: Wrap, spacing: Spacing, start: Cell, goal: Cell
) -> tuple[NDArray[np.intp], NDArray[np.intp]]:
    """Uniform-cost (scipy's dijkstra) or breadth-first search; the path and the cells an
    early-exit search would have expanded, in its order."""
    from scipy.sparse.csgraph import breadth_first_order, dijkstra

    shape = grid.shape
    graph = _graph(shape, wrap, spacing, grid.tobytes())
    src, dst = (int(np.ravel_multi_index(c, shape)) for c in (start, goal))
    if ucs:
        dist, pred = dijkstra(graph, indices=src, return_predecessors=True)
        reached = np.flatnonzero(dist <= dist[dst] if np.isfinite(dist[dst]) else np.isfinite(dist))
        expanded = reached[np.lexsort((reached == dst, dist[reached]))]  # the goal last of ties
    else:
        expanded, pred = breadth_first_order(graph, src, return_predecessors=True)
        hit = np.flatnonzero(expanded == dst)
        expanded = expanded[: hit[0] + 1] if hit.size else expanded
    path = _trace(pred, dst) if pred[dst] >= 0 else []
    return _cells(path, shape), _cells(expanded, shape)


def _trace(parent: NDArray[np.integer], node: int) -> list[int]:
    """The chain of parents from the root (parent < 0) to ``node``."""
    path = []
    while node >= 0:
        path.append(node)
        node = int(parent[node])
    return path[::-1]


def _cells(flat: list[int] | NDArray[np.intp], shape: Shape) -> NDArray[np.intp]:
    """Cells ``(m, ndim)`` of flat indices into ``shape``."""
    return np.stack(np.unravel_index(np.asarray(flat, dtype=np.intp), shape), axis=-1)


# every kernel above keyed by all kernel sources (armplan._kernel_cache)
from armplan._kernel_cache import stamp as _stamp  # noqa: E402

_stamp(globals())
