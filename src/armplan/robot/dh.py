"""Serial revolute chains from a standard Denavit–Hartenberg table.

Row ``i`` gives ``T_{i-1,i} = Rz(q_i + offset_i) · Tz(d_i) · Tx(a_i) · Rx(alpha_i)`` (standard,
"distal" DH). In the generated URDF joint ``i`` turns about the z axis of DH frame ``i-1``; the
constant parts of the rows become joint origins, the last row and the optional tool transform
become the fixed joint to ``tool0``.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from .._checks import as_array
from ..errors import InvalidArgumentError, ShapeError
from ..pose import Pose
from ..rotations import rot_x, rot_z
from .urdf_text import fixed_joint, link, revolute_joint, robot_xml, xyz_rpy

__all__ = ["dh_transform", "dh_urdf"]


def dh_transform(theta: float, d: float, a: float, alpha: float) -> np.ndarray:
    """The 4×4 standard-DH transform ``Rz(theta) Tz(d) Tx(a) Rx(alpha)``."""
    Tz = np.eye(4)
    Tz[:3, :3] = rot_z(theta)
    Tz[2, 3] = d
    Tx = np.eye(4)
    Tx[:3, :3] = rot_x(alpha)
    Tx[0, 3] = a
    return Tz @ Tx


def dh_urdf(
    d: ArrayLike,
    a: ArrayLike,
    alpha: ArrayLike,
    theta_offset: ArrayLike | None = None,
    lower: ArrayLike | None = None,
    upper: ArrayLike | None = None,
    velocity: ArrayLike | None = None,
    tool: Pose | None = None,
    name: str = "dh_robot",
) -> str:
    """URDF text of the chain described by DH columns ``d``, ``a`` [m], ``alpha``, offsets [rad].

    Limits default to ``[-π, π]``, velocities to 1 rad/s; ``tool`` is a fixed transform after
    the last DH frame.

    Raises:
        ShapeError: columns of different lengths.
        InvalidArgumentError: a lower limit above its upper limit.
    """
    cols = {"d": d, "a": a, "alpha": alpha}
    n = len(np.atleast_1d(np.asarray(d)))
    arrays = {k: as_array(v, (n,), f"DH column {k}") for k, v in cols.items()}
    offset = as_array(np.zeros(n) if theta_offset is None else theta_offset, (n,), "theta_offset")
    lo = as_array(np.full(n, -np.pi) if lower is None else lower, (n,), "lower")
    hi = as_array(np.full(n, np.pi) if upper is None else upper, (n,), "upper")
    vel = as_array(np.ones(n) if velocity is None else velocity, (n,), "velocity")
    if n == 0:
        raise ShapeError("a DH table needs at least one row")
    if np.any(lo > hi):
        i = int(np.argmax(lo > hi))
        raise InvalidArgumentError(f"joint {i + 1}: lower limit {lo[i]} > upper limit {hi[i]}")
    body: list[str] = [link("base_link")]
    previous = np.eye(4)  # constant transform from the last joint's frame to the next joint
    parent = "base_link"
    for i in range(n):
        origin = previous @ dh_transform(offset[i], 0.0, 0.0, 0.0)
        xyz, rpy = xyz_rpy(origin)
        child = f"link_{i + 1}"
        body.append(link(child))
        body.append(
            revolute_joint(
                f"joint_{i + 1}", parent, child, xyz, rpy, (0, 0, 1), lo[i], hi[i], vel[i]
            )
        )
        previous = dh_transform(0.0, arrays["d"][i], arrays["a"][i], arrays["alpha"][i])
        parent = child
    if tool is not None:
        previous = previous @ tool.matrix
    xyz, rpy = xyz_rpy(previous)
    body.append(link("tool0"))
    body.append(fixed_joint(f"joint_{n}-tool0", parent, "tool0", xyz, rpy))
    return robot_xml(name, body, comment=f"{n}-joint chain from a standard DH table (armplan)")
