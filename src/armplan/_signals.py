"""Signals that stop a command as Ctrl-C does: SIGTERM (``timeout``, CI, ``kill``) and SIGHUP
(the terminal closed) raise KeyboardInterrupt like SIGINT, so a benchmark keeps its finished
problems and the viewer stops its meshcat server whichever of the three arrives. The exit
status is 128 + the signal's number (130, 143, 129), as a shell reports it."""

from __future__ import annotations

import ctypes
import os
import signal
import sys
import threading
from collections.abc import Iterator
from contextlib import contextmanager

__all__ = ["STOPPING", "die_with_parent", "install", "once", "status"]

PR_SET_PDEATHSIG = 1  # linux/prctl.h

STOPPING = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)
_LAST = [int(signal.SIGINT)]  # the signal that stopped the command


def status() -> int:
    """The exit status of a command the last of :data:`STOPPING` stopped."""
    return 128 + _LAST[0]


def _stop(signum: int, _frame: object) -> None:
    _LAST[0] = int(signum)
    raise KeyboardInterrupt


def install() -> None:
    """SIGTERM and SIGHUP raise KeyboardInterrupt from now on, as SIGINT does by Python's own
    handler (in the main thread; elsewhere signals cannot be handled and this does
    nothing)."""
    _LAST[0] = int(signal.SIGINT)
    if threading.current_thread() is threading.main_thread():
        for s in (signal.SIGTERM, signal.SIGHUP):
            signal.signal(s, _stop)


@contextmanager
def once() -> Iterator[None]:
    """Inside the block the first of :data:`STOPPING` raises KeyboardInterrupt (a benchmark
    stops and keeps its finished rows) and later ones are ignored until the block ends, so
    the record is still written: two Ctrl-C 20 ms apart used to abort the JSON. Outside the
    main thread it does nothing."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def first(signum: int, _frame: object) -> None:
        for s in STOPPING:
            signal.signal(s, signal.SIG_IGN)
        _stop(signum, _frame)

    previous = {s: signal.signal(s, first) for s in STOPPING}
    try:
        yield
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)


def die_with_parent(parent: int) -> None:
    """SIGTERM to this process when its parent ``parent`` ends, however it ends (Linux's
    ``PR_SET_PDEATHSIG``; elsewhere nothing): a helper process armplan starts (the viewer's
    server, a kernel compile) is not left running, re-parented to init."""
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(PR_SET_PDEATHSIG, int(signal.SIGTERM))
    except (OSError, AttributeError):
        return
    if os.getppid() != parent:  # the parent ended before the request: end now
        sys.exit(0)
