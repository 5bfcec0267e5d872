"""Task automata from HOA files (Hanoi Omega-Automata format v1), e.g. made by Spot or Owl.

Stage: a ``task: {hoa: FILE}`` spec entry -> ``TaskAutomaton``. ``parse_hoa`` reads the text into
a frozen ``HoaAutomaton`` (every state and edge keeps its line); ``task_from_hoa`` turns it into
integer tables over the game's symbols. Every problem is a ``SpecError`` naming the HOA file,
line and column. The conventions (docs/export.md, "HOA") are those ``gisynth export hoa`` writes,
so a task survives the round trip:

* **Symbols.** A gisynth task reads one symbol per move, so a symbol ``s`` is read as the letter
  in which exactly the proposition named ``s`` holds, and a symbol that no proposition names as
  the letter in which none holds (so ``[!0]`` matches every other symbol, as in LTL). The
  propositions name the players' actions, or, when every one of them is written ``at_q``, the
  agent states entered (``at_3``: "the agent enters room 3"). The header ``gisynth-reads:
  states`` or ``gisynth-reads: actions`` says so explicitly.
* **Acceptance.** Finite words, state-based: a word is accepted when its run ends in a state of
  an ``Inf`` set of the acceptance condition (``Acceptance: 1 Inf(0)``, ``acc-name: Buchi``;
  also ``t``, ``f`` and disjunctions of ``Inf``). For the deterministic state-based Büchi
  automata of co-safety formulas (``ltl2tgba -B -D 'F at_1 & F at_2'``) the accepting states
  are absorbing, and this is exactly "the task is done". Transition-based acceptance, universal
  branching and nondeterminism are refused with a hint.
* **Initial states.** Every ``Start:`` state for every agent initial state, unless the header
  ``gisynth-initial: "q1" s ...`` maps agent states to start states (the paper's I_s, which
  ``visit_all`` needs: the room the agent starts in counts as visited).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from gisynth.automata.semiautomaton import Semiautomaton
from gisynth.errors import Location, SpecError, did_you_mean
from gisynth.spec.models import Spec
from gisynth.spec.source import read_input

if TYPE_CHECKING:
    from gisynth.automata.task import TaskAutomaton

STATE_PREFIX = "at_"
READS_HEADER = "gisynth-reads"
INITIAL_HEADER = "gisynth-initial"

# A label is a small tree: ("t",), ("f",), ("ap", i), ("not", x), ("and", x, y), ("or", x, y),
# or ("val", i) for the i-th implicit label (exactly the propositions of bitset i hold).
Label = tuple


@dataclass(frozen=True)
class Token:
    kind: str      # HEADER, STRING, INT, BOOL, IDENT, ANAME, PUNCT, BODY, END, ABORT, EOF
    value: str
    line: int
    column: int


@dataclass(frozen=True)
class HoaEdge:
    label: Label | None
    targets: tuple[int, ...]
    acceptance: tuple[int, ...]
    line: int
    column: int


@dataclass(frozen=True)
class HoaState:
    index: int
    name: str | None
    label: Label | None
    acceptance: tuple[int, ...]
    edges: tuple[HoaEdge, ...]
    line: int
    column: int


@dataclass(frozen=True)
class HoaAutomaton:
    """One parsed HOA automaton; ``headers`` keeps every header item's values and position."""

    file: Path | None
    n_states: int
    start: tuple[tuple[int, ...], ...]
    propositions: tuple[str, ...]
    n_sets: int
    acceptance: Label
    states: tuple[HoaState, ...]
    name: str | None = None
    headers: dict[str, tuple[tuple[Token, ...], ...]] = field(default_factory=dict)

    def where(self, line: int | None, column: int | None = None) -> Location:
        return Location(self.file, line, column)


_TOKEN = re.compile(r"""
    (?P<ws>[ \t\r\n]+)
  | (?P<comment>/\*)
  | (?P<string>"(?:\\.|[^\\"])*")
  | (?P<marker>--BODY--|--END--|--ABORT--)
  | (?P<header>[A-Za-z_][0-9A-Za-z_-]*:)
  | (?P<int>0|[1-9][0-9]*)
  | (?P<word>[A-Za-z_][0-9A-Za-z_-]*)
  | (?P<aname>@[0-9A-Za-z_-]+)
  | (?P<punct>[\[\]{}()!&|])
""", re.VERBOSE)

_ESCAPES = {"n": "\n", "t": "\t", "r": "\r", "\\": "\\", '"': '"'}


def _unescape(body: str) -> str:
    return re.sub(r"\\(.)", lambda m: _ESCAPES.get(m.group(1), m.group(1)), body)


