"""Mimic joints of a URDF: ``<mimic joint="master" multiplier="m" offset="o"/>`` on a joint
makes it move as ``m · q[master] + o`` (a gripper's second finger). Such a joint is not a
degree of freedom: :class:`~armplan.robot.chain.Chain` maps armplan's ``q`` onto it (see its
module doc for why armplan does this rather than Pinocchio's own mimic joints).

Read here: which joints mimic which (a mimic of a mimic is resolved to the first master),
what locking one of them means (locking a master locks its followers where the relation puts
them; a follower cannot be locked alone), and the reference configuration the locked joints
are held at.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Sequence

import numpy as np
import pinocchio as pin
from numpy.typing import NDArray

from ..errors import URDFError
from .chain import Chain
from .joints import Mimic
from .limits import joint_limits

__all__ = ["Mimic", "locked_reference", "read_mimic", "with_followers"]

_MOVABLE = ("revolute", "continuous", "prismatic")
MAX_RELATION = 1e6  # a mimic multiplier or offset at most this large (1e300 overflowed FK)


def read_mimic(root: ET.Element, source: str) -> dict[str, Mimic]:
    """The URDF's mimic joints by name, each resolved to a master that mimics nothing.

    Raises URDFError naming the joint for a master that does not exist or does not move, a
    multiplier or offset that is not a finite number, and mimic relations that form a cycle."""
    kinds = {j.get("name", "?"): j.get("type", "") for j in root.iter("joint")}
    direct: dict[str, Mimic] = {}
    for joint in root.iter("joint"):
        tag = joint.find("mimic")
        if tag is None or joint.get("type", "") == "fixed":
            continue
        name = joint.get("name", "?")
        if len(joint.findall("mimic")) > 1:
            raise URDFError(f"{source}: joint {name!r} has more than one <mimic>; keep one")
        master = tag.get("joint")
        if master is None:
            raise URDFError(f"{source}: joint {name!r} has a <mimic> without a joint attribute")
        if master not in kinds:
            raise URDFError(
                f"{source}: joint {name!r} mimics {master!r}, which is not a joint of the robot"
            )
        if kinds[master] not in _MOVABLE:
            raise URDFError(
                f"{source}: joint {name!r} mimics {master!r}, a {kinds[master] or 'untyped'} "
                f"joint; a mimic follows a {', '.join(_MOVABLE)} joint"
            )
        if kinds[name] not in _MOVABLE:
            raise URDFError(
                f"{source}: joint {name!r} is {kinds[name]!r}; only {', '.join(_MOVABLE)} "
                "joints can mimic"
            )
        values = []
        for field, default in (("multiplier", "1"), ("offset", "0")):
            text = tag.get(field, default)
            try:
                value = float(text)
            except ValueError:
                value = math.nan
            if not (math.isfinite(value) and abs(value) <= MAX_RELATION):
                raise URDFError(
                    f"{source}: joint {name!r} has mimic {field} {text!r}; it needs a finite "
                    f"number of at most {MAX_RELATION:g} in size"
                )
            values.append(value)
        direct[name] = Mimic(master, values[0], values[1])
    return {name: _resolved(name, direct, source) for name in direct}


def _resolved(name: str, direct: dict[str, Mimic], source: str) -> Mimic:
    """``name``'s relation to the first master up its mimic chain."""
    multiplier, offset, seen = 1.0, 0.0, [name]
    joint = name
    while joint in direct:
        m = direct[joint]
        multiplier, offset = multiplier * m.multiplier, multiplier * m.offset + offset
        joint = m.master
        if joint in seen:
            raise URDFError(f"{source}: mimic joints form a cycle: {' -> '.join([*seen, joint])}")
        seen.append(joint)
    if not (abs(multiplier) <= MAX_RELATION and abs(offset) <= MAX_RELATION):
        raise URDFError(
            f"{source}: mimic joint {name!r} moves as {multiplier:g} · {joint} + {offset:g} "
            f"through {' -> '.join(seen)}; multiplier and offset must stay within "
            f"{MAX_RELATION:g}"
        )
    return Mimic(joint, multiplier, offset)


def with_followers(mimic: dict[str, Mimic], locked: Sequence[str], source: str) -> list[str]:
    """``locked`` with the followers of each locked master added (a locked master holds its
    followers where the relation puts them). Raises URDFError for a follower locked while
    its master is not: the two would disagree."""
    chosen = set(locked)
    for name, m in mimic.items():
        if name in chosen and m.master not in chosen:
            raise URDFError(
                f"{source}: joint {name!r} mimics {m.master!r}, which is not locked; lock "
                f"{m.master!r} to hold both"
            )
    out = list(locked)
    out += [name for name, m in mimic.items() if m.master in chosen and name not in chosen]
    return out


def locked_reference(model: pin.Model, mimic: dict[str, Mimic]) -> NDArray[np.float64]:
    """Pinocchio's q (nq,) the locked joints are held at: each degree of freedom at 0 clipped
    into its limits (narrowed for its mimic joints, so they stay inside theirs), a mimic
    joint where its relation then puts it."""
    chain = Chain(model, mimic)
    lower, upper, _ = joint_limits(model, chain)
    return np.array(chain.to_pinocchio(np.clip(np.zeros(chain.dof), lower, upper)))
