"""Binary morphology and connected components on the grid, respecting the torus wrap."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray
from scipy import ndimage
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

__all__ = ["close", "dilate", "erode", "label"]


def _shift(
    grid: NDArray[np.bool_], by: int, axis: int, wrap: bool, fill: bool
) -> NDArray[np.bool_]:
    """``grid`` moved ``by`` cells along ``axis``: rolled on the torus, else filled."""
    if wrap:
        return np.roll(grid, by, axis=axis)
    out = np.full_like(grid, fill)
    n = grid.shape[axis]
    src = [slice(None)] * 2
    dst = [slice(None)] * 2
    src[axis] = slice(max(0, -by), n - max(0, by))
    dst[axis] = slice(max(0, by), n - max(0, -by))
    out[tuple(dst)] = grid[tuple(src)]
    return out


def _square(grid: NDArray[np.bool_], cells: int, wrap: bool, grow: bool) -> NDArray[np.bool_]:
    """Dilation (``grow``) or erosion by the (2k+1)² square: separable, one axis at a time."""
    out = grid.copy()
    for axis in (0, 1):
        for _ in range(cells):
            a, b = _shift(out, 1, axis, wrap, not grow), _shift(out, -1, axis, wrap, not grow)
            out = (out | a | b) if grow else (out & a & b)
    return out


def dilate(grid: NDArray[np.bool_], cells: int = 1, wrap: bool = True) -> NDArray[np.bool_]:
    """Grow by ``cells`` in the 8-neighbourhood (a (2k+1)² square)."""
    return _square(grid, cells, wrap, grow=True)


def erode(grid: NDArray[np.bool_], cells: int = 1, wrap: bool = True) -> NDArray[np.bool_]:
    """Shrink by ``cells`` (beyond the edges of a box without wrap counts as occupied)."""
    return _square(grid, cells, wrap, grow=False)


def close(grid: NDArray[np.bool_], cells: int = 1, wrap: bool = True) -> NDArray[np.bool_]:
    """Morphological closing: dilate then erode, closing gaps up to ``2·cells`` wide."""
    return erode(dilate(grid, cells, wrap), cells, wrap) | grid


def label(free: NDArray[np.bool_], wrap: bool = True) -> tuple[NDArray[np.intp], int]:
    """4-connected components of ``free`` (labels 1..n, 0 elsewhere), merged across the
    torus seams when ``wrap`` (the components of the graph of labels that face each other
    across a seam)."""
    labels, n = ndimage.label(free)
    if not wrap or n == 0:
        return labels.astype(np.intp), n
    seams = np.concatenate(
        [np.stack([labels[0, :], labels[-1, :]], 1), np.stack([labels[:, 0], labels[:, -1]], 1)]
    )
    seams = seams[(seams[:, 0] > 0) & (seams[:, 1] > 0)]
    graph = coo_matrix((np.ones(len(seams)), (seams[:, 0], seams[:, 1])), shape=(n + 1, n + 1))
    count, component = connected_components(graph, directed=False)
    # label 0 (not free) faces nothing, so it is its own component, numbered 0 (first seen)
    return component.astype(np.intp)[labels], count - 1
