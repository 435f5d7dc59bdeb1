"""Forward kinematics of one chain as numba helpers, shared by the compiled IK kernels
(:mod:`armplan.ik.arm_kernel`, :mod:`armplan.ik.opw_kernel`): a frame's chain of joints
unrolled once per robot (:func:`frame_chain`) and walked without allocating."""

from __future__ import annotations

import weakref
from dataclasses import dataclass

import numba
import numpy as np
from numpy.typing import NDArray

from ..robot.model import Robot

__all__ = ["FrameChain", "frame_chain", "frame_pose", "walk"]


@dataclass(frozen=True)
class FrameChain:
    """The joints from the base to a frame: per joint its placement (k, 3, 3), (k, 3), unit
    axis (k, 3) and the configuration column that moves it (k,); then the frame's offset."""

    rotations: NDArray[np.float64]
    translations: NDArray[np.float64]
    axes: NDArray[np.float64]
    columns: NDArray[np.int64]
    frame_rotation: NDArray[np.float64]
    frame_translation: NDArray[np.float64]

    @property
    def arrays(self) -> tuple[NDArray, ...]:
        """The arrays in :func:`walk`'s order (the kernels take them as a tuple)."""
        return (
            self.rotations,
            self.translations,
            self.axes,
            self.columns,
            self.frame_rotation,
            self.frame_translation,
        )


_CHAINS: weakref.WeakKeyDictionary[Robot, dict[int, FrameChain]] = weakref.WeakKeyDictionary()


def frame_chain(robot: Robot, frame_id: int) -> FrameChain:
    """The :class:`FrameChain` of ``robot``'s frame ``frame_id`` (cached per robot)."""
    chains = _CHAINS.setdefault(robot, {})
    if frame_id not in chains:
        path = robot.chain._path(frame_id)
        joints = [robot.chain.joints[jid - 1] for jid in path.chain]
        chains[frame_id] = FrameChain(
            np.array([j.placement_rotation for j in joints]),
            np.array([j.placement_translation for j in joints]),
            np.array([j.axis for j in joints]),
            np.array([j.idx_v for j in joints], dtype=np.int64),
            np.array(path.rotation),
            np.array(path.translation),
        )
    return chains[frame_id]


@numba.njit(cache=True, nogil=True)
def _turn(R, axis, angle, out):
    """out = R · Rot(axis, angle) (Rodrigues), all 3×3, without allocating."""
    c, s = np.cos(angle), np.sin(angle)
    x, y, z = axis[0], axis[1], axis[2]
    t = 1.0 - c
    r00, r01, r02 = c + x * x * t, x * y * t - z * s, x * z * t + y * s
    r10, r11, r12 = y * x * t + z * s, c + y * y * t, y * z * t - x * s
    r20, r21, r22 = z * x * t - y * s, z * y * t + x * s, c + z * z * t
    for i in range(3):
        a0, a1, a2 = R[i, 0], R[i, 1], R[i, 2]
        out[i, 0] = a0 * r00 + a1 * r10 + a2 * r20
        out[i, 1] = a0 * r01 + a1 * r11 + a2 * r21
        out[i, 2] = a0 * r02 + a1 * r12 + a2 * r22


@numba.njit(cache=True, nogil=True)
def _times(R, B, out):
    """out = R · B for 3×3 matrices, without allocating."""
    for i in range(3):
        for j in range(3):
            out[i, j] = R[i, 0] * B[0, j] + R[i, 1] * B[1, j] + R[i, 2] * B[2, j]


@numba.njit(cache=True, nogil=True)
def _advance(p, R, v):
    """p += R · v, in place."""
    p0 = R[0, 0] * v[0] + R[0, 1] * v[1] + R[0, 2] * v[2]
    p1 = R[1, 0] * v[0] + R[1, 1] * v[1] + R[1, 2] * v[2]
    p2 = R[2, 0] * v[0] + R[2, 1] * v[1] + R[2, 2] * v[2]
    p[0] += p0
    p[1] += p1
    p[2] += p2


@numba.njit(cache=True, nogil=True)
def walk(rotations, translations, axes, columns, frame_R, frame_t, q, R, p, T, axis_world, origin):
    """The frame's pose at configuration ``q`` into ``R`` (3, 3) and ``p`` (3,), ``T`` scratch
    (3, 3); on the way, each moving joint's axis and origin in the base frame into row
    ``columns[k]`` of ``axis_world`` and ``origin``. Joints with column -1 are held at zero.
    Revolute joints only (the kernels' robots)."""
    for i in range(3):
        p[i] = 0.0
        for j in range(3):
            R[i, j] = 1.0 if i == j else 0.0
    for k in range(len(columns)):
        _advance(p, R, translations[k])
        _times(R, rotations[k], T)
        _copy(T, R)
        c = columns[k]
        if c >= 0:
            for i in range(3):
                axis_world[c, i] = (
                    R[i, 0] * axes[k, 0] + R[i, 1] * axes[k, 1] + R[i, 2] * axes[k, 2]
                )
                origin[c, i] = p[i]
            _turn(R, axes[k], q[c], T)
            _copy(T, R)
    _advance(p, R, frame_t)
    _times(R, frame_R, T)
    _copy(T, R)


@numba.njit(cache=True, nogil=True)
def _copy(A, out):
    """out = A for 3×3 matrices (a loop: numba compiles ``out[:] = A`` to far more code)."""
    for i in range(3):
        for j in range(3):
            out[i, j] = A[i, j]


@numba.njit(cache=True, nogil=True)
def frame_pose(rotations, translations, axes, columns, frame_R, frame_t, q, R, p, T):
    """:func:`walk` without the axes: the frame's pose only."""
    n = len(q)
    walk(
        rotations, translations, axes, columns, frame_R, frame_t, q, R, p, T,
        np.empty((n, 3)), np.empty((n, 3)),
    )  # fmt: skip
