"""Forward kinematics of one chain as numba helpers, shared by the compiled IK kernels
(:mod:`armplan.ik.arm_kernel`, :mod:`armplan.ik.opw_kernel`): a frame's chain of joints
unrolled once per robot (:func:`frame_chain`) and walked without allocating."""

from __future__ import annotations

import weakref
from dataclasses import dataclass

import numba
import numpy as np
from numpy.typing import NDArray

from ..errors import UnsupportedRobotError
from ..robot.model import Robot

__all__ = ["FrameChain", "advance", "frame_chain", "frame_pose", "walk"]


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
    """The :class:`FrameChain` of ``robot``'s frame ``frame_id`` (cached per robot); a mimic
    joint on the way is refused (the kernels move each joint by one column of ``q``, as is;
    :func:`armplan.ik.structure.detect_spherical_wrist` keeps such robots off them)."""
    chains = _CHAINS.setdefault(robot, {})
    if frame_id not in chains:
        path = robot.chain._path(frame_id)
        joints = robot.chain.path_joints(frame_id)
        mimic = [j.name for j in joints if j.mimics is not None]
        if mimic:
            raise UnsupportedRobotError(
                f"the compiled IK kernels do not move mimic joints ({', '.join(mimic)}); "
                "solve this frame with SIR's generic search or CLIK"
            )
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
def advance(p, R, v):
    """p += R · v, in place."""
    p0 = R[0, 0] * v[0] + R[0, 1] * v[1] + R[0, 2] * v[2]
    p1 = R[1, 0] * v[0] + R[1, 1] * v[1] + R[1, 2] * v[2]
    p2 = R[2, 0] * v[0] + R[2, 1] * v[1] + R[2, 2] * v[2]
    p[0] += p0
    p[1] += p1
    p[2] += p2


@numba.njit(cache=True, nogil=True)
def walk(rotations, translations, axes, columns, frame_R, frame_t, q, R, p, axis_world, origin):
    """The frame's pose at configuration ``q`` into ``R`` (3, 3) and ``p`` (3,); on the way,
    each moving joint's axis and origin in the base frame into row ``columns[k]`` of
    ``axis_world`` and ``origin``. Joints with column -1 are held at zero. Revolute joints
    only (the kernels' robots).

    The running rotation and position are scalars, not arrays: numba keeps them in registers,
    which halved the arm's residual (0.50 → 0.28 µs on this machine) with the same operations
    in the same order, so the same bits."""
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0
    p0 = p1 = p2 = 0.0
    for k in range(len(columns)):
        t, B = translations[k], rotations[k]
        p0, p1, p2 = _moved(r00, r01, r02, r10, r11, r12, r20, r21, r22, p0, p1, p2, t)
        r00, r01, r02, r10, r11, r12, r20, r21, r22 = _product(
            r00, r01, r02, r10, r11, r12, r20, r21, r22,
            B[0, 0], B[0, 1], B[0, 2], B[1, 0], B[1, 1], B[1, 2], B[2, 0], B[2, 1], B[2, 2],
        )  # fmt: skip
        c = columns[k]
        if c >= 0:
            x, y, z = axes[k, 0], axes[k, 1], axes[k, 2]
            axis_world[c, 0] = r00 * x + r01 * y + r02 * z
            axis_world[c, 1] = r10 * x + r11 * y + r12 * z
            axis_world[c, 2] = r20 * x + r21 * y + r22 * z
            origin[c, 0], origin[c, 1], origin[c, 2] = p0, p1, p2
            # Rodrigues: Rot(axis, angle) = cos I + sin K + (1 − cos) a aᵀ
            cs, sn = np.cos(q[c]), np.sin(q[c])
            u = 1.0 - cs
            r00, r01, r02, r10, r11, r12, r20, r21, r22 = _product(
                r00, r01, r02, r10, r11, r12, r20, r21, r22,
                cs + x * x * u, x * y * u - z * sn, x * z * u + y * sn,
                y * x * u + z * sn, cs + y * y * u, y * z * u - x * sn,
                z * x * u - y * sn, z * y * u + x * sn, cs + z * z * u,
            )  # fmt: skip
    p0, p1, p2 = _moved(r00, r01, r02, r10, r11, r12, r20, r21, r22, p0, p1, p2, frame_t)
    B = frame_R
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = _product(
        r00, r01, r02, r10, r11, r12, r20, r21, r22,
        B[0, 0], B[0, 1], B[0, 2], B[1, 0], B[1, 1], B[1, 2], B[2, 0], B[2, 1], B[2, 2],
    )  # fmt: skip
    R[0, 0], R[0, 1], R[0, 2] = r00, r01, r02
    R[1, 0], R[1, 1], R[1, 2] = r10, r11, r12
    R[2, 0], R[2, 1], R[2, 2] = r20, r21, r22
    p[0], p[1], p[2] = p0, p1, p2


@numba.njit(cache=True, nogil=True, inline="always")
def _moved(r00, r01, r02, r10, r11, r12, r20, r21, r22, p0, p1, p2, t):
    """p + R · t, as three scalars."""
    return (
        p0 + (r00 * t[0] + r01 * t[1] + r02 * t[2]),
        p1 + (r10 * t[0] + r11 * t[1] + r12 * t[2]),
        p2 + (r20 * t[0] + r21 * t[1] + r22 * t[2]),
    )


@numba.njit(cache=True, nogil=True, inline="always")
def _product(a00, a01, a02, a10, a11, a12, a20, a21, a22,
             b00, b01, b02, b10, b11, b12, b20, b21, b22):  # fmt: skip
    """A · B for 3×3 matrices given as scalars (row by row), as nine scalars."""
    return (
        a00 * b00 + a01 * b10 + a02 * b20, a00 * b01 + a01 * b11 + a02 * b21,
        a00 * b02 + a01 * b12 + a02 * b22,
        a10 * b00 + a11 * b10 + a12 * b20, a10 * b01 + a11 * b11 + a12 * b21,
        a10 * b02 + a11 * b12 + a12 * b22,
        a20 * b00 + a21 * b10 + a22 * b20, a20 * b01 + a21 * b11 + a22 * b21,
        a20 * b02 + a21 * b12 + a22 * b22,
    )  # fmt: skip


@numba.njit(cache=True, nogil=True)
def frame_pose(rotations, translations, axes, columns, frame_R, frame_t, q, R, p):
    """:func:`walk` without the axes: the frame's pose only."""
    n = len(q)
    walk(
        rotations, translations, axes, columns, frame_R, frame_t, q, R, p,
        np.empty((n, 3)), np.empty((n, 3)),
    )  # fmt: skip


# every kernel above keyed by all kernel sources (armplan._kernel_cache)
from armplan._kernel_cache import stamp as _stamp  # noqa: E402

_stamp(globals())
