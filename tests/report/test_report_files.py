"""Atomic writes: all or nothing, and an unwritable path is a user error."""

import pytest

from gisynth.errors import GisynthError
from gisynth.report.files import write_atomic


def test_writes_bytes_and_text(tmp_path):
    write_atomic(tmp_path / "a.txt", "x")
    write_atomic(tmp_path / "b.bin", b"\x00\x01")
    assert (tmp_path / "a.txt").read_text() == "x"
    assert (tmp_path / "b.bin").read_bytes() == b"\x00\x01"


def test_unwritable_path_is_a_user_error_and_leaves_nothing(tmp_path):
    with pytest.raises(GisynthError, match=r"missing/out\.json: cannot write: No such file or directory"):
        write_atomic(tmp_path / "missing" / "out.json", "x")
    (tmp_path / "folder").mkdir()
    with pytest.raises(GisynthError, match=r"folder: cannot write"):
        write_atomic(tmp_path / "folder", "x")  # a folder in the way of the rename
    assert sorted(p.name for p in tmp_path.iterdir()) == ["folder"]  # no temporary file left


def test_an_interrupted_write_keeps_the_old_file(tmp_path, monkeypatch):
    target = tmp_path / "report.json"
    target.write_text("old")

    def interrupted(*args):
        raise KeyboardInterrupt

    monkeypatch.setattr("gisynth.report.files.os.replace", interrupted)
    with pytest.raises(KeyboardInterrupt):
        write_atomic(target, "new")
    assert target.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["report.json"]
