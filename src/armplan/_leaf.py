"""``leaf``: how armplan compiles a kernel helper that allocates nothing.

numba's runtime (NRT) counts the references of every array a compiled function receives or
binds, with an atomic increment and decrement each (~5 ns a pair of them on this project's
2-core host), and its pruning of those counts does not reach across calls or loops. A
helper called per pair or per GJK iteration pays them on each call: the clearance kernel's
one-pair coarse bound (nine arrays) cost 92 ns a call, 12 ns compiled without the runtime
(measured by calling it over the IRB 120 window scene's 104 pairs, 20,000 times), and a
profile of RRTC on that scene found 26 % of its samples in the two instructions of the
count. A function compiled without it (numba's private ``_nrt=False`` option, there since
numba 0.2x and in its own tests) may read and write arrays it is given but not allocate one:
numba refuses to compile one that does, so a helper that starts to allocate fails loudly at
its first call, never silently slower. Kernels that allocate (their scratch, their results)
keep the runtime and call leaves.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numba

__all__ = ["leaf"]


def leaf(**options: Any) -> Callable[[Callable[..., Any]], Any]:
    """``numba.njit`` for a helper that allocates nothing: cached, releasing the GIL, without
    numba's runtime (see the module doc); ``options`` as njit's (``inline``,
    ``error_model``...), over those."""
    return numba.njit(**{"cache": True, "nogil": True, "_nrt": False, **options})


# the options above are part of every leaf's compiled code: kernel modules that use ``leaf``
# are keyed by this file's source too
from armplan._kernel_cache import stamp as _stamp  # noqa: E402

_stamp(globals())
