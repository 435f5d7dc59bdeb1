"""A regular grid over the configuration space of a 2-joint arm: the torus [-π, π)², or a box
of joint limits without wrap-around.

Cell ``i`` of an axis covers ``[lo + i·res, lo + (i+1)·res)``; arrays are indexed
``[i1, i2]`` for (θ1, θ2). On the torus, angles are wrapped before they are binned.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from .._checks import as_array
from ..angles import TWO_PI
from ..errors import InvalidArgumentError

__all__ = ["CGrid"]


MAX_CELLS = 60_000_000  # a 0.05° torus (5.2e7 cells) fits; 0.001° asked numpy for 121 GiB


@dataclass(frozen=True)
class CGrid:
    """Cells of at most ``resolution_deg`` that tile the torus [-π, π)² with wrap-around, or,
    with ``lower``/``upper`` [rad], the box of those limits without wrap."""

    resolution_deg: float = 1.0
    lower: tuple[float, float] | None = None
    upper: tuple[float, float] | None = None

    def __post_init__(self) -> None:
        if isinstance(self.resolution_deg, bool) or not isinstance(
            self.resolution_deg, int | float | np.number
        ):
            raise InvalidArgumentError(
                f"resolution_deg must be a number in (0, 90], got {self.resolution_deg!r}"
            )
        res = float(self.resolution_deg)
        if not math.isfinite(res) or res <= 0 or res > 90:
            raise InvalidArgumentError(f"resolution_deg must be in (0, 90], got {res}")
        if (self.lower is None) != (self.upper is None):
            raise InvalidArgumentError("give both lower and upper limits, or neither")
        for name in ("lower", "upper"):  # two finite angles each, kept as plain floats
            if getattr(self, name) is not None:
                value = as_array(getattr(self, name), (2,), name)
                object.__setattr__(self, name, (float(value[0]), float(value[1])))
        if (
            self.lower is not None
            and self.upper is not None
            and any(lo >= hi for lo, hi in zip(self.lower, self.upper, strict=True))
        ):
            raise InvalidArgumentError(f"lower {self.lower} must be below upper {self.upper}")
        spans = (
            (TWO_PI, TWO_PI)
            if self.lower is None or self.upper is None
            else (
                self.upper[0] - self.lower[0],
                self.upper[1] - self.lower[1],
            )
        )
        cells = (spans[0] / self.res) * (spans[1] / self.res)  # floats: 1e-300° overflows ints
        if cells > MAX_CELLS:  # refused before numpy is asked for the arrays
            raise InvalidArgumentError(
                f"resolution {res:g}° makes a grid of {cells:.3g} cells, "
                f"{cells / 2**30:.3g} GiB for its occupancy alone (the C-space builds several "
                f"arrays that size); at most {MAX_CELLS:.0e} cells: a coarser resolution"
            )

    @property
    def torus(self) -> bool:
        return self.lower is None

    @property
    def res(self) -> float:
        """Cell size [rad]."""
        return math.radians(self.resolution_deg)

    @property
    def origin(self) -> NDArray[np.float64]:
        return np.array([-math.pi, -math.pi]) if self.lower is None else np.array(self.lower)

    @property
    def shape(self) -> tuple[int, int]:
        if self.torus:
            n = int(round(2 * math.pi / self.res))
            return n, n
        assert self.lower is not None and self.upper is not None
        return tuple(
            int(math.ceil((hi - lo) / self.res - 1e-9))
            for lo, hi in zip(self.lower, self.upper, strict=True)
        )  # type: ignore

    def cell_size(self) -> NDArray[np.float64]:
        """Cell sizes [rad] per axis: the span over the number of cells (2π/n on the torus,
        (upper − lower)/n in a box), so the cells tile it exactly, at most ``res`` wide."""
        if self.torus:
            return np.full(2, 2 * math.pi / self.shape[0])
        assert self.lower is not None and self.upper is not None
        span = np.asarray(self.upper, dtype=np.float64) - np.asarray(self.lower, dtype=np.float64)
        return span / np.asarray(self.shape, dtype=np.float64)

    def centres(self) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Cell-centre angles per axis (n1,), (n2,)."""
        size = self.cell_size()
        c1 = self.origin[0] + (np.arange(self.shape[0]) + 0.5) * size[0]
        c2 = self.origin[1] + (np.arange(self.shape[1]) + 0.5) * size[1]
        return c1, c2

    def configurations(self) -> NDArray[np.float64]:
        """All cell centres (n1·n2, 2), row-major ``[i1, i2]``."""
        c1, c2 = self.centres()
        return np.stack(np.meshgrid(c1, c2, indexing="ij"), axis=-1).reshape(-1, 2)

    def rasterize(self, theta: NDArray[np.float64]) -> NDArray[np.bool_]:
        """Occupancy (n1, n2) of the cells holding the points ``theta`` (m, 2) [rad]. Angles are
        taken modulo 2π: on a box grid, each lands on its turn starting at the lower limit
        (joint ranges beyond a full turn see one copy)."""
        grid = np.zeros(self.shape, dtype=bool)
        if len(theta) == 0:
            return grid
        size = self.cell_size()
        t = np.asarray(theta, dtype=np.float64)
        t = self.origin + (t - self.origin) % TWO_PI
        idx = np.floor((t - self.origin) / size).astype(np.intp)
        n1, n2 = self.shape
        if self.torus:
            idx[:, 0] %= n1
            idx[:, 1] %= n2
        else:
            ok = (idx[:, 0] >= 0) & (idx[:, 0] < n1) & (idx[:, 1] >= 0) & (idx[:, 1] < n2)
            idx = idx[ok]
        grid[idx[:, 0], idx[:, 1]] = True
        return grid
