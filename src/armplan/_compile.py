"""Whether armplan's compiled kernels are in numba's cache yet, and the one notice a user
gets when they are not: a fresh install compiles them once (about a minute on this project's
2-core host) on its first planning or IK command, and says so instead of a silent minute.

The check reads file names only (no import of numba or of the kernels): numba caches a
function as ``<module>.<function>-<line>.py311.nbi`` beside its source (in ``__pycache__``,
or under ``NUMBA_CACHE_DIR``), and an index older than its source is stale.
"""

from __future__ import annotations

import os
import re
import sys
from importlib import util
from pathlib import Path

__all__ = ["KERNELS", "announce", "cached"]

# (module, function) whose cache entries stand for each group of kernels
KERNELS = (
    ("armplan.collision.clearance_kernel", "march"),
    ("armplan.planners.rrtc_kernel", "rrtc"),
    ("armplan.ik.sir_kernel", "_poses"),
)


def _index(module: str, function: str) -> tuple[Path, str] | None:
    """The source file of ``module`` and the name numba gives ``function``'s index file."""
    spec = util.find_spec(module)
    if spec is None or spec.origin is None:
        return None
    source = Path(spec.origin)
    text = source.read_text(encoding="utf-8")
    found = re.search(rf"^def {re.escape(function)}\(", text, re.M)
    if found is None:
        return None
    lines = text.splitlines()
    line = text.count("\n", 0, found.start())  # 0-based: the def
    while line > 0 and lines[line - 1].lstrip().startswith("@"):
        line -= 1  # numba names the cache by the first decorator's line (co_firstlineno)
    line += 1
    tag = f"py{sys.version_info.major}{sys.version_info.minor}"
    return source, f"{module.rsplit('.', 1)[1]}.{function}-{line}.{tag}.nbi"


def cached() -> bool:
    """Whether every kernel group of :data:`KERNELS` has a current cache entry."""
    root = os.environ.get("NUMBA_CACHE_DIR")
    for module, function in KERNELS:
        found = _index(module, function)
        if found is None:
            continue
        source, name = found
        places = list(Path(root).rglob(name)) if root else [source.parent / "__pycache__" / name]
        fresh = [p for p in places if p.exists() and p.stat().st_mtime >= source.stat().st_mtime]
        if not fresh:
            return False
    return True


def announce() -> None:
    """Say on stderr, once per process, that the kernels are being compiled, where they are
    not cached yet and stderr is a terminal (a log or a pipe keeps the command's own lines)."""
    if _SAID or not _terminal() or cached():
        return
    _SAID.append(True)
    print(
        "armplan: compiling its kernels, once for this install (about a minute on 2 cores; "
        "later runs load them in under a second) ...",
        file=sys.stderr,
        flush=True,
    )


def _terminal() -> bool:
    try:
        return sys.stderr.isatty()
    except (AttributeError, ValueError):
        return False


_SAID: list[bool] = []
