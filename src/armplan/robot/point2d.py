"""A point (or disk) robot in a bounded 2-D map: two prismatic joints, x then y.

The thesis's map experiments plan for a point in the plane. Built as a Robot with prismatic
joints ``joint_x`` and ``joint_y`` whose limits are the map's bounds, every layer — collision
world, planners, benchmark — treats it like an arm. Its collision geometry is a sphere of
``radius`` [m] at ``tool0`` (z = 0, the plane of the map's obstacles); radius 0 is a point.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from ..errors import InvalidArgumentError
from .urdf_text import Geometry, link, revolute_joint, robot_xml

__all__ = ["point_robot_urdf"]


def point_robot_urdf(
    bounds: Sequence[Sequence[float]],
    radius: float = 0.0,
    name: str = "point2d",
    velocity_limit: float = 1.0,
) -> str:
    """URDF text of the point robot in ``bounds`` ``[[xmin, xmax], [ymin, ymax]]`` [m].

    Raises:
        InvalidArgumentError: bounds not two finite (min < max) pairs, radius negative.
    """
    try:
        pairs = [(float(lo), float(hi)) for lo, hi in bounds]
    except (TypeError, ValueError):
        raise InvalidArgumentError(
            f"bounds must be [[xmin, xmax], [ymin, ymax]] [m], got {bounds!r}"
        ) from None
    if len(pairs) != 2 or any(
        not (math.isfinite(lo) and math.isfinite(hi)) or lo >= hi for lo, hi in pairs
    ):
        raise InvalidArgumentError(
            f"bounds must be two finite [min, max] pairs with min < max [m], got {bounds!r}"
        )
    if not math.isfinite(radius) or radius < 0:
        raise InvalidArgumentError(f"radius must be finite and >= 0 m, got {radius}")
    sphere = Geometry("sphere", f'radius="{float(radius)!r}"')
    visual = Geometry("sphere", f'radius="{max(float(radius), 0.02)!r}"')
    body = [link("base_link"), link("carriage"), link("tool0", [visual], [sphere], material="dot")]
    for (axis, parent, child), (lo, hi) in zip(
        (((1, 0, 0), "base_link", "carriage"), ((0, 1, 0), "carriage", "tool0")),
        pairs,
        strict=True,
    ):
        joint = "joint_x" if axis[0] else "joint_y"
        body.append(
            revolute_joint(
                joint,
                parent,
                child,
                (0, 0, 0),
                (0, 0, 0),
                axis,
                lo,
                hi,
                velocity_limit,
                kind="prismatic",
            )
        )
    return robot_xml(
        name,
        body,
        comment=f"point robot written by armplan: map x {pairs[0]}, y {pairs[1]} m, radius "
        f"{radius:g} m",
        materials=[("dot", "0.85 0.2 0.2 1")],
    )
