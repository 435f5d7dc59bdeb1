"""The commands' one ``--json``: alone, the record as JSON on stdout and nothing else; with a
FILE, the record written there (atomically) and the usual text printed. (It was a flag in
some commands and took a FILE in the benchmarks.)"""

from __future__ import annotations

import argparse
import json
from collections.abc import Callable
from typing import Any

__all__ = ["JSON_ARG", "JSON_OPTS", "emit"]

JSON_ARG = ("--json",)
JSON_OPTS: dict[str, Any] = {
    "nargs": "?",
    "const": True,
    "metavar": "FILE",
    "help": "JSON in SI units: on stdout, or written to FILE",
}


def emit(args: argparse.Namespace, record: Any, text: Callable[[], None]) -> None:
    """The command's result: ``record`` as JSON on stdout with ``--json``; else ``text()``,
    and with ``--json FILE`` the record written there."""
    if args.json is True:
        print(json.dumps(record))
        return
    text()
    if isinstance(args.json, str):
        from ._files import atomic_write_text

        print(f"wrote {atomic_write_text(args.json, json.dumps(record, indent=2))}")
