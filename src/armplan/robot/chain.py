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
from typing import Any, NamedTuple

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
    translation_nonzero: tuple[tuple[int, float], ...] = ()
    rotation_identity: bool = False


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
        translation_nonzero=_nonzero(np.array(placement.translation)),
        rotation_identity=bool(np.array_equal(placement.rotation, np.eye(3))),
    )


_COLUMN_PAIRS = {"X": (1, 2), "Y": (2, 0), "Z": (0, 1)}
_AXIS_INDEX = {"X": 0, "Y": 1, "Z": 2}


def _rotate_columns(
    R: NDArray[np.float64], label: str, c: NDArray[np.float64], s: NDArray[np.float64]
) -> NDArray[np.float64]:
    """``R @ R_label(θ)`` for a stack R (3, 3, N), given cos/sin (N,): two column updates."""
    i, j = _COLUMN_PAIRS[label]
    out = np.empty_like(R)
    k = 3 - i - j
    out[:, k] = R[:, k]
    ci, cj = R[:, i], R[:, j]
    out[:, i] = ci * c + cj * s
    out[:, j] = cj * c - ci * s
    return out


def _axis_rotation(
    label: str, c: NDArray[np.float64], s: NDArray[np.float64]
) -> NDArray[np.float64]:
    """Rotations (3, 3, N) about the frame axis ``label`` with cos/sin (N,)."""
    i, j = _COLUMN_PAIRS[label]
    k = 3 - i - j
    out = np.zeros((3, 3, c.shape[0]))
    out[k, k] = 1.0
    out[i, i], out[j, i] = c, s
    out[i, j], out[j, j] = -s, c
    return out


def _rodrigues(
    axis: NDArray[np.float64], c: NDArray[np.float64], s: NDArray[np.float64]
) -> NDArray[np.float64]:
    """Rotations (3, 3, N) about the unit ``axis`` with cos/sin (N,)."""
    K = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    return np.eye(3)[:, :, None] + K[:, :, None] * s + (K @ K)[:, :, None] * (1.0 - c)


def _nonzero(t: NDArray[np.float64]) -> tuple[tuple[int, float], ...]:
    return tuple((int(k), float(t[k])) for k in np.flatnonzero(t))


def _translate(
    p: NDArray[np.float64],
    R: NDArray[np.float64] | None,
    t: NDArray[np.float64],
    nonzero: tuple[tuple[int, float], ...],
) -> NDArray[np.float64]:
    """``p + R @ t`` for stacks p (3, N), R (3, 3, N) or None (identity), t (3,) whose
    non-zero entries are ``nonzero``."""
    if R is None:
        return p + t[:, None]
    for k, value in nonzero:
        p = p + R[:, k] * value
    return p


def _rotate_const(
    R: NDArray[np.float64] | None, M: NDArray[np.float64], identity: bool, n: int
) -> NDArray[np.float64] | None:
    """``R @ M`` for a stack R (3, 3, N) or None (identity) and a constant (3, 3) M."""
    if identity:
        return R
    if R is None:
        return np.repeat(M[:, :, None], n, axis=2)
    return np.einsum("ijn,jk->ikn", R, M)


