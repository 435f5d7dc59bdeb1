"""Validity of states and motions for OMPL, from a :class:`~armplan.collision.CollisionWorld`.

A state is free when the world says so (its sphere kernel, coal where that cannot decide). A
motion, the straight joint-space segment ``a + s·d`` for s in [0, 1], is free when every
configuration on it is, and that is *certified by clearance*, not sampled:

* at a configuration where pair p's distance minus its margin is at least ``b_p``, and the
  pair's geometries move at most ``r_p`` [m] per unit of s along the motion (the sweep bound of
  :mod:`armplan.robot.sweep`, ``Σ_j R_jg |d_j]`` per moving geometry g, the two of a self pair
  summed), the pair stays apart for ``Δs < b_p / r_p``;
* the compiled march (:func:`armplan.collision.clearance_kernel.march`) steps by the smallest
  of these with ``b_p`` the sphere kernel's bound, and where the balls limit the step, the
  kernel's convex bound (GJK between convex supersets: as tight as coal's distance with meshes
  as hulls), so steps grow with the clearance and stay certified down to contact;
* where a step would fall under :data:`FLOOR_M` of motion for a pair the kernel has no convex
  bound of (or one within :data:`CONTACT_M` by it), coal measures the distance of the pairs
  that close (a mesh by its convex hull: a lower bound), and certifies them as far as that
  distance goes;
* a pair within :data:`CONTACT_M` of contact blocks the motion (found by the kernel where both
  solids are their convex descriptors, by GJK's upper bound, else by coal), as does a proof of
  a collision (GJK's, where both solids are their descriptors, or a witness), or a motion that
  needs more than :data:`MAX_STEPS` steps.

No spacing and no margin: a start 0.1 mm from contact can be left, and the whole motion is
free, not only its samples (no board of any thickness is crossed, no corner clipped). A motion
costs one kernel call (:func:`~armplan.collision.clearance_kernel.motion_start`) unless a
probe or a pair needs coal; coal distances only where a pair comes within a micrometre or
has no convex superset (a plane, an octree).
Every path a planner returns is checked again (:func:`revalidate`), state by state and motion
by motion where the query's checker has not certified that very motion already (its
:class:`~armplan.planning.certificates.Certificates`; a certified motion's states are free by
its certificate), with fresh counts.
"""

from __future__ import annotations

import abc
import itertools
import math
import os
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray
from ompl import base as ob

from ..collision import CollisionWorld
from ..collision.clearance import kernel_array
from ..collision.clearance_kernel import (
    COLLIDING,
    CONTACT_M,  # [m] a pair this near contact blocks a motion: it cannot be certified past
    FREE,
    TOLERANCE,
    UNDECIDED,
    motion_start,
)
from ..collision.clearance_kernel import march as march_kernel
from .certificates import Certificates
from .space import JointSpace

__all__ = [
    "CONTACT_M",
    "FLOOR_M",
    "MAX_STEPS",
    "CheckCounts",
    "Checker",
    "MarchState",
    "MotionChecker",
    "PathCheck",
    "SpaceInformationChecker",
    "checker_of",
    "decided",
    "motion_checker_of",
    "revalidate",
    "set_batch_threads",
]

FLOOR_M = 1e-3  # [m] of motion: a certified step shorter than this asks coal for distances
MAX_STEPS = 10_000  # certified steps of one motion at most (then it counts as blocked)
# coal distance calls of one motion at most (likewise): a motion that slides along an obstacle
# a fraction of a millimetre away advances by that fraction per call. Through the IRB 120's
# window 20 refused so many free motions that a query took 2 s against 0.28 s at 60 to 400
MAX_EXACT = 200
# where a motion is probed before the march: its end, then halves and quarters and eighths
PROBES = np.array([1.0, 0.5, 0.25, 0.75, 0.125, 0.375, 0.625, 0.875])
# certified steps tried before the probes (a motion they certify needs no probe): none, the
# probes first. A step bounds every pair (~20 µs on the IRB 120), a probe's verdict ~5 µs,
# and most motions a search tries are blocked at their end. 4 → 1 → 0, RRTC on the IRB 120
# scenes: mean whole call 17.4 → 14.4 ms (80 queries × 2); median of 20 seeds, window
# queries 30–40 → 24–31 ms, shelf 4.8–5.5 → 4.2–4.6, pick 3.3–3.5 → 2.9–3.0, table the same,
# the same paths; the Panda's unchanged
QUICK_STEPS = 0
_BATCH_THREADS = [min(2, os.cpu_count() or 1)]


