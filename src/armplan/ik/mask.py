"""Which components of a target pose an IK solve must reach: the task mask.

A mask is six booleans over (x, y, z, rotation, rotation, rotation) in the base frame. The
rotation counts as a whole (its three entries are equal): a partial orientation has no
frame-independent meaning here. Names: ``"pose"`` (everything, the default), ``"position"``
(x, y, z: a tool point, any orientation), ``"xy"``, ``"xz"``, ``"yz"`` (a planar arm reaching
a point of its plane, its height ignored). Errors of a masked solve are those of the
constrained components: the position error over the masked axes, the rotation error 0 when
the rotation is free.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from types import MappingProxyType

import numpy as np
from numpy.typing import NDArray

from ..errors import InvalidArgumentError

__all__ = ["MASKS", "mask_name", "masked_errors", "task_mask"]

MASKS: Mapping[str, tuple[bool, ...]] = MappingProxyType(
    {
        "pose": (True,) * 6,
        "position": (True, True, True, False, False, False),
        "xy": (True, True, False, False, False, False),
        "xz": (True, False, True, False, False, False),
        "yz": (False, True, True, False, False, False),
    }
)


def task_mask(mask: str | Sequence[bool] | NDArray[np.bool_] | None) -> NDArray[np.bool_]:
    """The (6,) boolean mask of a name of :data:`MASKS` or six booleans (None: the pose)."""
    if mask is None:
        return np.ones(6, dtype=bool)
    if isinstance(mask, str):
        if mask not in MASKS:
            raise InvalidArgumentError(
                f"unknown mask {mask!r}; masks: {', '.join(MASKS)} or six booleans "
                "(x, y, z, rotation ×3)"
            )
        return np.array(MASKS[mask])
    try:
        values = list(np.asarray(mask).reshape(-1)) if np.ndim(mask) == 1 else None
    except (TypeError, ValueError):
        values = None
    if (
        values is None
        or len(values) != 6
        or not all(isinstance(v, (bool, np.bool_)) or v in (0, 1) for v in values)
    ):
        raise InvalidArgumentError(
            f"mask must be a name ({', '.join(MASKS)}) or six booleans (x, y, z, rotation ×3), "
            f"got {mask!r}"
        )
    out = np.array([bool(v) for v in values])
    if len(set(out[3:].tolist())) != 1:
        raise InvalidArgumentError(
            f"the mask's rotation entries must be all true or all false, got {out[3:].tolist()}"
        )
    if not out.any():
        raise InvalidArgumentError("mask constrains nothing: give at least one axis")
    return out


def mask_name(mask: NDArray[np.bool_]) -> str:
    """The mask's name in :data:`MASKS`, or its booleans as text."""
    for name, value in MASKS.items():
        if tuple(mask.tolist()) == value:
            return name
    return "".join("1" if v else "0" for v in mask.tolist())


def masked_errors(
    dp: NDArray[np.float64], angle: NDArray[np.float64], mask: NDArray[np.bool_]
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Position errors [m] over the masked axes of the offsets ``dp`` (N, 3), and the rotation
    ``angle`` (N,) [rad], 0 where the rotation is free."""
    pos = np.sqrt(np.einsum("ni,ni->n", dp[:, mask[:3]], dp[:, mask[:3]]))
    return pos, angle if mask[3] else np.zeros_like(angle)
