"""Atomic writes: all or nothing, and an unwritable path is a user error."""

import pytest

from gisynth.errors import GisynthError
from gisynth.files import write_atomic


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

    monkeypatch.setattr("gisynth.files.os.replace", interrupted)
    with pytest.raises(KeyboardInterrupt):
        write_atomic(target, "new")
    assert target.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["report.json"]


def test_new_files_get_the_usual_mode_and_old_files_keep_theirs(tmp_path):
    import os
    old = os.umask(0o027)
    try:
        write_atomic(tmp_path / "new.json", "x")
    finally:
        os.umask(old)
    assert (tmp_path / "new.json").stat().st_mode & 0o777 == 0o640
    kept = tmp_path / "kept.json"
    kept.write_text("old")
    kept.chmod(0o604)
    write_atomic(kept, "new")
    assert kept.stat().st_mode & 0o777 == 0o604 and kept.read_text() == "new"


def test_a_fifo_is_written_into_not_replaced(tmp_path):
    import os
    import threading
    fifo = tmp_path / "out.fifo"
    os.mkfifo(fifo)
    with pytest.raises(GisynthError, match=r"out.fifo: cannot write: a pipe with no reader"):
        write_atomic(fifo, "x")  # no reader: refused at once, not blocked
    received = []
    reader = threading.Thread(target=lambda: received.append(fifo.read_text()))
    reader.start()
    while not received and reader.is_alive():
        try:
            write_atomic(fifo, "report")
            break
        except GisynthError:  # the reader has not opened its end yet
            continue
    reader.join(5)
    assert received == ["report"]
    assert fifo.is_fifo()


@pytest.mark.skipif(not __import__("os").path.exists("/dev/null"), reason="no /dev/null")
def test_a_device_is_written_into_not_replaced():
    from pathlib import Path
    write_atomic(Path("/dev/null"), "x")
    assert Path("/dev/null").is_char_device()


def test_a_name_longer_than_the_system_allows_is_one_error(tmp_path):
    with pytest.raises(GisynthError, match=r"cannot write: File name too long"):
        write_atomic(tmp_path / ("x" * 300), "x")
    write_atomic(tmp_path / ("y" * 250), "x")  # long but allowed: the temporary name is shorter
    assert (tmp_path / ("y" * 250)).read_text() == "x"


def test_a_closed_stdout_is_one_error(monkeypatch):
    import io
    import sys
    closed = io.StringIO()
    closed.close()
    monkeypatch.setattr(sys, "stdout", closed)
    with pytest.raises(GisynthError, match=r"^cannot write to stdout: it is closed$"):
        write_atomic("-", "x")


def test_streamed_chunks_are_written_in_order(tmp_path, capsysbinary):
    write_atomic(tmp_path / "s.txt", (part for part in (b"ab", bytearray(b"cd"), b"")))
    assert (tmp_path / "s.txt").read_bytes() == b"abcd"
    write_atomic("-", iter([b"x", bytearray(b"y")]))
    assert capsysbinary.readouterr().out == b"xy"


def test_a_stream_that_fails_midway_keeps_the_old_file(tmp_path):
    target = tmp_path / "game.json"
    target.write_text("old")

    def failing():
        yield b"new, half"
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        write_atomic(target, failing())
    assert target.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["game.json"]  # the temporary file is gone
