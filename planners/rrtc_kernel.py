"""RRTConnect compiled around the clearance kernel: the search of :mod:`.rrtc_planner`.

OMPL's RRTConnect (Kuffner and LaValle 2000, as ``ompl::geometric::RRTConnect`` writes it)
pays a Python call for every motion it checks: 30–60 µs of dispatch and array handling around
a 5–20 µs kernel call, most of a Panda query's time. This is the same search in one compiled
loop, the way VAMP runs it (Thomason, Kingston and Kavraki, ICRA 2024), with armplan's
certified motions instead of VAMP's sampled sphere checks:

* the trees alternate; each iteration samples a configuration uniformly (numba's generator,
  seeded by the caller), extends the tree in turn towards it by at most ``range`` (OMPL's
  ``growTree``), and on success grows the other tree towards the new node until it is
  reached or trapped (OMPL's connect);
* nearest neighbours by a linear scan in OMPL's metric of the joint space (Euclidean; with
  circle joints the compound space's sum of the joints' distances, the short way round): the
  trees of a query stay in the thousands of nodes, where a scan of contiguous rows beats a
  tree index (VAMP scans too);
* before the first iteration the straight motion from the start to each goal is tried (a
  start that already is a goal is returned as it is);
* a motion is certified by :func:`armplan.collision.clearance_kernel.motion_start`; where
  that needs coal (an undecided probe, a pair at the floor), the loop returns ``NEED`` with
  the motion pending, the caller finishes it (:meth:`MotionChecker.certify_rest`) and calls
  again with the verdict: the loop resumes where it stopped. It also returns every ``chunk``
  iterations (``PAUSE``: the caller's termination condition), when a tree is full (``FULL``:
  the caller grows the arrays) and when the trees meet (``SOLVED``).

The state between calls lives in the arrays the caller owns (see :func:`rrtc`).
"""

from __future__ import annotations

import enum
import math

import numba
import numpy as np

from armplan._leaf import leaf
from armplan.collision.clearance_kernel import FREE, UNDECIDED, motion_start

__all__ = [
    "BLOCKED_IN",
    "FREE_IN",
    "FULL",
    "NEED",
    "NO_VERDICT",
    "PAUSE",
    "REG",
    "SOLVED",
    "rrtc",
    "seed",
]

SOLVED, NEED, PAUSE, FULL = 0, 1, 2, 3  # what a call of rrtc returns
NO_VERDICT, FREE_IN, BLOCKED_IN = -1, 0, 1  # the caller's verdict of a pending motion
_DIRECT, _EXTEND, _CONNECT = 0, 1, 2  # phases


class REG(enum.IntEnum):
    """Indices of the integer registers ``reg`` of :func:`rrtc`."""

    PHASE = 0  # _DIRECT, _EXTEND or _CONNECT
    TREE = 1  # the tree the phase grows (0: the start tree, 1: the goal tree)
    NEAREST = 2  # the pending motion's origin, a node of TREE
    REACH = 3  # whether the pending motion ends on its target
    DIRECT = 4  # the next goal the direct phase tries
    CONFIGS = 5  # configurations the kernel evaluated for motions it decided
    MOTIONS = 6  # motions checked
    ITERATIONS = 7
    SOL_START = 8  # where the trees meet: a node of the start tree ...
    SOL_GOAL = 9  # ... and one of the goal tree
    VERDICT = 10  # the caller's verdict of the pending motion (NO_VERDICT, FREE_IN, BLOCKED_IN)
    STEPS = 11  # the pending motion's march so far: its steps ...
    PROBED = 12  # ... and whether it probed (1 all free, 2 some undecided; see motion_start)
    VERDICT_OUT = 13  # the kernel's verdict of the pending motion (UNDECIDED)
    SIZE = 14


@numba.njit(cache=True)
def seed(value):
    """Seed numba's generator (one per thread), which :func:`rrtc` samples from."""
    np.random.seed(value)


@leaf()
def _wrapped(x):
    return (x + math.pi) % (2.0 * math.pi) - math.pi


@leaf()
def _distance(a, b, circle, compound):
    total = 0.0
    for j in range(len(a)):
        d = b[j] - a[j]
        if circle[j]:
            d = _wrapped(d)
        total += abs(d) if compound else d * d
    return total if compound else math.sqrt(total)


@leaf()
def _nearest(nodes, n, q, circle, compound):
    best, at = 1e300, 0
    for i in range(n):
        g = _distance(nodes[i], q, circle, compound)
        if g < best:
            best, at = g, i
    return at, best


@numba.njit(cache=True, nogil=True)
def _certify(
    a, b, d, radii, circle, consts, tree, geom, anchors, pairs, convex, rates, until, step_out
):
    """Start certifying a → b (the short way round on circle joints; ``d`` ← b − a):
    (verdict, s, steps, probed, floor) of :func:`motion_start`."""
    for j in range(len(a)):
        x = b[j] - a[j]
        d[j] = _wrapped(x) if circle[j] else x
    floor_m, quick, max_steps = consts[0], int(consts[1]), int(consts[2])
    probes = consts[3:]
    return motion_start(
        a, d, radii, floor_m, quick, max_steps, probes, tree, geom, anchors, pairs, convex,
        rates, until, step_out,
    )  # fmt: skip


