"""Headless-Chromium pictures of saved viewer pages (Debian's ``chromium``).

A screenshot of the live page races meshcat's websocket; the static page
(:meth:`armplan.viz.SceneView.save_html`) has everything in it.
"""

from __future__ import annotations

import shutil
import subprocess
import tempfile
from pathlib import Path

from .._files import atomic_write
from ..errors import ArmplanError, InvalidArgumentError, MissingDependencyError

__all__ = ["CHROMIUM_FLAGS", "chromium", "screenshot"]

TIMEOUT_S = 120
CHROMIUM_FLAGS = (
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
)


def chromium() -> str | None:
    """The headless browser the screenshots use (Debian's ``chromium``), or None."""
    return shutil.which("chromium") or shutil.which("chromium-browser")


def screenshot(
    html: str | Path, png: str | Path, size: tuple[int, int] = (800, 600), budget_ms: int = 8000
) -> Path:
    """A PNG of the static page ``html`` by headless Chromium, written atomically.

    Raises:
        MissingDependencyError: no Chromium (``apt-get install chromium``).
        ArmplanError: Chromium ran but wrote no picture (its stderr in the message).
    """
    browser = chromium()
    if browser is None:
        raise MissingDependencyError(
            "screenshots need Chromium on the PATH (Debian: apt-get install chromium)"
        )
    page = Path(html).resolve()
    if not page.is_file():
        raise InvalidArgumentError(f"no page {str(html)!r} to take a screenshot of")

    def write(tmp: str) -> None:
        Path(tmp).unlink()  # Chromium writes the file itself: only a new one counts
        with tempfile.TemporaryDirectory() as profile:
            command = [
                browser,
                *CHROMIUM_FLAGS,
                f"--user-data-dir={profile}",
                f"--screenshot={tmp}",
                f"--window-size={size[0]},{size[1]}",
                f"--virtual-time-budget={budget_ms}",
                page.as_uri(),
            ]
            try:
                run = subprocess.run(
                    command, capture_output=True, text=True, timeout=TIMEOUT_S, check=False
                )
            except subprocess.TimeoutExpired:
                raise ArmplanError(
                    f"Chromium took more than {TIMEOUT_S} s: no screenshot"
                ) from None
        if not Path(tmp).is_file():
            raise ArmplanError(
                f"Chromium wrote no screenshot ({run.returncode}): {run.stderr[-500:]}"
            )

    return atomic_write(png, write, ".png")
