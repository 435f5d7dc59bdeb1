"""The published LOS walk on a :class:`~armplan.planning.grid_checks.GridChecker`'s grid, in numba.

Why a second implementation of the walk: :func:`~.los.los_search` spends 50–100 µs a step in
some 40 small numpy calls around a few µs of grid lookups, so on the 2R arm's 1° C-space a
70-step walk takes 5–13 ms in Python (60 ms for the longest suite walk); this kernel takes
0.05–2 ms on every suite query. Here the same walk — the same candidate sight lines in the same
order, batch for batch, from the same floating-point expressions, the same cycle memory, the
same records — runs in one kernel that looks each segment up with the grid checker's own DDA
walk (:func:`~armplan.planning.grid_checks.segment_free`). A test checks that both give the
same trace (points, tested segments, verdicts, status, counts) on every 2-D suite query; the
other checkers (the collision world, OMPL's own) keep the Python walk, which batches their
calls.

The kernel walks a slice of a given number of tested segments and returns, so that the
caller (:func:`~.los.los_search`) polls ``stop()`` (a time limit) between slices; a walk
stopped mid-turn resumes where it stood.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from armplan.angles import TWO_PI
from armplan.planning.grid_checks import grid_strides, segment_free, segment_scratch

__all__ = [
    "BUDGET",
    "COUNTERS",
    "CYCLE",
    "IMPATIENT",
    "LOOKED",
    "MOTIONS",
    "RUNNING",
    "SOLVED",
    "STALLED",
    "STATUS",
    "TURNING",
    "new_memory",
    "walk_slice",
]

# the kernel's status word
RUNNING, SOLVED, STALLED, CYCLE, BUDGET, IMPATIENT = range(6)
# the counters it keeps between slices
STEPS, TURNED, TURNING, SINCE, STATUS, LOOKED, MOTIONS = range(7)
COUNTERS = 7


@numba.njit(cache=True)
def new_memory():
    """An empty memory of (cell, heading) keys for :func:`walk_slice` (made in numba: 3 µs,
    against 70 µs for ``numba.typed.Dict.empty`` called from Python)."""
    key = (np.int64(0), np.int64(0), np.int64(0))
    memory = {key: True}
    memory.pop(key)
    return memory


@numba.njit(cache=True, nogil=True)
def _wrap(x, circle):
    """``x`` wrapped into [-π, π) on a circle joint (as :func:`armplan.angles.wrap_angle`)."""
    return (x + math.pi) % TWO_PI - math.pi if circle else x


@numba.njit(cache=True, nogil=True)
def _tested(grid, strides, scratch, here, segment, origins, moves, free, n, counters):
    """Whether the segment ``here`` → ``here + segment`` is free on ``grid``; recorded as row
    ``n`` of the slice's records and counted."""
    blocked, clearance, shape, wrap, lower, cell = grid
    ok, looked = segment_free(
        blocked, clearance, shape, wrap, lower, cell, strides, here, segment, scratch
    )
    origins[n], moves[n], free[n] = here, segment, ok
    counters[LOOKED] += looked
    counters[MOTIONS] += 1
    return ok


@numba.njit(cache=True, nogil=True)
def walk_slice(
    blocked,
    clearance,
    shape,
    wrap,
    lower,
    cell,
    circle,
    space_lower,
    space_upper,
    goal,
    step,
    turn,
    alpha0,
    sense,
    length,
    max_steps,
    patience,
    where,
    counters,
    headings,
    batch_turns,
    budget,
):
    """Walk on from ``where`` (the point, the accumulated rotation, the nearest gap to the goal
    yet) and ``counters`` (see the constants) until the walk ends (``counters[STATUS]``) or
    ``budget`` segments were tested this slice, testing ``batch_turns`` rotations per batch:
    the segments tested this slice (origins, moves, free flags) and the points stood on. Each
    expression is the Python walk's, in its order."""
    strides = grid_strides(shape)
    scratch = segment_scratch(2)
    grid = (blocked, clearance, shape, wrap, lower, cell)
    capacity = budget + batch_turns + 1  # a slice ends after a sight line and a batch at most
    origins = np.empty((capacity, 2))
    moves = np.empty((capacity, 2))
    free = np.zeros(capacity, np.bool_)
    points = np.empty((capacity, 2))
    n = p = 0
    here = where[:2].copy()
    rotation, nearest = where[2], where[3]
    limit = math.ceil(TWO_PI / turn)  # increments in a full turn
    per_turn = max(1, round(2 * TWO_PI / turn))  # half increments in a full turn
    size = step / 2  # the memory's cells
    move = np.empty(2)
    while counters[STATUS] == RUNNING and n < budget:
        if counters[TURNING] == 0:  # a new step: is the goal in sight?
            for j in range(2):
                move[j] = goal[j] - here[j]
                if circle[j]:
                    move[j] = _wrap(move[j], True)
            ok = _tested(grid, strides, scratch, here, move, origins, moves, free, n, counters)
            n += 1
            if ok:
                points[p] = goal
                p += 1
                counters[STATUS] = SOLVED
                break
            if counters[STEPS] >= max_steps:
                counters[STATUS] = BUDGET
                break
            counters[TURNING], counters[TURNED] = 1, 0
        turned = counters[TURNED]
        if turned >= limit:
            counters[STATUS] = STALLED
            break
        batch = min(batch_turns, limit - turned)
        base, increment = alpha0 + rotation, sense * turn
        found = 0
        for k in range(1, batch + 1):
            angle = base + increment * k
            move[0], move[1] = math.cos(angle), math.sin(angle)
            room = np.inf
            for j in range(2):
                if not circle[j] and move[j] != 0:
                    bound = space_upper[j] if move[j] > 0 else space_lower[j]
                    room = min(room, max((bound - here[j]) / move[j], 0.0))
            reach = min(length, room)
            if not reach >= step * (1 - 1e-12):
                continue
            segment = move * reach
            ok = _tested(grid, strides, scratch, here, segment, origins, moves, free, n, counters)
            n += 1
            if ok:
                found = k
                break
        if not found:
            rotation += increment * batch
            counters[TURNED] += batch
            continue
        rotation += increment * found
        heading = round(((alpha0 + rotation) % TWO_PI) / (turn / 2)) % per_turn
        key = (
            math.floor(_wrap(here[0], circle[0]) / size),
            math.floor(_wrap(here[1], circle[1]) / size),
            heading,
        )
        if key in headings:
            counters[STATUS] = CYCLE
            break
        headings[key] = True
        for j in range(2):
            here[j] = _wrap(here[j] + move[j] * step, circle[j])
        points[p] = here
        p += 1
        counters[STEPS] += 1
        counters[TURNING] = 0
        if patience >= 0:
            gap_0 = _wrap(goal[0] - here[0], circle[0])
            gap_1 = _wrap(goal[1] - here[1], circle[1])
            gap = math.sqrt(gap_0 * gap_0 + gap_1 * gap_1)
            if gap < nearest - step / 2:
                nearest, counters[SINCE] = gap, 0
            else:
                counters[SINCE] += 1
            if counters[SINCE] >= patience:
                counters[STATUS] = IMPATIENT
                break
    where[:2] = here
    where[2], where[3] = rotation, nearest
    return origins[:n], moves[:n], free[:n], points[:p]


# every kernel above keyed by all kernel sources (armplan._kernel_cache)
from armplan._kernel_cache import stamp as _stamp  # noqa: E402

_stamp(globals())
