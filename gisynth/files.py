"""Atomic file output: a report or model is either fully written or not at all.

A regular file (or a new one) is written through a temporary file and a rename, and gets the
usual mode: an existing file keeps its own, a new one gets 0666 minus the umask (the temporary
file's 0600 is never left behind). Anything else at the path is never renamed over: a FIFO or a
character device (``/dev/null``, ``/dev/stdout``, a terminal) is written into directly, opened
without waiting for a reader; a folder, a block device or a socket is refused.

The data is text, bytes, or an iterable of byte chunks (a large export streamed as it is made,
never held whole): chunks go into the temporary file one by one, and the rename comes after the
last, so a streamed file is still all or nothing.
"""

from __future__ import annotations

import errno
import fcntl
import os
import stat
import sys
import tempfile
from collections.abc import Iterable, Iterator
from pathlib import Path

from gisynth.errors import GisynthError, Location


Data = str | bytes | bytearray | Iterable[bytes | bytearray]


def _chunks(data: Data) -> Iterator[bytes | bytearray]:
    if isinstance(data, str):
        yield data.encode("utf-8")
    elif isinstance(data, (bytes, bytearray)):
        yield data
    else:
        yield from data


def _new_file_mode() -> int:
    umask = os.umask(0o022)  # reading the umask means setting it; put it back at once
    os.umask(umask)
    return 0o666 & ~umask


def _write_stdout(data: Data) -> None:
    if sys.stdout is None:  # the process was started with its stdout closed
        raise GisynthError("cannot write to stdout: it is closed")
    try:
        if isinstance(data, str):
            sys.stdout.write(data)
        else:
            sys.stdout.flush()  # text written before goes first
            for chunk in _chunks(data):
                sys.stdout.buffer.write(chunk)
        sys.stdout.flush()
    except (OSError, ValueError) as error:  # a closed stdout is a ValueError, a gone reader EPIPE
        reason = getattr(error, "strerror", None) or "it is closed"
        raise GisynthError(f"cannot write to stdout: {reason}") from None


def _write_into(path: Path, data: Data) -> None:
    """Write into a FIFO or character device in place, without blocking on a missing reader."""
    try:
        fd = os.open(path, os.O_WRONLY | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0))
    except OSError as error:
        reason = "a pipe with no reader" if error.errno == errno.ENXIO else (error.strerror or str(error))
        raise GisynthError(f"cannot write: {reason}", Location(path)) from None
    try:
        fcntl.fcntl(fd, fcntl.F_SETFL, fcntl.fcntl(fd, fcntl.F_GETFL) & ~os.O_NONBLOCK)
        for chunk in _chunks(data):
            view = memoryview(chunk)
            while view:
                view = view[os.write(fd, view):]
    except OSError as error:
        raise GisynthError(f"cannot write: {error.strerror or error}", Location(path)) from None
    finally:
        os.close(fd)


def write_atomic(path: Path | str, data: Data) -> None:
    """Write ``data`` to ``path`` through a temporary file and a rename; ``-`` means stdout.

    A crash or Ctrl-C midway leaves any earlier file at ``path`` untouched. A path that cannot
    be written (no such folder, no permission, a full disk, a folder or device in the way) is a
    ``GisynthError`` naming it. Special files: module docstring.
    """
    if str(path) == "-":
        _write_stdout(data)
        return
    path = Path(path)
    try:
        existing = os.stat(path).st_mode
    except FileNotFoundError:
        existing = None
    except OSError as error:
        raise GisynthError(f"cannot write: {error.strerror or error}", Location(path)) from None
    if existing is not None and not stat.S_ISREG(existing):
        if stat.S_ISFIFO(existing) or stat.S_ISCHR(existing):
            _write_into(path, data)
            return
        what = "a folder" if stat.S_ISDIR(existing) else "not a regular file"
        raise GisynthError(f"cannot write: {what} is in the way (it is never replaced)", Location(path))
    mode = stat.S_IMODE(existing) if existing is not None else _new_file_mode()
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name[:64]}.", suffix=".tmp", dir=path.parent or Path("."))
    except OSError as error:
        raise GisynthError(f"cannot write: {error.strerror or error}", Location(path)) from None
    try:
        with os.fdopen(fd, "wb") as handle:
            for chunk in _chunks(data):
                handle.write(chunk)
            handle.flush()
            os.fchmod(handle.fileno(), mode)
            os.fsync(handle.fileno())
        os.replace(tmp, path)
    except OSError as error:
        Path(tmp).unlink(missing_ok=True)
        raise GisynthError(f"cannot write: {error.strerror or error}", Location(path)) from None
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