def tokenize(text: str, file: Path | None = None) -> list[Token]:
    """Split HOA text into tokens with 1-based positions; comments nest, as the format says.

    >>> [t.value for t in tokenize('HOA: v1 /* a /* nested */ comment */ States: 2')]
    ['HOA', 'v1', 'States', '2', '']
    """
    tokens: list[Token] = []
    pos, line, line_start = 0, 1, 0
    kinds = {"string": "STRING", "header": "HEADER", "int": "INT", "aname": "ANAME", "punct": "PUNCT"}
    while pos < len(text):
        column = pos - line_start + 1
        match = _TOKEN.match(text, pos)
        if match is None:
            raise SpecError(f"HOA: unexpected character {text[pos]!r}", Location(file, line, column))
        kind, value, end = match.lastgroup, match.group(), match.end()
        if kind == "comment":
            depth, end = 1, pos + 2
            while depth:  # each step passes one "/*" or "*/", so this ends
                opening, closing = text.find("/*", end), text.find("*/", end)
                if closing < 0:
                    raise SpecError("HOA: unterminated comment", Location(file, line, column))
                if 0 <= opening < closing:
                    depth, end = depth + 1, opening + 2
                else:
                    depth, end = depth - 1, closing + 2
        elif kind == "int" and int(value) >= 2**31:
            raise SpecError(f"HOA: integer {value} is not below 2^31", Location(file, line, column))
        elif kind == "word":
            tokens.append(Token("BOOL" if value in ("t", "f") else "IDENT", value, line, column))
        elif kind == "marker":
            tokens.append(Token(value.strip("-"), value, line, column))
        elif kind == "string":
            tokens.append(Token("STRING", _unescape(value[1:-1]), line, column))
        elif kind == "header":
            tokens.append(Token("HEADER", value[:-1], line, column))
        if kind in kinds and kind not in ("string", "header"):
            tokens.append(Token(kinds[kind], value, line, column))
        newlines = text.count("\n", pos, end)
        if newlines:
            line += newlines
            line_start = text.rfind("\n", pos, end) + 1
        pos = end
    tokens.append(Token("EOF", "", line, pos - line_start + 1))
    return tokens