@numba.njit(cache=True, nogil=True)
def rrtc(
    reg, regf, nodes, parent, moves, count, pending, lower, upper, circle, compound, radii,
    consts, chunk, tree, geom, anchors, pairs, convex, rates, until, step_out,
):  # fmt: skip
    """Run the search until it returns SOLVED, NEED, PAUSE or FULL (see the module doc).

    The caller's arrays: ``reg`` (REG.SIZE,) int64 registers, ``regf`` (3,) float64: the range,
    the pending motion's s and floor; ``nodes`` (2, capacity, dof) the trees (0: the start tree
    rooted at its first row, 1: the goal tree with one root per goal, the first ``count[1]``
    rows at the start), ``parent`` (2, capacity) int64 (-1 at a root), ``moves`` (2, capacity,
    dof) the displacement each node's motion from its parent was certified with (the motion
    ``parent + s·move``), ``count`` (2,); ``pending`` (3, dof): the pending motion's end, the
    phase's target, its displacement; ``lower``/``upper``/``circle`` (dof,) the joint space,
    ``compound`` its metric; ``radii`` (dof, npairs) the pairs' sweep radii; ``consts`` the
    floor [m], the quick steps, the most steps, then the probes;
    ``rates``/``until``/``step_out`` the pending motion's per-pair arrays. On NEED the caller
    certifies ``nodes[reg[TREE], reg[NEAREST]]`` → ``+ pending[2]`` on from (REG.VERDICT_OUT,
    regf[1], REG.STEPS, REG.PROBED, regf[2]) and sets REG.VERDICT; on FULL it grows
    ``nodes``/``parent``/``moves``; on SOLVED the path runs from the start root to ``nodes[0,
    reg[SOL_START]]`` and on from ``nodes[1, reg[SOL_GOAL]]`` to its root, the motion between
    them certified from ``nodes[reg[TREE], reg[NEAREST]]`` by ``pending[2]``."""
    dof = len(lower)
    capacity = nodes.shape[1]
    ngoals = 0
    for i in range(count[1]):
        if parent[1, i] < 0:
            ngoals += 1
    done = 0
    while True:
        phase = reg[REG.PHASE]
        verdict = reg[REG.VERDICT]
        reg[REG.VERDICT] = NO_VERDICT
        if verdict == NO_VERDICT:
            if count[0] >= capacity or count[1] >= capacity:
                return FULL
            if phase == _DIRECT:
                g = reg[REG.DIRECT]
                if g >= ngoals:
                    reg[REG.PHASE] = _EXTEND
                    reg[REG.TREE] = 0
                    continue
                reg[REG.TREE], reg[REG.NEAREST], reg[REG.REACH] = 0, 0, 1
                for j in range(dof):
                    pending[0, j] = nodes[1, g, j]
            else:
                if phase == _EXTEND:
                    if done >= chunk:
                        return PAUSE
                    done += 1
                    reg[REG.ITERATIONS] += 1
                    for j in range(dof):
                        pending[1, j] = lower[j] + np.random.random() * (upper[j] - lower[j])
                t = reg[REG.TREE]
                near, gap = _nearest(nodes[t], count[t], pending[1], circle, compound)
                reg[REG.NEAREST] = near
                reach = gap <= regf[0]
                reg[REG.REACH] = 1 if reach else 0
                f = 1.0 if reach else regf[0] / gap
                for j in range(dof):
                    x = pending[1, j] - nodes[t, near, j]
                    if circle[j]:
                        x = _wrapped(x)
                    y = nodes[t, near, j] + f * x
                    pending[0, j] = _wrapped(y) if circle[j] else y
                if reach:
                    for j in range(dof):
                        pending[0, j] = pending[1, j]
            t = reg[REG.TREE]
            reg[REG.MOTIONS] += 1
            v, s, steps, probed, floor = _certify(
                nodes[t, reg[REG.NEAREST]], pending[0], pending[2], radii, circle, consts,
                tree, geom, anchors, pairs, convex, rates, until, step_out,
            )  # fmt: skip
            if v == UNDECIDED:
                reg[REG.VERDICT_OUT], reg[REG.STEPS], reg[REG.PROBED] = v, steps, probed
                regf[1], regf[2] = s, floor
                return NEED
            reg[REG.CONFIGS] += steps + (len(consts) - 3 if probed else 0)
            free = v == FREE
        else:
            free = verdict == FREE_IN
        t = reg[REG.TREE]
        near = reg[REG.NEAREST]
        if phase == _DIRECT:
            g = reg[REG.DIRECT]
            reg[REG.DIRECT] = g + 1
            if free:
                reg[REG.SOL_START], reg[REG.SOL_GOAL] = 0, g
                return SOLVED
            continue
        if not free:  # trapped: the other tree extends next
            reg[REG.PHASE] = _EXTEND
            reg[REG.TREE] = 1 - t if phase == _EXTEND else t
            continue
        if phase == _CONNECT and reg[REG.REACH]:  # the trees meet at the target
            new = count[1 - t] - 1  # the node the other tree added last is the target
            if t == 0:
                reg[REG.SOL_START], reg[REG.SOL_GOAL] = near, new
            else:
                reg[REG.SOL_START], reg[REG.SOL_GOAL] = new, near
            return SOLVED
        i = count[t]
        for j in range(dof):
            nodes[t, i, j] = pending[0, j]
            moves[t, i, j] = pending[2, j]
        parent[t, i] = near
        count[t] = i + 1
        if phase == _EXTEND:  # connect the other tree to the new node
            for j in range(dof):
                pending[1, j] = pending[0, j]
            reg[REG.PHASE] = _CONNECT
            reg[REG.TREE] = 1 - t
        # _CONNECT advanced: it goes on towards the same target


# every kernel above keyed by all kernel sources (armplan._kernel_cache)
from armplan._kernel_cache import stamp as _stamp  # noqa: E402

_stamp(globals())
