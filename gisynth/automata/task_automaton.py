"""The task automaton type A_s = <Q_s, Sigma, T_s, I_s, F_s> as integer tables.

Stage: made by the task builders (``automata.task``, ``automata.objective_tasks``,
``automata.ltlf``, ``automata.hoa_task``), read by ``game.product``. Its own module, below every
builder, so that the dispatcher and the builders import it one way.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gisynth import limits
from gisynth.automata.acceptance import Acceptance
from gisynth.errors import Location, SpecError


@dataclass(frozen=True, eq=False)
class TaskAutomaton:
    """``next[qs, symbol] == -1`` rejects; symbols index ``symbols`` (actions or agent states).
    ``acceptance`` is the winning condition over task states; None means reach ``final``.
    ``lost`` marks the task states whose play is lost whatever follows, dead ends included
    (``avoid``'s "violated"); None: none. For ``visit_all``, ``parts`` names the targets and
    ``visited[qs]`` is the bitmask of those task state qs has visited (what a repair that drops
    targets relaxes); None for other tasks (``visit_in_order``'s states cannot say which inner
    target was skipped)."""

    states: tuple[str, ...]
    symbols: tuple[str, ...]
    reads: str
    next: np.ndarray
    initial: np.ndarray
    final: np.ndarray
    acceptance: Acceptance | None = None
    lost: np.ndarray | None = None
    parts: tuple[str, ...] = ()
    visited: np.ndarray | None = None

    @property
    def n_states(self) -> int:
        return len(self.states)

    def condition(self) -> Acceptance:
        """The winning condition: ``acceptance``, or reach ``final``."""
        return self.acceptance or Acceptance("reach", self.final)


def check_table_size(n_states: int, n_symbols: int, where: Location) -> None:
    """Refuse a task table over ``MAX_TASK_CELLS`` before it is allocated."""
    if n_states * n_symbols > limits.MAX_TASK_CELLS:
        raise SpecError(f"a task of {n_states:,} states over {n_symbols:,} symbols is over the limit of "
                        f"{limits.MAX_TASK_CELLS:,} task table cells", where)
