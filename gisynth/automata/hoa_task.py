"""Task automata from HOA files: a parsed ``HoaAutomaton`` -> ``TaskAutomaton`` over the game's
symbols (the conventions are in ``automata.hoa``).

Stage: a ``task: {hoa: FILE}`` spec entry -> ``TaskAutomaton``.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path
from typing import cast

import numpy as np

from gisynth.automata.acceptance import Acceptance, degeneralize
from gisynth.automata.hoa import (
    INITIAL_HEADER,
    READS_HEADER,
    STATE_PREFIX,
    WORDS_HEADER,
    HoaAutomaton,
    HoaEdge,
    Label,
)
from gisynth.automata.hoa_parser import parse_hoa
from gisynth.automata.semiautomaton import Semiautomaton
from gisynth.automata.task_automaton import TaskAutomaton, check_table_size
from gisynth.errors import Location, SpecError, did_you_mean
from gisynth.spec.input_files import read_input
from gisynth.spec.models import Spec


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
        return bool(bits == label[1])
    if kind == "not":
        return not evaluate(label[1], bits)
    if kind == "and":
        return evaluate(label[1], bits) and evaluate(label[2], bits)
    return evaluate(label[1], bits) or evaluate(label[2], bits)


SUPPORTED = ("supported: t, f, Inf(i) | Inf(j) ... (reach, or Büchi), Inf(i) & Inf(j) ... (generalized "
             "Büchi), Fin(i) (co-Büchi), parity min/max even/odd")


def parity_condition(n_sets: int, maximum: bool, even: bool) -> Label:
    """The acceptance tree HOA writes for ``parity max|min even|odd n_sets``: the most
    significant set first, ``Inf`` for a good set (its parity is ``even``'s), ``Fin`` for a bad one.

    >>> parity_condition(3, True, True)
    ('or', ('Inf', 2, False), ('and', ('Fin', 1, False), ('Inf', 0, False)))
    """
    indices = list(range(n_sets - 1, -1, -1) if maximum else range(n_sets))
    tree: Label | None = None
    for i in reversed(indices):
        good = (i % 2 == 0) == even
        atom = ("Inf" if good else "Fin", i, False)
        tree = atom if tree is None else (("or" if good else "and"), atom, tree)
    assert tree is not None
    return tree


def _flatten(condition: Label, kind: str) -> list[Label]:
    if condition[0] == kind:
        return _flatten(condition[1], kind) + _flatten(condition[2], kind)
    return [condition]


@dataclass(frozen=True)
class Condition:
    """An acceptance condition as gisynth reads it: its ``kind`` and the acceptance ``sets`` it
    names; ``always`` is the value of ``t`` / ``f`` (a reach condition with no sets), ``maximum``
    and ``even`` say which parity."""

    kind: str
    sets: tuple[int, ...] = ()
    always: bool | None = None
    maximum: bool = True
    even: bool = True


def read_condition(automaton: HoaAutomaton) -> Condition:
    """Classify the acceptance condition: ``reach`` (finite words: the run ends in a state of one
    of ``sets``, or ``always`` for ``t`` / ``f``), ``buchi`` (one of the sets infinitely often),
    ``generalized`` (each of them infinitely often), ``cobuchi`` (its one set finitely often) or
    ``parity``. A Büchi condition is read on finite words when the header
    ``gisynth-words: finite`` says so or when its accepting states are closed under the
    transitions (then both readings agree: the task is done once they are entered).

    Raises
    ------
    SpecError
        At the ``Acceptance:`` header, naming the supported conditions.
    """
    condition = automaton.acceptance
    where = _header_line(automaton, "Acceptance")
    if condition[0] in ("t", "f"):
        return Condition("reach", always=condition[0] == "t")
    atoms_or = _flatten(condition, "or")
    if all(a[0] == "Inf" and not a[2] for a in atoms_or):
        sets = frozenset(a[1] for a in atoms_or)
        return Condition("reach" if _finite_words(automaton, sets) else "buchi", tuple(sorted(sets)))
    atoms_and = _flatten(condition, "and")
    if len(atoms_and) > 1 and all(a[0] == "Inf" and not a[2] for a in atoms_and):
        return Condition("generalized", tuple(dict.fromkeys(a[1] for a in atoms_and)))
    if condition[0] == "Fin" and not condition[2]:
        return Condition("cobuchi", (condition[1],))
    for maximum in (True, False):
        for even in (True, False):
            if automaton.n_sets >= 2 and condition == parity_condition(automaton.n_sets, maximum, even):
                return Condition("parity", maximum=maximum, even=even)
    raise SpecError("HOA: this acceptance condition is not supported", where,
                    SUPPORTED + "; e.g. ltl2tgba -D -S -B (Büchi) or ltl2tgba -D -S -P (parity)")


def _finite_words(automaton: HoaAutomaton, sets: frozenset[int]) -> bool:
    items = automaton.headers.get(WORDS_HEADER)
    if items:
        values = items[0][1:]
        if len(values) != 1 or values[0].value not in ("finite", "infinite"):
            raise SpecError(f"HOA: {WORDS_HEADER}: must be 'finite' or 'infinite'", _header_line(automaton, WORDS_HEADER))
        return values[0].value == "finite"
    accepting = {s.index for s in automaton.states if set(s.acceptance) & sets}
    return all(t in accepting for s in automaton.states if s.index in accepting for e in s.edges for t in e.targets)


def _members(automaton: HoaAutomaton) -> np.ndarray:
    """[set, state]: whether the state is in the acceptance set."""
    member = np.zeros((max(automaton.n_sets, 1), automaton.n_states), dtype=bool)
    for state in automaton.states:
        member[list(state.acceptance), state.index] = True
    return member


def _acceptance(automaton: HoaAutomaton, condition: Condition) -> tuple[np.ndarray, Acceptance | None]:
    """(final states, the infinite condition or None for reach) over the HOA states."""
    n = automaton.n_states
    member = _members(automaton)
    sets = list(condition.sets)
    # in one of the sets, per state (an array: numpy's stubs allow a scalar for any axis)
    in_sets = cast(np.ndarray, member[sets].any(axis=0))
    if condition.kind == "reach":
        return (in_sets if condition.always is None else np.full(n, condition.always)), None
    none = np.zeros(n, dtype=bool)
    if condition.kind == "buchi":
        return none, Acceptance("buchi", in_sets)
    if condition.kind == "cobuchi":
        return none, Acceptance("cobuchi", ~member[sets[0]])
    maximum, even = condition.maximum, condition.even
    m = automaton.n_sets
    colour = np.full(n, -1 if maximum else m, dtype=np.int64)  # a state without a set: least significant
    for state in automaton.states:
        if state.acceptance:
            colour[state.index] = max(state.acceptance) if maximum else min(state.acceptance)
    good = 0 if even else 1
    if not maximum:  # min-parity as max-parity: reverse the order, which moves the good parity
        colour, good = m - colour, (m - good) % 2
    priority = colour + (2 if good == 0 else 1)  # max-even, all priorities >= 0
    return none, Acceptance("parity", none, priority.astype(np.int32))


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
    reads = _reads(automaton)
    symbols = agent.states if reads == "states" else agent.actions + environment.actions
    check_table_size(automaton.n_states, len(symbols), _header_line(automaton, "States"))
    bits = _symbol_bits(automaton, reads, tuple(symbols))
    condition = read_condition(automaton)
    table = np.full((automaton.n_states, len(symbols)), -1, dtype=np.int32)
    for state in automaton.states:
        implicit = state.label is None and all(e.label is None for e in state.edges)
        chosen_at: dict[int, HoaEdge] = {}
        for i, edge in enumerate(state.edges):
            where = automaton.where(edge.line, edge.column)
            if len(edge.targets) > 1:
                raise SpecError("HOA: universal branching ('&' between targets) is not supported", where)
            if edge.acceptance and not (condition.kind == "reach" and condition.always is not None):
                raise SpecError("HOA: transition-based acceptance is not supported (gisynth marks task states)",
                                where, "give acceptance on states, e.g. with autfilt -S or ltl2tgba -S")
            label = state.label if state.label is not None else (("val", i) if implicit else edge.label)
            assert label is not None  # hoa_parser refuses a state that mixes labelled and unlabelled edges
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
    names = _state_names(automaton)
    if condition.kind == "generalized":
        sets = [_members(automaton)[i] for i in condition.sets]
        table, initial, marks, names = degeneralize(table, initial, sets, names)
        return TaskAutomaton(names, tuple(symbols), reads, table, initial, np.zeros(len(names), dtype=bool),
                             Acceptance("buchi", marks))
    final, infinite = _acceptance(automaton, condition)
    return TaskAutomaton(names, tuple(symbols), reads, table, initial, final, infinite)


def read_spec_hoa(spec: Spec) -> HoaAutomaton:
    """The parsed file of a spec's ``task: {hoa: FILE}``; a relative FILE is read from the spec's
    folder, so a spec and its HOA file move together. A path that names no readable file (empty,
    missing, a folder, a device, unreadable) is reported at the spec's ``task.hoa``, where it is
    written; only what is inside the file is reported in the file."""
    assert spec.task.hoa is not None
    where = spec.source.locate(("task", "hoa"))
    hint = "a relative path is read from the spec's folder"
    if not spec.task.hoa:
        raise SpecError("an empty path names no HOA file", where, "give the HOA file's path")
    path = Path(spec.task.hoa)
    if not path.is_absolute() and spec.source.file is not None:
        path = spec.source.file.parent / path
    if not os.path.lexists(path):
        raise SpecError(f"no such HOA file {str(path)!r}", where, hint)
    try:
        text = read_input(path, "HOA file")
    except SpecError as error:
        if error.location.line is not None:  # a bad byte: its line and column are in the file
            raise
        raise SpecError(f"HOA file {str(path)!r}: {error.message}", where, error.hint) from None
    return parse_hoa(text, path)


def spec_hoa_task(spec: Spec, agent: Semiautomaton, environment: Semiautomaton) -> TaskAutomaton:
    """The task of a spec's ``task: {hoa: FILE}``."""
    return task_from_hoa(read_spec_hoa(spec), agent, environment)
