"""The environment's winning strategy against GR(1): a memory of the assumption it heads for next.

Stage: ``Game`` + the GR(1) ``Acceptance`` (+ edge mask, dead-end rule) -> ``Memory`` (the game
beside the environment's memory) and the environment's region and memoryless strategy on it,
for ``solve.counter``. The environment wins a play that sees the guarantee J only finitely often
while it sees every assumption A_0 .. A_{m-1} infinitely often. It cannot do that without memory
(it must know which assumption it owes next), so, as slugs's counter-strategy does, its strategy
reads a counter i: the assumption it heads for. The counter is no choice of the environment's: it
moves on (i -> i + 1 mod m) on each move out of a state of A_i, so every assumption is seen
infinitely often exactly when the counter wraps infinitely often.

On the product of the game and the counter (state q with counter i is ``q * m + i``; m = 1 and
m = 0 need no counter, the game is its own product) the environment's objective is one Rabin
pair, "the wrap infinitely often, J finitely often", which is the max-parity condition with
priority 2 at J, 1 at a wrap (a state of A_{m-1} with counter m - 1; with no assumption, every
state) and 0 elsewhere, the agent being Even. Zielonka's recursion (``solve.parity``) solves it
after the dead ends are settled as for every infinite objective, and its strategy for the
environment is memoryless on the product: that is the counter-strategy, with the counter as its
memory. The counter does not change who wins (the objective ignores any prefix), so the
environment wins (q, i) for every i exactly when the agent's GR(1) solver loses q; the tests
check it. A play from an initial state starts with counter 0.

The product's task component is the task state beside the counter (``"t [assume i]"``), so
every consumer of a ``Game`` (the controller tables, the spoiling plays) reads the memory as it
reads the task state; ``state_of`` and ``edge_of`` lead back to the game's own states and edges.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from gisynth.arrays import csr_positions, readonly
from gisynth.automata.acceptance import Acceptance
from gisynth.game.compiled import ENVIRONMENT, Game
from gisynth.game.packed import PackedStates
from gisynth.solve.attractor import DeadEnds
from gisynth.solve.objective import assumptions_on_states, on_states, settle_dead_ends
from gisynth.solve.parity import zielonka
from gisynth.solve.subgame import Subgame


@dataclass(frozen=True, eq=False)
class Memory:
    """The game beside the environment's counter (module docstring): ``game`` the product,
    ``size`` the counter's values, ``state_of[p]`` / ``edge_of[f]`` the game's state and edge
    under product state p / edge f (None with ``size`` 1: the game is its own product)."""

    game: Game
    size: int = 1
    state_of: np.ndarray | None = None
    edge_of: np.ndarray | None = None

    def lift(self, values: np.ndarray) -> np.ndarray:
        """A per-state array of the game on the product's states."""
        lifted: np.ndarray = np.asarray(values) if self.state_of is None else np.asarray(values)[self.state_of]
        return lifted

    def lift_edges(self, values: np.ndarray) -> np.ndarray:
        """A per-edge array of the game on the product's edges."""
        lifted: np.ndarray = np.asarray(values) if self.edge_of is None else np.asarray(values)[self.edge_of]
        return lifted

    def states(self, product_states: np.ndarray) -> np.ndarray:
        """The game's states under product states."""
        return product_states if self.state_of is None else self.state_of[product_states]

    def edges(self, product_edges: np.ndarray) -> np.ndarray:
        """The game's edges under product edges."""
        return product_edges if self.edge_of is None else self.edge_of[product_edges]


def memory_game(game: Game, assumptions: list[np.ndarray]) -> Memory:
    """The product of ``game`` and the counter over ``assumptions`` (masks over game states)."""
    m = len(assumptions)
    if m <= 1:
        return Memory(game)
    n = game.n_states
    state_of = np.repeat(np.arange(n, dtype=np.int64), m)
    counter = np.tile(np.arange(m, dtype=np.int64), n)
    degree = np.diff(game.indptr)[state_of]
    indptr = np.concatenate([[0], np.cumsum(degree)])
    edge_of = csr_positions(np.asarray(game.indptr, dtype=np.int64), state_of)
    owed = np.repeat(counter, degree)
    seen = np.stack(assumptions)[owed, game.source[edge_of]]
    targets = game.targets[edge_of].astype(np.int64) * m + np.where(seen, (owed + 1) % m, owed)
    components = game.components[state_of].astype(np.int32)
    components[:, 3] = components[:, 3] * m + counter.astype(np.int32)
    names = tuple(f"{t} [assume {i}]" for t in game.task_states for i in range(m))
    lost = None if game.task_lost is None else np.repeat(np.asarray(game.task_lost), m)
    product = replace(game, components=PackedStates.of(components), indptr=readonly(indptr),
                      targets=readonly(targets.astype(np.int32 if len(targets) < 2**31 else np.int64)),
                      actions=readonly(game.actions[edge_of]), initial=readonly(game.initial.astype(np.int64) * m),
                      final=readonly(np.asarray(game.final)[state_of]), task_states=names, task_lost=lost)
    return Memory(product, m, readonly(state_of), readonly(edge_of))


def gr1_parity(game: Game, acceptance: Acceptance) -> tuple[Memory, np.ndarray]:
    """The product with the counter and its max-parity priorities, the agent Even (module
    docstring): 2 at the guarantee, 1 at a wrap, 0 elsewhere. Also what oink cross-checks."""
    assumptions = assumptions_on_states(game, acceptance)
    memory = memory_game(game, assumptions)
    product, m = memory.game, len(assumptions)
    guarantee = memory.lift(on_states(game, acceptance.marks))
    if m == 0:
        wrap = np.ones(product.n_states, dtype=bool)
    else:
        counter = np.arange(product.n_states) % memory.size
        wrap = (counter == memory.size - 1) & memory.lift(assumptions[-1])
    return memory, np.where(guarantee, 2, wrap.astype(np.int32)).astype(np.int32)


def gr1_counter(game: Game, acceptance: Acceptance, edge_mask: np.ndarray | None, dead_ends: DeadEnds,
                backend: str | None = None) -> tuple[Memory, np.ndarray, np.ndarray]:
    """The product with the counter, the environment's winning states on it and its strategy
    there (edge ids of the product, -1 elsewhere), by the parity reduction (module docstring)."""
    memory, priority = gr1_parity(game, acceptance)
    product = memory.game
    mask = None if edge_mask is None else memory.lift_edges(np.asarray(edge_mask, dtype=bool))
    sub = Subgame(product, mask, backend, track_degrees=False)
    agent = settle_dead_ends(sub, dead_ends)
    agent |= zielonka(sub, priority)
    winning = ~agent
    move = np.asarray(sub.strategy, dtype=np.int64).copy()
    move[~winning | (product.turn != ENVIRONMENT)] = -1
    return memory, winning, move
