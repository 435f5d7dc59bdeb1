"""Grid search against scipy's shortest paths on a graph built here, independently of the module."""

from __future__ import annotations

import functools
import itertools
import math
import re

import numpy as np
import pytest
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from armplan.errors import InvalidArgumentError, NonFiniteError, ShapeError
from armplan.planners.grid_search import GRID_METHODS, _heuristic, grid_search

N_CASES = 30


def oracle_graph(grid, wrap, spacing):
    """The free-cell graph (flat cell indices), moves to all 3**ndim - 1 neighbours; where two
    moves join the same cells (axes of one or two cells) the cheaper is kept, self-loops dropped."""
    shape, cells = grid.shape, np.argwhere(~grid)
    rows, cols, costs = [], [], []
    for offset in itertools.product((-1, 0, 1), repeat=grid.ndim):
        if not any(offset):
            continue
        nb = cells + offset
        ok = np.ones(len(cells), dtype=bool)
        for axis, n in enumerate(shape):
            if wrap[axis]:
                nb[:, axis] %= n
            else:
                ok &= (nb[:, axis] >= 0) & (nb[:, axis] < n)
        ok[ok] = ~grid[tuple(nb[ok].T)]
        rows.append(np.ravel_multi_index(tuple(cells[ok].T), shape))
        cols.append(np.ravel_multi_index(tuple(nb[ok].T), shape))
        costs.append(np.full(ok.sum(), np.linalg.norm(np.multiply(offset, spacing))))
    u, v, w = (np.concatenate(a) for a in (rows, cols, costs))
    order = np.lexsort((w, v, u))
    u, v, w = u[order], v[order], w[order]
    first = np.r_[True, (u[1:] != u[:-1]) | (v[1:] != v[:-1])]
    keep = first & (u != v)
    n = grid.size
    return csr_matrix((w[keep], (u[keep], v[keep])), shape=(n, n))


@functools.cache
def random_case(seed):
    """A random 2-D or 3-D grid (some axes wrapped, some spacings anisotropic), a start, a goal
    reachable from it, the oracle graph and the distances from the start."""
    rng = np.random.default_rng(seed)
    ndim = 3 if seed % 3 == 0 else 2
    shape = tuple(rng.integers(2, 10, ndim) if ndim == 3 else rng.integers(3, 30, ndim))
    grid = rng.random(shape) < rng.uniform(0.1, 0.35)
    wrap = tuple(bool(w) for w in rng.random(ndim) < 0.5)
    spacing = tuple(rng.uniform(0.2, 3.0, ndim)) if seed % 2 else (1.0,) * ndim
    free = np.flatnonzero(~grid)
    start = int(rng.choice(free))
    graph = oracle_graph(grid, wrap, spacing)
    dist = dijkstra(graph, indices=start)
    reachable = np.flatnonzero(np.isfinite(dist) & (np.arange(grid.size) != start))
    goal = int(rng.choice(reachable)) if reachable.size else start
    cell = lambda flat: tuple(int(i) for i in np.unravel_index(flat, shape))  # noqa: E731
    return grid, cell(start), cell(goal), wrap, spacing, graph, dist


def assert_valid_path(result, grid, start, goal, wrap, spacing):
    path = result.path
    assert result.solved and tuple(path[0]) == start and tuple(path[-1]) == goal
    assert not grid[tuple(path.T)].any(), "path crosses an occupied cell"
    n = np.array(grid.shape)
    step = np.abs(np.diff(path, axis=0))
    step = np.where(wrap, np.minimum(step, n - step), step)
    assert ((step <= 1).all(axis=1) & step.any(axis=1)).all(), "consecutive cells not neighbours"
    lengths = np.linalg.norm(step * np.array(spacing), axis=1)
    assert result.cost == pytest.approx(lengths.sum(), rel=1e-12, abs=1e-12)


