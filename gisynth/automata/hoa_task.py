"""Task automata from HOA files: a parsed ``HoaAutomaton`` -> ``TaskAutomaton`` over the game's
symbols (the conventions are in ``automata.hoa``).

Stage: a ``task: {hoa: FILE}`` spec entry -> ``TaskAutomaton``.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from gisynth.automata.hoa import (
    INITIAL_HEADER,
    READS_HEADER,
    STATE_PREFIX,
    HoaAutomaton,
    HoaEdge,
    Label,
    read_hoa,
)
from gisynth.automata.semiautomaton import Semiautomaton
from gisynth.errors import Location, SpecError, did_you_mean
from gisynth.spec.models import Spec

if TYPE_CHECKING:
    from gisynth.automata.task import TaskAutomaton


def evaluate(label: Label, bits: int) -> bool:
    """Whether ``label`` holds for the letter whose true propositions are the bits of ``bits``.

    >>> evaluate(("and", ("ap", 0), ("not", ("ap", 1))), 0b01)
    True
    """
    kind = label[0]
    if kind == "t":
        return True
    if kind == "f":
        return False
    if kind == "ap":
        return bool(bits >> label[1] & 1)
    if kind == "val":
        return bits == label[1]
    if kind == "not":
        return not evaluate(label[1], bits)
    if kind == "and":
        return evaluate(label[1], bits) and evaluate(label[2], bits)
    return evaluate(label[1], bits) or evaluate(label[2], bits)


def accepting_sets(automaton: HoaAutomaton) -> frozenset[int] | bool:
    """The sets whose states are final, or ``True``/``False`` for the conditions ``t``/``f``.

    Only ``t``, ``f`` and disjunctions of ``Inf(n)`` have a finite-word reading (module docstring).
    """
    def sets(condition: Label) -> frozenset[int] | bool:
        kind = condition[0]
        if kind in ("t", "f"):
            return kind == "t"
        if kind == "Inf" and not condition[2]:
            return frozenset([condition[1]])
        if kind == "or":
            left, right = sets(condition[1]), sets(condition[2])
            if left is True or right is True:
                return True
            return (left or frozenset()) | (right or frozenset())
        raise SpecError("HOA: gisynth reads finite-word tasks with state-based Büchi acceptance; this "
                        "acceptance condition has no such reading",
                        _header_line(automaton, "Acceptance"),
                        "use 'Acceptance: 1 Inf(0)', e.g. from ltl2tgba -B -D or autfilt -B -D")

    return sets(automaton.acceptance)


def _header_line(automaton: HoaAutomaton, name: str) -> Location:
    items = automaton.headers.get(name)
    token = items[0][0] if items else automaton.headers["HOA"][0][0]
    return automaton.where(token.line, token.column)


def _reads(automaton: HoaAutomaton) -> str:
    items = automaton.headers.get(READS_HEADER)
    if items:
        values = items[0][1:]
        if len(values) != 1 or values[0].value not in ("states", "actions"):
            raise SpecError(f"HOA: {READS_HEADER}: must be 'states' or 'actions'", _header_line(automaton, READS_HEADER))
        return values[0].value
    # docs/export.md: states when every proposition is written at_q, so also when there are none
    # (AP: 0), where both readings see the same letter and only the turns read differ.
    return "states" if all(p.startswith(STATE_PREFIX) for p in automaton.propositions) else "actions"


def _symbol_bits(automaton: HoaAutomaton, reads: str, symbols: tuple[str, ...]) -> list[int]:
    """The letter (bitset over the propositions) each symbol is read as: one-hot, or empty."""
    where = _header_line(automaton, "AP")
    position = {s: i for i, s in enumerate(symbols)}
    bits = [0] * len(symbols)
    for j, proposition in enumerate(automaton.propositions):
        if reads == "states":
            if not proposition.startswith(STATE_PREFIX):
                raise SpecError(f"HOA: proposition {proposition!r} does not name an agent state",
                                where, f"write the agent state q as \"{STATE_PREFIX}q\"")
            name = proposition[len(STATE_PREFIX):]
            what = "agent state"
        else:
            name, what = proposition, "action"
        if name not in position:
            raise SpecError(f"HOA: proposition {proposition!r} names no {what} of the game",
                            where, did_you_mean(name, symbols))
        bits[position[name]] = 1 << j
    return bits


def _state_names(automaton: HoaAutomaton) -> tuple[str, ...]:
    given = {s.index: s.name for s in automaton.states if s.name is not None}
    names = [given.get(q, str(q)) for q in range(automaton.n_states)]
    if len(set(names)) != len(names):  # keep names distinct: reports look states up by name
        names = [f"{q} {name}" if q in given else name for q, name in enumerate(names)]
    return tuple(names)


def _initial(automaton: HoaAutomaton, agent: Semiautomaton) -> np.ndarray:
    for conjunction in automaton.start:
        if len(conjunction) > 1:
            raise SpecError("HOA: universal branching (Start: with '&') is not supported",
                            _header_line(automaton, "Start"))
    starts = [c[0] for c in automaton.start]
    for s in starts:
        if s >= automaton.n_states:
            raise SpecError(f"HOA: start state {s} is not below States: {automaton.n_states}",
                            _header_line(automaton, "Start"))
    initial = np.zeros((agent.n_states, automaton.n_states), dtype=bool)
    items = automaton.headers.get(INITIAL_HEADER)
    if not items:
        initial[:, starts] = True
        return initial
    where = _header_line(automaton, INITIAL_HEADER)
    values = items[0][1:]
    if len(values) % 2 or any(v.kind != "STRING" for v in values[::2]) or any(v.kind != "INT" for v in values[1::2]):
        raise SpecError(f"HOA: {INITIAL_HEADER}: is a list of pairs \"agent state\" start-state", where)
    for q1_token, s_token in zip(values[::2], values[1::2], strict=True):
        if q1_token.value not in agent.states:
            raise SpecError(f"HOA: {INITIAL_HEADER}: unknown agent state {q1_token.value!r}",
                            automaton.where(q1_token.line, q1_token.column), did_you_mean(q1_token.value, agent.states))
        s = int(s_token.value)
        if s not in starts:
            raise SpecError(f"HOA: {INITIAL_HEADER}: state {s} is not a Start: state",
                            automaton.where(s_token.line, s_token.column))
        initial[agent.states.index(q1_token.value), s] = True
    return initial


def task_from_hoa(automaton: HoaAutomaton, agent: Semiautomaton, environment: Semiautomaton) -> TaskAutomaton:
    """The task automaton of a parsed HOA file over the game's symbols (module docstring).

    Raises
    ------
    SpecError
        At the HOA line of the first problem: unknown propositions, transition-based acceptance,
        universal branching, or two edges that read one symbol into different states.
    """
    from gisynth.automata.task import TaskAutomaton, check_table_size  # late: task.py imports this module

    reads = _reads(automaton)
    symbols = agent.states if reads == "states" else agent.actions + environment.actions
    check_table_size(automaton.n_states, len(symbols), _header_line(automaton, "States"))
    bits = _symbol_bits(automaton, reads, tuple(symbols))
    final_sets = accepting_sets(automaton)
    table = np.full((automaton.n_states, len(symbols)), -1, dtype=np.int32)
    final = np.zeros(automaton.n_states, dtype=bool)
    for state in automaton.states:
        if final_sets is True or (final_sets is not False and set(state.acceptance) & final_sets):
            final[state.index] = True
        implicit = state.label is None and all(e.label is None for e in state.edges)
        chosen_at: dict[int, HoaEdge] = {}
        for i, edge in enumerate(state.edges):
            where = automaton.where(edge.line, edge.column)
            if len(edge.targets) > 1:
                raise SpecError("HOA: universal branching ('&' between targets) is not supported", where)
            if final_sets is not True and final_sets is not False and set(edge.acceptance) & final_sets:
                raise SpecError("HOA: transition-based acceptance has no finite-word reading here", where,
                                "give acceptance on states, e.g. with autfilt -S or ltl2tgba -B")
            label = state.label if state.label is not None else (("val", i) if implicit else edge.label)
            target = edge.targets[0]
            for a, letter in enumerate(bits):
                if not evaluate(label, letter):
                    continue
                if table[state.index, a] >= 0 and table[state.index, a] != target:
                    first = chosen_at[a]
                    what = "agent state" if reads == "states" else "action"
                    raise SpecError(f"HOA: nondeterministic: state {state.index} reads {what} {symbols[a]!r} into both "
                                    f"{table[state.index, a]} (line {first.line}) and {target}", where,
                                    "give a deterministic automaton, e.g. from ltl2tgba -D or autfilt -D")
                table[state.index, a] = target
                chosen_at[a] = edge
    initial = _initial(automaton, agent)
    return TaskAutomaton(_state_names(automaton), tuple(symbols), reads, table, initial, final)


def load_hoa_task(path: Path, agent: Semiautomaton, environment: Semiautomaton) -> TaskAutomaton:
    """``read_hoa`` then ``task_from_hoa``: the task of a ``task: {hoa: FILE}`` entry."""
    return task_from_hoa(read_hoa(path), agent, environment)


def spec_hoa_task(spec: Spec, agent: Semiautomaton, environment: Semiautomaton) -> TaskAutomaton:
    """The task of a spec's ``task: {hoa: FILE}``; a relative FILE is read from the spec's folder,
    so a spec and its HOA file move together."""
    assert spec.task.hoa is not None
    path = Path(spec.task.hoa)
    if not path.is_absolute() and spec.source.file is not None:
        path = spec.source.file.parent / path
    if not os.path.lexists(path):  # a folder, a FIFO or a name too long: the reader says what it is
        raise SpecError(f"no such HOA file {str(path)!r}", spec.source.locate(("task", "hoa")),
                        "a relative path is read from the spec's folder")
    return load_hoa_task(path, agent, environment)
