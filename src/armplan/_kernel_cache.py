"""numba's cache keyed by a kernel module's source and the sources of the kernels it calls.

numba stamps a cached kernel with its own file's hash only: a kernel that calls one of
another module (RRTC's search calls the clearance kernel's ``motion_start``; SIR calls the
chain and arm kernels) kept the callee it was compiled with when only the callee's file
changed, and a changed callee's layout made the stale caller crash (a segmentation fault in
``rrtc`` after an edit of ``clearance_kernel.py``; pip's upgrade leaves ``__pycache__``'s
``.nbi``/``.nbc`` files, which it did not install, in place). :func:`stamp`, called at the end
of each kernel module, re-keys the module's kernels by a hash of its source and of the stamps
of the kernel modules it uses (those it imports kernels or itself from, stamped before it,
and :mod:`armplan._leaf`, whose compile options its helpers are built with): an edit or an
upgrade of a callee recompiles its callers too (``armplan._compile`` does the first run's
compile in parallel).

It sets numba's private ``_cache._cache_file._source_stamp`` (numba 0.68); where that is not
there, numba's own keying is left as it is.
"""

from __future__ import annotations

import hashlib
from pathlib import Path
from types import ModuleType
from typing import Any

__all__ = ["STAMPS", "stamp"]

STAMPS: dict[str, str] = {}  # kernel module → the hash its kernels are keyed by


def stamp(namespace: dict[str, Any]) -> None:
    """Key the cache of the numba kernels a module defines (``namespace``: its ``globals()``)
    by its source and the stamps of the stamped modules it uses (see the module doc)."""
    name = namespace["__name__"]
    used: set[str | None] = set()
    for value in namespace.values():
        if isinstance(value, ModuleType):
            used.add(value.__name__)
        else:  # a kernel by its Python function's module, a function (``leaf``) by its own
            used.add(getattr(getattr(value, "py_func", value), "__module__", None))
    digest = hashlib.sha256(Path(namespace["__file__"]).read_bytes())
    for dependency in sorted(m for m in used if m in STAMPS and m != name):
        digest.update(f"{dependency}:{STAMPS[dependency]}".encode())
    STAMPS[name] = digest.hexdigest()
    for value in namespace.values():
        if getattr(getattr(value, "py_func", None), "__module__", None) != name:
            continue  # not this module's kernel (an imported one is keyed by its own module)
        cache_file: Any = getattr(getattr(value, "_cache", None), "_cache_file", None)
        if getattr(cache_file, "_source_stamp", None) is not None:
            cache_file._source_stamp = ("armplan", STAMPS[name])
