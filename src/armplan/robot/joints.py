"""A joint of a Pinocchio model as armplan sees it (:class:`JointInfo`): its kind, axis,
placement and where its value comes from in armplan's ``q`` — its own column, or, for a mimic
joint, its master's through the URDF relation (:class:`Mimic`)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
import pinocchio as pin
from numpy.typing import NDArray

from ..errors import UnsupportedRobotError

__all__ = ["JointInfo", "Mimic", "joint_info", "joint_value", "nonzero_entries"]

_AXES = {
    "X": np.array([1.0, 0.0, 0.0]),
    "Y": np.array([0.0, 1.0, 0.0]),
    "Z": np.array([0.0, 0.0, 1.0]),
}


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
    idx_v: int  # the column of armplan's q that moves it (a mimic joint: its master's)
    pin_v: int  # index in Pinocchio's v (= idx_v on a robot without mimic joints)
    placement_rotation: NDArray[np.float64]
    placement_translation: NDArray[np.float64]
    translation_nonzero: tuple[tuple[int, float], ...] = ()
    rotation_identity: bool = False
    mimics: str | None = None  # a mimic joint's master (then it is not a DOF)
    multiplier: float = 1.0  # the joint's value: multiplier · q[idx_v] + offset
    offset: float = 0.0


class Mimic(NamedTuple):
    """A mimic joint's relation (URDF ``<mimic>``): it moves as ``multiplier · q[master] +
    offset``."""

    master: str
    multiplier: float = 1.0
    offset: float = 0.0


_UNBOUNDED_UNALIGNED = "JointModelRevoluteUnboundedUnaligned"  # a continuous joint off the axes


def joint_info(model: pin.Model, jid: int) -> JointInfo:
    """Joint ``jid`` of ``model`` (its own column of ``q``: Pinocchio's v index)."""
    jm = model.joints[jid]
    short = jm.shortname()
    unbounded = short.startswith("JointModelRUB") or short == _UNBOUNDED_UNALIGNED
    if short in ("JointModelRX", "JointModelRY", "JointModelRZ", "JointModelRUBX",
                 "JointModelRUBY", "JointModelRUBZ"):  # fmt: skip
        kind, label = "revolute", short[-1]
        axis = _AXES[label]
    elif short in ("JointModelPX", "JointModelPY", "JointModelPZ"):
        kind, label = "prismatic", short[-1]
        axis = _AXES[label]
    elif short in ("JointModelRevoluteUnaligned", "JointModelPrismaticUnaligned",
                   _UNBOUNDED_UNALIGNED):  # fmt: skip
        kind = "revolute" if "Revolute" in short else "prismatic"
        if short == _UNBOUNDED_UNALIGNED:  # its Python binding has no .axis: the motion
            motion = jm.createData()  # subspace's angular part is the axis
            jm.calc(motion, np.array([1.0, 0.0]))
            axis = np.array(motion.S, dtype=np.float64).reshape(-1)[3:]
        else:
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
        pin_v=int(jm.idx_v),
        placement_rotation=np.array(placement.rotation),
        placement_translation=np.array(placement.translation),
        translation_nonzero=nonzero_entries(np.array(placement.translation)),
        rotation_identity=bool(np.array_equal(placement.rotation, np.eye(3))),
    )


def joint_value(Q: NDArray[np.float64], j: JointInfo) -> NDArray[np.float64]:
    """Joint ``j``'s value (N,) in the configurations ``Q`` (N, dof)."""
    x = Q[:, j.idx_v]
    return x if j.mimics is None else j.multiplier * x + j.offset


def nonzero_entries(t: NDArray[np.float64]) -> tuple[tuple[int, float], ...]:
    """The (index, value) pairs of ``t``'s non-zero entries (the offsets FK must add)."""
    return tuple((int(k), float(t[k])) for k in np.flatnonzero(t))
