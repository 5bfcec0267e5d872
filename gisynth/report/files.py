"""Atomic file output: a report or model is either fully written or not at all."""

from __future__ import annotations

import os
import sys
import tempfile
from pathlib import Path

from gisynth.errors import GisynthError, Location


def write_atomic(path: Path | str, data: str | bytes) -> None:
    """Write ``data`` to ``path`` through a temporary file and a rename; ``-`` means stdout.

    A crash or Ctrl-C midway leaves any earlier file at ``path`` untouched. A path that cannot
    be written (no such folder, no permission, a full disk) is a ``GisynthError`` naming it.
    """
    if str(path) == "-":
        if isinstance(data, bytes):
            sys.stdout.buffer.write(data)
        else:
            sys.stdout.write(data)
        sys.stdout.flush()
        return
    path = Path(path)
    payload = data.encode("utf-8") if isinstance(data, str) else data
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent or Path("."))
    except OSError as error:
        raise GisynthError(f"cannot write: {error.strerror or error}", Location(path)) from None
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(payload)
            handle.flush()
            os.fsync(handle.fileno())
        os.replace(tmp, path)
    except OSError as error:
        Path(tmp).unlink(missing_ok=True)
        raise GisynthError(f"cannot write: {error.strerror or error}", Location(path)) from None
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
