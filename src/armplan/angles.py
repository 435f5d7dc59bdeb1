"""Angles: the full turn and wrapping into [-π, π), shared by every layer (one definition)."""

from __future__ import annotations

import math
from typing import TypeVar

import numpy as np

__all__ = ["TWO_PI", "wrap_angle"]

TWO_PI = 2.0 * math.pi

A = TypeVar("A", float, np.ndarray)


def wrap_angle(x: A) -> A:
    """``x`` [rad] (a float or an array) wrapped into [-π, π)."""
    return (x + math.pi) % TWO_PI - math.pi
