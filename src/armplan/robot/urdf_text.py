"""Writing small URDF documents in code (planar arms, DH chains).

Only what the generated models need: links with primitive visuals and collisions, revolute and
fixed joints. ``<capsule>`` needs the root tag to declare ``version="1.2"``, otherwise urdfdom
drops the shape with only a warning on stderr; :func:`robot_xml` always declares it.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np

from ..rotations import euler_from_matrix

__all__ = ["Geometry", "fixed_joint", "link", "revolute_joint", "robot_xml", "xyz_rpy"]


@dataclass(frozen=True)
class Geometry:
    """One primitive: ``kind`` in box/cylinder/capsule/sphere, its URDF attributes and origin."""

    kind: str
    attributes: str
    xyz: Sequence[float] = (0.0, 0.0, 0.0)
    rpy: Sequence[float] = (0.0, 0.0, 0.0)

    def origin(self) -> str:
        return f'<origin xyz="{_num(self.xyz)}" rpy="{_num(self.rpy)}"/>'

    def element(self) -> str:
        return f"<geometry><{self.kind} {self.attributes}/></geometry>"


def _num(values: Iterable[float]) -> str:
    return " ".join(repr(float(v)) for v in values)


def xyz_rpy(T: np.ndarray) -> tuple[list[float], list[float]]:
    """URDF ``xyz`` and ``rpy`` of a 4×4 transform (rpy = Rz(y)Ry(p)Rx(r))."""
    yaw, pitch, roll = euler_from_matrix(T[:3, :3], "ZYX")
    return [float(v) for v in T[:3, 3]], [float(roll), float(pitch), float(yaw)]


def link(
    name: str,
    visuals: Sequence[Geometry] = (),
    collisions: Sequence[Geometry] = (),
    material: str | None = None,
) -> str:
    parts = [f'  <link name="{name}">']
    mat = f'<material name="{material}"/>' if material else ""
    parts += [f"    <visual>{g.origin()}{g.element()}{mat}</visual>" for g in visuals]
    parts += [f"    <collision>{g.origin()}{g.element()}</collision>" for g in collisions]
    parts.append("  </link>")
    return "\n".join(parts)


def revolute_joint(
    name: str,
    parent: str,
    child: str,
    xyz: Sequence[float],
    rpy: Sequence[float],
    axis: Sequence[float],
    lower: float,
    upper: float,
    velocity: float,
    kind: str = "revolute",
) -> str:
    """A revolute (or, with ``kind="prismatic"``, prismatic) joint with limits."""
    return (
        f'  <joint name="{name}" type="{kind}">\n'
        f'    <parent link="{parent}"/><child link="{child}"/>\n'
        f'    <origin xyz="{_num(xyz)}" rpy="{_num(rpy)}"/><axis xyz="{_num(axis)}"/>\n'
        f'    <limit lower="{float(lower)!r}" upper="{float(upper)!r}" effort="0" '
        f'velocity="{float(velocity)!r}"/>\n'
        "  </joint>"
    )


def fixed_joint(
    name: str, parent: str, child: str, xyz: Sequence[float], rpy: Sequence[float]
) -> str:
    return (
        f'  <joint name="{name}" type="fixed">\n'
        f'    <parent link="{parent}"/><child link="{child}"/>\n'
        f'    <origin xyz="{_num(xyz)}" rpy="{_num(rpy)}"/>\n'
        "  </joint>"
    )


def robot_xml(
    name: str, body: Iterable[str], comment: str = "", materials: Sequence[tuple[str, str]] = ()
) -> str:
    """The whole document; ``materials`` are ``(name, "r g b a")`` pairs."""
    head = ['<?xml version="1.0"?>']
    if comment:
        head.append(f"<!-- {comment} -->")
    head.append(f'<robot name="{name}" version="1.2">')
    head += [f'  <material name="{m}"><color rgba="{rgba}"/></material>' for m, rgba in materials]
    return "\n".join([*head, *body, "</robot>"]) + "\n"