class _Parser:
    def __init__(self, tokens: list[Token], file: Path | None):
        self.tokens = tokens
        self.i = 0
        self.file = file
        self.aliases: dict[str, Label] = {}
        self.n_aps = 0

    @property
    def token(self) -> Token:
        return self.tokens[self.i]

    def fail(self, message: str, token: Token | None = None, hint: str | None = None) -> SpecError:
        token = token or self.token
        return SpecError(f"HOA: {message}", Location(self.file, token.line, token.column), hint)

    def take(self, kind: str, value: str | None = None, what: str | None = None) -> Token:
        token = self.token
        if token.kind != kind or (value is not None and token.value != value):
            wanted = what or (repr(value) if value else kind.lower())
            found = "end of file" if token.kind == "EOF" else repr(token.value)
            raise self.fail(f"expected {wanted}, found {found}")
        self.i += 1
        return token

    def at(self, kind: str, value: str | None = None) -> bool:
        return self.token.kind == kind and (value is None or self.token.value == value)

    def integer(self, what: str) -> int:
        return int(self.take("INT", what=what).value)

    # label-expr ::= or-expr; "!" binds tighter than "&", which binds tighter than "|".
    def label(self) -> Label:
        left = self.conjunction()
        while self.at("PUNCT", "|"):
            self.i += 1
            left = ("or", left, self.conjunction())
        return left

    def conjunction(self) -> Label:
        left = self.atom()
        while self.at("PUNCT", "&"):
            self.i += 1
            left = ("and", left, self.atom())
        return left

    def atom(self) -> Label:
        token = self.token
        if self.at("PUNCT", "!"):
            self.i += 1
            return ("not", self.atom())
        if self.at("PUNCT", "("):
            self.i += 1
            inner = self.label()
            self.take("PUNCT", ")")
            return inner
        if token.kind == "BOOL":
            self.i += 1
            return (token.value,)
        if token.kind == "INT":
            self.i += 1
            if int(token.value) >= self.n_aps:
                raise self.fail(f"atomic proposition {token.value} is not declared (AP: has {self.n_aps})", token)
            return ("ap", int(token.value))
        if token.kind == "ANAME":
            self.i += 1
            if token.value not in self.aliases:
                raise self.fail(f"unknown alias {token.value}", token, did_you_mean(token.value, self.aliases))
            return self.aliases[token.value]
        raise self.fail(f"expected a label expression, found {token.value!r}")

    def acceptance(self) -> Label:
        left = self.acc_conjunction()
        while self.at("PUNCT", "|"):
            self.i += 1
            left = ("or", left, self.acc_conjunction())
        return left

    def acc_conjunction(self) -> Label:
        left = self.acc_atom()
        while self.at("PUNCT", "&"):
            self.i += 1
            left = ("and", left, self.acc_atom())
        return left

    def acc_atom(self) -> Label:
        token = self.token
        if self.at("PUNCT", "("):
            self.i += 1
            inner = self.acceptance()
            self.take("PUNCT", ")")
            return inner
        if token.kind == "BOOL":
            self.i += 1
            return (token.value,)
        if token.kind == "IDENT" and token.value in ("Inf", "Fin"):
            self.i += 1
            self.take("PUNCT", "(")
            negated = self.at("PUNCT", "!")
            if negated:
                self.i += 1
            number = self.integer("an acceptance set number")
            self.take("PUNCT", ")")
            return (token.value, number, negated)
        raise self.fail(f"expected Inf(n), Fin(n), t or f in the acceptance condition, found {token.value!r}")

    def state_conjunction(self) -> tuple[int, ...]:
        states = [self.integer("a state number")]
        while self.at("PUNCT", "&"):
            self.i += 1
            states.append(self.integer("a state number"))
        return tuple(states)

    def acc_signature(self) -> tuple[int, ...]:
        if not self.at("PUNCT", "{"):
            return ()
        self.i += 1
        sets = []
        while self.at("INT"):
            sets.append(self.integer("an acceptance set number"))
        self.take("PUNCT", "}", what="'}' closing the acceptance sets")
        return tuple(sets)

    def values(self) -> tuple[Token, ...]:
        out = []
        while self.token.kind in ("STRING", "INT", "BOOL", "IDENT"):
            out.append(self.token)
            self.i += 1
        return tuple(out)

    def automaton(self) -> HoaAutomaton:
        first = self.take("HEADER", "HOA", what="'HOA: v1' at the start of the file")
        version = self.take("IDENT", what="a format version")
        if version.value != "v1":
            raise self.fail(f"format version {version.value!r} is not supported (gisynth reads HOA v1)", version)
        headers: dict[str, list[tuple[Token, ...]]] = {"HOA": [(first, version)]}
        n_states: int | None = None
        start: list[tuple[int, ...]] = []
        aps: tuple[str, ...] = ()
        acceptance: Label | None = None
        n_sets = 0
        name = None
        while self.at("HEADER"):
            key = self.take("HEADER")
            if key.value in headers and key.value not in ("Start", "Alias", "properties"):
                raise self.fail(f"header {key.value}: given twice", key)
            if key.value == "States":
                n_states = self.integer("the number of states")
                values: tuple[Token, ...] = (key,)
            elif key.value == "Start":
                start.append(self.state_conjunction())
                values = (key,)
            elif key.value == "AP":
                count = self.integer("the number of atomic propositions")
                names = []
                while self.at("STRING"):
                    names.append(self.take("STRING").value)
                if len(names) != count:
                    raise self.fail(f"AP: declares {count} propositions but names {len(names)}", key)
                if len(set(names)) != len(names):
                    raise self.fail("AP: the proposition names are not all different", key)
                aps = tuple(names)
                self.n_aps = count
                values = (key,)
            elif key.value == "Alias":
                alias = self.take("ANAME", what="an alias name (@name)")
                if alias.value in self.aliases:
                    raise self.fail(f"alias {alias.value} is defined twice", alias)
                self.aliases[alias.value] = self.label()
                values = (key,)
            elif key.value == "Acceptance":
                n_sets = self.integer("the number of acceptance sets")
                acceptance = self.acceptance()
                values = (key,)
            elif key.value == "name":
                name = self.take("STRING", what="a quoted name").value
                values = (key,)
            else:
                if key.value[0].isupper() and key.value not in ("HOA",):
                    raise self.fail(f"header {key.value}: is not known to gisynth and may change the "
                                    "automaton's meaning", key)
                values = (key,) + self.values()
            headers.setdefault(key.value, []).append(values)
        if acceptance is None:
            raise self.fail("missing header 'Acceptance:' (required by HOA v1)")
        self.take("BODY", what="'--BODY--'")
        states: dict[int, HoaState] = {}
        while self.at("HEADER", "State"):
            key = self.take("HEADER")
            label = None
            if self.at("PUNCT", "["):
                self.i += 1
                label = self.label()
                self.take("PUNCT", "]")
            number_token = self.token
            number = self.integer("a state number")
            state_name = self.take("STRING").value if self.at("STRING") else None
            state_acc = self.acc_signature()
            if number in states:
                raise self.fail(f"state {number} is defined twice (first at line {states[number].line})", number_token)
            edges = []
            while self.at("PUNCT", "[") or self.at("INT"):
                edge_token = self.token
                edge_label = None
                if self.at("PUNCT", "["):
                    self.i += 1
                    edge_label = self.label()
                    self.take("PUNCT", "]")
                targets = self.state_conjunction()
                edges.append(HoaEdge(edge_label, targets, self.acc_signature(), edge_token.line, edge_token.column))
            states[number] = HoaState(number, state_name, label, state_acc, tuple(edges), key.line, key.column)
        if self.at("ABORT"):
            raise self.fail("the automaton was aborted by the tool that wrote it (--ABORT--)")
        self.take("END", what="'State:' or '--END--'")
        if not self.at("EOF"):
            raise self.fail("text after '--END--': gisynth reads one automaton per file")
        highest = max([s for conj in start for s in conj] + list(states)
                      + [t for s in states.values() for e in s.edges for t in e.targets], default=-1)
        if n_states is None:
            n_states = highest + 1
        return self.finish(n_states, start, aps, n_sets, acceptance, states, name, headers)

    def finish(self, n_states: int, start: list[tuple[int, ...]], aps: tuple[str, ...], n_sets: int,
               acceptance: Label, states: dict[int, HoaState], name: str | None,
               headers: dict[str, list[tuple[Token, ...]]]) -> HoaAutomaton:
        def check_state(number: int, line: int, column: int, what: str) -> None:
            if number >= n_states:
                raise SpecError(f"HOA: {what} {number} is not below States: {n_states}",
                                Location(self.file, line, column))

        for state in states.values():
            check_state(state.index, state.line, state.column, "state")
            implicit = state.label is None and all(e.label is None for e in state.edges)
            if state.label is not None and any(e.label is not None for e in state.edges):
                raise SpecError(f"HOA: state {state.index} has a label, so its edges may not have one",
                                Location(self.file, state.line, state.column))
            if (state.label is None and any(e.label is None for e in state.edges)
                    and not implicit):
                raise SpecError(f"HOA: state {state.index} mixes labelled and unlabelled edges",
                                Location(self.file, state.line, state.column))
            for edge in state.edges:
                for t in edge.targets:
                    check_state(t, edge.line, edge.column, "edge target")
            if implicit and state.edges and len(state.edges) != 1 << len(aps):
                raise SpecError(f"HOA: state {state.index} has {len(state.edges)} unlabelled edges; implicit "
                                f"labels need exactly 2^{len(aps)} = {1 << len(aps)}",
                                Location(self.file, state.line, state.column))
            for where, sets in [(state, state.acceptance)] + [(e, e.acceptance) for e in state.edges]:
                for number in sets:
                    if number >= n_sets:
                        raise SpecError(f"HOA: acceptance set {number} is not below Acceptance: {n_sets}",
                                        Location(self.file, where.line, where.column))
        return HoaAutomaton(self.file, n_states, tuple(start), aps, n_sets, acceptance,
                            tuple(states[q] for q in sorted(states)), name,
                            {k: tuple(v) for k, v in headers.items()})


