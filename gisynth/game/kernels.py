"""Optional compiled kernels: numba when it is installed and pays off, numpy otherwise.

numba is imported only when a kernel is first needed (so ``gisynth --help`` stays fast),
compiled code is cached on disk, and ``GISYNTH_BACKEND=numpy`` (or a solver's
``backend="numpy"``) selects the vectorised numpy code instead. Kernels are written as plain
Python loops over arrays, so without numba they still run (slowly) as they are.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from functools import cache
from typing import Any

import numpy as np

from gisynth.errors import install_hint

BACKENDS = ("auto", "numba", "numpy")
AUTO_NUMBA_MIN_TRANSITIONS = 200_000  # below this, importing numba costs more than it saves


@cache
def _numba_njit() -> Callable[[Callable[..., Any]], Callable[..., Any]] | None:
    try:
        import numba
    except ImportError:  # pragma: no cover - numba is a dependency, but stay usable without it
        return None
    return numba.njit(cache=True, nogil=True)


def numba_available() -> bool:
    """Whether numba kernels can be used here."""
    return _numba_njit() is not None


_compiled: dict[Callable[..., Any], Callable[..., Any]] = {}


def jit(function: Callable[..., Any]) -> Callable[..., Any]:
    """``function`` compiled by numba (cached on disk and per process); the function itself
    when numba is missing, so a kernel written as plain Python loops always runs."""
    kernel = _compiled.get(function)
    if kernel is None:
        njit = _numba_njit()
        kernel = _compiled[function] = function if njit is None else njit(function)
    return kernel


def backend(requested: str | None, n_transitions: int) -> str:
    """Resolve a solver backend: ``numba`` or ``numpy``.

    ``requested`` (a solver's ``backend`` argument) wins, then the ``GISYNTH_BACKEND``
    environment variable, then ``auto``: numba when it is installed and the game has at least
    ``AUTO_NUMBA_MIN_TRANSITIONS`` transitions. The choice depends on the game alone, never on
    what the process ran before: the backends break ties between winning moves differently, and
    the same spec must give the same strategy wherever it is solved.

    >>> backend("numpy", 10**9)
    'numpy'
    """
    choice = requested or os.environ.get("GISYNTH_BACKEND", "auto").strip().lower() or "auto"
    if choice not in BACKENDS:
        raise ValueError(f"unknown backend {choice!r} (choose from {', '.join(BACKENDS)})")
    if choice == "auto":
        choice = "numba" if n_transitions >= AUTO_NUMBA_MIN_TRANSITIONS and numba_available() else "numpy"
    if choice == "numba" and not numba_available():
        raise ValueError(f"backend 'numba' was asked for but numba is not installed ({install_hint('fast')})")
    return choice


def _count_sort_kernel(keys: np.ndarray, n_keys: int, indptr: np.ndarray, order: np.ndarray) -> None:
    # Stable counting sort: indptr[k] .. indptr[k + 1] will hold the positions i with keys[i] == k.
    for i in range(len(keys)):
        indptr[keys[i] + 1] += 1
    for k in range(n_keys):
        indptr[k + 1] += indptr[k]
    fill = indptr[:-1].copy()
    for i in range(len(keys)):
        k = keys[i]
        order[fill[k]] = i
        fill[k] += 1


def group_by(keys: np.ndarray, n_keys: int, kernel: str | None = None) -> tuple[np.ndarray, np.ndarray]:
    """CSR grouping of positions by key: (indptr [n_keys + 1] int64, positions stably sorted by
    key), in O(len + n_keys) with numba, by a stable argsort otherwise.

    >>> indptr, order = group_by(np.array([2, 0, 2, 1]), 3, kernel="numpy")
    >>> indptr.tolist(), order.tolist()
    ([0, 1, 2, 4], [1, 3, 0, 2])
    """
    dtype = np.int32 if len(keys) < 2**31 else np.int64
    indptr = np.zeros(n_keys + 1, dtype=np.int64)
    if backend(kernel, len(keys)) == "numba":
        order = np.empty(len(keys), dtype=dtype)
        jit(_count_sort_kernel)(keys, n_keys, indptr, order)
        return indptr, order
    np.cumsum(np.bincount(keys, minlength=n_keys), out=indptr[1:])
    return indptr, np.argsort(keys, kind="stable").astype(dtype)


def _predecessors_kernel(indptr: np.ndarray, targets: np.ndarray, rindptr: np.ndarray, preds: np.ndarray) -> None:
    # Count edges into each state, prefix-sum, then fill in edge order (sources ascending, so each
    # row keeps the order of the edge ids) using rindptr[t] as t's cursor and shifting it back.
    n = len(rindptr) - 1
    for e in range(len(targets)):
        rindptr[targets[e] + 1] += 1
    for t in range(n):
        rindptr[t + 1] += rindptr[t]
    for q in range(n):
        for e in range(indptr[q], indptr[q + 1]):
            t = targets[e]
            preds[rindptr[t]] = q
            rindptr[t] += 1
    for t in range(n, 0, -1):
        rindptr[t] = rindptr[t - 1]
    rindptr[0] = 0


def predecessor_lists(indptr: np.ndarray, targets: np.ndarray, kernel: str | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Reverse CSR by state: (rindptr [n + 1], the source state of every edge into each state,
    in edge-id order), int32 while the sizes fit. Unlike ``group_by`` on targets it holds state
    ids, not edge ids, so a backward pass reads one array instead of two at random.

    >>> rindptr, preds = predecessor_lists(np.array([0, 2, 3, 3]), np.array([1, 2, 1]), kernel="numpy")
    >>> rindptr.tolist(), preds.tolist()
    ([0, 0, 2, 3], [0, 1, 0])
    """
    n = len(indptr) - 1
    m = len(targets)
    index = np.int32 if m < 2**31 else np.int64
    state = np.int32 if n < 2**31 else np.int64
    if backend(kernel, m) == "numba":
        rindptr = np.zeros(n + 1, dtype=index)
        preds = np.empty(m, dtype=state)
        jit(_predecessors_kernel)(indptr, targets, rindptr, preds)
        return rindptr, preds
    rindptr = np.zeros(n + 1, dtype=index)
    np.cumsum(np.bincount(targets, minlength=n), out=rindptr[1:])
    source = np.repeat(np.arange(n, dtype=state), np.diff(indptr))
    return rindptr, source[np.argsort(targets, kind="stable")]
