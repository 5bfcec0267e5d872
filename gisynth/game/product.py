"""Compile the game automaton G = (A1 ∘ A2) x A_s (Defs. "Turn-based product", "Game automaton").

Stage: the built automata -> ``Game``. Only the part reachable from Q0 is built, breadth first,
one whole BFS layer at a time with numpy (one vectorised step per action, no per-transition
Python). State ids follow discovery order, so the same spec always compiles to the same arrays.
"""

from __future__ import annotations

import numpy as np

from gisynth.automata.interaction import Interaction
from gisynth.automata.semiautomaton import Semiautomaton
from gisynth.automata.task import TaskAutomaton
from gisynth.errors import CompileError
from gisynth.game.compiled import AGENT, Game, _readonly

DEFAULT_MAX_STATES = 20_000_000
MAX_PRODUCT_SPACE = 1 << 28


def _initial_keys(agent: Semiautomaton, env: Semiautomaton, task: TaskAutomaton) -> np.ndarray:
    rows = []
    for q1 in agent.initial:
        for q2 in env.initial:
            for qs in np.flatnonzero(task.initial[q1]):
                rows.append((q1, q2, AGENT, qs))
    return np.array(rows, dtype=np.int64).reshape(-1, 4)


def compile_game(agent: Semiautomaton, env: Semiautomaton, interaction: Interaction, task: TaskAutomaton,
                 max_states: int = DEFAULT_MAX_STATES) -> Game:
    """Build the reachable game automaton.

    Raises
    ------
    CompileError
        When more than ``max_states`` states are reachable (checked as each layer is found, before
        its transitions are stored) or the product space is too large to index.
    """
    n1, n2, ns = agent.n_states, env.n_states, task.n_states
    m1, m2 = len(agent.actions), len(env.actions)
    space = n1 * n2 * ns * 2
    if space > MAX_PRODUCT_SPACE:
        raise CompileError(f"the product space has {space:,} states (|Q1|={n1}, |Q2|={n2}, |Qs|={ns}), "
                           f"more than the {MAX_PRODUCT_SPACE:,} this compiler indexes")

    def encode(q1, q2, c, qs):
        return ((q1 * n2 + q2) * ns + qs) * 2 + c

    ids = np.full(space, -1, dtype=np.int32)
    start = _initial_keys(agent, env, task)
    if len(start) == 0:
        raise CompileError("no initial state: Q0 = I1 x I2 x I_s is empty")
    keys = encode(start[:, 0], start[:, 1], start[:, 2], start[:, 3])
    keys = keys[np.sort(np.unique(keys, return_index=True)[1])]
    if len(keys) > max_states:
        raise CompileError(f"Q0 alone has {len(keys):,} states, over --max-states {max_states:,}")
    ids[keys] = np.arange(len(keys), dtype=np.int32)
    state_keys = [keys]
    n_found = len(keys)
    frontier = keys
    edge_src, edge_dst, edge_act, edge_sw = [], [], [], []
    agent_symbol_is_state = task.reads == "states"
    while len(frontier):
        c = frontier % 2
        rest = frontier // 2
        qs, rest = rest % ns, rest // ns
        q2, q1 = rest % n2, rest // n2
        srcs, dsts, acts, sws = [], [], [], []
        mover = c == AGENT
        if mover.any():
            f, a1, a2, at = frontier[mover], q1[mover], q2[mover], qs[mover]
            for a in range(m1):
                t1 = agent.next[a1, a].astype(np.int64)
                ok = t1 >= 0
                ok[ok] &= ~interaction.agent_blocked(a1[ok], a2[ok], a)
                symbol = t1[ok] if agent_symbol_is_state else np.full(ok.sum(), a)
                tq = task.next[at[ok], symbol].astype(np.int64)
                good = tq >= 0
                sel = np.flatnonzero(ok)[good]
                srcs.append(f[sel])
                dsts.append(encode(t1[sel], a2[sel], 0, tq[good]))
                acts.append(np.full(len(sel), a, dtype=np.int32))
                sws.append(np.full(len(sel), -1, dtype=np.int32))
        if (~mover).any():
            f, b1, b2, bt = frontier[~mover], q1[~mover], q2[~mover], qs[~mover]
            for b in range(m2):
                t2 = env.next[b2, b].astype(np.int64)
                ok = t2 >= 0
                ok[ok] &= ~interaction.environment_blocked(b1[ok], b2[ok], b)
                if agent_symbol_is_state:
                    tq = bt[ok]
                else:
                    tq = task.next[bt[ok], m1 + b].astype(np.int64)
                good = tq >= 0
                sel = np.flatnonzero(ok)[good]
                srcs.append(f[sel])
                dsts.append(encode(b1[sel], t2[sel], 1, tq[good]))
                acts.append(np.full(len(sel), m1 + b, dtype=np.int32))
                sws.append((b2[sel] * m2 + b).astype(np.int32))
        dst = np.concatenate(dsts)
        unseen = dst[ids[dst] < 0]
        if len(unseen):
            first = np.sort(np.unique(unseen, return_index=True)[1])
            new = unseen[first]
            if n_found + len(new) > max_states:
                raise CompileError(f"the game has more than {max_states:,} reachable states",
                                   hint="raise --max-states, or shrink the spec")
            ids[new] = np.arange(n_found, n_found + len(new), dtype=np.int32)
            n_found += len(new)
            state_keys.append(new)
        else:
            new = unseen
        edge_src.append(ids[np.concatenate(srcs)])
        edge_dst.append(ids[dst])
        edge_act.append(np.concatenate(acts))
        edge_sw.append(np.concatenate(sws))
        frontier = new

    all_keys = np.concatenate(state_keys)
    src = np.concatenate(edge_src)
    order = np.lexsort((np.concatenate(edge_act), src))
    src = src[order]
    indptr = np.zeros(n_found + 1, dtype=np.int64)
    np.cumsum(np.bincount(src, minlength=n_found), out=indptr[1:])
    c = all_keys % 2
    rest = all_keys // 2
    qs, rest = rest % ns, rest // ns
    components = np.stack([rest // n2, rest % n2, c, qs], axis=1).astype(np.int32)
    final = (c == 0) & task.final[qs]
    return Game(
        components=_readonly(components),
        indptr=_readonly(indptr),
        targets=_readonly(np.concatenate(edge_dst)[order].astype(np.int32)),
        actions=_readonly(np.concatenate(edge_act)[order].astype(np.int32)),
        switch=_readonly(np.concatenate(edge_sw)[order].astype(np.int32)),
        initial=_readonly(np.arange(len(keys), dtype=np.int32)),
        final=_readonly(final),
        agent_states=agent.states,
        environment_states=env.states,
        task_states=task.states,
        action_names=agent.actions + env.actions,
        n_agent_actions=m1,
    )
