"""The HOA reader: text -> a ``HoaAutomaton`` (``automata.hoa``), from the tokens of
``automata.hoa_tokens``.

Stage: a ``task: {hoa: FILE}`` file's text -> ``HoaAutomaton`` whose states and edges keep their
lines. Every problem is a ``SpecError`` naming the HOA file, line and column; labels are bounded
(``MAX_LABEL_DEPTH``, the size limits of ``gisynth.limits``) before anything recurses on them.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from pathlib import Path

from gisynth import limits
from gisynth.automata.hoa import MAX_LABEL_DEPTH, HoaAutomaton, HoaEdge, HoaState, Label
from gisynth.automata.hoa_tokens import Token, iter_tokens
from gisynth.errors import Location, SpecError, did_you_mean


class _Parser:
    def __init__(self, tokens: Iterator[Token], file: Path | None):
        self.tokens = tokens
        self.current = next(tokens)
        self.file = file
        self.aliases: dict[str, tuple[Label, int, int]] = {}   # name -> (label, depth, nodes)
        self.n_aps = 0
        self.depth = 0          # parentheses and negations open around the current token
        self.label_nodes = 0    # nodes of all labels so far, aliases expanded

    @property
    def token(self) -> Token:
        return self.current

    def advance(self) -> None:
        if self.current.kind != "EOF":
            self.current = next(self.tokens)

    def fail(self, message: str, token: Token | None = None, hint: str | None = None) -> SpecError:
        token = token or self.token
        return SpecError(f"HOA: {message}", Location(self.file, token.line, token.column), hint)

    def take(self, kind: str, value: str | None = None, what: str | None = None) -> Token:
        token = self.token
        if token.kind != kind or (value is not None and token.value != value):
            wanted = what or (repr(value) if value else kind.lower())
            found = "end of file" if token.kind == "EOF" else repr(token.value)
            raise self.fail(f"expected {wanted}, found {found}")
        self.advance()
        return token

    def at(self, kind: str, value: str | None = None) -> bool:
        return self.token.kind == kind and (value is None or self.token.value == value)

    def integer(self, what: str) -> int:
        return int(self.take("INT", what=what).value)

    # label-expr ::= or-expr; "!" binds tighter than "&", which binds tighter than "|". A chain
    # of one operator becomes a balanced tree, so that a long flat conjunction stays shallow for
    # the evaluators, which recurse; each sub-expression is parsed with its tree depth.
    def label(self) -> Label:
        return self.expression(self.atom)[0]

    def acceptance(self) -> Label:
        return self.expression(self.acc_atom)[0]

    def expression(self, atom: Callable[[], tuple[Label, int]]) -> tuple[Label, int]:
        disjuncts = [self.chain("and", "&", atom)]
        while self.at("PUNCT", "|"):
            self.advance()
            disjuncts.append(self.chain("and", "&", atom))
        return self.balanced("or", disjuncts)

    def chain(self, kind: str, operator: str, atom: Callable[[], tuple[Label, int]]) -> tuple[Label, int]:
        parts = [atom()]
        while self.at("PUNCT", operator):
            self.advance()
            parts.append(atom())
        return self.balanced(kind, parts)

    def balanced(self, kind: str, parts: list[tuple[Label, int]]) -> tuple[Label, int]:
        token = self.token
        while len(parts) > 1:
            paired = [((kind, a, b), max(da, db) + 1) for (a, da), (b, db) in zip(parts[::2], parts[1::2])]
            parts = paired + parts[len(paired) * 2:]
            self.count(len(paired), token)
        tree, depth = parts[0]
        if depth > MAX_LABEL_DEPTH:
            raise self.fail(f"expression nested more than {MAX_LABEL_DEPTH} deep once aliases are expanded", token)
        return tree, depth

    def count(self, nodes: int, token: Token) -> None:
        self.label_nodes += nodes
        if self.label_nodes > limits.MAX_HOA_LABEL_NODES:
            raise self.fail(f"label expressions have more than {limits.MAX_HOA_LABEL_NODES:,} nodes once aliases "
                            "are expanded", token)

    def nested(self, atom: Callable[[], tuple[Label, int]]) -> tuple[Label, int]:
        """The parenthesized expression at the current token, its nesting checked first."""
        self.depth += 1
        if self.depth > limits.MAX_NESTING:
            raise self.fail(f"parentheses and negations nested more than {limits.MAX_NESTING} deep")
        self.advance()
        inner = self.expression(atom)
        self.take("PUNCT", ")")
        self.depth -= 1
        return inner

    def atom(self) -> tuple[Label, int]:
        token = self.token
        if self.at("PUNCT", "!"):
            self.depth += 1
            if self.depth > limits.MAX_NESTING:
                raise self.fail(f"parentheses and negations nested more than {limits.MAX_NESTING} deep")
            self.advance()
            inner, depth = self.atom()
            self.depth -= 1
            self.count(1, token)
            return ("not", inner), depth + 1
        if self.at("PUNCT", "("):
            return self.nested(self.atom)
        self.count(1, token)
        if token.kind == "BOOL":
            self.advance()
            return (token.value,), 1
        if token.kind == "INT":
            self.advance()
            if int(token.value) >= self.n_aps:
                raise self.fail(f"atomic proposition {token.value} is not declared (AP: has {self.n_aps})", token)
            return ("ap", int(token.value)), 1
        if token.kind == "ANAME":
            self.advance()
            if token.value not in self.aliases:
                raise self.fail(f"unknown alias {token.value}", token, did_you_mean(token.value, self.aliases))
            label, depth, nodes = self.aliases[token.value]
            self.count(nodes - 1, token)
            return label, depth
        raise self.fail(f"expected a label expression, found {token.value!r}")

    def acc_atom(self) -> tuple[Label, int]:
        token = self.token
        if self.at("PUNCT", "("):
            return self.nested(self.acc_atom)
        if token.kind == "BOOL":
            self.advance()
            return (token.value,), 1
        if token.kind == "IDENT" and token.value in ("Inf", "Fin"):
            self.advance()
            self.take("PUNCT", "(")
            negated = self.at("PUNCT", "!")
            if negated:
                self.advance()
            number = self.integer("an acceptance set number")
            self.take("PUNCT", ")")
            return (token.value, number, negated), 1
        raise self.fail(f"expected Inf(n), Fin(n), t or f in the acceptance condition, found {token.value!r}")

    def state_conjunction(self) -> tuple[int, ...]:
        states = [self.integer("a state number")]
        while self.at("PUNCT", "&"):
            self.advance()
            states.append(self.integer("a state number"))
        return tuple(states)

    def acc_signature(self) -> tuple[int, ...]:
        if not self.at("PUNCT", "{"):
            return ()
        self.advance()
        sets = []
        while self.at("INT"):
            sets.append(self.integer("an acceptance set number"))
        self.take("PUNCT", "}", what="'}' closing the acceptance sets")
        return tuple(sets)

    def values(self) -> tuple[Token, ...]:
        out = []
        while self.token.kind in ("STRING", "INT", "BOOL", "IDENT"):
            out.append(self.token)
            self.advance()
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
                if n_states > limits.MAX_HOA_STATES:
                    raise self.fail(f"States: {n_states:,} is over the limit of {limits.MAX_HOA_STATES:,} states", key)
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
                before = self.label_nodes
                label, depth = self.expression(self.atom)
                self.aliases[alias.value] = (label, depth, self.label_nodes - before)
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
            state_label: Label | None = None
            if self.at("PUNCT", "["):
                self.advance()
                state_label = self.label()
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
                edge_label: Label | None = None
                if self.at("PUNCT", "["):
                    self.advance()
                    edge_label = self.label()
                    self.take("PUNCT", "]")
                targets = self.state_conjunction()
                edges.append(HoaEdge(edge_label, targets, self.acc_signature(), edge_token.line, edge_token.column))
            states[number] = HoaState(number, state_name, state_label, state_acc, tuple(edges), key.line, key.column)
        if self.at("ABORT"):
            raise self.fail("the automaton was aborted by the tool that wrote it (--ABORT--)")
        self.take("END", what="'State:' or '--END--'")
        if not self.at("EOF"):
            raise self.fail("text after '--END--': gisynth reads one automaton per file")
        highest = max([s for conj in start for s in conj] + list(states)
                      + [t for s in states.values() for e in s.edges for t in e.targets], default=-1)
        if n_states is None:
            n_states = highest + 1
            if n_states > limits.MAX_HOA_STATES:
                raise self.fail(f"state {highest:,} is over the limit of {limits.MAX_HOA_STATES:,} states")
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
    return _Parser(iter_tokens(text, file), file).automaton()

