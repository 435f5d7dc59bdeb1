"""The arm half of a wrist-partitioned SIR solve (joints 1–3 placing the wrist centre) as one
numba kernel: the wrist centre's FK, its 3×3 Jacobian and the iterations of
:func:`armplan.ik.lm.minimise` with ``gauss_newton=True`` and the rules :data:`~armplan.ik.lm.LM`,
row by row.

Why a kernel: the numpy path walks the generic chain (:meth:`Chain.frame_batch_axes`) and
takes a dozen small array calls per Newton round, ~18 rounds a pose; its cost is the calls,
not the arithmetic. The kernel does the same iterations — Gauss–Newton on the square system,
Levenberg–Marquardt from the first slow step, the same caps, clipping and stopping rules —
with the chain's joint placements unrolled once per robot
(:func:`arm_chain`). ``SIROptions(arm_kernel=False)`` keeps the numpy path, which ``bench ik``
can time beside it (``--option arm_kernel=0``); a test checks both reach the same solutions.
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass, replace

import numba
import numpy as np
from numpy.typing import NDArray

from ..robot.model import Robot
from .chain_kernel import FrameChain, advance, frame_chain, walk
from .lm import LM
from .structure import SphericalWrist

__all__ = [
    "ITERATIONS",
    "ROUNDING",
    "ArmChain",
    "arm_chain",
    "arm_newton",
    "newton_row",
    "residual",
    "scratch",
]


ROUNDING = 1e-15  # [m] an arm row stops once its wrist centre is this close (rounding)
ITERATIONS = 40  # Newton steps per arm row at most
_SLOW, _STALLS, _DAMPING, _FLOOR, _MAX_STEP = LM.slow, LM.stalls, LM.damping, LM.floor, LM.max_step


@dataclass(frozen=True)
class ArmChain:
    """The joints from the base to joint 4's frame (at θ4 = 0), for the kernel: the frame's
    :class:`~armplan.ik.chain_kernel.FrameChain` with only joints 1–3 moving (the others'
    columns -1: held at zero), and the wrist centre in that frame."""

    chain: FrameChain
    point: NDArray[np.float64]

    @property
    def arrays(self) -> tuple[NDArray, ...]:
        """The arrays as the kernels take them (:func:`residual`'s ``chain``)."""
        return (*self.chain.arrays, self.point)


_CHAINS: weakref.WeakKeyDictionary[Robot, ArmChain] = weakref.WeakKeyDictionary()


def arm_chain(robot: Robot, wrist: SphericalWrist) -> ArmChain:
    """The :class:`ArmChain` of ``robot``'s wrist partition (cached per robot)."""
    if robot not in _CHAINS:
        chain = frame_chain(robot, wrist.wrist_frame)
        arm = replace(chain, columns=np.where(chain.columns < 3, chain.columns, -1))
        _CHAINS[robot] = ArmChain(arm, np.array(wrist.point_in_wrist_frame, dtype=np.float64))
    return _CHAINS[robot]


def arm_newton(
    chain: ArmChain,
    goal: NDArray[np.float64],
    X: NDArray[np.float64],
    lo: NDArray[np.float64],
    hi: NDArray[np.float64],
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Newton from each row of ``X`` (c, 3) to joints placing the wrist centre at ``goal``,
    each step clipped into [lo, hi]: the rows and their residual norms [m]."""
    return _newton_kernel(
        chain.arrays,
        np.asarray(goal, dtype=np.float64),
        np.array(X, dtype=np.float64),
        np.asarray(lo, dtype=np.float64),
        np.asarray(hi, dtype=np.float64),
    )


@numba.njit(cache=True, nogil=True)
def residual(chain, goal, x, work, e, J):
    """The error goal − wrist centre into ``e`` (3,) and the Jacobian into ``J`` (3, 3) at arm
    joints ``x``; ``work`` holds the scratch arrays (see :func:`scratch`)."""
    rotations, translations, axes, columns, frame_R, frame_t, point_local = chain
    R, p, axis_world, origin = work
    walk(rotations, translations, axes, columns, frame_R, frame_t, x, R, p, axis_world, origin)
    advance(p, R, point_local)  # p is now the wrist centre
    for c in range(3):
        l0, l1, l2 = p[0] - origin[c, 0], p[1] - origin[c, 1], p[2] - origin[c, 2]
        a0, a1, a2 = axis_world[c, 0], axis_world[c, 1], axis_world[c, 2]
        J[0, c] = a1 * l2 - a2 * l1
        J[1, c] = a2 * l0 - a0 * l2
        J[2, c] = a0 * l1 - a1 * l0
    for i in range(3):
        e[i] = goal[i] - p[i]


@numba.njit(cache=True, nogil=True)
def _solve3(A, b, M, v, out):
    """A⁻¹ b for a 3×3 ``A`` by Gaussian elimination with partial pivoting, into ``out``;
    False where a pivot is zero. ``M`` (3, 3) and ``v`` (3,) are scratch: nothing is
    allocated (a dozen small allocations per step were most of a Newton row's time)."""
    for r in range(3):
        v[r] = b[r]
        for c in range(3):
            M[r, c] = A[r, c]
    for col in range(3):
        pivot = col
        for r in range(col + 1, 3):
            if abs(M[r, col]) > abs(M[pivot, col]):
                pivot = r
        if M[pivot, col] == 0.0:
            return False
        if pivot != col:
            for k in range(3):
                M[col, k], M[pivot, k] = M[pivot, k], M[col, k]
            v[col], v[pivot] = v[pivot], v[col]
        for r in range(col + 1, 3):
            f = M[r, col] / M[col, col]
            for k in range(col, 3):
                M[r, k] -= f * M[col, k]
            v[r] -= f * v[col]
    for r in range(2, -1, -1):
        s = v[r]
        for k in range(r + 1, 3):
            s -= M[r, k] * out[k]
        out[r] = s / M[r, r]
    return True


@numba.njit(cache=True, nogil=True)
def newton_row(chain, goal, x, lo, hi, work, e, J, A, g, M, v, dx):
    """Newton from ``x`` (3,), updated in place, to joints placing the wrist centre at
    ``goal``, each step clipped into [lo, hi]; returns the last residual norm [m]. ``chain``
    is :class:`ArmChain`'s arrays as a tuple; the rest scratch (see :func:`scratch`)."""
    previous = reference = np.inf
    stalls = 0
    damped = False
    for step in range(ITERATIONS + 1):
        residual(chain, goal, x, work, e, J)
        new = np.sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2])
        if new <= _SLOW * reference or not damped:
            reference, stalls = new, 0
        else:
            stalls += 1
        damped = damped or new > _SLOW * previous
        previous = new
        if new < ROUNDING or stalls >= _STALLS or step == ITERATIONS:
            break
        if not damped and not _solve3(J, e, M, v, dx):
            damped = True
        if damped:
            lam = _DAMPING * new * new + _FLOOR
            for r in range(3):
                g[r] = J[0, r] * e[0] + J[1, r] * e[1] + J[2, r] * e[2]
                for c in range(3):
                    A[r, c] = J[0, r] * J[0, c] + J[1, r] * J[1, c] + J[2, r] * J[2, c]
                A[r, r] += lam
            if not _solve3(A, g, M, v, dx):
                dx[:] = 0.0
        biggest = max(abs(dx[0]), abs(dx[1]), abs(dx[2]))
        scale = _MAX_STEP / biggest if biggest > _MAX_STEP else 1.0
        for c in range(3):
            x[c] = min(max(x[c] + dx[c] * scale, lo[c]), hi[c])
    return previous


@numba.njit(cache=True, nogil=True)
def scratch():
    """The scratch arrays of :func:`newton_row` after ``lo, hi`` (and of :func:`residual`:
    the first three): (work, e, J, A, g, M, v, dx)."""
    work = (np.empty((3, 3)), np.empty(3), np.empty((3, 3)), np.empty((3, 3)))
    return (
        work, np.empty(3), np.empty((3, 3)), np.empty((3, 3)), np.empty(3), np.empty((3, 3)),
        np.empty(3), np.empty(3),
    )  # fmt: skip


@numba.njit(cache=True, nogil=True)
def _newton_kernel(chain, goal, X, lo, hi):
    """Newton from every row of ``X`` (:func:`newton_row`); ``chain`` is ArmChain.arrays."""
    work, e, J, A, g, M, v, dx = scratch()
    m = X.shape[0]
    err = np.full(m, np.inf)
    for i in range(m):
        x = X[i].copy()
        err[i] = newton_row(chain, goal, x, lo, hi, work, e, J, A, g, M, v, dx)
        X[i] = x
    return X, err


# every kernel above keyed by all kernel sources (armplan._kernel_cache)
from armplan._kernel_cache import stamp as _stamp  # noqa: E402

_stamp(globals())
