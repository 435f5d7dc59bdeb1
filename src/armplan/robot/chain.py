"""The kinematic chain of a Pinocchio model, for batched forward kinematics in numpy.

Pinocchio 4.1's Python wheel has no batched FK (no CasADi/CppAD modules) and one call costs
about 1 µs of Python overhead. :class:`Chain` takes the joint placements and axes out of the
model once and evaluates ``N`` configurations with a handful of vectorised numpy products per
joint, agreeing with Pinocchio to ~1e-15.

Joint coordinates: armplan uses one coordinate per degree of freedom (angle [rad] or
displacement [m]). Pinocchio stores an unbounded revolute joint (URDF ``continuous``) as
``(cos θ, sin θ)``; :meth:`Chain.to_pinocchio` does that conversion.

Mimic joints (URDF ``<mimic joint="j" multiplier="m" offset="o"/>``: a gripper's second
finger): a mimic joint is not a degree of freedom; it moves as ``m · q[j] + o``. armplan
reads the model with each mimic joint as an ordinary one (Pinocchio's own
``buildModelFromXML(..., mimic=True)`` in 4.1 cannot be reduced — ``buildReducedModel``
raises "Mimic joint index is lower than its directing joint" once the fingers are locked —
and its JointModelMimic shows Python neither the follower's axis nor its type), so
:class:`Chain` maps armplan's ``q`` (one coordinate per degree of freedom) onto Pinocchio's
(one per joint) and sums a mimic joint's Jacobian column, times ``m``, into its master's.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any, NamedTuple

import numpy as np
import pinocchio as pin
from numpy.typing import NDArray

from ..errors import InvalidArgumentError
from .joints import JointInfo, Mimic, joint_info, joint_value, nonzero_entries

__all__ = ["Chain", "FKBatch"]


class FKBatch(NamedTuple):
    """Poses of one frame for N configurations: ``position`` (N, 3) [m], ``rotation`` (N, 3, 3)."""

    position: NDArray[np.float64]
    rotation: NDArray[np.float64]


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
    """Joint placements and axes of a Pinocchio model, with numpy batched FK.

    ``joints`` are the degrees of freedom, in the order of armplan's ``q``; ``mimic_joints``
    the joints that follow one of them (see the module doc), keyed by name in ``mimic``."""

    def __init__(self, model: pin.Model, mimic: dict[str, Mimic] | None = None) -> None:
        self.model = model
        mimic = mimic or {}
        raw = [joint_info(model, jid) for jid in range(1, model.njoints)]
        masters = [j for j in raw if j.name not in mimic]
        column = {j.name: k for k, j in enumerate(masters)}
        for name, m in mimic.items():
            if m.master not in column:
                raise InvalidArgumentError(
                    f"mimic joint {name!r} follows {m.master!r}, which is not a degree of "
                    f"freedom of the model; its DOFs: {', '.join(column)}"
                )
        self.joints = [replace(j, idx_v=column[j.name]) for j in masters]
        self.mimic_joints = [
            replace(
                j,
                idx_v=column[mimic[j.name].master],
                mimics=mimic[j.name].master,
                multiplier=mimic[j.name].multiplier,
                offset=mimic[j.name].offset,
            )
            for j in raw
            if j.name in mimic
        ]
        self._by_id = {
            j.index: j for j in sorted((*self.joints, *self.mimic_joints), key=lambda j: j.index)
        }
        self.dof = len(self.joints)
        self._plain = not self.mimic_joints and not any(j.unbounded for j in raw)
        self._paths: dict[int, _FramePath] = {}

    def joint(self, jid: int) -> JointInfo:
        """The joint with Pinocchio id ``jid`` (a degree of freedom or a mimic joint)."""
        return self._by_id[jid]

    @property
    def all_joints(self) -> list[JointInfo]:
        """Every joint, degrees of freedom and mimic joints, in Pinocchio's (tree) order."""
        return list(self._by_id.values())

    def path_joints(self, frame_id: int) -> list[JointInfo]:
        """The joints from the base to frame ``frame_id``, in order."""
        return [self._by_id[jid] for jid in self._path(frame_id).chain]

    def _path(self, frame_id: int) -> _FramePath:
        path = self._paths.get(frame_id)
        if path is None:
            frame = self.model.frames[frame_id]
            t = np.array(frame.placement.translation)
            R = np.array(frame.placement.rotation)
            chain = tuple(j for j in self.model.supports[frame.parentJoint] if j > 0)
            path = _FramePath(chain, t, nonzero_entries(t), R, bool(np.array_equal(R, np.eye(3))))
            self._paths[frame_id] = path
        return path

    def to_pinocchio(self, q: NDArray[np.float64]) -> NDArray[np.float64]:
        """Pinocchio's configuration vector (nq,) of armplan coordinates ``q`` (dof,)."""
        if self._plain:
            return q
        return self.to_pinocchio_batch(np.asarray(q, dtype=np.float64)[None])[:, 0].copy()

    def to_pinocchio_batch(self, Q: NDArray[np.float64]) -> NDArray[np.float64]:
        """Pinocchio configurations (nq, N), Fortran-ordered as Pinocchio's parallel batch
        calls want them, of armplan configurations ``Q`` (N, dof)."""
        out = np.empty((self.model.nq, len(Q)), order="F")
        for j in self._by_id.values():
            x = joint_value(Q, j)
            if j.unbounded:
                out[j.idx_q] = np.cos(x)
                out[j.idx_q + 1] = np.sin(x)
            else:
                out[j.idx_q] = x
        return out

    def from_pinocchio_jacobian(self, J: NDArray[np.float64]) -> NDArray[np.float64]:
        """A Jacobian (r, dof) in armplan's coordinates of one (r, nv) in Pinocchio's: a mimic
        joint's column, times its multiplier, added to its master's."""
        if not self.mimic_joints:
            return J
        out = np.zeros((J.shape[0], self.dof))
        for j in self._by_id.values():
            out[:, j.idx_v] += j.multiplier * J[:, j.pin_v]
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
        out = [(axis.T, origin.T) for _, _, axis, origin, _ in axes[:n_axes]]
        return FKBatch(p.T, np.moveaxis(R, 2, 0)), out

    def frame_batch_levers(
        self, Q: NDArray[np.float64], frame_id: int
    ) -> tuple[FKBatch, NDArray[np.float64], NDArray[np.float64]]:
        """Like :meth:`frame_batch`, plus how fast the frame can move per unit of each degree
        of freedom: its origin (N, dof) — a revolute joint's distance from the origin to its
        axis, 1 [m per m] for a prismatic joint — and its rotation (dof,) [rad per rad], each
        times ``|multiplier|`` and summed over the joints a degree of freedom drives (a mimic
        joint moves with its master); 0 for those the frame does not depend on."""
        p, R, axes = self._walk(Q, frame_id, want_axes=True)
        levers, turns = np.zeros((self.dof, Q.shape[0])), np.zeros(self.dof)
        for idx_v, kind, axis, origin, multiplier in axes:
            if kind == "prismatic":
                levers[idx_v] += abs(multiplier)
            else:
                c = _cross(axis, p - origin)
                levers[idx_v] += abs(multiplier) * np.sqrt(c[0] ** 2 + c[1] ** 2 + c[2] ** 2)
                turns[idx_v] += abs(multiplier)
        return FKBatch(p.T, np.moveaxis(R, 2, 0)), levers.T, turns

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
        for idx_v, kind, axis, origin, multiplier in axes:
            if kind == "prismatic":
                J[:3, idx_v] += multiplier * axis
            else:
                J[:3, idx_v] += multiplier * _cross(axis, p - origin)
                J[3:, idx_v] += multiplier * axis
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
        asked, each joint's (idx_v, kind, world axis (3, N), world origin (3, N), multiplier). With
        ``start`` the walk begins at that joint, after its placement."""
        path = self._path(frame_id)
        n = Q.shape[0]
        R: NDArray[np.float64] | None = None  # None stands for the identity
        p = np.zeros((3, n))
        axes: list[tuple[Any, ...]] = []
        for jid in path.chain:
            if jid < start:
                continue
            j = self._by_id[jid]
            if jid > start:
                p = _translate(p, R, j.placement_translation, j.translation_nonzero)
                R = _rotate_const(R, j.placement_rotation, j.rotation_identity, n)
            x = joint_value(Q, j)
            if want_axes or j.kind == "prismatic":
                if R is None:
                    world_axis = np.repeat(j.axis[:, None], n, axis=1)
                elif j.axis_label is not None:
                    world_axis = R[:, _AXIS_INDEX[j.axis_label]]
                else:
                    world_axis = np.einsum("ijn,j->in", R, j.axis)
                if want_axes:
                    axes.append((j.idx_v, j.kind, world_axis, p, j.multiplier))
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
