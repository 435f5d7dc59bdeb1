"""Benchmark plumbing shared by the benchmark commands: run metadata, tables, JSON files."""

from __future__ import annotations

import datetime as _dt
import os
import platform
import sys
import time
from collections.abc import Callable, Sequence
from importlib import metadata
from pathlib import Path
from typing import Any

import numpy as np

from .. import _signals
from .._files import atomic_write
from .._table import format_table

__all__ = [
    "Progress",
    "format_table",
    "interrupt_once",
    "percentile",
    "run_interruptible",
    "run_metadata",
    "write_json_atomic",
]

_PACKAGES = (
    "armplan",
    "pin",
    "coal",
    "ompl",
    "numpy",
    "meshcat",
    "example-robot-data",
    "toppra",
    "numba",
    "roboplan",
)


def run_metadata() -> dict[str, Any]:
    """Versions of the stack and facts about the machine, for every benchmark record."""
    versions: dict[str, str | None] = {}
    for pkg in _PACKAGES:
        try:
            versions[pkg] = metadata.version(pkg)
        except metadata.PackageNotFoundError:
            versions[pkg] = None
    return {
        "versions": versions,
        "python": sys.version.split()[0],
        "machine": {
            "cpu_count": os.cpu_count(),
            "platform": platform.platform(),
            "processor": platform.machine(),
        },
        "date_utc": _dt.datetime.now(_dt.UTC).isoformat(timespec="seconds"),
    }


def percentile(values: Sequence[float], q: float) -> float:
    """The q-th percentile of ``values`` (nan when empty)."""
    return float(np.percentile(values, q)) if len(values) else float("nan")


def write_json_atomic(path: str | os.PathLike[str], payload: dict[str, Any]) -> Path:
    """Write ``payload`` as JSON via a temporary file and a rename: never a half-written file."""

    from .._emit import json_text

    def write(tmp: str) -> None:
        with open(tmp, "w", encoding="utf-8") as fh:
            fh.write(json_text(payload, indent=2) + "\n")

    return atomic_write(path, write, ".json")


class Progress:
    """Progress on stderr, about every 5 % of ``total``, with an estimate of the time left
    (the mean time per item so far); silent when disabled."""

    def __init__(self, total: int, label: str, enabled: bool = True) -> None:
        self.total, self.label, self.enabled = total, label, enabled
        self._step = max(1, total // 20)
        self._start = time.monotonic()

    def update(self, done: int) -> None:
        if self.enabled and (done % self._step == 0 or done == self.total):
            left = ""
            if 0 < done < self.total:
                seconds = (time.monotonic() - self._start) / done * (self.total - done)
                left = f", about {_duration(seconds)} left"
            # the line is rewritten in place: padded over a longer previous one
            line = f"{self.label}: {done}/{self.total}{left}"
            print(f"\r{line:<60}", end="", file=sys.stderr, flush=True)
            if done == self.total:
                print(file=sys.stderr)


def _duration(seconds: float) -> str:
    if seconds < 90:
        return f"{seconds:.0f} s"
    if seconds < 5400:
        return f"{seconds / 60:.0f} min"
    return f"{seconds / 3600:.1f} h"


def interrupt_once() -> Any:
    """:func:`armplan._signals.once`: the first SIGINT, SIGTERM or SIGHUP stops the block,
    later ones wait until it ends."""
    return _signals.once()


def run_interruptible(
    steps: Sequence[Any], run: Callable[[Any], None], label: str, progress: bool
) -> bool:
    """``run(step)`` for each step with progress on stderr; True when Ctrl-C stopped it (what
    ``run`` kept of the finished steps stays kept)."""
    bar = Progress(len(steps), label, progress)
    try:
        for done, step in enumerate(steps, 1):
            run(step)
            bar.update(done)
    except KeyboardInterrupt:
        return True
    return False