def parse_hoa(text: str, file: Path | None = None) -> HoaAutomaton:
    """Parse one HOA v1 automaton; ``file`` names it in messages.

    >>> a = parse_hoa('HOA: v1 States: 1 Start: 0 AP: 1 "x" Acceptance: 1 Inf(0) '
    ...               '--BODY-- State: 0 {0} [0] 0 --END--')
    >>> a.n_states, a.propositions, a.states[0].acceptance
    (1, ('x',), (0,))
    """
    return _Parser(tokenize(text, file), file).automaton()


def read_hoa(path: Path | str) -> HoaAutomaton:
    """Read and parse a HOA file (refusing a missing, oversize or non-UTF-8 file)."""
    return parse_hoa(read_input(path, "HOA file"), Path(path))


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
    aps = automaton.propositions
    return "states" if aps and all(p.startswith(STATE_PREFIX) for p in aps) else "actions"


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
    from gisynth.automata.task import TaskAutomaton  # late: task.py imports this module

    reads = _reads(automaton)
    symbols = agent.states if reads == "states" else agent.actions + environment.actions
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
    if not path.is_file():
        raise SpecError(f"no such HOA file {str(path)!r}", spec.source.locate(("task", "hoa")),
                        "a relative path is read from the spec's folder")
    return load_hoa_task(path, agent, environment)