def set_batch_threads(threads: int) -> None:
    """Threads each batched collision call of a :class:`MotionChecker` made from now on uses
    (default: 2, or 1 on a one-core machine). The sphere kernel checks batches of fewer than
    :data:`~armplan.collision.clearance.SERIAL_ROWS` rows (a motion's probes) on the calling
    thread whatever this says: its parallel region costs ~80 µs to start. Processes that
    share the cores lower it, or their OpenMP threads fight over the cores."""
    if threads < 1:
        from ..errors import InvalidArgumentError

        raise InvalidArgumentError(f"threads must be >= 1, got {threads}")
    _BATCH_THREADS[0] = int(threads)


@dataclass
class CheckCounts:
    """Collision work of one query: single states, motions, and configurations checked."""

    states: int = 0
    motions: int = 0
    configurations: int = 0  # configurations the kernel evaluated, coal calls included
    exact: int = 0  # of those, coal distance calls (the kernel's bound was too small)


class Checker(abc.ABC):
    """What OMPL asks of a problem — is this state free, is this motion free — answered by
    ``state_free`` and ``motion_free`` of a subclass, with ``counts`` of the work."""

    space: JointSpace
    counts: CheckCounts
    # the start and goal of the problem this checker serves, when armplan set it up
    # (make_setup): planners read them here, not from OMPL (see planners/inputs.py)
    query: tuple[NDArray[np.float64], NDArray[np.float64]] | None = None
    goals: NDArray[np.float64] | None = None  # the goal set (k, dof) of that problem

    @abc.abstractmethod
    def state_free(self, q: NDArray[np.float64]) -> bool:
        """Whether configuration ``q`` (dof,) is free."""

    @abc.abstractmethod
    def motion_free(self, a: NDArray[np.float64], b: NDArray[np.float64]) -> bool:
        """Whether every configuration of the straight joint-space motion a → b is free."""

    def motions_free(self, A: NDArray[np.float64], B: NDArray[np.float64]) -> NDArray[np.bool_]:
        """Whether each motion ``A[i]`` → ``B[i]`` ((m, dof) each) is free, as
        :meth:`motion_free` would answer it."""
        A, B = np.atleast_2d(A), np.atleast_2d(B)
        return self.segments_free(A, self.space.difference(A, B))

    def segments_free(
        self, A: NDArray[np.float64], D: NDArray[np.float64], first: bool = False
    ) -> NDArray[np.bool_]:
        """Whether each straight segment ``A[i]`` → ``A[i] + D[i]`` is free, taken as given
        (a circle joint may turn by more than π: the segment does not take the short way).
        With ``first``, only the first free segment in row order is certain to be reported
        free: the check may stop there (rows after it read False). Subclasses batch the work;
        this one checks motion by motion, in pieces that turn no circle joint by π."""
        A, D = np.atleast_2d(A), np.atleast_2d(D)
        free = np.zeros(len(A), dtype=bool)
        for i, (a, d) in enumerate(zip(A, D, strict=True)):
            turn = np.abs(d[self.space.circle]).max(initial=0.0)
            pieces = max(1, math.ceil(turn / 3.0))
            ends = self.space.wrap(a + np.linspace(0.0, 1.0, pieces + 1)[:, None] * d)
            free[i] = all(self.motion_free(p, q) for p, q in itertools.pairwise(ends))
            if free[i] and first:
                break
        return free

    # a budget that ends planning from the callbacks: (configurations, the solve's condition)
    stop_when: tuple[int, ob.PlannerTerminationCondition] | None = None

    def validity_function(self) -> Callable[[ob.State], bool]:
        space = self.space

        def valid(state: ob.State) -> bool:
            free = self.state_free(space.to_array(state))
            self.check_budget()
            return free

        return valid

    def check_budget(self) -> None:
        """End the solve (its condition's ``terminate()``, a flag in C++) once ``stop_when``'s
        budget of configurations is spent."""
        if self.stop_when is not None and self.counts.configurations >= self.stop_when[0]:
            self.stop_when[1].terminate()

    def motion_validator(self, si: ob.SpaceInformation) -> ob.MotionValidator:
        return _MotionValidator(si, self)


