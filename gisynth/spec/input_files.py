"""Reading an input file's text safely: bounded, never blocking, decoded with a located error.

Stage: a path or an open stream -> text, for every reader of user input (specs, plans, HOA,
model, play and sample files). Nothing is parsed here; ``spec.source`` parses what this returns.
"""

from __future__ import annotations

import os
import stat
from pathlib import Path
from typing import BinaryIO

from gisynth import limits
from gisynth.errors import GisynthError, Location, SpecError


def read_input(path: Path | str, what: str = "spec file", error: type[GisynthError] = SpecError) -> str:
    """The text of an input file, or one ``error`` saying why not (missing, a folder, a FIFO or
    device, over ``limits.MAX_INPUT_BYTES``, unreadable, not UTF-8 with the line and column of the bad
    byte).

    Whatever the file is, at most the limit plus one byte is read, and nothing blocks: the file
    is opened without waiting (a FIFO with no writer) and the open descriptor is checked to be a
    regular file before anything is read. A UTF-8 byte-order mark is dropped.
    """
    path = Path(path)
    limit = limits.MAX_INPUT_BYTES
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0))
    except FileNotFoundError:
        raise error("no such file", Location(path)) from None
    except IsADirectoryError:
        raise error(f"is a folder, not a {what}", Location(path)) from None
    except OSError as exc:
        raise error(f"cannot read: {exc.strerror or exc}", Location(path)) from None
    try:
        mode = os.fstat(fd).st_mode
        if stat.S_ISDIR(mode):
            raise error(f"is a folder, not a {what}", Location(path))
        if not stat.S_ISREG(mode):
            raise error(f"is not a regular file (a pipe, socket or device), so it is not read as a {what}",
                        Location(path), "save the input to a file first")
        chunks, size = [], 0
        while size <= limit:
            chunk = os.read(fd, min(1 << 20, limit + 1 - size))
            if not chunk:
                break
            chunks.append(chunk)
            size += len(chunk)
    except OSError as exc:
        raise error(f"cannot read: {exc.strerror or exc}", Location(path)) from None
    finally:
        os.close(fd)
    return _text(b"".join(chunks), path, what, error)


def read_stream(stream: BinaryIO, name: Path, what: str = "spec file", error: type[GisynthError] = SpecError) -> str:
    """``read_input`` for an open stream (stdin): at most the limit plus one byte is read."""
    try:
        data = stream.read(limits.MAX_INPUT_BYTES + 1)
    except OSError as exc:
        raise error(f"cannot read: {exc.strerror or exc}", Location(name)) from None
    return _text(data, name, what, error)


def _text(data: bytes, path: Path, what: str, error: type[GisynthError]) -> str:
    """The UTF-8 text of an input's bytes (a byte-order mark dropped), or the located error."""
    limit = limits.MAX_INPUT_BYTES
    if len(data) > limit:
        raise error(f"{what} is over the limit of {limit:,} bytes", Location(path))
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        column = exc.start - (data.rfind(b"\n", 0, exc.start) + 1) + 1
        raise error("not UTF-8 text", Location(path, line, column), f"byte 0x{data[exc.start]:02x}") from None
