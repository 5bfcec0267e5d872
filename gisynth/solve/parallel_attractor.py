"""The attractor's propagation on several threads: each layer's states split across them.

Stage: the arrays of ``solve.attractor._numba_attractor`` -> the same queue of states and where
each rank begins. Imported only when a large game is solved with more than one numba thread
(``numba.get_num_threads``, which ``NUMBA_NUM_THREADS`` sets), since it compiles with numba.

Each thread walks the predecessor lists of its slice of the layer and decrements the counters
it meets with an atomic fetch-and-add (an LLVM ``atomicrmw``, numba having none of its own):
exactly one thread sees a counter go from 1 to 0, and that one queues the state, through a
buffer of its own flushed to the shared tail by one more atomic add. A counter is read before
it is decremented, so that a won state (0) costs no atomic; two threads may still both pass
that read on a counter of 1, which then ends at -1 (hence signed counters). The states a layer
adds do not depend on the schedule, only their order in the queue does, and the ranks (the
layers) are what the solve keeps: they are identical to the sequential kernel's for any number
of threads. A large layer is put in state order (a parallel scan of a byte per state, as the
sequential kernel does), which also makes its order deterministic.
"""

from __future__ import annotations

from typing import Any

import numba
import numpy as np
from numba import prange, types
from numba.core import cgutils
from numba.extending import intrinsic

BUFFER = 1024  # states a thread collects before it takes room at the queue's tail


def _fetch_add_typing(typingctx: Any, array: Any, index: Any, value: Any) -> Any:
    """``array[index] += value`` as one atomic step, returning the value before it (the typing
    and code of the intrinsic ``_fetch_add``)."""
    if not isinstance(array, types.Array) or not isinstance(index, types.Integer):
        return None
    signature = array.dtype(array, index, array.dtype)

    def codegen(context: Any, builder: Any, sig: Any, args: Any) -> Any:
        kind = sig.args[0]
        pointer = cgutils.get_item_pointer(  # type: ignore[no-untyped-call]
            context, builder, kind, context.make_array(kind)(context, builder, args[0]), [args[1]])
        return builder.atomic_rmw("add", pointer, args[2], "monotonic")

    return signature, codegen


_fetch_add: Any = intrinsic(_fetch_add_typing)


@numba.njit(cache=True, nogil=True)
def _walk(rindptr: np.ndarray, items: np.ndarray, source: np.ndarray, enabled: np.ndarray, masked: bool,
          counter: np.ndarray, queue: np.ndarray, lo: int, hi: int, buffer: np.ndarray, tail: np.ndarray) -> None:
    # The predecessors of queue[lo:hi] whose counter this thread takes to 0, queued at tail[0].
    held = 0
    for head in range(lo, hi):
        v = queue[head]
        for k in range(rindptr[v], rindptr[v + 1]):
            if masked:
                e = items[k]
                if not enabled[e]:
                    continue
                u = source[e]
            else:
                u = items[k]
            if counter[u] > 0 and _fetch_add(counter, u, -1) == 1:
                buffer[held] = u
                held += 1
                if held == len(buffer):
                    at = _fetch_add(tail, 0, held)
                    queue[at:at + held] = buffer
                    held = 0
    at = _fetch_add(tail, 0, held)
    queue[at:at + held] = buffer[:held]


@numba.njit(cache=True, nogil=True, parallel=True)
def _sort_layer(queue: np.ndarray, lo: int, hi: int, fresh: np.ndarray, threads: int) -> None:
    # queue[lo:hi] in state order: mark, count the marks of each thread's range of states, write.
    for i in prange(lo, hi):
        fresh[queue[i]] = 1
    n = len(fresh)
    counts = np.zeros(threads + 1, dtype=np.int64)
    for t in prange(threads):
        count = 0
        for q in range(n * t // threads, n * (t + 1) // threads):
            count += fresh[q]
        counts[t + 1] = count
    offsets = np.cumsum(counts)
    for t in prange(threads):
        j = lo + offsets[t]
        for q in range(n * t // threads, n * (t + 1) // threads):
            if fresh[q]:
                fresh[q] = 0
                queue[j] = q
                j += 1


@numba.njit(cache=True, nogil=True, parallel=True)
def _split_layer(rindptr: np.ndarray, items: np.ndarray, source: np.ndarray, enabled: np.ndarray, masked: bool,
                 counter: np.ndarray, queue: np.ndarray, lo: int, hi: int, tail: np.ndarray, threads: int) -> None:
    # queue[lo:hi] in ``threads`` slices, one a thread, each with its own buffer.
    width = hi - lo
    for t in prange(threads):
        _walk(rindptr, items, source, enabled, masked, counter, queue, lo + width * t // threads,
              lo + width * (t + 1) // threads, np.empty(BUFFER, dtype=queue.dtype), tail)


@numba.njit(cache=True, nogil=True)
def propagate(rindptr: np.ndarray, items: np.ndarray, source: np.ndarray, enabled: np.ndarray, masked: bool,
              counter: np.ndarray, queue: np.ndarray, targets: int, tail: int, starts: np.ndarray,
              fresh: np.ndarray, sorted_layer: int, threads: int, serial_layer: int) -> tuple[int, np.ndarray, int]:
    """``solve.attractor._propagate_kernel`` on ``threads`` threads, with the same arguments and
    results (the queue's order within a small layer aside); a layer of fewer than
    ``serial_layer`` states is walked by one thread. The loop over the layers is serial code
    calling the parallel loops (in a ``parallel=True`` function, an array rebound in a loop, as
    ``starts`` is when it grows, was read stale past its second growth: out of bounds)."""
    n = len(counter)
    shared = np.full(1, tail, dtype=np.int64)
    buffer = np.empty(BUFFER, dtype=queue.dtype)
    lo, hi, levels = 0, targets, 1
    while lo < tail:
        if hi - lo < serial_layer:
            _walk(rindptr, items, source, enabled, masked, counter, queue, lo, hi, buffer, shared)
        else:
            _split_layer(rindptr, items, source, enabled, masked, counter, queue, lo, hi, shared, threads)
        tail = shared[0]
        if (tail - hi) * sorted_layer > n:
            _sort_layer(queue, hi, tail, fresh, threads)
        if levels == len(starts):
            grown = np.empty(2 * levels, dtype=starts.dtype)
            grown[:levels] = starts
            starts = grown
        starts[levels] = hi
        levels += 1
        lo, hi = hi, tail
    return tail, starts, levels