@pytest.mark.parametrize("method", GRID_METHODS)
@pytest.mark.parametrize("seed", range(N_CASES))
def test_methods_against_scipy_on_random_grids(seed, method):
    grid, start, goal, wrap, spacing, graph, dist = random_case(seed)
    result = grid_search(grid, start, goal, method=method, wrap=wrap, spacing=spacing)
    assert_valid_path(result, grid, start, goal, wrap, spacing)
    best = dist[np.ravel_multi_index(goal, grid.shape)]
    if method in ("astar", "ucs"):
        assert result.cost == pytest.approx(best, rel=1e-9)
    else:
        assert result.cost >= best - 1e-9
    if method == "bfs":
        hops = dijkstra(graph, indices=np.ravel_multi_index(start, grid.shape), unweighted=True)
        assert len(result.path) - 1 == hops[np.ravel_multi_index(goal, grid.shape)]
    if method == "ucs":  # the cells an early-exit UCS settles, by distance
        flat = np.ravel_multi_index(tuple(result.expanded.T), grid.shape)
        assert set(flat.tolist()) == set(np.flatnonzero(dist <= best).tolist())
        assert (np.diff(dist[flat]) >= 0).all()
    if method == "astar":
        ucs = grid_search(grid, start, goal, method="ucs", wrap=wrap, spacing=spacing)
        assert len(result.expanded) <= len(ucs.expanded)
    assert tuple(result.expanded[-1]) == goal


@pytest.mark.parametrize("seed", range(0, N_CASES, 5))
def test_heuristic_is_admissible_consistent_and_exact_without_obstacles(seed):
    grid, _, goal, wrap, spacing, graph, _ = random_case(seed)
    h = _heuristic(grid.shape, wrap, spacing, goal).ravel()
    true = dijkstra(graph, indices=np.ravel_multi_index(goal, grid.shape))  # symmetric graph
    reached = np.isfinite(true)
    assert (h[reached] <= true[reached] + 1e-9).all()
    edges = graph.tocoo()
    assert (h[edges.row] <= edges.data + h[edges.col] + 1e-9).all()
    empty = np.zeros_like(grid)
    free_true = dijkstra(oracle_graph(empty, wrap, spacing), indices=int(np.flatnonzero(~empty)[0]))
    corner = (0,) * grid.ndim
    np.testing.assert_allclose(_heuristic(grid.shape, wrap, spacing, corner).ravel(), free_true)


def seam_grid():
    """A 5° torus with a wall at θ2 = 0 (cell 36) open only for θ1 near -π (rows 0..2)."""
    grid = np.zeros((72, 72), dtype=bool)
    grid[3:, 36] = True
    return grid, (36, 16), (36, 56), 2 * math.pi / 72


def test_astar_crosses_the_seam_on_the_torus():
    grid, start, goal, res = seam_grid()
    result = grid_search(grid, start, goal, wrap=True, spacing=res)
    assert_valid_path(result, grid, start, goal, (True, True), (res, res))
    jumps = np.abs(np.diff(result.path[:, 1]))
    assert (jumps == 71).any(), "the path does not cross θ2 = ±π"
    assert result.cost == pytest.approx((16 + 72 - 56) * res)


def test_astar_without_wrap_goes_round_through_the_gap():
    grid, start, goal, res = seam_grid()
    result = grid_search(grid, start, goal, wrap=False, spacing=res)
    assert_valid_path(result, grid, start, goal, (False, False), (res, res))
    assert (np.abs(np.diff(result.path, axis=0)) <= 1).all()
    assert (result.path[:, 0][result.path[:, 1] == 36] < 3).all()
    oracle = dijkstra(oracle_graph(grid, (False, False), (res, res)), indices=36 * 72 + 16)
    assert result.cost == pytest.approx(oracle[36 * 72 + 56])
    assert result.cost > 2 * (16 + 72 - 56) * res


def test_greedy_is_lured_along_a_wall():
    grid = np.zeros((12, 12), dtype=bool)
    grid[:10, 6] = True  # the goal is behind a wall open at the bottom
    greedy = grid_search(grid, (0, 0), (0, 11), method="greedy")
    astar = grid_search(grid, (0, 0), (0, 11))
    assert_valid_path(greedy, grid, (0, 0), (0, 11), (False, False), (1.0, 1.0))
    assert greedy.cost > astar.cost + 1.0


MAZE = """
.....#..
.#..#...
##.##.#.
..##.#..
...#....
.##.#...
###.#..#
.##...#.
"""


def test_bfs_takes_fewest_steps_where_ucs_takes_more():
    grid = np.array([list(row) for row in MAZE.split()]) == "#"
    bfs = grid_search(grid, (0, 0), (7, 7), method="bfs")
    ucs = grid_search(grid, (0, 0), (7, 7), method="ucs")
    assert len(bfs.path) == 11 and len(ucs.path) == 12  # 10 steps against 11
    assert bfs.cost > ucs.cost


