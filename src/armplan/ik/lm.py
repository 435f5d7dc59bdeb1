"""The one Levenberg–Marquardt core of armplan's iterative IK: CLIK's attempts, the batched
refinement of SIR's and OPW's candidates, and SIR's 3-joint arm Newton all run
:func:`minimise`; :mod:`armplan.ik.arm_kernel` is its compiled copy for the arm, with the
same rules (a test holds the two to the same solutions).

A step solves ``(JᵀJ + λI) dx = Jᵀe``, equivalently ``dx = Jᵀ(JJᵀ + λI)⁻¹e`` (the smaller
of the two systems is solved), with ``e`` the residual (target minus value, so ``de = −J dx``)
and ``λ = damping · |e|² + floor``: large far from the target, vanishing near it, so the last
steps are Gauss–Newton and converge quadratically. With ``gauss_newton=True`` (square
systems) a row takes undamped steps ``J dx = e`` — J's conditioning, not JᵀJ's, so a row
1e-9 m from a singular axis still converges — until its first slow step, then damped ones,
which settle where no exact solution exists by rounding instead of oscillating.

The rules, in :data:`LM` (one set for all callers):

- ``damping = 1e-3``, ``floor = 1e-12``: λ as above; 1e-3 keeps the step Gauss–Newton-like
  once |e| < 0.1, which all three callers reach within a few steps of a good start.
- ``max_step = 0.3`` rad: a step whose largest joint change is bigger is scaled down
  (direction kept); 0.3 rad keeps the linear model meaningful for arms of ~0.3 m links.
- ``slow = 0.9``, ``stalls = 4``: a row makes progress when its residual falls to 90 % of its
  value at the last progress; it gives up after 4 damped steps in a row without progress —
  pinned against a limit, in the basin of a point that is not a solution, or at rounding.
  Counting from the last progress, not step to step, lets a row far from its target (CLIK
  from a random start, steps capped at ``max_step``) go on while each step gains a little.
  With ``gauss_newton=True`` a row switches to damped steps at its first step that keeps more
  than 90 % of the previous residual.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

__all__ = ["LM", "LMResult", "LMRules", "damped_steps", "minimise"]


@dataclass(frozen=True)
class LMRules:
    """The constants of :func:`minimise` (see the module doc)."""

    damping: float = 1e-3
    floor: float = 1e-12
    max_step: float = 0.3
    slow: float = 0.9
    stalls: int = 4


LM = LMRules()

#: ``residual(X (m, k), rows (m,)) -> (e (m, r), J (m, r, k))``, ``rows`` the row numbers
Residual = Callable[[NDArray[np.float64], NDArray[np.intp]], tuple[NDArray, NDArray]]
#: ``converged(e (m, r), rows (m,)) -> (m,) bool``
Converged = Callable[[NDArray[np.float64], NDArray[np.intp]], NDArray[np.bool_]]


@dataclass(frozen=True)
class LMResult:
    """Final rows (n, k), their residuals (n, r) and norms (n,), which converged, the
    iterations taken (the most of any row) and the residual evaluations (rows summed)."""

    X: NDArray[np.float64]
    residuals: NDArray[np.float64]
    norms: NDArray[np.float64]
    converged: NDArray[np.bool_]
    iterations: int
    evaluations: int


def damped_steps(
    J: NDArray[np.float64], e: NDArray[np.float64], lam: NDArray[np.float64]
) -> NDArray[np.float64]:
    """Steps (m, k) solving ``(JᵀJ + λI) dx = Jᵀe`` for stacks J (m, r, k), e (m, r), λ (m,)."""
    _, r, k = J.shape
    Jt = np.transpose(J, (0, 2, 1))
    diagonal = np.arange(min(r, k))
    if r <= k:  # dx = Jᵀ (JJᵀ + λI)⁻¹ e: an r × r system
        A = J @ Jt
        A[:, diagonal, diagonal] += lam[:, None]
        return np.asarray((Jt @ np.linalg.solve(A, e[:, :, None]))[:, :, 0], dtype=np.float64)
    A = Jt @ J
    A[:, diagonal, diagonal] += lam[:, None]
    return np.asarray(np.linalg.solve(A, Jt @ e[:, :, None])[:, :, 0], dtype=np.float64)


def minimise(
    residual: Residual,
    X0: NDArray[np.float64],
    *,
    converged: Converged,
    iterations: int,
    clip: Callable[[NDArray[np.float64]], NDArray[np.float64]] | None = None,
    gauss_newton: bool = False,
    rules: LMRules = LM,
) -> LMResult:
    """Levenberg–Marquardt from every row of ``X0`` (n, k) at once (see the module doc).

    Rows stop when ``converged`` says so, after ``rules.stalls`` slow steps in a row, or after
    ``iterations`` steps; ``clip`` maps stepped rows back into their box (joint limits)."""
    X = np.array(X0, dtype=np.float64, copy=True)
    n = len(X)
    norms = np.full(n, np.inf)
    residuals: NDArray[np.float64] | None = None
    done = np.zeros(n, dtype=bool)
    stalls = np.zeros(n, dtype=np.intp)
    damped = np.full(n, not gauss_newton)
    reference = np.full(n, np.inf)  # the norm at a row's last real progress
    active: NDArray[np.intp] | slice = slice(None)  # every row, as a view, until one stops
    rows = np.arange(n)
    taken = evaluations = 0
    for step in range(iterations + 1):
        e, J = residual(X[active], rows[active])
        evaluations += len(e)
        if residuals is None:
            residuals = np.full((n, e.shape[1]), np.inf)
        residuals[active] = e
        new = np.sqrt(np.einsum("ni,ni->n", e, e))
        was_damped = damped[active]
        progress = new <= rules.slow * reference[active]
        reference[active] = np.where(progress | ~was_damped, new, reference[active])
        row_stalls = np.where(progress | ~was_damped, 0, stalls[active] + 1)
        stalls[active] = row_stalls
        now_damped = was_damped | (new > rules.slow * norms[active])
        damped[active] = now_damped
        norms[active] = new
        finished = converged(e, rows[active])
        done[active] |= finished
        go = ~finished & (row_stalls < rules.stalls)
        if step == iterations or not go.any():
            break
        taken += 1
        if not go.all():
            active = rows[active][go]
            e, J, new, now_damped = e[go], J[go], new[go], now_damped[go]
        if now_damped.all():
            dX = damped_steps(J, e, rules.damping * new**2 + rules.floor)
        else:
            dX = np.empty((len(e), X.shape[1]))
            plain = ~now_damped
            plain[plain] = np.linalg.det(J[plain]) != 0.0  # exactly singular: damp instead
            damped[rows[active][~plain]] = True
            dX[plain] = np.linalg.solve(J[plain], e[plain][:, :, None])[:, :, 0]
            if not plain.all():
                lam = rules.damping * new[~plain] ** 2 + rules.floor
                dX[~plain] = damped_steps(J[~plain], e[~plain], lam)
        biggest = np.abs(dX).max(axis=1)
        if biggest.max() > rules.max_step:
            dX *= np.minimum(1.0, rules.max_step / biggest)[:, None]
        X[active] = X[active] + dX if clip is None else clip(X[active] + dX)
    if residuals is None:
        residuals = np.empty((0, 0))
    return LMResult(X, residuals, norms, done, taken, evaluations)
