"""Task automata A_s = <Q_s, Sigma, T_s, I_s, F_s> as integer tables, written out or built.

Stage: ``TaskSpec`` + the agent's semiautomaton -> ``TaskAutomaton``. A task reads either the
players' actions (Sigma1 ∪ Sigma2) or the agent states entered; the builders read states, so
"visit room 3" does not depend on how the move into room 3 is named. ``initial[q1, qs]`` says
task state qs may start with agent initial state q1 (the paper's I_s depends on the agent).
"""

from __future__ import annotations

import numpy as np

from gisynth import limits
from gisynth.arrays import csr_positions, readonly
from gisynth.automata.conditions import task_states, task_targets
from gisynth.automata.hoa_task import spec_hoa_task
from gisynth.automata.objective_tasks import patrol_task, persist_task, safe_task, with_avoid
from gisynth.automata.semiautomaton import Semiautomaton
from gisynth.automata.task_automaton import TaskAutomaton, check_table_size
from gisynth.errors import Location, SpecError
from gisynth.spec.models import Spec

MAX_VISIT_ALL = 62  # the visited set is an int64 bitmask


def _join(names: list[str]) -> str:
    """Name a set or sequence of states compactly, as the paper does ('124')."""
    sep = "" if all(len(n) == 1 for n in names) else ","
    return sep.join(names) if names else "∅"


def _distinct(targets: list[tuple[str, np.ndarray]]) -> list[tuple[str, np.ndarray]]:
    """The targets as a set (one named twice, in any way, is one), in the order of their first
    agent state."""
    seen: dict[bytes, tuple[str, np.ndarray]] = {}
    for name, mask in targets:
        seen.setdefault(np.packbits(mask).tobytes(), (name, mask))
    return sorted(seen.values(), key=lambda t: (int(np.argmax(t[1])) if t[1].any() else len(t[1]), t[0]))


def _visit_all(agent: Semiautomaton, targets: list[tuple[str, np.ndarray]], where: Location) -> TaskAutomaton:
    # Union of shuffle ideals of the permutations of the targets: a state is the set visited so
    # far (a bitmask over ``targets``); the starting state counts as visited. Only the sets the
    # agent can reach are built, by a search over (agent state, visited set) from I1: a path of
    # 20 targets makes 21 task states, not 2^20.
    targets = _distinct(targets)
    order = [name for name, _ in targets]
    n = agent.n_states
    bit_of = np.zeros(n, dtype=np.int64)
    for bit, (_, held) in enumerate(targets):
        bit_of[held] |= np.int64(1) << np.int64(bit)
    state, action = np.nonzero(agent.next >= 0)
    indptr = np.zeros(n + 1, dtype=np.int64)
    np.cumsum(np.bincount(state, minlength=n), out=indptr[1:])
    successor = agent.next[state, action].astype(np.int64)
    starts = np.unique(agent.initial).astype(np.int64)
    free = _visited_in_any_order(indptr, successor, bit_of, starts)
    if len(free) > 1 and (1 << (len(free) - 1)) * n > limits.MAX_TASK_CELLS:
        shown = ", ".join(agent.states[q] for q in free[:8]) + (", ..." if len(free) > 8 else "")
        raise SpecError(f"the agent can visit {len(free)} of the targets ({shown}) in any order, so "
                        f"at least 2^{len(free) - 1} sets of visited targets, over the limit of "
                        f"{limits.MAX_TASK_CELLS:,} task table cells", where, "split the task, or visit fewer targets")
    reached: dict[int, np.ndarray] = {}      # visited set -> agent states reached with it
    frontier = {int(m): starts[bit_of[starts] == m] for m in np.unique(bit_of[starts])}
    while frontier:
        layer: dict[int, list[np.ndarray]] = {}
        for mask, qs in frontier.items():
            seen = reached.setdefault(mask, np.zeros(n, dtype=bool))
            qs = qs[~seen[qs]]
            seen[qs] = True
            if len(qs) == 0:
                continue
            nxt = successor[csr_positions(indptr, qs)]
            masks = mask | bit_of[nxt]
            for m in np.unique(masks):
                layer.setdefault(int(m), []).append(nxt[masks == m])
        if len(reached) * n > limits.MAX_TASK_CELLS:
            raise SpecError(f"visit_all reaches more than {len(reached):,} sets of visited targets, over the "
                            f"limit of {limits.MAX_TASK_CELLS:,} task table cells", where,
                            "split the task, or visit fewer targets")
        frontier = {m: np.unique(np.concatenate(parts)) for m, parts in layer.items()}
        frontier = {m: qs for m, qs in frontier.items() if m not in reached or not reached[m][qs].all()}
    masks = sorted(reached, key=lambda m: (bin(m).count("1"), [i for i in range(len(order)) if m >> i & 1]))
    position = {m: i for i, m in enumerate(masks)}
    names = tuple(_join([q for i, q in enumerate(order) if m >> i & 1]) for m in masks)
    values = np.array(masks, dtype=np.int64)
    by_value = np.argsort(values)
    table = np.empty((len(masks), n), dtype=np.int32)
    for row in range(0, len(masks), 1024):  # bounded temporaries
        wanted = values[row:row + 1024, None] | bit_of[None, :]
        at = np.minimum(np.searchsorted(values, wanted, sorter=by_value), len(values) - 1)
        found = by_value[at]
        table[row:row + 1024] = np.where(values[found] == wanted, found, -1)
    initial = np.zeros((n, len(masks)), dtype=bool)
    initial[starts, [position[int(m)] for m in bit_of[starts]]] = True
    final = np.zeros(len(masks), dtype=bool)
    full = (1 << len(order)) - 1
    if full in position:
        final[position[full]] = True
    return TaskAutomaton(names, agent.states, "states", table, initial, final, parts=tuple(order), visited=values)


