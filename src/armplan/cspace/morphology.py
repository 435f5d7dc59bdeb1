"""Binary morphology and connected components on the grid, respecting the torus wrap."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray
from scipy import ndimage

__all__ = ["close", "dilate", "erode", "label"]

_NEIGHBOURS = [(di, dj) for di in (-1, 0, 1) for dj in (-1, 0, 1)]


def _shift(grid: NDArray[np.bool_], di: int, dj: int, wrap: bool, fill: bool) -> NDArray[np.bool_]:
    if wrap:
        return np.roll(np.roll(grid, di, axis=0), dj, axis=1)
    out = np.full_like(grid, fill)
    n1, n2 = grid.shape
    src = grid[max(0, -di) : n1 - max(0, di), max(0, -dj) : n2 - max(0, dj)]
    out[max(0, di) : max(0, di) + src.shape[0], max(0, dj) : max(0, dj) + src.shape[1]] = src
    return out


def dilate(grid: NDArray[np.bool_], cells: int = 1, wrap: bool = True) -> NDArray[np.bool_]:
    """Grow by ``cells`` in the 8-neighbourhood (a (2k+1)² square)."""
    out = grid.copy()
    for _ in range(cells):
        out = np.logical_or.reduce([_shift(out, di, dj, wrap, False) for di, dj in _NEIGHBOURS])
    return out


def erode(grid: NDArray[np.bool_], cells: int = 1, wrap: bool = True) -> NDArray[np.bool_]:
    """Shrink by ``cells`` (beyond the edges of a box without wrap counts as occupied)."""
    out = grid.copy()
    for _ in range(cells):
        out = np.logical_and.reduce([_shift(out, di, dj, wrap, True) for di, dj in _NEIGHBOURS])
    return out


def close(grid: NDArray[np.bool_], cells: int = 1, wrap: bool = True) -> NDArray[np.bool_]:
    """Morphological closing: dilate then erode, closing gaps up to ``2·cells`` wide."""
    return erode(dilate(grid, cells, wrap), cells, wrap) | grid


def label(free: NDArray[np.bool_], wrap: bool = True) -> tuple[NDArray[np.intp], int]:
    """4-connected components of ``free`` (labels 1..n, 0 elsewhere), merged across the
    torus seams when ``wrap``."""
    labels, n = ndimage.label(free)
    if not wrap or n == 0:
        return labels, n
    parent = np.arange(n + 1)

    def find(a: int) -> int:
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    seams = np.concatenate(
        [np.stack([labels[0, :], labels[-1, :]], 1), np.stack([labels[:, 0], labels[:, -1]], 1)]
    )
    seams = np.unique(seams[(seams[:, 0] > 0) & (seams[:, 1] > 0)], axis=0)
    for x, y in seams:
        ra, rb = find(int(x)), find(int(y))
        if ra != rb:
            parent[max(ra, rb)] = min(ra, rb)
    roots = np.array([find(i) for i in range(n + 1)])
    uniq, remapped = np.unique(roots, return_inverse=True)
    out = remapped.reshape(-1)[labels]
    return out.astype(np.intp), len(uniq) - 1
