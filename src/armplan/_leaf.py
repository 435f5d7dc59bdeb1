"""``leaf``: how armplan compiles a kernel helper that allocates nothing.

numba's runtime (NRT) counts the references of every array a compiled function receives or
binds, with an atomic increment and decrement each, and its pruning of those counts does not
reach across calls or loops: a helper called per pair, per march step or per GJK iteration
paid them on every call, several times the work of the helper itself (the CHANGELOG has the
figures). A function compiled without the runtime (numba's ``_nrt=False`` option, private
but in numba's own tests for years) may read and write the arrays it is given but not
allocate one: numba refuses to compile one that does, so a helper that starts to allocate
fails loudly at its first call instead of turning slow. Kernels that allocate (their
scratch, their results) keep the runtime and call leaves. A numba without the option
compiles leaves with the runtime: the same results, slower (the leaf test then fails).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numba
import numba.core.cpu

__all__ = ["NO_RUNTIME", "leaf"]

# whether this numba knows the option (its CPU target's options carry it)
NO_RUNTIME = hasattr(getattr(numba.core.cpu, "CPUTargetOptions", None), "_nrt")


def leaf(**options: Any) -> Callable[[Callable[..., Any]], Any]:
    """``numba.njit`` for a helper that allocates nothing: cached, releasing the GIL, without
    numba's runtime where numba allows it (see the module doc); ``options`` as njit's
    (``inline``, ``error_model``...), over those."""
    base: dict[str, Any] = {"cache": True, "nogil": True}
    if NO_RUNTIME:
        base["_nrt"] = False
    return numba.njit(**{**base, **options})


# the options above are part of every leaf's compiled code: kernel modules that use ``leaf``
# are keyed by this file's source too
from armplan._kernel_cache import stamp as _stamp  # noqa: E402

_stamp(globals())
