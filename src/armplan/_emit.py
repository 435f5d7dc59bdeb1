"""The commands' one ``--json``: alone, the record as JSON on stdout and nothing else; with a
FILE, the record written there (atomically) and the usual text printed. (It was a flag in
some commands and took a FILE in the benchmarks.)"""

from __future__ import annotations

import argparse
import json
import math
from collections.abc import Callable
from typing import Any

__all__ = ["JSON_ARG", "JSON_OPTS", "emit", "json_text"]


def _target(text: str) -> str | bool:
    """``--json``'s FILE; ``-`` is stdout, as alone."""
    return True if text == "-" else text


JSON_ARG = ("--json",)
JSON_OPTS: dict[str, Any] = {
    "nargs": "?",
    "const": True,
    "type": _target,
    "metavar": "FILE",
    "help": "JSON in SI units: on stdout (alone or FILE -), or written to FILE",
}


def _strict(value: Any) -> Any:
    """``value`` with NaN and infinities as None, numpy scalars as Python ones."""
    if isinstance(value, dict):
        return {k: _strict(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_strict(v) for v in value]
    if hasattr(value, "item") and not isinstance(value, str | bytes):  # numpy scalars
        value = value.item()
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def json_text(record: Any, indent: int | None = None) -> str:
    """``record`` as strict JSON: a NaN (no solution, nothing timed) is ``null``, so every
    JSON parser reads it (``json.dumps`` wrote ``NaN``)."""
    return json.dumps(_strict(record), indent=indent, allow_nan=False)


def emit(args: argparse.Namespace, record: Any, text: Callable[[], None]) -> None:
    """The command's result: ``record`` as JSON on stdout with ``--json``; else ``text()``,
    and with ``--json FILE`` the record written there first (an output pipe closed early
    cannot cost it); ``FILE`` may be the command's own stdout or stderr (``/dev/stdout``),
    which then gets the record after the text."""
    if args.json is True:
        print(json_text(record))
        return
    if isinstance(args.json, str):  # the file first: a closed stdout must not cost it
        from ._files import _own_stream, atomic_write_text

        if _own_stream(args.json) is None:
            wrote = atomic_write_text(args.json, json_text(record, indent=2) + chr(10))
            text()
            print(f"wrote {wrote}")
            return
        text()  # --json /dev/stdout: the record after the text, on the same stream
        print(f"wrote {atomic_write_text(args.json, json_text(record, indent=2) + chr(10))}")
        return
    text()