def _visited_in_any_order(indptr: np.ndarray, successor: np.ndarray, bit_of: np.ndarray,
                          starts: np.ndarray) -> list[int]:
    """Target states S, reachable from ``starts``, each of which reaches every other without
    entering a third target: from the first one entered, every subset of S can be visited next,
    so the agent reaches at least 2^(|S|-1) visited sets. Found greedily before any set is
    enumerated, in O(targets x transitions), so a visit_all that would enumerate millions of sets
    is refused at once (a path of targets gives |S| = 2 and is built)."""
    n = len(bit_of)
    single = bit_of & (bit_of - 1) == 0                      # one bit (or none) ...
    values, counts = np.unique(bit_of[bit_of != 0], return_counts=True)
    simple = np.flatnonzero(single & np.isin(bit_of, values[counts == 1]))  # ... held by one state
    if len(simple) < 2:
        return []
    is_target = bit_of != 0
    label = np.where(is_target, bit_of, 0)  # the targets that reach a state without entering another
    into = np.zeros(n, dtype=np.int64)      # into[t]: the targets that reach target t so
    frontier = np.flatnonzero(is_target)
    while len(frontier):
        dst = successor[csr_positions(indptr, frontier)]
        carry = label[np.repeat(frontier, indptr[frontier + 1] - indptr[frontier])]
        hit = is_target[dst]
        np.bitwise_or.at(into, dst[hit], carry[hit])
        dst, carry = dst[~hit], carry[~hit]
        before = label[dst]
        np.bitwise_or.at(label, dst, carry)
        frontier = np.unique(dst[label[dst] != before])
    seen = np.zeros(n, dtype=bool)
    frontier = starts
    while len(frontier):
        seen[frontier] = True
        nxt = np.unique(successor[csr_positions(indptr, frontier)])
        frontier = nxt[~seen[nxt]]
    simple = simple[seen[simple]]
    mutual = {int(a): {int(b) for b in simple if b != a and into[b] & bit_of[a] and into[a] & bit_of[b]}
              for a in simple}
    chosen: list[int] = []
    for a in sorted(mutual, key=lambda a: (-len(mutual[a]), a)):
        if all(b in mutual[a] for b in chosen):
            chosen.append(a)
    return chosen


def _visit_in_order(agent: Semiautomaton, sequence: list[tuple[str, np.ndarray]]) -> TaskAutomaton:
    # State i: the first i targets have been visited in order.
    n = len(sequence) + 1
    names = tuple(_join([name for name, _ in sequence[:i]]) if i else "∅" for i in range(n))
    table = np.repeat(np.arange(n, dtype=np.int32)[:, None], agent.n_states, axis=1)
    for i, (_, mask) in enumerate(sequence):
        table[i, mask] = i + 1
    initial = np.zeros((agent.n_states, n), dtype=bool)
    for j in range(agent.n_states):
        initial[j, table[0, j]] = True
    final = np.zeros(n, dtype=bool)
    final[-1] = True
    return TaskAutomaton(names, agent.states, "states", table, initial, final)


