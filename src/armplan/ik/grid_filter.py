"""Sampling importance resampling over a hierarchical grid of joint space.

The filter behind the ``"sir"`` IK solver, independent of any robot: it searches a box
``[lo, hi]`` of a d-dimensional space for the zeros of an error function with ``k``
components (position [m], angle [rad], ...), for several independent problems at once.

Level 0 divides each side of the box into ``n_0`` parts and puts one particle at every cell
centre. Each particle is weighted by ``exp(-½ Σ_c (e_c / σ_c)²)`` and the weights are
normalised per problem; resampling (systematic by default) keeps cells in proportion to
their weights, so cells holding solutions survive and the rest vanish. Level ``l`` divides
each surviving cell into ``n_l^d`` children and runs one independent filter per surviving
cell (weights normalised within the parent), and so on.

Errors are measured in cells. The error function returns, with each error component
``e``, a first-order bound ``b = Σ_j |∂e/∂q_j| · h_j`` of how much it can change inside the
particle's cell of half-widths ``h`` (for a point: its lever arm about each axis times the
half-width; for an angle: ``Σ h_j``, exact). The normalised error ``r = e / b`` is about 1 or
less when the cell holds a solution, at any level. A particle with ``r > margin`` on any
component is taken to have an empty cell (weight 0; ``margin`` > 1 leaves room for the
second-order terms); the weight is ``exp(-½ Σ (r / κ)²)``. ``κ`` (``kappa``), ``margin``, the
schedule and the draws per level are the tuning knobs.
"""

from __future__ import annotations

import functools
import itertools
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..errors import InvalidArgumentError

__all__ = [
    "RESAMPLING_SCHEMES",
    "FilterOutput",
    "LevelStats",
    "check_size",
    "cluster_cells",
    "grid_filter",
    "level_grid",
    "resample_grouped",
]

RESAMPLING_SCHEMES = ("systematic", "multinomial")
MARGIN = 1.5  # normalised error above which a cell is taken to be empty (see the module doc)
TOUCHING = 1.0001  # cells whose centres are this many widths apart, or closer, touch
BOUND_FLOOR = 1e-300  # an error bound of 0 (a particle on a singular set) divides as this
MAX_PARTICLES = 10_000_000  # per level at most (~100 B each on 6 joints: ~1 GB)

ErrorFn = Callable[
    [NDArray[np.float64], NDArray[np.intp], NDArray[np.float64], int],
    tuple[NDArray[np.float64], NDArray[np.float64]],
]


@dataclass(frozen=True)
class LevelStats:
    """One level of the filter: particles evaluated, cells alive after resampling, and the
    fraction of the search volume those cells still cover (the location uncertainty)."""

    level: int
    divisions: int
    particles: int
    cells_alive: int
    volume_fraction: float


@dataclass(frozen=True)
class FilterOutput:
    """Surviving cells of the last level: centres (m, d), their problem index (m,), their
    normalised errors (m, k), the cell half-widths (d,), and the per-level statistics."""

    centres: NDArray[np.float64]
    problems: NDArray[np.intp]
    errors: NDArray[np.float64]
    half_widths: NDArray[np.float64]
    levels: tuple[LevelStats, ...]
    best: NDArray[np.float64]  # centre of the lowest-error particle evaluated (d,)


@functools.lru_cache(maxsize=64)
def _cell_offsets(n: int, d: int) -> NDArray[np.float64]:
    """Centres of the n^d sub-cells of the cell [-1, 1]^d, in units of the parent half-width
    (cached, read-only)."""
    ticks = (2.0 * np.arange(n) + 1.0) / n - 1.0
    out = np.array(list(itertools.product(ticks, repeat=d)), dtype=np.float64)
    out.setflags(write=False)
    return out


