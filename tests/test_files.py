"""Atomic output: an interrupted write leaves nothing behind and never a partial target."""

from __future__ import annotations

from pathlib import Path

import pytest

from armplan._files import atomic_write


def test_interrupted_write_leaves_nothing(tmp_path: Path):
    target = tmp_path / "sub" / "out.json"

    def fail(tmp: str) -> None:
        Path(tmp).write_text("{half")
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        atomic_write(target, fail, ".json")
    assert not target.exists() and list(target.parent.iterdir()) == []


def test_existing_target_is_replaced_whole(tmp_path: Path):
    target = tmp_path / "out.txt"
    target.write_text("old")
    atomic_write(target, lambda tmp: Path(tmp).write_text("new"))
    assert target.read_text() == "new" and [p.name for p in tmp_path.iterdir()] == ["out.txt"]


def test_written_files_get_the_permissions_of_a_plain_open(tmp_path: Path):
    import os

    plain = tmp_path / "plain.txt"
    plain.write_text("x")
    target = atomic_write(tmp_path / "atomic.txt", lambda tmp: Path(tmp).write_text("x"))
    assert os.stat(target).st_mode & 0o777 == os.stat(plain).st_mode & 0o777
