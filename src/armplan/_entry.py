"""The ``armplan`` command's entry point: Ctrl-C during the first half second (numpy,
Pinocchio, coal, OMPL and numba loading) ends the command quietly with status 130 instead of
a traceback from the middle of an import; then :func:`armplan.cli.main` takes over."""

from __future__ import annotations

import os
import signal
import sys


def run() -> None:
    def quiet(_signum: int, _frame: object) -> None:
        sys.stderr.write("armplan: interrupted\n")
        sys.stderr.flush()
        os._exit(130)  # mid-import: nothing of ours to clean up, and no traceback

    previous = signal.signal(signal.SIGINT, quiet)
    from .cli import main

    signal.signal(signal.SIGINT, previous)
    sys.exit(main())
