"""The compiled game automaton G = P x A_s as read-only integer arrays (CSR), names in tables.

Stage: produced by ``game.product``, consumed by ``solve`` and ``learn``. A state id indexes
``components[q] = (agent state, environment state, turn, task state)``; ``turn`` is the paper's
c: 1 = the agent (player 1) moves, 0 = the environment (player 2). Edge e goes from
``source[e]`` to ``targets[e]`` labelled ``actions[e]`` (agent actions first, then the
environment's); ``switch[e]`` is the environment pair ``q2 * |Sigma2| + b`` of an environment
edge (-1 for the agent's), so a switching function over A2 is one boolean array (eq. extendsw).

Memory is the arrays alone: 16 bytes per state (components) + 8 (indptr), 12 bytes per edge
(targets, actions, switch), and, once a solver asks, 8 per edge for ``source`` and the reverse
CSR (int32 edge ids while there are fewer than 2^31 edges).

The hot loops of ``solve`` can run as numba kernels. ``jit`` and ``backend`` live here, with the
arrays they run on: numba is imported only when a kernel is first needed (so ``gisynth --help``
stays fast), compiled code is cached on disk, and ``GISYNTH_BACKEND=numpy`` (or a solver's
``backend="numpy"``) selects the vectorised numpy code instead.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from dataclasses import dataclass
from functools import cache, cached_property

import numpy as np

AGENT, ENVIRONMENT = 1, 0
BACKENDS = ("auto", "numba", "numpy")
AUTO_NUMBA_MIN_TRANSITIONS = 200_000  # below this, importing numba costs more than it saves


def _readonly(array: np.ndarray) -> np.ndarray:
    array.setflags(write=False)
    return array


@cache
def _numba_njit() -> Callable | None:
    try:
        import numba
    except ImportError:  # pragma: no cover - numba is a dependency, but stay usable without it
        return None
    return numba.njit(cache=True, nogil=True)


def numba_available() -> bool:
    """Whether numba kernels can be used here."""
    return _numba_njit() is not None


_compiled: dict[Callable, Callable] = {}


def jit(function: Callable) -> Callable:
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
    ``AUTO_NUMBA_MIN_TRANSITIONS`` transitions or numba is loaded already (a long-running
    process that solved one large game solves its small ones with the kernels too).

    >>> backend("numpy", 10**9)
    'numpy'
    """
    choice = requested or os.environ.get("GISYNTH_BACKEND", "auto").strip().lower() or "auto"
    if choice not in BACKENDS:
        raise ValueError(f"unknown backend {choice!r} (choose from {', '.join(BACKENDS)})")
    if choice == "auto":
        loaded = _numba_njit.cache_info().currsize > 0
        choice = "numba" if (n_transitions >= AUTO_NUMBA_MIN_TRANSITIONS or loaded) and numba_available() else "numpy"
    if choice == "numba" and not numba_available():
        raise ValueError("backend 'numba' was asked for but numba is not installed (pip install numba)")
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


@dataclass(frozen=True, eq=False)
class Game:
    """A turn-based reachability game; see the module docstring for the layout."""

    components: np.ndarray   # [n, 4] int32: agent, environment, turn, task
    indptr: np.ndarray       # [n + 1] int64
    targets: np.ndarray      # [m] int32
    actions: np.ndarray      # [m] int32
    switch: np.ndarray       # [m] int32
    initial: np.ndarray      # Q0, int32 state ids
    final: np.ndarray        # F, [n] bool
    agent_states: tuple[str, ...]
    environment_states: tuple[str, ...]
    task_states: tuple[str, ...]
    action_names: tuple[str, ...]
    n_agent_actions: int

    @property
    def n_states(self) -> int:
        return len(self.components)

    @property
    def n_transitions(self) -> int:
        return len(self.targets)

    @property
    def n_environment_actions(self) -> int:
        return len(self.action_names) - self.n_agent_actions

    @cached_property
    def turn(self) -> np.ndarray:
        """1 where the agent moves, 0 where the environment does."""
        return _readonly(self.components[:, 2].copy())

    @cached_property
    def source(self) -> np.ndarray:
        """The source state of every edge."""
        return _readonly(np.repeat(np.arange(self.n_states, dtype=np.int32), np.diff(self.indptr)))

    @cached_property
    def reverse(self) -> tuple[np.ndarray, np.ndarray]:
        """Reverse CSR: (rindptr, edge ids stably sorted by target) for backward propagation."""
        rindptr, order = group_by(self.targets, self.n_states)
        return _readonly(rindptr), _readonly(order)

    def edges(self, q: int) -> range:
        """The edge ids leaving state ``q``."""
        return range(int(self.indptr[q]), int(self.indptr[q + 1]))

    def describe(self, q: int) -> dict[str, str | int]:
        """A state's components by name, for reports."""
        a, e, c, s = (int(x) for x in self.components[q])
        return {"agent": self.agent_states[a], "environment": self.environment_states[e],
                "turn": c, "task": self.task_states[s]}

    def label(self, q: int) -> str:
        """A one-line name such as ``(1, ad, 1, 14)``."""
        d = self.describe(q)
        return f"({d['agent']}, {d['environment']}, {d['turn']}, {d['task']})"

    def switch_mask(self, switched_on: np.ndarray) -> np.ndarray:
        """Edge mask of eq. (extendsw): agent edges always, environment edges where sw(q2, b) = 1."""
        mask = np.ones(self.n_transitions, dtype=bool)
        env = self.switch >= 0
        mask[env] = switched_on.reshape(-1)[self.switch[env]]
        return mask
