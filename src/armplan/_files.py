"""Atomic file output: write to a temporary file beside the target, then rename — a reader
never sees a half-written file, and an interrupted write leaves nothing behind."""

from __future__ import annotations

import errno
import os
import stat
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import Any

__all__ = ["atomic_write", "atomic_write_text", "read_capped", "require_writable"]


def atomic_write(
    path: str | os.PathLike[str], write: Callable[[str], None], suffix: str = ""
) -> Path:
    """Call ``write(tmp_path)`` and move the result to ``path`` (parents created), with the
    permissions a plain ``open`` would give (mkstemp's file is private: 0600).

    A symbolic link is followed: its target is written (as root, the rename used to replace
    the link ``/dev/stdout`` by a regular file). A ``path`` that exists and is not a regular
    file is never replaced: a device or a FIFO (``/dev/null``, a pipe) is written through, a
    folder is an error."""
    stream = _own_stream(path)
    if stream is not None:  # /dev/stdout, /proc/self/fd/1, ...: through the stream itself
        _through(stream, write, suffix)
        return Path(path)
    target = Path(path)
    if target.is_symlink():  # write where the link points; never replace the link itself
        target = target.resolve()
    if target.exists() and not target.is_file():
        if target.is_dir():
            raise IsADirectoryError(errno.EISDIR, "is a folder; give a file name", str(target))
        reader = _fifo_reader(target)  # a FIFO nobody reads: an error, not a hang
        try:
            write(str(target))
        except OSError as exc:  # named by the file (a full device says only ENOSPC)
            raise OSError(exc.errno, exc.strerror or str(exc), str(target)) from None
        finally:
            if reader is not None:
                os.close(reader)
        return target
    target.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=suffix, dir=target.parent)
    os.close(fd)
    try:
        write(tmp)
        os.chmod(tmp, 0o666 & ~_umask())
        os.replace(tmp, target)
    except OSError as exc:
        Path(tmp).unlink(missing_ok=True)
        raise OSError(exc.errno, exc.strerror or str(exc), str(target)) from None
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return target


def _own_stream(path: str | os.PathLike[str]) -> Any:
    """``sys.stdout`` or ``sys.stderr`` where ``path`` is the file one of them writes to
    (``/dev/stdout`` into a pipe or a redirect: the pipe has no path to write a temporary
    file beside, and renaming over the redirect's file would lose what was printed to it),
    else None."""
    import sys

    try:
        st = os.stat(path)  # follows links, /proc's fd links too
    except OSError:
        return None
    for stream in (sys.stdout, sys.stderr):
        try:
            if os.path.samestat(st, os.fstat(stream.fileno())):
                return stream
        except (OSError, ValueError, AttributeError):  # no descriptor (captured)
            continue
    return None


def _through(stream: Any, write: Callable[[str], None], suffix: str) -> None:
    """``write`` into a private temporary file, its bytes then appended to ``stream`` after
    what was printed there."""
    fd, tmp = tempfile.mkstemp(prefix=".armplan-", suffix=suffix)
    os.close(fd)
    try:
        write(tmp)
        data = Path(tmp).read_bytes()
    finally:
        Path(tmp).unlink(missing_ok=True)
    stream.flush()
    out = stream.fileno()
    while data:
        data = data[os.write(out, data) :]


_HELD: dict[Path, int] = {}  # FIFOs checked up front: their write end, until the write


def release_held() -> None:
    """Close the write ends :func:`require_writable` holds for FIFOs not written (the
    command failed first): their readers then see the end of the data."""
    while _HELD:
        os.close(_HELD.popitem()[1])


def _fifo_reader(target: Path) -> int | None:
    """For a FIFO, a write end opened without blocking (kept open while the caller writes, so
    the reader does not see the end of the data early; the one :func:`require_writable`
    opened, where it did); OSError (ENXIO) when no process reads it: opening it to write
    would wait for one forever. None for anything else."""
    if not stat.S_ISFIFO(target.stat().st_mode):
        return None
    held = _HELD.pop(target.resolve(), None)
    if held is not None:
        return held
    try:
        return os.open(target, os.O_WRONLY | os.O_NONBLOCK)
    except OSError as exc:
        if exc.errno == errno.ENXIO:
            raise OSError(errno.ENXIO, "a FIFO that no process reads", str(target)) from None
        raise


def atomic_write_text(path: str | os.PathLike[str], text: str) -> Path:
    """``text`` (UTF-8) written to ``path`` atomically."""

    def write(tmp: str) -> None:
        Path(tmp).write_text(text, encoding="utf-8")

    return atomic_write(path, write, Path(path).suffix)


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def require_writable(path: str | os.PathLike[str], what: str) -> Path:
    """``path`` checked before any work: its folder exists or can be made, and can be
    written to, and it is not a folder itself (InvalidArgumentError naming ``what`` and the
    reason). Nothing is left behind: the probe file is made in the nearest folder that
    exists (missing folders are made by the write itself, once there is something to write)."""
    from .errors import InvalidArgumentError

    target = Path(path)
    if target.is_dir():
        raise InvalidArgumentError(f"{what} {str(path)!r} is a folder; give a file name")
    if target.exists() and not target.is_file():  # a device or a FIFO: written through
        try:  # a FIFO must have a reader now; its write end is held until the write
            reader = _fifo_reader(target)
        except OSError as exc:
            raise InvalidArgumentError(
                f"{what} {str(path)!r} cannot be written: {exc.strerror or exc}"
            ) from None
        if reader is not None:
            _HELD[target.resolve()] = reader
        return target
    if target.exists() and not os.access(target, os.W_OK):
        raise InvalidArgumentError(f"{what} {str(path)!r} cannot be written: it is read-only")
    existing = target.parent
    while not existing.exists() and existing != existing.parent:
        existing = existing.parent
    try:
        if not existing.is_dir():
            raise NotADirectoryError(errno.ENOTDIR, f"{existing} is not a folder")
        fd, probe = tempfile.mkstemp(prefix=f".{target.name}.", dir=existing)
        os.close(fd)
        os.unlink(probe)
    except OSError as exc:  # the file is written beside itself first, then renamed
        raise InvalidArgumentError(
            f"{what} {str(path)!r} cannot be written: no new file can be made in "
            f"{str(existing)!r} ({exc.strerror or exc})"
        ) from None
    return target


def read_capped(path: str | os.PathLike[str], limit: int, what: str) -> str:
    """The text (UTF-8) of the regular file ``path``, at most ``limit`` bytes. A FIFO or a
    device is refused before it is opened (``--scene`` on a FIFO hung; on /dev/zero it read
    until MemoryError), a larger file after ``limit + 1`` bytes; both as OSError, which the
    callers report with the path."""
    p = Path(path)
    if p.exists() and not p.is_file():
        kind = "a folder" if p.is_dir() else "not a regular file (a FIFO or a device?)"
        raise OSError(f"{what} is {kind}")
    with open(p, "rb") as stream:
        data = stream.read(limit + 1)
    if len(data) > limit:
        raise OSError(f"{what} is larger than {limit / 2**20:g} MiB")
    return data.decode("utf-8")
