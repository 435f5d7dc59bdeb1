"""Lazy matplotlib import with a message that says what to install."""

from __future__ import annotations

from typing import Any

from ..errors import ArmplanError

__all__ = ["MissingDependencyError", "pyplot"]


class MissingDependencyError(ArmplanError, ImportError):
    """An optional dependency is not installed (the message names the package)."""


def pyplot() -> Any:
    """``matplotlib.pyplot`` with the non-interactive Agg backend (figures go to files)."""
    try:
        import matplotlib
    except ImportError:
        raise MissingDependencyError(
            "figures need matplotlib: pip install 'armplan[plot]' (or pip install matplotlib)"
        ) from None
    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    return plt
