"""OPW kinematic parameters (ortho-parallel base, spherical wrist).

The parameter set of Brandstötter, Angerer and Hofbaur (2014): lengths ``a1, a2, b, c1, c2,
c3, c4`` [m], a zero offset [rad] and a sign correction (±1) per joint, relating the paper's zero
(arm straight up) to the manufacturer's. The tool frame is the one whose z axis runs along the
last joint axis, ``c4`` behind it lies the wrist centre. Joint ``i`` of the robot is
``(θ_i + offset_i) · sign_i`` where ``θ`` are the paper's angles.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..errors import InvalidArgumentError

__all__ = ["IRB120_OPW", "OPWParameters"]


@dataclass(frozen=True)
class OPWParameters:
    """OPW lengths [m], joint offsets [rad] and sign corrections (±1)."""

    a1: float
    a2: float
    b: float
    c1: float
    c2: float
    c3: float
    c4: float
    offsets: tuple[float, float, float, float, float, float] = (0.0,) * 6
    signs: tuple[int, int, int, int, int, int] = (1,) * 6

    def __post_init__(self) -> None:
        lengths = (self.a1, self.a2, self.b, self.c1, self.c2, self.c3, self.c4)
        if not all(math.isfinite(v) for v in (*lengths, *self.offsets)):
            raise InvalidArgumentError("OPW parameters must be finite")
        if len(self.offsets) != 6 or len(self.signs) != 6:
            raise InvalidArgumentError("OPW offsets and signs need 6 entries each")
        if any(s not in (1, -1) for s in self.signs):
            raise InvalidArgumentError(f"OPW sign corrections must be ±1, got {self.signs}")
        if self.c2 <= 0 or math.hypot(self.a2, self.c3) <= 0:
            raise InvalidArgumentError("OPW c2 and hypot(a2, c3) must be > 0")


# IRB120.md: the parameter set published for irb120_3_58 (tool frame = tool0)
IRB120_OPW = OPWParameters(
    a1=0.0,
    a2=-0.070,
    b=0.0,
    c1=0.290,
    c2=0.270,
    c3=0.302,
    c4=0.072,
    offsets=(0.0, 0.0, -math.pi / 2, 0.0, 0.0, 0.0),
)
