"""Give the C heap's free pages back to the system once a large game is built.

Stage: called by the game's builders (``game.product``, ``game.build``). glibc raises its mmap
threshold to the size of each large block freed (up to 32 MiB), so a build's growing arrays and
per-chunk temporaries end up on the brk heap, where freed blocks stay resident until the top of
the heap is free: measured at 10^7 transitions, 24 MiB beyond the game's own arrays after one
build and 73 after a second in the same process, held through the solve that follows.
``malloc_trim(0)`` returns every free page of the heap (glibc 2.8 and later); where there is no
glibc this does nothing.
"""

from __future__ import annotations

import ctypes
from collections.abc import Callable
from functools import cache

TRIM_MIN_TRANSITIONS = 1 << 20  # below this the heap is a few MiB: trimming is not worth a call


@cache
def _malloc_trim() -> Callable[[int], int] | None:
    try:
        libc = ctypes.CDLL(None)
    except (OSError, TypeError):  # pragma: no cover - no C library to load by name (Windows)
        return None
    trim: Callable[[int], int] | None = getattr(libc, "malloc_trim", None)
    return trim


def release_free_heap(n_transitions: int) -> None:
    """Return the heap's free pages to the system after building a game of ``n_transitions``
    (only from ``TRIM_MIN_TRANSITIONS`` on)."""
    trim = _malloc_trim()
    if trim is not None and n_transitions >= TRIM_MIN_TRANSITIONS:
        trim(0)
