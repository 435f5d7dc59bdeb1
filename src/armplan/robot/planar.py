"""Planar serial arms with parallel z joint axes, built in code.

Link ``i`` runs along its frame's x axis from joint ``i`` to joint ``i + 1`` (length ``l_i``);
``tool0`` sits at the tip of the last link. Joint limits are ``[-π, π]`` so the configuration
space is the torus. A thick link of radius ``r`` is the set of points within ``r`` of its
segment, i.e. a capsule whose cylinder part has length ``l_i``. With ``link_radius = 0`` the
links are true segments: a URDF cannot describe a zero-radius solid, so the file then has no
collision elements and the collision world models the segments itself.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from ..errors import InvalidArgumentError
from .urdf_text import Geometry, fixed_joint, link, revolute_joint, robot_xml

__all__ = ["DEFAULT_2R", "DEFAULT_3R", "planar_arm_urdf"]

DEFAULT_2R = (1.0, 0.8)
DEFAULT_3R = (1.0, 0.8, 0.5)
HALF_PI = math.pi / 2
VISUAL_RADIUS_MIN = 0.02


# [m] longer links are a unit mistake (millimetres?): their squares overflow nothing yet, but
# geometry at 1e300 m does (the C-space's and coal's arithmetic)
MAX_LENGTH = 1e3


def planar_arm_urdf(
    link_lengths: Sequence[float] = DEFAULT_2R,
    link_radius: float = 0.0,
    name: str | None = None,
    velocity_limit: float = 2.0,
    limits: Sequence[tuple[float, float]] | None = None,
) -> str:
    """URDF text of a planar arm with ``link_lengths`` [m] and capsule links of ``link_radius`` [m];
    joint ``limits`` (lower, upper) [rad] per joint, ±π by default.

    Raises:
        InvalidArgumentError: no links, a length not in (0, 1e3] m, a radius not in [0, 1e3] m,
            limits not one finite (lower < upper) pair per joint.
    """
    lengths = [float(v) for v in link_lengths]
    if not lengths:
        raise InvalidArgumentError("a planar arm needs at least one link length")
    if any(not math.isfinite(v) or v <= 0 or v > MAX_LENGTH for v in lengths):
        raise InvalidArgumentError(f"link lengths must be in (0, {MAX_LENGTH:g}] m, got {lengths}")
    if not math.isfinite(link_radius) or link_radius < 0 or link_radius > MAX_LENGTH:
        raise InvalidArgumentError(
            f"link_radius must be in [0, {MAX_LENGTH:g}] m, got {link_radius}"
        )
    n = len(lengths)
    bounds = [(-math.pi, math.pi)] * n if limits is None else [tuple(map(float, b)) for b in limits]
    if len(bounds) != n or any(
        len(b) != 2 or not all(map(math.isfinite, b)) or b[0] >= b[1] for b in bounds
    ):
        raise InvalidArgumentError(
            f"limits must be {n} finite (lower, upper) pairs with lower < upper [rad], got {limits}"
        )
    body = [
        link("base_link", [Geometry("cylinder", 'radius="0.06" length="0.04"')], material="base")
    ]
    parent = "base_link"
    joint_x = 0.0
    for i, length in enumerate(lengths, start=1):
        along_x = ((length / 2, 0.0, 0.0), (0.0, HALF_PI, 0.0))
        vis_r = max(link_radius, VISUAL_RADIUS_MIN)
        visual = Geometry("cylinder", f'radius="{vis_r!r}" length="{length!r}"', *along_x)
        colls = (
            [Geometry("capsule", f'radius="{link_radius!r}" length="{length!r}"', *along_x)]
            if link_radius > 0
            else []
        )
        body.append(link(f"link_{i}", [visual], colls, material="link"))
        body.append(
            revolute_joint(
                f"joint_{i}",
                parent,
                f"link_{i}",
                (joint_x, 0, 0),
                (0, 0, 0),
                (0, 0, 1),
                bounds[i - 1][0],
                bounds[i - 1][1],
                velocity_limit,
            )
        )
        parent, joint_x = f"link_{i}", length
    body.append(link("tool0"))
    body.append(fixed_joint(f"joint_{n}-tool0", parent, "tool0", (joint_x, 0, 0), (0, 0, 0)))
    desc = ", ".join(f"{v:g}" for v in lengths)
    return robot_xml(
        name or f"planar_{n}r",
        body,
        comment=f"planar {n}R arm written by armplan: link lengths [{desc}] m, "
        f"link radius {link_radius:g} m, parallel z joint axes",
        materials=[("base", "0.3 0.3 0.3 1"), ("link", "0.2 0.45 0.8 1")],
    )