@dataclass
class MarchState:
    """A motion's per-pair arrays while it is certified: each pair's rate [m per unit s], the
    s up to which it is certified, its last certified step (see
    :func:`~armplan.collision.clearance_kernel.march`)."""

    rates: NDArray[np.float64]
    until: NDArray[np.float64]
    step_out: NDArray[np.float64]

    @classmethod
    def empty(cls, npairs: int) -> MarchState:
        return cls(np.empty(npairs), np.zeros(npairs), np.empty(npairs))


@dataclass
class MotionChecker(Checker):
    """States and motions of ``world``'s robot, motions certified by clearance (see the
    module doc)."""

    world: CollisionWorld
    space: JointSpace
    counts: CheckCounts = field(default_factory=CheckCounts)
    threads: int = field(default_factory=lambda: _BATCH_THREADS[0])
    max_exact: int = MAX_EXACT  # coal distance calls one motion may make
    # the motions it certified free (see armplan.planning.certificates)
    certificates: Certificates = field(default_factory=Certificates, repr=False, compare=False)

    def __post_init__(self) -> None:
        clearance = self.world.clearance
        self._pair_radii = clearance.pair_radii
        self._clearance = clearance
        self._margins = np.asarray(self.world.pair_margins, dtype=float)

    def warm(self, q: NDArray[np.float64]) -> None:
        """Load (or compile) the kernel code a certification runs (its start and the march
        it goes on with) on the null motion at ``q``, so no timed solve loads it."""
        if not self._clearance.world_pairs:
            return
        a = kernel_array(q)
        march, c = MarchState.empty(len(self._clearance.world_pairs)), self._clearance
        self.certify(a, np.zeros_like(a), CheckCounts())
        march_kernel(
            a, np.zeros_like(a), 0.0, np.zeros_like(march.until), march.until, 1.0, 1,
            c.tree, c.geom, c.anchors, c.pairs, c.convex, march.step_out,
        )  # fmt: skip

    def state_free(self, q: NDArray[np.float64]) -> bool:
        self.counts.states += 1
        self.counts.configurations += 1
        within = bool(np.all((q >= self.space.lower - 1e-12) & (q <= self.space.upper + 1e-12)))
        return within and not self.world.in_collision(q)

    def motion_free(self, a: NDArray[np.float64], b: NDArray[np.float64]) -> bool:
        """Whether the whole motion a → b (the short way round on circle joints) is free."""
        self.counts.motions += 1
        return self.certify(a, self.space.difference(a, b), self.counts)

    def segments_free(
        self, A: NDArray[np.float64], D: NDArray[np.float64], first: bool = False
    ) -> NDArray[np.bool_]:
        """Whether each straight segment ``A[i]`` → ``A[i] + D[i]`` is free, taken as given (a
        circle joint may turn by more than π); with ``first``, up to the first free one in
        row order (the rows after it read False)."""
        A, D = np.atleast_2d(A), np.atleast_2d(D)
        free = np.zeros(len(A), dtype=bool)
        for i, (a, d) in enumerate(zip(A, D, strict=True)):
            self.counts.motions += 1
            free[i] = self.certify(a, d, self.counts)
            if free[i] and first:
                break
        return free

    def certify(self, a: NDArray[np.float64], d: NDArray[np.float64], counts: CheckCounts) -> bool:
        """Whether every configuration ``a + s·d``, s in [0, 1], is free (the module doc's
        march): the kernel's part (:func:`~armplan.collision.clearance_kernel.motion_start`),
        then :meth:`certify_rest`; the work is added to ``counts``."""
        a, d = kernel_array(a), kernel_array(d)
        npairs = len(self._clearance.world_pairs)
        if npairs == 0:
            return True
        march = MarchState.empty(npairs)
        c = self._clearance
        verdict, t, total, probed, floor = motion_start(
            a, d, self._pair_radii, FLOOR_M, QUICK_STEPS, MAX_STEPS, PROBES,
            c.tree, c.geom, c.anchors, c.pairs, c.convex, march.rates, march.until,
            march.step_out,
        )  # fmt: skip
        return self.certify_rest(a, d, verdict, t, total, probed, floor, march, counts)

    def certify_rest(
        self, a: NDArray[np.float64], d: NDArray[np.float64], verdict: int, t: float,
        total: int, probed: int, floor: float, march: MarchState, counts: CheckCounts,
    ) -> bool:  # fmt: skip
        """The rest of :meth:`certify` after the kernel's part returned ``verdict`` at s =
        ``t`` after ``total`` steps (``probed``: 0 no probes, or a probe that collided, the
        probes evaluated then counted in ``total``; 1 all free; 2 some undecided;
        ``floor`` in s; ``march`` its per-pair arrays): coal decides undecided probes and
        measures the pairs that reach the floor, the march goes on between. All the motion's
        work, the kernel's part included, is added to ``counts``."""
        c = self._clearance
        rates, until, step_out = march.rates, march.until, march.step_out
        last_gap = np.full(len(rates), np.inf)
        exact = 0
        free = looked_ahead = False
        if probed:
            counts.configurations += len(PROBES)
        while True:
            if probed == 2:  # an undecided probe: coal decides the probes
                probed = 1
                counts.configurations += len(PROBES)
                if self._any_collides(a + PROBES[:, None] * d):
                    break
                if step_out.min() > floor:  # no pair at the floor: the march goes on
                    verdict, t, steps = march_kernel(
                        a, d, t, rates, until, floor, MAX_STEPS - total,
                        c.tree, c.geom, c.anchors, c.pairs, c.convex, step_out,
                    )  # fmt: skip
                    total += steps
                    continue
            if verdict == FREE:
                free = True
                break
            if verdict == COLLIDING or total >= MAX_STEPS or exact >= self.max_exact:
                break
            near = np.flatnonzero(step_out <= floor)
            exact += 1
            gaps = (
                self.world.pair_distance_bounds(a + t * d, near) - self._margins[near] - TOLERANCE
            )
            if np.any(gaps <= CONTACT_M):
                break
            speed = rates[near]
            ahead = np.divide(gaps, speed, out=np.full(len(near), np.inf), where=speed > 0)
            until[near] = np.maximum(until[near], t + ahead)
            closing = gaps < last_gap[near]
            last_gap[near] = gaps
            if closing.any() and not looked_ahead:
                looked_ahead = True  # once a motion: the probes cost coal calls of their own
                if self._blocked_ahead(a, d, t, float(ahead[closing].min()), counts):
                    break
            verdict, t, steps = march_kernel(
                a, d, t, rates, until, floor, MAX_STEPS - total,
                c.tree, c.geom, c.anchors, c.pairs, c.convex, step_out,
            )  # fmt: skip
            total += steps
        counts.configurations += total + exact
        counts.exact += exact
        if free:
            self.certificates.add(a, d)
        return free

    def _blocked_ahead(
        self, a: NDArray[np.float64], d: NDArray[np.float64], t: float, ahead: float,
        counts: CheckCounts,
    ) -> bool:  # fmt: skip
        """Whether a configuration ahead of s = t collides, at ``t + k · ahead`` for
        k = 2, 4, 8, 16 (a pair closing in: the march would creep up to it)."""
        s = t + ahead * np.array([2.0, 4.0, 8.0, 16.0])
        s = s[s < 1.0]
        if not len(s):
            return False
        counts.configurations += len(s)
        return self._any_collides(a + s[:, None] * d)

    def _any_collides(self, Q: NDArray[np.float64]) -> bool:
        """Whether a row of ``Q`` collides: the kernel's verdicts, then coal one row at a
        time in row order for the undecided (a few rows: cheaper than coal's parallel pool,
        and it stops at the first collision)."""
        verdicts = self._clearance.verdicts(Q, self.threads)
        if (verdicts == COLLIDING).any():
            return True
        return any(self.world.exact_in_collision(q) for q in Q[verdicts == UNDECIDED])

    def colliding_rows(self, Q: NDArray[np.float64]) -> NDArray[np.bool_]:
        """Whether each row of ``Q`` collides, decided as :meth:`_any_collides` decides (the
        kernel's verdicts, coal one row at a time for the undecided), every row."""
        verdicts = self._clearance.verdicts(Q, self.threads)
        out = verdicts == COLLIDING
        for i in np.flatnonzero(verdicts == UNDECIDED):
            out[i] = self.world.exact_in_collision(Q[i])
        return out


