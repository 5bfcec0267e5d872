"""Compile the game automaton G = (A1 ∘ A2) x A_s (Defs. "Turn-based product", "Game automaton").

Stage: the built automata -> ``Game``. Only the part reachable from Q0 is built, breadth first,
one whole BFS layer at a time with numpy: each player's enabled moves are a small CSR table over
its own states, so a layer expands into exactly its (state, move) pairs, which are then filtered
by the interaction (U1, U2) and stepped through the task automaton, all vectorised. No step costs
Python per state or per transition, and there is no sort:

* State ids follow discovery order and each layer's new states get consecutive ids, so the next
  frontier is an id range and the edges, generated in (frontier order, action order), are
  already in CSR order.
* Product states are keyed ``((q1 * |Q2| + q2) * |Qs| + qs) * 2 + c``. While the product space
  is at most ``DENSE_MAX_SPACE`` keys the key -> id map is one int32 array, allocated zeroed
  (untouched pages cost no memory); beyond that it is an open-addressing hash table of the
  reachable keys only, probed in vectorised rounds, so a huge sparse space costs memory in
  proportion to what is reached.
* ``max_states`` is checked as each layer's new states are counted, before their edges are
  stored or the next layer is expanded.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gisynth.arrays import csr_positions, readonly
from gisynth.automata.interaction import Interaction, _Blocking
from gisynth.automata.semiautomaton import Semiautomaton
from gisynth.automata.task import TaskAutomaton
from gisynth.errors import CompileError
from gisynth.game.compiled import AGENT, ENVIRONMENT, Game

DEFAULT_MAX_STATES = 20_000_000
DENSE_MAX_SPACE = 1 << 26       # a dense id map of at most 256 MiB (int32 per key of the space)
MAX_PRODUCT_SPACE = 1 << 62     # keys are int64


class _DenseIds:
    """Key -> id over the whole product space: ``slot[key] = id + 1`` (0 = not seen)."""

    def __init__(self, space: int):
        self.slot = np.zeros(space, dtype=np.int32)  # calloc: pages are mapped when first written

    def find(self, keys: np.ndarray) -> np.ndarray:
        return self.slot[keys].astype(np.int64) - 1

    def distinct(self, keys: np.ndarray) -> np.ndarray:
        """The distinct ``keys`` (all unseen) in order of first occurrence, without sorting."""
        # Every occurrence writes its -(position + 1); exactly one occurrence of each key finds
        # its own position afterwards, whichever write won. Writing in reverse makes it the first
        # occurrence when the last write wins, as numpy does.
        positions = np.arange(1, len(keys) + 1, dtype=np.int32)
        self.slot[keys[::-1]] = -positions[::-1]
        return keys[self.slot[keys] == -positions]

    def add(self, keys: np.ndarray, first_id: int) -> None:
        self.slot[keys] = np.arange(first_id + 1, first_id + 1 + len(keys), dtype=np.int32)


class _HashIds:
    """Key -> id for the reachable keys only: open addressing with linear probing, load <= 1/2.

    Probing is vectorised: each round moves every unresolved key one slot on, so the number of
    rounds is the longest probe sequence, short at this load.
    """

    _EMPTY = -1

    def __init__(self, bits: int = 16):
        self._allocate(bits)
        self.count = 0

    def _allocate(self, bits: int) -> None:
        self.bits = bits
        self.mask = (1 << bits) - 1
        self.keys = np.full(1 << bits, self._EMPTY, dtype=np.int64)
        self.ids = np.zeros(1 << bits, dtype=np.int32)

    def _home(self, keys: np.ndarray) -> np.ndarray:
        # Fibonacci hashing: the top bits of key * 2^64 / phi.
        mixed = keys.astype(np.uint64) * np.uint64(0x9E3779B97F4A7C15)
        return (mixed >> np.uint64(64 - self.bits)).astype(np.int64)

    def find(self, keys: np.ndarray) -> np.ndarray:
        out = np.full(len(keys), -1, dtype=np.int64)
        slot = self._home(keys)
        pending = np.arange(len(keys))
        while len(pending):
            stored = self.keys[slot[pending]]
            hit = stored == keys[pending]
            out[pending[hit]] = self.ids[slot[pending[hit]]]
            pending = pending[~hit & (stored != self._EMPTY)]
            slot[pending] = (slot[pending] + 1) & self.mask
        return out

    def distinct(self, keys: np.ndarray) -> np.ndarray:
        first = np.unique(keys, return_index=True)[1]
        return keys[np.sort(first)]

    def _insert(self, keys: np.ndarray, ids: np.ndarray) -> None:
        slot = self._home(keys)
        pending = np.arange(len(keys))
        while len(pending):  # keys are distinct and absent: each round settles every free slot
            s = slot[pending]
            free = self.keys[s] == self._EMPTY
            claim = pending[free]
            self.keys[s[free]] = keys[claim]
            won = self.keys[slot[claim]] == keys[claim]
            self.ids[slot[claim[won]]] = ids[claim[won]]
            pending = np.concatenate([claim[~won], pending[~free]])
            slot[pending] = (slot[pending] + 1) & self.mask

    def add(self, keys: np.ndarray, first_id: int) -> None:
        if 2 * (self.count + len(keys)) > len(self.keys):
            old_keys, old_ids = self.keys, self.ids
            used = old_keys != self._EMPTY
            bits = self.bits
            while 2 * (self.count + len(keys)) > (1 << bits):
                bits += 1
            self._allocate(bits)
            self._insert(old_keys[used], old_ids[used])
        self._insert(keys, np.arange(first_id, first_id + len(keys), dtype=np.int32))
        self.count += len(keys)


@dataclass(frozen=True, eq=False)
class _Moves:
    """One player's enabled moves as CSR over its states, with what the interaction needs."""

    indptr: np.ndarray      # [n + 1] int64
    action: np.ndarray      # [k] int64, in the player's alphabet, ascending within a state
    target: np.ndarray      # [k] int64
    uses: np.ndarray        # [k, words] uint64: resources each move uses
    blocking: _Blocking

    @classmethod
    def of(cls, player: Semiautomaton, blocking: _Blocking, projection: np.ndarray | None = None) -> _Moves:
        state, action = np.nonzero(player.next >= 0)  # row-major: by state, then action
        indptr = np.zeros(player.n_states + 1, dtype=np.int64)
        np.cumsum(np.bincount(state, minlength=player.n_states), out=indptr[1:])
        physical = state if projection is None else projection[state]
        return cls(indptr, action.astype(np.int64), player.next[state, action].astype(np.int64),
                   np.ascontiguousarray(blocking.uses[physical, action]), blocking)

    def expand(self, own: np.ndarray, other: np.ndarray,
               own_physical: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """(position in the frontier, move index) of every move not blocked by the other player,
        in frontier order, then action order. The interaction reads ``own_physical`` (default
        ``own``) and ``other``: the states it is written over."""
        degree = self.indptr[own + 1] - self.indptr[own]
        pos = np.repeat(np.arange(len(own), dtype=np.int64), degree)
        move = csr_positions(self.indptr, own)
        if self.blocking.blocks_anything:
            mover = own if own_physical is None else own_physical
            blocked = self.blocking.blocked_moves(mover[pos], other[pos], self.action[move], self.uses[move])
            if blocked.any():
                keep = ~blocked
                pos, move = pos[keep], move[keep]
        return pos, move


def _initial_keys(agent: Semiautomaton, env: Semiautomaton, task: TaskAutomaton) -> np.ndarray:
    """Q0 = {(q1, q2, 1, qs) | q1 in I1, q2 in I2, qs in I_s(q1)} as rows, in that nested order."""
    starts = task.initial[agent.initial]  # [|I1|, |Qs|]
    i, j, qs = np.nonzero(np.broadcast_to(starts[:, None, :], (len(agent.initial), len(env.initial), task.n_states)))
    q1 = agent.initial[i].astype(np.int64)
    q2 = env.initial[j].astype(np.int64)
    return np.stack([q1, q2, np.full(len(q1), AGENT, dtype=np.int64), qs.astype(np.int64)], axis=1)


def compile_game(agent: Semiautomaton, env: Semiautomaton, interaction: Interaction, task: TaskAutomaton,
                 max_states: int = DEFAULT_MAX_STATES, environment_projection: np.ndarray | None = None) -> Game:
    """Build the reachable game automaton.

    ``environment_projection[q2]`` is the physical environment state that state q2 of ``env``
    stands for, when ``env`` is not the one ``interaction`` was built over (a learner's
    hypothesis, a true adversary with a rule): the interaction is then evaluated on
    (agent state, physical environment state, action), whatever its form.

    Raises
    ------
    CompileError
        When Q0 is empty, when more than ``max_states`` states are reachable (checked as each
        layer is found, before its transitions are stored), or when the product space does not
        fit int64 keys.
    """
    n1, n2, ns = agent.n_states, env.n_states, task.n_states
    m1, m2 = len(agent.actions), len(env.actions)
    space = n1 * n2 * ns * 2
    if space > MAX_PRODUCT_SPACE:
        raise CompileError(f"the product space has {space:,} states (|Q1|={n1}, |Q2|={n2}, |Qs|={ns}), "
                           f"more than the 2^62 this compiler can key")
    # |Q0| is counted before Q0 is built: I1 x I2 x I_s can be far larger than the file.
    n_start = int(task.initial[np.unique(agent.initial)].sum()) * len(np.unique(env.initial))
    if n_start > max_states:
        raise CompileError(f"Q0 alone has {n_start:,} states, over --max-states {max_states:,}",
                           hint="raise --max-states, or shrink the spec")
    start = _initial_keys(agent, env, task)
    if len(start) == 0:
        raise CompileError("no initial state: Q0 = I1 x I2 x I_s is empty")
    ids: _DenseIds | _HashIds = _DenseIds(space) if space <= DENSE_MAX_SPACE else _HashIds()
    keys = ids.distinct(((start[:, 0] * n2 + start[:, 1]) * ns + start[:, 3]) * 2 + AGENT)
    ids.add(keys, 0)
    n_found = len(keys)
    projection = None if environment_projection is None else np.asarray(environment_projection, dtype=np.int64)
    moves = {AGENT: _Moves.of(agent, interaction.agent),
             ENVIRONMENT: _Moves.of(env, interaction.environment, projection)}
    reads_states = task.reads == "states"
    state_keys, counts, targets, actions, switches = [keys], [], [], [], []
    frontier = keys
    while len(frontier):
        # Layers alternate turns (every move passes the turn), but nothing here relies on it.
        c = frontier % 2
        rest = frontier // 2
        qs, rest = rest % ns, rest // ns
        q2, q1 = rest % n2, rest // n2
        layer_pos, layer_dst, layer_act, layer_sw = [], [], [], []
        for turn in (AGENT, ENVIRONMENT):
            who = np.flatnonzero(c == turn) if c.min() != c.max() else (np.arange(len(c)) if c[0] == turn else None)
            if who is None or len(who) == 0:
                continue
            a1, a2, at = q1[who], q2[who], qs[who]
            if turn == AGENT:
                pos, move = moves[AGENT].expand(a1, a2 if projection is None else projection[a2])
                act = moves[AGENT].action[move]
                t1, t2 = moves[AGENT].target[move], a2[pos]
                symbol = t1 if reads_states else act
                tq = task.next[at[pos], symbol].astype(np.int64)
                sw = np.full(len(pos), -1, dtype=np.int64)
            else:
                pos, move = moves[ENVIRONMENT].expand(a2, a1, None if projection is None else projection[a2])
                act = moves[ENVIRONMENT].action[move]
                t1, t2 = a1[pos], moves[ENVIRONMENT].target[move]
                # Reading agent states, the task does not move when the environment does.
                tq = at[pos] if reads_states else task.next[at[pos], m1 + act].astype(np.int64)
                sw = a2[pos] * m2 + act
                act = act + m1
            ok = tq >= 0
            if not ok.all():
                pos, act, t1, t2, tq, sw = pos[ok], act[ok], t1[ok], t2[ok], tq[ok], sw[ok]
            layer_pos.append(who[pos])
            layer_dst.append(((t1 * n2 + t2) * ns + tq) * 2 + (1 - turn))
            layer_act.append(act)
            layer_sw.append(sw)
        if len(layer_pos) == 2:  # mixed turns: restore (frontier order, action order)
            order = np.argsort(np.concatenate(layer_pos), kind="stable")
            pos = np.concatenate(layer_pos)[order]
            dst, act, sw = (np.concatenate(x)[order] for x in (layer_dst, layer_act, layer_sw))
        elif layer_pos:
            pos, dst, act, sw = layer_pos[0], layer_dst[0], layer_act[0], layer_sw[0]
        else:
            pos = dst = act = sw = np.empty(0, dtype=np.int64)
        found = ids.find(dst)
        unseen = found < 0
        new = ids.distinct(dst[unseen]) if unseen.any() else dst[:0]
        if n_found + len(new) > max_states:
            raise CompileError(f"the game has more than {max_states:,} reachable states",
                               hint="raise --max-states, or shrink the spec")
        if len(new):
            ids.add(new, n_found)
            found[unseen] = ids.find(dst[unseen])
            n_found += len(new)
            state_keys.append(new)
        counts.append(np.bincount(pos, minlength=len(frontier)))
        targets.append(found.astype(np.int32))
        actions.append(act.astype(np.int32))
        switches.append(sw.astype(np.int32))
        frontier = new
    del ids
    all_keys = np.concatenate(state_keys)
    indptr = np.zeros(n_found + 1, dtype=np.int64)
    np.cumsum(np.concatenate(counts), out=indptr[1:])
    c = all_keys % 2
    rest = all_keys // 2
    qs, rest = rest % ns, rest // ns
    components = np.stack([rest // n2, rest % n2, c, qs], axis=1).astype(np.int32)
    final = (c == ENVIRONMENT) & task.final[qs]
    return Game(
        components=readonly(components),
        indptr=readonly(indptr),
        targets=readonly(np.concatenate(targets)),
        actions=readonly(np.concatenate(actions)),
        switch=readonly(np.concatenate(switches)),
        initial=readonly(np.arange(len(keys), dtype=np.int32)),
        final=readonly(final),
        agent_states=agent.states,
        environment_states=env.states,
        task_states=task.states,
        action_names=agent.actions + env.actions,
        n_agent_actions=m1,
    )