def level_grid(
    lo: NDArray[np.float64], hi: NDArray[np.float64], n: int
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Level 0: the centres (n^d, d) of the n parts per side of the box and their half-widths
    (d,); more than :data:`MAX_PARTICLES` centres are refused (:func:`check_size`)."""
    check_size((n,), None, lo.shape[0])
    grid = (lo + hi) / 2.0 + _cell_offsets(n, lo.shape[0]) * ((hi - lo) / 2.0)
    return grid, (hi - lo) / (2.0 * n)


def resample_grouped(
    weights: NDArray[np.float64],
    group_sizes: NDArray[np.intp],
    scheme: str,
    rng: np.random.Generator,
    draws: int | None = None,
) -> NDArray[np.intp]:
    """Resampling counts (M,) for weights laid out as contiguous groups of ``group_sizes``;
    each group draws ``draws`` times (default: as many as it has members) from its own
    normalised weights. Groups of total weight zero draw nothing."""
    cum = np.cumsum(weights)
    ends = np.cumsum(group_sizes) - 1
    totals = np.diff(np.concatenate([[0.0], cum[ends]]))
    bases = cum[ends] - totals
    live = totals > 0
    if not np.any(live):
        return np.zeros(weights.shape[0], dtype=np.intp)
    sizes = group_sizes[live] if draws is None else np.full(live.sum(), draws, dtype=np.intp)
    owner = np.repeat(np.arange(live.sum()), sizes)
    if scheme == "systematic":
        u = rng.random(live.sum())[owner]
        rank = np.arange(sizes.sum()) - np.repeat(np.cumsum(sizes) - sizes, sizes)
        frac = (u + rank) / np.repeat(sizes, sizes)
    elif scheme == "multinomial":
        frac = rng.random(sizes.sum())
    else:
        raise InvalidArgumentError(
            f"resampling {scheme!r} is not one of {', '.join(RESAMPLING_SCHEMES)}"
        )
    positions = bases[live][owner] + totals[live][owner] * frac
    idx = np.searchsorted(cum, positions, side="right")
    return np.bincount(np.minimum(idx, weights.shape[0] - 1), minlength=weights.shape[0])


def grid_filter(
    lo: NDArray[np.float64],
    hi: NDArray[np.float64],
    n_problems: int,
    evaluate: ErrorFn,
    schedule: Sequence[int],
    kappa: float,
    rng: np.random.Generator,
    resampling: str = "systematic",
    draws: Sequence[int] | None = None,
    margin: float = MARGIN,
) -> FilterOutput:
    """Run the hierarchical filter (see the module doc).

    Args:
        lo, hi: the box (d,).
        n_problems: independent problems searched in the same box.
        evaluate: ``(centres (M, d), problem (M,), half_widths (d,), level) -> (errors
            (M, k), bounds (M, k))``, errors >= 0 and their in-cell change bounds > 0. At
            level 0 the centres are the fixed grid repeated per problem (cacheable).
        schedule: divisions per side at each level, e.g. (6, 4, 2).
        kappa: spread of the weights in normalised error.
        margin: normalised error above which a cell is taken to be empty.
        draws: resampling draws per filter at each level (default: one per particle); fewer
            draws keep fewer, better cells.
    """
    d = lo.shape[0]
    check_size(schedule, draws, d, n_problems)
    grid, h = level_grid(lo, hi, schedule[0])
    centres = np.tile(grid, (n_problems, 1))
    problems = np.repeat(np.arange(n_problems), len(grid))
    group_sizes = np.full(n_problems, len(grid), dtype=np.intp)
    total_volume = n_problems * float(np.prod(hi - lo))
    stats: list[LevelStats] = []
    best, best_error = centres[0].copy(), np.inf
    for level, n in enumerate(schedule):
        if level > 0:
            child = _cell_offsets(n, d)
            h = h / n
            centres = (centres[:, None, :] + child[None, :, :] * (h * n)).reshape(-1, d)
            problems = np.repeat(problems, len(child))
            group_sizes = np.full(len(centres) // len(child), len(child), dtype=np.intp)
        errors, bounds = evaluate(centres, problems, h, level)
        total = errors.sum(axis=1)
        i_best = int(np.argmin(total))
        if total[i_best] < best_error:
            best, best_error = centres[i_best].copy(), float(total[i_best])
        ratio = errors / np.maximum(bounds, BOUND_FLOOR)
        feasible = np.all(ratio <= margin, axis=1)
        logw = -0.5 * np.sum((ratio / kappa) ** 2, axis=1)
        weights = np.where(feasible, np.exp(logw), 0.0)
        n_draws = None if draws is None else int(draws[min(level, len(draws) - 1)])
        counts = resample_grouped(weights, group_sizes, resampling, rng, n_draws)
        alive = counts > 0
        cell_volume = float(np.prod(2.0 * h))
        stats.append(
            LevelStats(
                level,
                n,
                len(centres),
                int(alive.sum()),
                alive.sum() * cell_volume / total_volume,
            )
        )
        centres, problems, errors = centres[alive], problems[alive], ratio[alive]
        if len(centres) == 0:
            break
    return FilterOutput(centres, problems, errors, h, tuple(stats), best)


def check_size(
    schedule: Sequence[int], draws: Sequence[int] | None, d: int, n_problems: int = 1
) -> None:
    """Refuse, before anything is allocated, a schedule whose levels could hold more than
    :data:`MAX_PARTICLES` particles over ``d`` joints, or draws that many: level 0 has
    ``n_0^d`` particles per problem, level ``l`` ``n_l^d`` for each cell the previous level
    keeps (at most its draws per group), and each group draws its ``draws``.
    InvalidArgumentError gives the count and the memory it would take."""
    groups, particles = n_problems, n_problems * int(schedule[0]) ** d
    given = f"schedule {tuple(schedule)}" + ("" if draws is None else f" with draws {tuple(draws)}")
    for level, n in enumerate(schedule):
        if level > 0:
            particles = groups * int(n) ** d
        drawn = particles if draws is None else groups * int(draws[min(level, len(draws) - 1)])
        # bytes each: a particle's centre, errors, bounds and weight; a draw's position, index
        for count, what, size in ((particles, "particles", 8 * (d + 6)), (drawn, "draws", 16)):
            if count > MAX_PARTICLES:
                raise InvalidArgumentError(
                    f"{given} makes up to {count:.3g} {what} at level {level} of a filter "
                    f"over {d} joints (~{count * size / 2**30:.3g} GiB); at most "
                    f"{MAX_PARTICLES:,}: fewer divisions or draws"
                )
        groups = min(particles, drawn)


def cluster_cells(
    centres: NDArray[np.float64],
    problems: NDArray[np.intp],
    score: NDArray[np.float64],
    half_widths: NDArray[np.float64],
) -> NDArray[np.intp]:
    """Non-maximum suppression: indices of cells, best score first, each suppressing its
    touching neighbours (same problem, centres one cell apart in every coordinate). Not
    transitive, so two solutions a few cells apart keep a candidate each."""
    return cluster_estimates(centres, problems, score, half_widths)[0]


def cluster_estimates(
    centres: NDArray[np.float64],
    problems: NDArray[np.intp],
    score: NDArray[np.float64],
    half_widths: NDArray[np.float64],
    weights: NDArray[np.float64] | None = None,
) -> tuple[NDArray[np.intp], NDArray[np.float64]]:
    """:func:`cluster_cells` plus one estimate per representative: the ``weights``-weighted
    mean of the centres of the cells touching it (the SIR estimate of the solution in that
    neighbourhood; the representative's own centre when no weights are given)."""
    order = np.argsort(score, kind="stable")
    step = 2.0 * half_widths * TOUCHING
    suppressed = np.zeros(len(centres), dtype=bool)
    reps: list[int] = []
    estimates: list[NDArray[np.float64]] = []
    for i in order:
        if suppressed[i]:
            continue
        reps.append(int(i))
        near = (problems == problems[i]) & np.all(np.abs(centres - centres[i]) <= step, axis=1)
        suppressed |= near
        if weights is None:
            estimates.append(centres[i])
        else:
            w = weights[near]
            estimates.append(w @ centres[near] / w.sum() if w.sum() > 0 else centres[i])
    d = centres.shape[1]
    return np.array(reps, dtype=np.intp), np.array(estimates).reshape(-1, d)
