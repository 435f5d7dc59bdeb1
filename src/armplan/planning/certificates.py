"""The motions a query's checker certified free, so a path made of them is not certified twice.

A certificate is the outcome of :meth:`~armplan.planning.checks.MotionChecker.certify`: the
whole straight segment ``a + s·d``, s in [0, 1], is free. It is a proof, and certifying the
same segment again computes the same numbers, often more work than the search that found the
path. The re-check of a returned path (:func:`~armplan.planning.checks.revalidate`) asks this
record first and certifies what it does not cover: a motion some code path assembled without
a check (a planner's bug, a state OMPL made up) still meets the full certification.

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


def _key(x: NDArray[np.float64]) -> bytes:
    """The bytes of ``x`` as float64, -0.0 as 0.0 (a joint that does not move is 0 either
    way)."""
    return (np.asarray(x, dtype=np.float64) + 0.0).tobytes()


@dataclass
class Certificates:
    """Certified segments, by the bytes of their origin and displacement (see the module
    doc): a lookup is two dictionary probes."""

    _segments: dict[tuple[bytes, bytes], NDArray[np.float64]] = field(
        default_factory=dict, init=False, repr=False
    )

    def __len__(self) -> int:
        return len(self._segments)

    def __repr__(self) -> str:
        return f"Certificates({len(self)} segments)"

    def clear(self) -> None:
        """Forget every certificate (a new query, a new run)."""
        self._segments.clear()

    def add(self, a: NDArray[np.float64], d: NDArray[np.float64]) -> None:
        """Record that the segment ``a + s·d``, s in [0, 1], was certified free."""
        a = np.array(a, dtype=np.float64)
        self._segments[_key(a), _key(d)] = a + np.asarray(d, dtype=np.float64)

    def covers(
        self, p: NDArray[np.float64], q: NDArray[np.float64], e: NDArray[np.float64]
    ) -> bool:
        """Whether the motion ``p → q`` along ``e`` is a certified segment (forward or
        backward, see the module doc); ``e`` must be the motion's displacement (the joint
        space's ``difference(p, q)``, as :func:`~armplan.planning.checks.revalidate` gives)."""
        if (_key(p), _key(e)) in self._segments:
            return True
        end = self._segments.get((_key(q), _key(-np.asarray(e, dtype=np.float64))))
        if end is None:
            return False
        p = np.asarray(p, dtype=np.float64)
        return bool(np.all(np.abs(end - p) <= ENDS_ULP * np.spacing(np.abs(p))))