@pytest.mark.parametrize("wrap", [False, True])
@pytest.mark.parametrize("method", GRID_METHODS)
def test_no_path_on_a_disconnected_grid(method, wrap):
    grid = np.zeros((10, 10), dtype=bool)
    grid[:, [3, 7]] = True  # columns 4..6 are cut off, with or without wrap
    result = grid_search(grid, (0, 5), (0, 1), method=method, wrap=wrap)
    assert result.status == "no_path" and not result.solved
    assert result.cost == math.inf and result.path.shape == (0, 2)
    assert len(result.expanded) == 30  # the whole component of the start, once each


@pytest.mark.parametrize("method", GRID_METHODS)
def test_start_equal_to_goal(method):
    grid = np.zeros((4, 5, 6), dtype=bool)
    result = grid_search(grid, (1, 2, 3), (1, 2, 3), method=method)
    assert result.solved and result.cost == 0.0
    np.testing.assert_array_equal(result.path, [[1, 2, 3]])


def test_result_arrays_are_read_only():
    result = grid_search(np.zeros((5, 5), dtype=bool), (0, 0), (4, 4))
    for arr in (result.path, result.expanded):
        with pytest.raises(ValueError, match="read-only"):
            arr[0, 0] = 1


def test_astar_explores_a_small_part_of_a_1_degree_torus():
    rng = np.random.default_rng(7)
    grid = np.zeros((360, 360), dtype=bool)
    for i, j, a, b in rng.integers(0, 360, (20, 4)):
        grid[i : i + a % 50, j : j + b % 50] = True
    start, goal = (10, 200), (300, 30)
    grid[start] = grid[goal] = False
    astar = grid_search(grid, start, goal, wrap=True, spacing=math.radians(1))
    ucs = grid_search(grid, start, goal, method="ucs", wrap=True, spacing=math.radians(1))
    assert astar.cost == pytest.approx(ucs.cost)
    assert len(astar.expanded) < 0.05 * len(ucs.expanded)


GRID = np.zeros((10, 10), dtype=bool)
GRID[5, 5] = True
BAD_INPUTS = [
    ({"occupied": np.zeros(5, dtype=bool)}, ShapeError, "2-D or 3-D"),
    ({"occupied": np.zeros((2, 2, 2, 2), dtype=bool)}, ShapeError, "2-D or 3-D"),
    ({"occupied": np.zeros((0, 4), dtype=bool)}, ShapeError, "non-empty"),
    ({"occupied": np.full((10, 10), 2)}, InvalidArgumentError, "boolean"),
    ({"occupied": np.full((10, 10), "x")}, InvalidArgumentError, "boolean"),
    ({"start": (0, 0, 0)}, ShapeError, "start must be 2 cell indices"),
    ({"goal": (1.5, 2)}, InvalidArgumentError, "integer"),
    ({"goal": (10, 0)}, InvalidArgumentError, "0..9 on axis 0"),
    ({"start": (-1, 0)}, InvalidArgumentError, "outside the grid"),
    ({"start": (5, 5)}, InvalidArgumentError, "start cell (5, 5) is occupied"),
    ({"goal": (5, 5)}, InvalidArgumentError, "goal cell (5, 5) is occupied"),
    ({"method": "dfs"}, InvalidArgumentError, "astar, ucs, bfs, greedy"),
    ({"wrap": (True, False, True)}, ShapeError, "wrap"),
    ({"wrap": (1, 0)}, InvalidArgumentError, "bools"),
    ({"spacing": (1.0, 1.0, 1.0)}, ShapeError, "spacing"),
    ({"spacing": 0.0}, InvalidArgumentError, "> 0"),
    ({"spacing": (1.0, -2.0)}, InvalidArgumentError, "> 0"),
    ({"spacing": (1.0, math.nan)}, NonFiniteError, "finite"),
]


@pytest.mark.parametrize(("change", "error", "word"), BAD_INPUTS)
def test_bad_input_is_refused(change, error, word):
    args = {"occupied": GRID, "start": (0, 0), "goal": (9, 9)} | change
    with pytest.raises(error, match=re.escape(word)):
        grid_search(args.pop("occupied"), args.pop("start"), args.pop("goal"), **args)
