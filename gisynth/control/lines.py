"""Lines of bounded length from a byte stream (stdin, or a TCP client's socket file).

A client that sends a line over the limit gets one error reply for it, and the controller never
holds more than the limit of it in memory: the rest of the line is read and dropped in chunks.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Protocol

_CHUNK = 65536


class LineReader(Protocol):
    def readline(self, size: int = -1, /) -> bytes: ...


def bounded_lines(stream: LineReader, limit: int) -> Iterator[bytes | None]:
    """Each line of ``stream`` without its line ending, or None for a line over ``limit`` bytes;
    ends at end of input (a last line without a newline counts)."""
    while True:
        line = stream.readline(limit + 1)
        if not line:
            return
        if len(line) > limit and not (len(line) == limit + 1 and line.endswith(b"\n")):
            while not line.endswith(b"\n"):
                line = stream.readline(_CHUNK)
                if not line:
                    break
            yield None
            continue
        yield line.rstrip(b"\r\n")