def decided(free: NDArray[np.bool_]) -> int:
    """Segments a ``first`` check decided: those up to the first free one, or all."""
    hits = np.flatnonzero(free)
    return int(hits[0]) + 1 if len(hits) else len(free)


class _MotionValidator(ob.MotionValidator):
    """OMPL's motion checks answered by one batched collision call per motion."""

    def __init__(self, si: ob.SpaceInformation, checker: Checker) -> None:
        super().__init__(si)
        self._checker = checker

    @property
    def checker(self) -> Checker:
        return self._checker

    def checkMotion(self, s1: ob.State, s2: ob.State) -> bool:
        space = self._checker.space
        free = self._checker.motion_free(space.to_array(s1), space.to_array(s2))
        self._checker.check_budget()
        return free


@dataclass
class SpaceInformationChecker(Checker):
    """States and motions answered by OMPL's ``si`` itself (its validity checker and motion
    validator), for problems armplan did not set up."""

    si: ob.SpaceInformation
    space: JointSpace
    counts: CheckCounts = field(default_factory=CheckCounts)

    def state_free(self, q: NDArray[np.float64]) -> bool:
        self.counts.states += 1
        self.counts.configurations += 1
        return bool(self.si.isValid(self.space.new_state(q)))

    def motion_free(self, a: NDArray[np.float64], b: NDArray[np.float64]) -> bool:
        self.counts.motions += 1
        return bool(self.si.checkMotion(self.space.new_state(a), self.space.new_state(b)))