def _cross(a: NDArray[np.float64], b: NDArray[np.float64]) -> NDArray[np.float64]:
    """Row-wise cross product of (3, N) stacks (numpy.cross costs ~50 µs of overhead)."""
    return np.stack(
        [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    )


@dataclass(frozen=True)
class _FramePath:
    chain: tuple[int, ...]
    translation: NDArray[np.float64]
    nonzero: tuple[tuple[int, float], ...]
    rotation: NDArray[np.float64]
    identity: bool


class Chain:
    """Joint placements and axes of a Pinocchio model, with numpy batched FK."""

    def __init__(self, model: pin.Model) -> None:
        self.model = model
        self.joints = [_joint_info(model, jid) for jid in range(1, model.njoints)]
        self.dof = int(model.nv)
        self._unbounded = [j for j in self.joints if j.unbounded]
        self._paths: dict[int, _FramePath] = {}

    def _path(self, frame_id: int) -> _FramePath:
        path = self._paths.get(frame_id)
        if path is None:
            frame = self.model.frames[frame_id]
            t = np.array(frame.placement.translation)
            R = np.array(frame.placement.rotation)
            chain = tuple(j for j in self.model.supports[frame.parentJoint] if j > 0)
            path = _FramePath(chain, t, _nonzero(t), R, bool(np.array_equal(R, np.eye(3))))
            self._paths[frame_id] = path
        return path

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

    def to_pinocchio_batch(self, Q: NDArray[np.float64]) -> NDArray[np.float64]:
        """Pinocchio configurations (nq, N), Fortran-ordered as Pinocchio's parallel batch
        calls want them, of armplan configurations ``Q`` (N, dof)."""
        out = np.empty((self.model.nq, len(Q)), order="F")
        for j in self.joints:
            if j.unbounded:
                out[j.idx_q] = np.cos(Q[:, j.idx_v])
                out[j.idx_q + 1] = np.sin(Q[:, j.idx_v])
            else:
                out[j.idx_q] = Q[:, j.idx_v]
        return out

    def frame_batch(self, Q: NDArray[np.float64], frame_id: int) -> FKBatch:
        """Poses in the base frame of frame ``frame_id`` for the configurations ``Q`` (N, dof).

        Internally the stacks are laid out (3, 3, N) so that every column update is a
        contiguous vector operation (about 4× faster than (N, 3, 3) matmuls); identity
        placements and zero offsets are skipped. ``rotation`` is returned as an (N, 3, 3) view.
        """
        p, R, _ = self._walk(Q, frame_id, want_axes=False)
        return FKBatch(p.T, np.moveaxis(R, 2, 0))

    def frame_batch_axes(
        self, Q: NDArray[np.float64], frame_id: int, n_axes: int, start: int = 0
    ) -> tuple[FKBatch, list[tuple[NDArray[np.float64], NDArray[np.float64]]]]:
        """Like :meth:`frame_batch` (or :meth:`frame_batch_from` with ``start``), plus the
        axis (N, 3) and origin (N, 3) of each of the first ``n_axes`` joints walked."""
        p, R, axes = self._walk(Q, frame_id, want_axes=True, start=start)
        out = [(axis.T, origin.T) for _, _, axis, origin in axes[:n_axes]]
        return FKBatch(p.T, np.moveaxis(R, 2, 0)), out

    def jacobian_batch(
        self, Q: NDArray[np.float64], frame_id: int, start: int = 0
    ) -> tuple[FKBatch, NDArray[np.float64]]:
        """Poses and frame Jacobians (N, 6, dof), rows ``[linear; angular]`` in base axes
        (Pinocchio's LOCAL_WORLD_ALIGNED), for the configurations ``Q`` (N, dof). With
        ``start`` (a joint id) both are relative to that joint's frame, as in
        :meth:`frame_batch_from`, and the columns of earlier joints are zero."""
        p, R, axes = self._walk(Q, frame_id, want_axes=True, start=start)
        n = Q.shape[0]
        J = np.zeros((6, self.dof, n))
        for idx_v, kind, axis, origin in axes:
            if kind == "prismatic":
                J[:3, idx_v] = axis
            else:
                J[:3, idx_v] = _cross(axis, p - origin)
                J[3:, idx_v] = axis
        return FKBatch(p.T, np.moveaxis(R, 2, 0)), np.ascontiguousarray(J.transpose(2, 0, 1))

    def frame_batch_from(self, Q: NDArray[np.float64], frame_id: int, start: int) -> FKBatch:
        """Poses of frame ``frame_id`` relative to joint ``start``'s frame at zero motion
        (Pinocchio joint id): only joints from ``start`` on are walked, so the columns of
        ``Q`` for the joints before it are ignored. Used for the wrist of a partitioned arm."""
        p, R, _ = self._walk(Q, frame_id, want_axes=False, start=start)
        return FKBatch(p.T, np.moveaxis(R, 2, 0))

    def _walk(
        self, Q: NDArray[np.float64], frame_id: int, want_axes: bool, start: int = 0
    ) -> tuple[NDArray[np.float64], NDArray[np.float64], list[tuple[Any, ...]]]:
        """Walk the support chain of the frame: position (3, N), rotation (3, 3, N) and, when
        asked, each joint's (idx_v, kind, world axis (3, N), world origin (3, N)). With
        ``start`` the walk begins at that joint, after its placement."""
        path = self._path(frame_id)
        n = Q.shape[0]
        R: NDArray[np.float64] | None = None  # None stands for the identity
        p = np.zeros((3, n))
        axes: list[tuple[Any, ...]] = []
        for jid in path.chain:
            if jid < start:
                continue
            j = self.joints[jid - 1]
            if jid > start:
                p = _translate(p, R, j.placement_translation, j.translation_nonzero)
                R = _rotate_const(R, j.placement_rotation, j.rotation_identity, n)
            x = Q[:, j.idx_v]
            if want_axes or j.kind == "prismatic":
                if R is None:
                    world_axis = np.repeat(j.axis[:, None], n, axis=1)
                elif j.axis_label is not None:
                    world_axis = R[:, _AXIS_INDEX[j.axis_label]]
                else:
                    world_axis = np.einsum("ijn,j->in", R, j.axis)
                if want_axes:
                    axes.append((j.idx_v, j.kind, world_axis, p))
                if j.kind == "prismatic":
                    p = p + world_axis * x
                    continue
            c, s = np.cos(x), np.sin(x)
            if R is None:  # first moving joint: its rotation is the stack itself
                R = _axis_rotation(j.axis_label, c, s) if j.axis_label else _rodrigues(j.axis, c, s)
            elif j.axis_label is not None:
                R = _rotate_columns(R, j.axis_label, c, s)
            else:
                R = np.einsum("ijn,jkn->ikn", R, _rodrigues(j.axis, c, s))
        p = _translate(p, R, path.translation, path.nonzero)
        R = _rotate_const(R, path.rotation, path.identity, n)
        if R is None:
            R = np.repeat(np.eye(3)[:, :, None], n, axis=2)
        return p, R, axes
