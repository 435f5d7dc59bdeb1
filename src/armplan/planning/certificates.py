"""The motions a query's checker certified free, so a path made of them is not certified twice.

A certificate is the outcome of :meth:`~armplan.planning.checks.MotionChecker.certify`: the
whole straight segment ``a + s·d``, s in [0, 1], is free. It is a proof, and certifying the
same segment again computes the same numbers: the re-check of a returned path
(:func:`~armplan.planning.checks.revalidate`) certified every motion of it a second time,
more configurations than the search itself on the IRB 120's pick and shelf queries (201
against a median 161 on the pick). Now the re-check asks this record first and certifies
what it does not cover: a motion some code path assembled without a check (a planner's bug, a
state OMPL made up) still meets the full certification.

A motion ``p → q`` (``e`` = q − p, the short way round) is covered by a certificate
``(a, d)`` when it is the same segment:

* forward, ``a`` is ``p`` (the same bytes) and ``d == e``;
* backward (a search certifies its goal tree's edges from the parent outwards, and a path
  walks them towards the root), ``a`` is ``q``, ``d == -e``, and ``a + d`` within
  :data:`ENDS_ULP` units in the last place of ``p``: the segment certified from ``a`` ends
  where its float sum ends, which the node it reached may differ from by a rounding; a
  search's own edges carry that rounding already. On a circle joint the short way round is
  not antisymmetric to the last bit (``wrap(-x)`` is not ``-wrap(x)``): such a motion walked
  backwards is not covered, and the re-check certifies it.

The record belongs to one checker, which lives for one query (a changed world is a new
query): it is never consulted across worlds.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

__all__ = ["ENDS_ULP", "Certificates"]

ENDS_ULP = 4  # units in the last place a backward certificate's end may differ by


@dataclass
class Certificates:
    """Certified segments, by the bytes of their origin (see the module doc)."""

    _from: dict[bytes, list[NDArray[np.float64]]] = field(default_factory=dict)

    def __len__(self) -> int:
        return sum(len(v) for v in self._from.values())

    def add(self, a: NDArray[np.float64], d: NDArray[np.float64]) -> None:
        """Record that the segment ``a + s·d``, s in [0, 1], was certified free."""
        a = np.ascontiguousarray(a, dtype=np.float64)
        self._from.setdefault(a.tobytes(), []).append(np.array(d, dtype=np.float64))

    def covers(
        self, p: NDArray[np.float64], q: NDArray[np.float64], e: NDArray[np.float64]
    ) -> bool:
        """Whether the motion ``p → q`` along ``e`` is a certified segment (forward or
        backward, see the module doc)."""
        p = np.ascontiguousarray(p, dtype=np.float64)
        q = np.ascontiguousarray(q, dtype=np.float64)
        e = np.asarray(e, dtype=np.float64)
        if any(np.array_equal(d, e) for d in self._from.get(p.tobytes(), ())):
            return True
        slack = ENDS_ULP * np.spacing(np.abs(p))
        return any(
            np.array_equal(d, -e) and bool(np.all(np.abs(q + d - p) <= slack))
            for d in self._from.get(q.tobytes(), ())
        )
