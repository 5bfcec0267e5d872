"""Deterministic semiautomata <Q, Sigma, T> as integer tables, built from a player's spec.

Stage: ``PlayerSpec`` -> ``Semiautomaton``. Determinism is checked here: two transitions from
the same state on the same action to different states are an error at the second one's line.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from gisynth import limits
from gisynth.arrays import readonly
from gisynth.automata.valuations import Valuations
from gisynth.errors import Location, SpecError
from gisynth.spec.expand import blocked_resources, expand_transitions, player_actions
from gisynth.spec.models import PlayerSpec
from gisynth.spec.source import SourceMap


@dataclass(frozen=True, eq=False)
class Semiautomaton:
    """States and actions are indices into the name tables; ``next[q, a] == -1`` means undefined.

    ``uses[(q, a)]`` and ``blocks[q]`` are the resources of the attribute form of the interaction.
    ``silent`` is the index of the silent action (a self-loop at every state) or ``None``.
    ``variables`` holds each state's values when the player is parametric (``vars``), else None.
    """

    states: tuple[str, ...]
    actions: tuple[str, ...]
    next: np.ndarray
    initial: np.ndarray
    silent: int | None
    uses: dict[tuple[int, int], frozenset[str]]
    blocks: tuple[frozenset[str], ...]
    variables: Valuations | None = None

    @property
    def n_states(self) -> int:
        return len(self.states)

    @property
    def n_transitions(self) -> int:
        return int((self.next >= 0).sum())

    def enabled(self, q: int) -> list[int]:
        """Gamma(q): the actions defined at state ``q``."""
        return [a for a in range(len(self.actions)) if self.next[q, a] >= 0]


def check_player_cells(n_states: int, n_actions: int, where: Location, hint: str) -> None:
    """Refuse a player whose dense table (states x actions) is over ``MAX_PLAYER_CELLS``, before it
    is taken: listed and parametric players alike."""
    if n_states * n_actions > limits.MAX_PLAYER_CELLS:
        raise SpecError(f"{n_states:,} states x {n_actions:,} actions is over the limit of "
                        f"{limits.MAX_PLAYER_CELLS:,} table cells", where, hint)


def build_semiautomaton(player: PlayerSpec, section: str, source: SourceMap) -> Semiautomaton:
    """Build the integer tables of ``player`` (``section`` is ``agent`` or ``environment``)."""
    states = tuple(player.states)
    index = {q: i for i, q in enumerate(states)}
    actions = tuple(player_actions(player, section))
    action_index = {a: i for i, a in enumerate(actions)}
    check_player_cells(len(states), len(actions), source.locate((section,)),
                       "use fewer action names: adjacency and moves name each move by its target")
    table = np.full((len(states), len(actions)), -1, dtype=np.int32)
    uses: dict[tuple[int, int], frozenset[str]] = {}
    origin: dict[tuple[int, int], tuple[str | int, ...]] = {}
    for t in expand_transitions(player, section):
        q, a, r = index[t.source], action_index[t.action], index[t.target]
        if table[q, a] >= 0:
            raise _defined_twice(table, states, actions, (q, a, r), source.locate(t.loc), source.locate(origin[(q, a)]))
        table[q, a] = r
        origin[(q, a)] = t.loc
        if t.uses:
            uses[(q, a)] = frozenset(t.uses)
    if player.moves == "complete" and len(states) > 1:
        # every state to every other, named by the state entered: n(n-1) cells at once, after the
        # other forms (as the spec lists them), a cell they define already being the same error
        sources, targets = np.nonzero(~np.eye(len(states), dtype=bool))
        columns = np.array([action_index[q] for q in states])[targets]
        taken = np.flatnonzero(table[sources, columns] >= 0)
        if len(taken):
            q, a, r = int(sources[taken[0]]), int(columns[taken[0]]), int(targets[taken[0]])
            raise _defined_twice(table, states, actions, (q, a, r), source.locate((section, "moves")),
                                 source.locate(origin[(q, a)]))
        table[sources, columns] = targets
    silent = None
    if player.silent is not None:
        silent = action_index[player.silent]
        table[:, silent] = np.arange(len(states), dtype=np.int32)
    initial = (np.arange(len(states)) if player.initial == "all"
               else np.array([index[q] for q in player.initial]))
    held = blocked_resources(player)
    blocks = tuple(held.get(q, frozenset()) for q in states)
    return Semiautomaton(states, actions, readonly(table), readonly(initial.astype(np.int32)), silent, uses, blocks)


def _defined_twice(table: np.ndarray, states: tuple[str, ...], actions: tuple[str, ...], move: tuple[int, int, int],
                   where: Location, previous: Location) -> SpecError:
    """The error for a move (state, action, target) whose cell another move defined first."""
    q, a, r = move
    if table[q, a] == r:
        message = f"duplicate transition {states[q]} --{actions[a]}--> {states[r]}"
    else:
        message = f"nondeterministic: {states[q]} --{actions[a]}--> goes to both {states[table[q, a]]!r} and {states[r]!r}"
    return SpecError(message, where, f"first defined at {previous}")


def observable_alphabet(env: Semiautomaton, declared: Sequence[str] | None) -> tuple[list[int], list[str]]:
    """The environment's non-silent actions that a learner may see (those in ``declared``, all
    if None), and the names of the actions it really takes outside ``declared``."""
    observable = [b for b in range(len(env.actions)) if b != env.silent]
    alphabet = [b for b in observable if declared is None or env.actions[b] in declared]
    undeclared = [env.actions[b] for b in observable if b not in alphabet and (env.next[:, b] >= 0).any()]
    return alphabet, undeclared
