"""Lazy matplotlib import with a message that says what to install."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

from ..errors import InvalidArgumentError, MissingDependencyError

__all__ = ["FIGURE_FORMATS", "MissingDependencyError", "figure_format", "pyplot", "save"]

# the file types a figure is written as, by the file's extension (matplotlib's Agg and vector
# backends; JPEG and TIFF would need Pillow, which armplan does not require)
FIGURE_FORMATS = ("png", "svg", "pdf", "eps", "ps")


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


def figure_format(path: str | os.PathLike[str], what: str = "figure") -> str:
    """The format a figure at ``path`` is written in, by its extension (InvalidArgumentError
    naming ``what`` and the valid ones for any other; PNG into a device or a FIFO)."""
    suffix = Path(path).suffix.lower().lstrip(".")
    if not suffix and Path(path).exists() and not Path(path).is_file():
        return "png"  # a device or a FIFO (/dev/null, a pipe): PNG, as before
    if suffix not in FIGURE_FORMATS:
        raise InvalidArgumentError(
            f"{what} {str(path)!r}: a figure's file name must end in "
            f"{', '.join('.' + f for f in FIGURE_FORMATS)}, got "
            f"{('.' + suffix) if suffix else 'no extension'}"
        )
    return suffix


def save(fig: Any, path: str | os.PathLike[str], dpi: int) -> Path:
    """``fig`` written atomically to ``path`` in the format its extension names."""
    from .._files import atomic_write

    kind = figure_format(path)
    return atomic_write(path, lambda tmp: fig.savefig(tmp, dpi=dpi, format=kind), "." + kind)