def motion_checker_of(si: ob.SpaceInformation) -> MotionChecker | None:
    """The :class:`MotionChecker` behind ``si``'s motion validator, or None where it is not
    one (a grid, or a problem armplan did not set up)."""
    validator = si.getMotionValidator()
    if isinstance(validator, _MotionValidator) and isinstance(validator.checker, MotionChecker):
        return validator.checker
    return None


def checker_of(si: ob.SpaceInformation, space: JointSpace) -> Checker:
    """The :class:`Checker` behind ``si``'s motion validator when it is one of ours (``si``'s
    ``getMotionValidator`` hands back the Python object), so a planner written in Python can
    check many motions in one batched call; else one that asks ``si`` motion by motion."""
    validator = si.getMotionValidator()
    if isinstance(validator, _MotionValidator):
        return validator.checker
    return SpaceInformationChecker(si, space)


@dataclass(frozen=True)
class PathCheck:
    """Outcome of :func:`revalidate`: the first bad state or motion, if any; the
    configurations it checked, and the motions the checker's certificates covered."""

    valid: bool
    configurations: int
    bad_state: int | None = None
    bad_motion: int | None = None
    covered: int = 0


def revalidate(checker: MotionChecker, path: NDArray[np.float64]) -> PathCheck:
    """Check every state of ``path`` (k, dof) (limits, then the world, in one batch: the
    first bad one is reported) and certify every motion between consecutive states that
    ``checker`` has not certified in this query (:mod:`armplan.planning.certificates`: a
    fresh checker certifies them all), with fresh counts. A state at an end of a motion the
    checker certified is free by that certificate (its configurations include their ends, to
    the ulps of the certificates' rule): only the other states ask the world."""
    world, space = checker.world, checker.space
    counts = CheckCounts()
    path = world.robot.check_batch(path, "path")
    pairs = list(itertools.pairwise(path))
    steps = [space.difference(a, b) for a, b in pairs]
    covered = np.array(
        [checker.certificates.covers(a, b, d) for (a, b), d in zip(pairs, steps, strict=True)],
        dtype=bool,
    )
    certified = np.zeros(len(path), dtype=bool)
    certified[:-1] |= covered
    certified[1:] |= covered
    inside = np.all((path >= space.lower - 1e-9) & (path <= space.upper + 1e-9), axis=1)
    bad = ~inside
    ask = inside & ~certified
    if ask.any():
        bad[ask] = checker.colliding_rows(path[ask])
    counts.configurations += int(ask.sum())
    if bad.any():
        return PathCheck(False, counts.configurations, bad_state=int(np.argmax(bad)))
    for i, ((a, _), d) in enumerate(zip(pairs, steps, strict=True)):
        if not covered[i] and not checker.certify(a, d, counts):
            return PathCheck(False, counts.configurations, bad_motion=i, covered=int(covered.sum()))
    return PathCheck(True, counts.configurations, covered=int(covered.sum()))