def _reach(agent: Semiautomaton, hit: np.ndarray) -> TaskAutomaton:
    table = np.vstack([hit.astype(np.int32), np.ones(agent.n_states, dtype=np.int32)])
    initial = np.zeros((agent.n_states, 2), dtype=bool)
    initial[np.arange(agent.n_states), hit.astype(int)] = True
    return TaskAutomaton(("not reached", "reached"), agent.states, "states", table, initial,
                         np.array([False, True]))


def _written_out(spec: Spec, agent: Semiautomaton, environment: Semiautomaton) -> TaskAutomaton:
    fsa = spec.task.fsa
    assert fsa is not None
    states = tuple(fsa.states)
    index = {q: i for i, q in enumerate(states)}
    symbols = agent.states if fsa.reads == "states" else agent.actions + environment.actions
    symbol_index = {s: i for i, s in enumerate(symbols)}
    check_table_size(len(states), len(symbols), spec.source.locate(("task", "fsa", "states")))
    table = np.full((len(states), len(symbols)), -1, dtype=np.int32)
    if fsa.missing == "stay":
        table[:] = np.arange(len(states), dtype=np.int32)[:, None]
    seen: set[tuple[int, int]] = set()
    for i, t in enumerate(fsa.transitions):
        key = (index[t.source], symbol_index[t.symbol])
        if key in seen:
            raise SpecError(f"nondeterministic task: {t.source} --{t.symbol}--> defined twice",
                            spec.source.locate(("task", "fsa", "transitions", i)))
        seen.add(key)
        table[key] = index[t.target]
    initial = np.zeros((agent.n_states, len(states)), dtype=bool)
    if isinstance(fsa.initial, dict):
        for q1, qs in fsa.initial.items():
            initial[agent.states.index(q1), index[qs]] = True
    else:
        for qs in fsa.initial:
            initial[:, index[qs]] = True
    final = np.zeros(len(states), dtype=bool)
    final[[index[q] for q in fsa.final]] = True
    return TaskAutomaton(states, tuple(symbols), fsa.reads, table, initial, final)


def build_task(spec: Spec, agent: Semiautomaton, environment: Semiautomaton, avoid: bool = True) -> TaskAutomaton:
    """The task automaton of ``spec`` over the built players' names; ``avoid=False``: without
    its ``avoid`` set (a repair that relaxes it marks the avoided states lost itself)."""
    task = spec.task
    if task.visit_all is not None:
        where = spec.source.locate(("task", "visit_all"))
        count = len(set(task.visit_all))
        if count > MAX_VISIT_ALL:
            raise SpecError(f"visit_all of {count} states: at most {MAX_VISIT_ALL} targets", where)
        built = _visit_all(agent, task_targets(spec, agent, "visit_all"), where)
    elif task.visit_in_order is not None:
        built = _visit_in_order(agent, task_targets(spec, agent, "visit_in_order"))
    elif task.reach is not None:
        built = _reach(agent, task_states(spec, agent, "reach"))
    elif task.fsa is not None:
        built = _written_out(spec, agent, environment)
    elif task.patrol is not None:
        assume = () if task.assume is None else tuple(
            mask for _, mask in task_targets(spec, environment, "assume", "environment"))
        built = patrol_task(agent, task_targets(spec, agent, "patrol"), assume)
    elif task.persist is not None:
        built = persist_task(agent, task_states(spec, agent, "persist"))
    elif task.ltlf is not None:
        from gisynth.automata.ltlf import spec_ltlf_task  # its parser is lark's: only an ltlf task pays for it

        built = spec_ltlf_task(spec, agent, environment)
    elif task.hoa is None:
        built = safe_task(agent)
    else:
        built = spec_hoa_task(spec, agent, environment)
    if task.avoid is not None and avoid:
        if built.reads != "states":
            raise SpecError("avoid names agent states, but this task reads actions",
                            spec.source.locate(("task", "avoid")), "write the task over agent states, or drop avoid")
        built = with_avoid(built, agent, task_states(spec, agent, "avoid"))
    for array in (built.next, built.initial, built.final, built.visited):
        if array is not None:
            readonly(array)
    return built
