"""Acceptance conditions of task automata: which runs of A_s the agent wins.

Stage: built by the task builders (``automata.task``, ``automata.objective_tasks``,
``automata.hoa_task``), carried by ``TaskAutomaton.acceptance``, lifted to game states by
``solve.objective``. A condition is a function of the task state only: a game state carries the
task state after the last move, so along a play the task run is seen with repetitions
(stuttering), which changes neither which states occur nor which occur infinitely often. Hence
the compiled ``Game`` needs nothing new; the objective sits beside it.

* ``reach``: the play ends well once a final task state is entered (the paper's objective;
  ``marks`` = F_s, the game's own ``final`` also says it).
* ``safety``: ``marks`` are the unsafe task states, never to be entered.
* ``buchi``: ``marks`` are visited infinitely often (a generalized Büchi condition is made one
  through a counter by ``degeneralize``).
* ``cobuchi``: ``marks`` are where the play eventually stays forever.
* ``parity``: ``priority`` per task state, max-parity, the agent wins when the highest priority
  seen infinitely often is even (PGSolver's and oink's convention, the agent being Even).
* ``gr1``: ``marks`` (the guarantee) are visited infinitely often unless some assumption holds
  only finitely often; ``assume`` holds, per assumption, the environment states where it holds
  (the one condition not over task states: the task reads the agent only; ``solve.gr1``).
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import numpy as np

from gisynth.arrays import readonly

KINDS = ("reach", "safety", "buchi", "cobuchi", "parity", "gr1")
INFINITE = ("buchi", "cobuchi", "parity", "gr1")


@dataclass(frozen=True, eq=False)
class Acceptance:
    """One winning condition over task states (module docstring)."""

    kind: str
    marks: np.ndarray                 # [n_task] bool; what they mean depends on ``kind``
    priority: np.ndarray | None = None  # [n_task] int32, parity only
    assume: tuple[np.ndarray, ...] = ()  # gr1 only: [n_environment] bool per assumption

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise ValueError(f"unknown acceptance kind {self.kind!r} (choose from {', '.join(KINDS)})")
        readonly(np.asarray(self.marks))
        if self.kind == "parity" and self.priority is None:
            raise ValueError("a parity condition needs priorities")

    @property
    def infinite(self) -> bool:
        """Whether plays are infinite (a winning play is a lasso) rather than ending in F."""
        return self.kind in INFINITE

    def hopeful(self) -> np.ndarray:
        """The task states a winning run must see (reach, Büchi, co-Büchi: the marks; safety:
        the safe states; parity: the even priorities): none reachable, the task is hopeless."""
        if self.kind == "safety":
            return ~np.asarray(self.marks)
        if self.kind == "parity":
            assert self.priority is not None
            even: np.ndarray = self.priority % 2 == 0
            return even
        return np.asarray(self.marks)

    def priorities(self) -> np.ndarray:
        """The same condition as max-even priorities per task state (safety and reach have no
        such reading without absorbing states; ``report.pgsolver`` encodes those)."""
        if self.kind == "parity":
            assert self.priority is not None
            return self.priority
        if self.kind == "buchi":
            return np.where(self.marks, 2, 1).astype(np.int32)
        if self.kind == "cobuchi":
            return np.where(self.marks, 0, 1).astype(np.int32)
        raise ValueError(f"a {self.kind} condition has no priorities of its own")


def degeneralize(table: np.ndarray, initial: np.ndarray, sets: list[np.ndarray],
                 names: tuple[str, ...]) -> tuple[np.ndarray, np.ndarray, np.ndarray, tuple[str, ...]]:
    """Generalized Büchi (visit each of ``sets`` infinitely often) as Büchi, through a counter.

    A state is (s, j): j < k waits for set j, j == k marks "a round was just completed" and
    waits for set 0 again. Entering a state of the awaited set moves the counter on, so a run
    passes the marked counter value k infinitely often exactly when it enters every set
    infinitely often. Only the pairs reachable from the initial states are built.

    Returns (next table, initial [rows, states], Büchi marks, state names).

    >>> t, i, m, n = degeneralize(np.array([[1], [0]]), np.array([[True, False]]),
    ...                           [np.array([True, False]), np.array([False, True])], ("a", "b"))
    >>> t.tolist(), m.tolist()
    ([[1], [0]], [False, True])
    """
    k = len(sets)
    members = np.stack(sets).astype(bool)  # [k, n]

    def step(s: int, j: int) -> tuple[int, int]:
        awaited = 0 if j == k else j
        return s, awaited + 1 if members[awaited, s] else awaited

    pairs: dict[tuple[int, int], int] = {}
    queue: deque[tuple[int, int]] = deque()

    def intern(pair: tuple[int, int]) -> int:
        if pair not in pairs:
            pairs[pair] = len(pairs)
            queue.append(pair)
        return pairs[pair]

    start_of = [[intern(step(int(s), 0)) for s in np.flatnonzero(row)] for row in initial]
    edges: list[list[int]] = []
    while queue:
        s, j = queue.popleft()
        edges.append([-1 if t < 0 else intern(step(int(t), j)) for t in table[s]])
    n = len(pairs)
    out_initial = np.zeros((initial.shape[0], n), dtype=bool)
    for r, starts in enumerate(start_of):
        out_initial[r, starts] = True
    marks = np.zeros(n, dtype=bool)
    out_names = [""] * n
    for (s, j), i in pairs.items():
        marks[i] = j == k
        out_names[i] = f"{names[s]} #{j}" if k > 1 else f"{names[s]}{' ✓' if j == k else ''}"
    return np.array(edges, dtype=np.int32).reshape(n, table.shape[1]), out_initial, marks, tuple(out_names)
