"""Compile the game automaton G = (A1 ∘ A2) x A_s (Defs. "Turn-based product", "Game automaton").

Stage: the built automata -> ``Game``. Only the part reachable from Q0 is built, breadth first,
one BFS layer at a time with numpy, in chunks of ``CHUNK_STATES`` states: each player's enabled moves are a small CSR table over
its own states, so a layer expands into exactly its (state, move) pairs, which are then filtered
by the interaction (U1, U2) and stepped through the task automaton, all vectorised. No step costs
Python per state or per transition, and there is no sort:

* State ids follow discovery order and each layer's new states get consecutive ids, so the next
  frontier is an id range and the edges, generated in (frontier order, action order), are
  already in CSR order: each array of the game is written once, front to back, into a
  ``Growable`` (no per-layer pieces concatenated at the end), and every temporary is the size of
  a chunk, so memory is reused instead of faulted in afresh for each layer.
* Product states are keyed ``((q1 * |Q2| + q2) * |Qs| + qs) * 2 + c``. While the product space
  is at most ``DENSE_MAX_SPACE`` keys the key -> id map is one int32 array, allocated zeroed
  (untouched pages cost no memory); beyond that it is an open-addressing hash table of the
  reachable keys only, probed in vectorised rounds, so a huge sparse space costs memory in
  proportion to what is reached.
* ``max_states`` is checked as each chunk's new states are counted, before their edges are
  stored or the next chunk is expanded.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gisynth.arrays import csr_positions, narrow_offsets, narrowest_int, readonly
from gisynth.automata.interaction import Interaction, _Blocking
from gisynth.automata.semiautomaton import Semiautomaton
from gisynth.automata.task_automaton import TaskAutomaton
from gisynth.errors import CompileError
from gisynth.game.compiled import AGENT, ENVIRONMENT, Game
from gisynth.game.growable import Growable
from gisynth.game.heap import release_free_heap
from gisynth.game.kernels import backend as resolve_backend
from gisynth.game.kernels import jit
from gisynth.game.packed import PackedStates
from gisynth.game.product_kernels import expand_chunk, number_keys
from gisynth.game.state_ids import DenseIds, HashIds

from gisynth.limits import DEFAULT_MAX_STATES as DEFAULT_MAX_STATES
DENSE_MAX_SPACE = 1 << 26       # a dense id map of at most 256 MiB (int32 per key of the space)
MAX_PRODUCT_SPACE = 1 << 62     # keys are int64
CHUNK_STATES = 1 << 15          # states expanded at once: temporaries of a few MiB, reused, not faulted in afresh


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


@dataclass(frozen=True, eq=False)
class _Product:
    """Product keys ``((q1 * |Q2| + q2) * |Qs| + qs) * 2 + c`` and the moves out of them."""

    n2: int
    ns: int
    m1: int
    moves: dict[int, _Moves]
    task: TaskAutomaton
    projection: np.ndarray | None

    def decode(self, keys: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(q1, q2, qs, c) of each key."""
        c = keys % 2
        rest = keys // 2
        qs, rest = rest % self.ns, rest // self.ns
        return rest // self.n2, rest % self.n2, qs, c

    def edges(self, q1: np.ndarray, q2: np.ndarray, qs: np.ndarray,
              c: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(position of the source, target key, action) of every move out of the
        decoded states, in (state order, action order)."""
        projection, task, n2, ns, m1 = self.projection, self.task, self.n2, self.ns, self.m1
        reads_states = task.reads == "states"
        parts = []
        for turn in (AGENT, ENVIRONMENT):
            # Layers alternate turns (every move passes the turn), but nothing here relies on it.
            who = np.flatnonzero(c == turn) if c.min() != c.max() else (np.arange(len(c)) if c[0] == turn else None)
            if who is None or len(who) == 0:
                continue
            a1, a2, at = q1[who], q2[who], qs[who]
            moves = self.moves[turn]
            if turn == AGENT:
                pos, move = moves.expand(a1, a2 if projection is None else projection[a2])
                act = moves.action[move]
                t1, t2 = moves.target[move], a2[pos]
                symbol = t1 if reads_states else act
                tq = task.next[at[pos], symbol].astype(np.int64)
            else:
                pos, move = moves.expand(a2, a1, None if projection is None else projection[a2])
                act = moves.action[move]
                t1, t2 = a1[pos], moves.target[move]
                # Reading agent states, the task does not move when the environment does.
                tq = at[pos] if reads_states else task.next[at[pos], m1 + act].astype(np.int64)
                act = act + m1
            ok = tq >= 0
            if not ok.all():
                pos, act, t1, t2, tq = pos[ok], act[ok], t1[ok], t2[ok], tq[ok]
            parts.append((who[pos], ((t1 * n2 + t2) * ns + tq) * 2 + (1 - turn), act))
        if len(parts) == 2:  # mixed turns: restore (state order, action order)
            pos = np.concatenate([parts[0][0], parts[1][0]])
            order = np.argsort(pos, kind="stable")
            merged_who, merged_codes, merged_act = (np.concatenate([parts[0][i], parts[1][i]])[order] for i in range(3))
            return merged_who, merged_codes, merged_act
        if parts:
            return parts[0]
        empty = np.empty(0, dtype=np.int64)
        return empty, empty, empty


def _too_many(max_states: int) -> CompileError:
    return CompileError(f"the game has more than {max_states:,} reachable states",
                        hint="raise --max-states, or shrink the spec")


class _Output:
    """The game's arrays as they are written, state by state in id order."""

    def __init__(self, sizes: tuple[int, int, int], n_actions: int) -> None:
        """``sizes``: the agent's, the environment's and the task's state counts."""
        self.sizes = sizes
        self.key, self.turn = Growable(narrowest_int(max(sizes[0] * sizes[1] * sizes[2], 1))), Growable(np.int8)
        self.final, self.indptr = Growable(bool), Growable(np.int64)
        self.targets, self.actions = Growable(np.int32), Growable(narrowest_int(n_actions))
        self.indptr.append([0])
        self.n_edges = 0

    def add_states(self, keys: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Views of the packed keys and turns of ``keys``'s states, to be written."""
        return self.key.append_slots(len(keys)), self.turn.append_slots(len(keys))

    def components(self) -> PackedStates:
        """The states written, packed; the builder must not write more."""
        n1, n2, ns = self.sizes
        return PackedStates(self.key.finish(), self.turn.finish(), n2, ns, narrowest_int(max(n1, n2, ns, 2)))

    def add_edges(self, ends: np.ndarray, found: np.ndarray, act: np.ndarray) -> None:
        """A chunk's edges; ``ends[i]``: edges of the chunk's states up to and including i."""
        self.indptr.append_slots(len(ends))[...] = ends + self.n_edges
        self.n_edges += len(found)
        self.targets.append(found)
        self.actions.append(act)


def _expand(product: _Product, ids: DenseIds | HashIds, chunk: np.ndarray, out: _Output,
            n_found: int, max_states: int) -> np.ndarray:
    """Expand ``chunk`` with numpy, any interaction; its new keys (numbered from ``n_found``)."""
    q1, q2, qs, c = product.decode(chunk)
    key, turn = out.add_states(chunk)
    key[...], turn[...] = chunk // 2, c  # the product key is the packed one and the turn
    del key, turn
    out.final.append((c == ENVIRONMENT) & product.task.final[qs])
    pos, dst, act = product.edges(q1, q2, qs, c)
    found, new = _number(ids, dst, n_found, max_states)
    out.add_edges(np.cumsum(np.bincount(pos, minlength=len(chunk))), found, act)
    return new


def _number(ids: DenseIds | HashIds, dst: np.ndarray, n_found: int, max_states: int) -> tuple[np.ndarray, np.ndarray]:
    """(the id of every key of ``dst``, the keys first seen here, numbered from ``n_found`` on
    in order of first occurrence)."""
    found = ids.find(dst)
    unseen = found < 0
    if not unseen.any():
        return found, dst[:0]
    new = ids.distinct(dst[unseen])
    if n_found + len(new) > max_states:
        raise _too_many(max_states)
    ids.add(new, n_found)
    found[unseen] = ids.find(dst[unseen])
    return found, new


def _kernel_can_expand(interaction: Interaction) -> bool:
    """Resources only: no explicit blocked table, no ``blocked_when`` guard."""
    return all(len(b.table) == 0 and b.guard is None for b in (interaction.agent, interaction.environment))


@dataclass(frozen=True, eq=False)
class _CompiledExpansion:
    """``_expand`` by the kernels of ``game.product_kernels``, with scratch buffers for a chunk."""

    product: _Product
    ids: DenseIds | HashIds
    dst: np.ndarray
    act: np.ndarray
    found: np.ndarray
    ends: np.ndarray
    new: np.ndarray

    @classmethod
    def of(cls, product: _Product, ids: DenseIds | HashIds) -> _CompiledExpansion:
        degree = max(int(np.diff(m.indptr).max(initial=0)) for m in product.moves.values())
        room = CHUNK_STATES * degree
        return cls(product, ids, np.empty(room, dtype=np.int64), np.empty(room, dtype=np.int32),
                   np.empty(room, dtype=np.int32),
                   np.empty(CHUNK_STATES, dtype=np.int64), np.empty(room, dtype=np.int64))

    def expand(self, chunk: np.ndarray, out: _Output, n_found: int, max_states: int) -> np.ndarray:
        p = self.product
        a, e = p.moves[AGENT], p.moves[ENVIRONMENT]
        projection = np.zeros(1, dtype=np.int64) if p.projection is None else p.projection
        (key, turn), final = out.add_states(chunk), out.final.append_slots(len(chunk))
        ends = self.ends[:len(chunk)]
        k = jit(expand_chunk)(chunk, p.n2, p.ns, p.m1, a.indptr, a.action, a.target, a.uses, a.blocking.blocks,
                              e.indptr, e.action, e.target, e.uses, e.blocking.blocks, projection,
                              p.projection is not None, p.task.next, p.task.reads == "states", p.task.final,
                              key, turn, final, ends, self.dst, self.act)
        del key, turn, final
        dst = self.dst[:k]
        if isinstance(self.ids, DenseIds):
            limit = min(max_states, np.iinfo(np.int64).max)  # any larger limit is no limit
            n_new = jit(number_keys)(self.ids.slot, dst, n_found, limit, self.found, self.new)
            if n_new < 0:
                raise _too_many(max_states)
            found, new = self.found[:k], self.new[:n_new].copy()
        else:
            found, new = _number(self.ids, dst, n_found, max_states)
        out.add_edges(ends, found, self.act[:k])
        return new


def _initial_keys(agent: Semiautomaton, env: Semiautomaton, task: TaskAutomaton) -> np.ndarray:
    """Q0 = {(q1, q2, 1, qs) | q1 in I1, q2 in I2, qs in I_s(q1)} as rows, in that nested order."""
    starts = task.initial[agent.initial]  # [|I1|, |Qs|]
    i, j, qs = np.nonzero(np.broadcast_to(starts[:, None, :], (len(agent.initial), len(env.initial), task.n_states)))
    q1 = agent.initial[i].astype(np.int64)
    q2 = env.initial[j].astype(np.int64)
    return np.stack([q1, q2, np.full(len(q1), AGENT, dtype=np.int64), qs.astype(np.int64)], axis=1)


def compile_game(agent: Semiautomaton, env: Semiautomaton, interaction: Interaction, task: TaskAutomaton,
                 max_states: int = DEFAULT_MAX_STATES, environment_projection: np.ndarray | None = None, *,
                 backend: str | None = None) -> Game:
    """Build the reachable game automaton.

    ``backend`` picks the inner loop as for the solvers (``game.kernels.backend``): with numba,
    once the game has grown past a few hundred thousand edges, chunks whose interaction is
    resources only are expanded by ``game.product_kernels``; the arrays are the same either way.

    ``environment_projection[q2]`` is the physical environment state that state q2 of ``env``
    stands for, when ``env`` is not the one ``interaction`` was built over (a learner's
    hypothesis, a true adversary with a rule): the interaction is then evaluated on
    (agent state, physical environment state, action), whatever its form.

    Raises
    ------
    CompileError
        When Q0 is empty, when more than ``max_states`` states are reachable (checked as each
        chunk is found, before its transitions are stored), or when the product space does not
        fit int64 keys.
    """
    n1, n2, ns = agent.n_states, env.n_states, task.n_states
    m1 = len(agent.actions)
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
    ids: DenseIds | HashIds = DenseIds(space) if space <= DENSE_MAX_SPACE else HashIds()
    start_keys = ids.distinct(((start[:, 0] * n2 + start[:, 1]) * ns + start[:, 3]) * 2 + AGENT)
    ids.add(start_keys, 0)
    n_found = len(start_keys)
    projection = None if environment_projection is None else np.asarray(environment_projection, dtype=np.int64)
    product = _Product(n2, ns, m1, {AGENT: _Moves.of(agent, interaction.agent),
                                        ENVIRONMENT: _Moves.of(env, interaction.environment, projection)},
                       task, projection)
    # State ids are expanded in order, so every array is written once, front to back.
    out = _Output((n1, n2, ns), m1 + len(env.actions))
    compiled, kernel_can_expand = None, _kernel_can_expand(interaction)
    frontier = start_keys
    while len(frontier):
        layer = []
        for lo in range(0, len(frontier), CHUNK_STATES):
            chunk = frontier[lo:lo + CHUNK_STATES]
            if kernel_can_expand and resolve_backend(backend, out.n_edges) == "numba":
                compiled = compiled or _CompiledExpansion.of(product, ids)  # its buffers only when used
                new = compiled.expand(chunk, out, n_found, max_states)
            else:
                new = _expand(product, ids, chunk, out, n_found, max_states)
            n_found += len(new)
            if len(new):
                layer.append(new)
        frontier = np.concatenate(layer) if layer else frontier[:0]
    del ids, frontier, chunk, compiled  # chunk is a view that keeps the last frontier alive
    game = Game(
        components=out.components(),
        indptr=narrow_offsets(out.indptr.finish()),
        targets=out.targets.finish(),
        actions=out.actions.finish(),
        initial=readonly(np.arange(len(start_keys), dtype=np.int32)),
        final=out.final.finish(),
        agent_states=agent.states,
        environment_states=env.states,
        task_states=task.states,
        action_names=agent.actions + env.actions,
        n_agent_actions=m1,
        task_lost=task.lost,
    )
    release_free_heap(game.n_transitions)  # the chunks' temporaries, before a solve allocates on top
    return game
