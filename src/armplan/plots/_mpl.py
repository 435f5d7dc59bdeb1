"""Lazy matplotlib import with a message that says what to install."""

from __future__ import annotations

from typing import Any

from ..errors import MissingDependencyError

__all__ = ["MissingDependencyError", "pyplot"]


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
