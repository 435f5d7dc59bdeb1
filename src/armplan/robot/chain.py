"""The kinematic chain of a Pinocchio model, for batched forward kinematics in numpy.

Pinocchio 4.1's Python wheel has no batched FK (no CasADi/CppAD modules) and one call costs
about 1 µs of Python overhead. :class:`Chain` takes the joint placements and axes out of the
model once and evaluates ``N`` configurations with a handful of vectorised numpy products per
joint, agreeing with Pinocchio to ~1e-15.

Joint coordinates: armplan uses one coordinate per degree of freedom (angle [rad] or
displacement [m]). Pinocchio stores an unbounded revolute joint (URDF ``continuous``) as
``(cos θ, sin θ)``; :meth:`Chain.to_pinocchio` does that conversion.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
import pinocchio as pin
from numpy.typing import NDArray

from ..errors import UnsupportedRobotError

__all__ = ["Chain", "FKBatch", "JointInfo"]

_AXES = {
    "X": np.array([1.0, 0.0, 0.0]),
    "Y": np.array([0.0, 1.0, 0.0]),
    "Z": np.array([0.0, 0.0, 1.0]),
}


class FKBatch(NamedTuple):
    """Poses of one frame for N configurations: ``position`` (N, 3) [m], ``rotation`` (N, 3, 3)."""

    position: NDArray[np.float64]
    rotation: NDArray[np.float64]


@dataclass(frozen=True)
class JointInfo:
    """One joint of the chain, as armplan sees it."""

    name: str
    index: int  # Pinocchio joint id (1-based; 0 is the universe)
    parent: int
    kind: str  # "revolute" or "prismatic"
    axis: NDArray[np.float64]  # unit axis in the joint frame
    axis_label: str | None  # "X", "Y", "Z" when aligned with a frame axis
    unbounded: bool  # Pinocchio stores (cos, sin)
    idx_q: int  # index in Pinocchio's q
    idx_v: int  # index in armplan's q (= Pinocchio's v)
    placement_rotation: NDArray[np.float64]
    placement_translation: NDArray[np.float64]


def _joint_info(model: pin.Model, jid: int) -> JointInfo:
    jm = model.joints[jid]
    short = jm.shortname()
    unbounded = short.startswith("JointModelRUB")
    if short in ("JointModelRX", "JointModelRY", "JointModelRZ") or unbounded:
        kind, label = "revolute", short[-1]
        axis = _AXES[label]
    elif short in ("JointModelPX", "JointModelPY", "JointModelPZ"):
        kind, label = "prismatic", short[-1]
        axis = _AXES[label]
    elif short in ("JointModelRevoluteUnaligned", "JointModelPrismaticUnaligned"):
        kind = "revolute" if "Revolute" in short else "prismatic"
        axis = np.asarray(jm.extract().axis, dtype=np.float64).copy()
        axis /= np.linalg.norm(axis)
        label = None
    else:
        raise UnsupportedRobotError(
            f"joint {model.names[jid]!r} is of type {short}; armplan handles revolute "
            "(aligned, unaligned, continuous) and prismatic joints only"
        )
    placement = model.jointPlacements[jid]
    return JointInfo(
        name=model.names[jid],
        index=jid,
        parent=int(model.parents[jid]),
        kind=kind,
        axis=axis,
        axis_label=label,
        unbounded=unbounded,
        idx_q=int(jm.idx_q),
        idx_v=int(jm.idx_v),
        placement_rotation=np.array(placement.rotation),
        placement_translation=np.array(placement.translation),
    )


_COLUMN_PAIRS = {"X": (1, 2), "Y": (2, 0), "Z": (0, 1)}


def _rotate_columns(
    R: NDArray[np.float64], label: str, c: NDArray[np.float64], s: NDArray[np.float64]
) -> NDArray[np.float64]:
    """``R @ R_label(θ)`` for a stack R (3, 3, N), given cos/sin (N,): two column updates."""
    i, j = _COLUMN_PAIRS[label]
    out = R.copy()
    ci, cj = R[:, i], R[:, j]
    out[:, i] = ci * c + cj * s
    out[:, j] = cj * c - ci * s
    return out


def _rodrigues(
    axis: NDArray[np.float64], c: NDArray[np.float64], s: NDArray[np.float64]
) -> NDArray[np.float64]:
    """Rotations (3, 3, N) about the unit ``axis`` with cos/sin (N,)."""
    K = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    return np.eye(3)[:, :, None] + K[:, :, None] * s + (K @ K)[:, :, None] * (1.0 - c)


def _translate(
    p: NDArray[np.float64], R: NDArray[np.float64] | None, t: NDArray[np.float64]
) -> NDArray[np.float64]:
    """``p + R @ t`` for stacks p (3, N), R (3, 3, N) or None (identity), t (3,)."""
    if R is None:
        return p + t[:, None]
    for k in np.flatnonzero(t):
        p = p + R[:, k] * t[k]
    return p


def _rotate_const(
    R: NDArray[np.float64] | None, M: NDArray[np.float64], n: int
) -> NDArray[np.float64] | None:
    """``R @ M`` for a stack R (3, 3, N) or None (identity) and a constant (3, 3) M."""
    if np.array_equal(M, np.eye(3)):
        return R
    if R is None:
        return np.repeat(M[:, :, None], n, axis=2)
    return np.einsum("ijn,jk->ikn", R, M)


class Chain:
    """Joint placements and axes of a Pinocchio model, with numpy batched FK."""

    def __init__(self, model: pin.Model) -> None:
        self.model = model
        self.joints = [_joint_info(model, jid) for jid in range(1, model.njoints)]
        self.dof = int(model.nv)
        self._unbounded = [j for j in self.joints if j.unbounded]

    def to_pinocchio(self, q: NDArray[np.float64]) -> NDArray[np.float64]:
        """Pinocchio's configuration vector (nq,) of armplan coordinates ``q`` (dof,)."""
        if not self._unbounded:
            return q
        out = np.empty(self.model.nq)
        for j in self.joints:
            if j.unbounded:
                out[j.idx_q] = np.cos(q[j.idx_v])
                out[j.idx_q + 1] = np.sin(q[j.idx_v])
            else:
                out[j.idx_q] = q[j.idx_v]
        return out

    def frame_batch(self, Q: NDArray[np.float64], frame_id: int) -> FKBatch:
        """Poses in the base frame of frame ``frame_id`` for the configurations ``Q`` (N, dof).

        Internally the stacks are laid out (3, 3, N) so that every column update is a
        contiguous vector operation (about 4× faster than (N, 3, 3) matmuls); identity
        placements and zero offsets are skipped. ``rotation`` is returned as an (N, 3, 3) view.
        """
        frame = self.model.frames[frame_id]
        chain = [jid for jid in self.model.supports[frame.parentJoint] if jid > 0]
        n = Q.shape[0]
        R: NDArray[np.float64] | None = None  # None stands for the identity
        p = np.zeros((3, n))
        for jid in chain:
            j = self.joints[jid - 1]
            p = _translate(p, R, j.placement_translation)
            R = _rotate_const(R, j.placement_rotation, n)
            x = Q[:, j.idx_v]
            if j.kind == "prismatic":
                moved = j.axis[:, None] if R is None else np.einsum("ijn,j->in", R, j.axis)
                p = p + moved * x
                continue
            if R is None:
                R = np.repeat(np.eye(3)[:, :, None], n, axis=2)
            c, s = np.cos(x), np.sin(x)
            if j.axis_label is not None:
                R = _rotate_columns(R, j.axis_label, c, s)
            else:
                R = np.einsum("ijn,jkn->ikn", R, _rodrigues(j.axis, c, s))
        p = _translate(p, R, np.asarray(frame.placement.translation))
        R = _rotate_const(R, np.asarray(frame.placement.rotation), n)
        if R is None:
            R = np.repeat(np.eye(3)[:, :, None], n, axis=2)
        return FKBatch(p.T, np.moveaxis(R, 2, 0))
