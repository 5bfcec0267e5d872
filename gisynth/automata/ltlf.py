"""LTLf tasks: a formula over finite traces -> its minimal DFA, built by progression.

Stage: ``task: {ltlf: ...}`` -> ``TaskAutomaton`` (reach its accepting states). The translation
is formula progression (Bacchus and Kabanza 2000), the construction De Giacomo and Vardi use
for LTLf ("Linear temporal logic and linear dynamic logic on finite traces", IJCAI 2013;
"Synthesis for LTL and LDL on finite traces", IJCAI 2015): a DFA state is the obligation
formula the rest of the trace must meet, reading letter s moves it to ``progress(phi, s)``,
and a state accepts when the empty rest meets it (``accepts_empty``). Formulas are kept in
negation normal form with conjunctions and disjunctions as sets, so equal obligations are one
state and the construction ends (the closure is finite up to these identities); Moore
minimisation (``automata.dfa.minimize``) then gives the canonical minimal DFA, completed with
one rejecting sink when some letter leads nowhere.

Traces: a position is one symbol (an agent state entered, or an action), so a letter makes
exactly one proposition true. Reading states, the trace starts with the agent's starting
state, which is read into ``initial`` (as ``visit_all`` counts the start). X needs a next
position, WX does not; F f = true U f, G f = false R f.
"""

from __future__ import annotations

from collections import deque

import numpy as np

from gisynth.automata.dfa import DFA, minimize
from gisynth.automata.ltlf_parser import Formula, LtlfSyntaxError, parse_ltlf
from gisynth.automata.semiautomaton import Semiautomaton
from gisynth.automata.task_automaton import TaskAutomaton
from gisynth.errors import Location, SpecError, did_you_mean
from gisynth.spec.models import Spec

MAX_LTLF_STATES = 50_000
TRUE: Formula = ("true",)
FALSE: Formula = ("false",)
STATE_PREFIX = "at_"


def _junction(kind: str, parts: list[Formula]) -> Formula:
    unit, zero = (TRUE, FALSE) if kind == "and" else (FALSE, TRUE)
    flat: set[Formula] = set()
    for part in parts:
        if part == zero:
            return zero
        if part[0] == kind:
            flat |= part[1]
        elif part != unit:
            flat.add(part)
    if not flat:
        return unit
    if len(flat) == 1:
        return next(iter(flat))
    return (kind, frozenset(flat))


def nnf(formula: Formula, negated: bool = False) -> Formula:
    """Negation normal form: ``not`` only on propositions, F and G as U and R."""
    kind = formula[0]
    if kind in ("true", "false"):
        return (FALSE if kind == "true" else TRUE) if negated else formula
    if kind == "ap":
        return ("nap", formula[1]) if negated else formula
    if kind == "not":
        return nnf(formula[1], not negated)
    if kind in ("and", "or"):
        flipped = {"and": "or", "or": "and"}[kind] if negated else kind
        return _junction(flipped, [nnf(formula[1], negated), nnf(formula[2], negated)])
    if kind in ("X", "WX"):
        flipped = {"X": "WX", "WX": "X"}[kind] if negated else kind
        return (flipped, nnf(formula[1], negated))
    if kind == "F":
        return nnf(("U", TRUE, formula[1]), negated)
    if kind == "G":
        return nnf(("R", FALSE, formula[1]), negated)
    flipped = {"U": "R", "R": "U"}[kind] if negated else kind
    return (flipped, nnf(formula[1], negated), nnf(formula[2], negated))


NOT_LAST = ("U", TRUE, TRUE)   # F true: there is a position still to come
LAST = ("R", FALSE, FALSE)     # G false: there is none

# An obligation is a formula in disjunctive normal form: a set of clauses, each a set of atoms
# (NNF formulas whose top is not a junction), keeping only the minimal clauses. Atoms come from
# a finite set (literals, U and R subformulas, the arguments of X and WX), so there are finitely
# many obligations: this is what makes the construction end.
Obligation = frozenset[frozenset[Formula]]


def _minimal(clauses: set[frozenset[Formula]]) -> Obligation:
    return frozenset(c for c in clauses if not any(d < c for d in clauses))


def dnf(formula: Formula) -> Obligation:
    """``formula`` (NNF) as an obligation."""
    kind = formula[0]
    if kind == "true":
        return frozenset([frozenset()])
    if kind == "false":
        return frozenset()
    if kind == "or":
        return _minimal(set().union(*(dnf(part) for part in formula[1])))
    if kind == "and":
        clauses: set[frozenset[Formula]] = {frozenset()}
        for part in formula[1]:
            clauses = set(_minimal({c | d for c in clauses for d in dnf(part)}))
        return _minimal(clauses)
    return frozenset([frozenset([formula])])


def _step(atom: Formula, letter: str) -> Formula:
    """Progression of one atom through a position where exactly ``letter`` holds."""
    kind = atom[0]
    if kind == "ap":
        return TRUE if atom[1] == letter else FALSE
    if kind == "nap":
        return FALSE if atom[1] == letter else TRUE
    if kind == "X":
        return _junction("and", [atom[1], NOT_LAST])
    if kind == "WX":
        return _junction("or", [atom[1], LAST])
    left, right = _progress_formula(atom[1], letter), _progress_formula(atom[2], letter)
    if kind == "U":
        return _junction("or", [right, _junction("and", [left, atom])])
    return _junction("and", [right, _junction("or", [left, atom])])


def _progress_formula(formula: Formula, letter: str) -> Formula:
    if formula[0] in ("true", "false"):
        return formula
    if formula[0] in ("and", "or"):
        return _junction(formula[0], [_progress_formula(part, letter) for part in formula[1]])
    return _step(formula, letter)


def progress(obligation: Obligation, letter: str) -> Obligation:
    """What the rest of the trace must meet after a position where exactly ``letter`` holds."""
    clauses = [_junction("and", [_step(atom, letter) for atom in clause]) for clause in obligation]
    return dnf(_junction("or", clauses))


def _accepts_empty_atom(atom: Formula) -> bool:
    return atom[0] in ("WX", "R")


def accepts_empty(obligation: Obligation) -> bool:
    """Whether the empty rest of a trace meets the obligation (the trace may end here)."""
    return any(all(_accepts_empty_atom(a) for a in clause) for clause in obligation)


def obligation_text(obligation: Obligation) -> str:
    """A readable, stable name for an obligation."""
    if not obligation:
        return "false"
    clauses = sorted(" & ".join(sorted(text(a) for a in clause)) or "true" for clause in obligation)
    if len(clauses) == 1:
        return clauses[0]
    return " | ".join(f"({c})" if " & " in c else c for c in clauses)


def text(formula: Formula) -> str:
    """A readable name for an obligation (sorted, so names are stable)."""
    kind: str = formula[0]
    if kind in ("true", "false"):
        return kind
    if kind == "ap":
        return str(formula[1])
    if kind == "nap":
        return "!" + str(formula[1])
    if kind in ("and", "or"):
        joint = " & " if kind == "and" else " | "
        return "(" + joint.join(sorted(text(p) for p in formula[1])) + ")"
    if formula == NOT_LAST:
        return "X true"
    if formula == LAST:
        return "end"
    if kind in ("X", "WX"):
        return f"{kind} {text(formula[1])}"
    if kind == "U" and formula[1] == TRUE:
        return f"F {text(formula[2])}"
    if kind == "R" and formula[1] == FALSE:
        return f"G {text(formula[2])}"
    return f"({text(formula[1])} {kind} {text(formula[2])})"


def propositions(formula: Formula) -> set[str]:
    kind = formula[0]
    if kind == "ap":
        return {formula[1]}
    return set().union(*(propositions(f) for f in formula[1:] if isinstance(f, tuple)))


def ltlf_dfa(formula: Formula, letters: tuple[str, ...]) -> tuple[DFA, tuple[str, ...]]:
    """The minimal complete DFA of ``formula`` over one-proposition ``letters``, with a name
    per state (the obligation it stands for; the sink, if any, is last and named ``false``).

    >>> dfa, names = ltlf_dfa(parse_ltlf("F a & F b"), ("a", "b", "c"))
    >>> dfa.n_states, names[0]
    (4, 'F a & F b')
    """
    start = dnf(nnf(formula))
    index = {start: 0}
    order = [start]
    rows: list[list[int]] = []
    queue = deque([start])
    while queue:
        phi = queue.popleft()
        row = []
        for letter in letters:
            psi = progress(phi, letter)
            if psi not in index:
                if len(index) >= MAX_LTLF_STATES:
                    raise ValueError(f"the formula's automaton has more than {MAX_LTLF_STATES:,} states")
                index[psi] = len(order)
                order.append(psi)
                queue.append(psi)
            row.append(index[psi])
        rows.append(row)
    raw = DFA(letters, np.array(rows, dtype=np.int32).reshape(len(order), len(letters)), 0,
              np.array([accepts_empty(phi) for phi in order], dtype=bool))
    if not raw.final.any():  # the formula is unsatisfiable: one rejecting state
        return DFA(letters, np.zeros((1, len(letters)), dtype=np.int32), 0, np.zeros(1, dtype=bool)), ("false",)
    small = minimize(raw)
    names = [""] * small.n_states
    seen = {(0, 0)}
    pairs = deque([(0, 0)])  # (raw state, minimal state) in breadth-first order: first names win
    while pairs:
        q, m = pairs.popleft()
        if not names[m]:
            names[m] = obligation_text(order[q])
        for a in range(len(letters)):
            r, s = int(raw.next[q, a]), int(small.next[m, a])
            if s >= 0 and (r, s) not in seen:
                seen.add((r, s))
                pairs.append((r, s))
    table = small.next
    if (table < 0).any():
        sink = small.n_states
        table = np.vstack([np.where(table < 0, sink, table), np.full((1, len(letters)), sink, dtype=np.int32)])
        return DFA(letters, table, 0, np.append(small.final, False)), tuple(names) + ("false",)
    return small, tuple(names)


def ltlf_task(formula: Formula, reads: str, agent: Semiautomaton, environment: Semiautomaton) -> TaskAutomaton:
    """The task of reaching an accepting state of ``formula``'s minimal DFA.

    Raises
    ------
    ValueError
        Naming a proposition that is no symbol of the game, or an automaton over the size limit.
    """
    symbols = agent.states if reads == "states" else agent.actions + environment.actions
    letters = tuple(symbols)
    renamed: dict[str, str] = {}
    for p in sorted(propositions(formula)):
        if p in letters:
            renamed[p] = p
        elif reads == "states" and p.startswith(STATE_PREFIX) and p[len(STATE_PREFIX):] in letters:
            renamed[p] = p[len(STATE_PREFIX):]
        else:
            what = "agent state" if reads == "states" else "action"
            hint = did_you_mean(p, letters)
            raise ValueError(f"proposition {p!r} names no {what} of the game" + (f" ({hint})" if hint else ""))
    dfa, names = ltlf_dfa(_rename(formula, renamed), letters)
    initial = np.zeros((agent.n_states, dfa.n_states), dtype=bool)
    if reads == "states":
        initial[np.arange(agent.n_states), dfa.next[0]] = True
    else:
        initial[:, 0] = True
    return TaskAutomaton(names, letters, reads, np.array(dfa.next), initial, np.array(dfa.final))


def _rename(formula: Formula, names: dict[str, str]) -> Formula:
    if formula[0] == "ap":
        return ("ap", names[formula[1]])
    return (formula[0],) + tuple(_rename(f, names) if isinstance(f, tuple) else f for f in formula[1:])


def _formula_location(spec: Spec, path: tuple[str | int, ...], column: int) -> Location:
    """Where column ``column`` of the formula string is in the spec file (one-line scalars)."""
    where = spec.source.locate(path)
    if where.line is None or where.column is None or spec.source.file is None:
        return where
    try:
        line = spec.source.file.read_text(encoding="utf-8").splitlines()[where.line - 1]
    except (OSError, IndexError, UnicodeDecodeError):
        return where
    quote = 1 if line[where.column - 1:where.column] in ("'", '"') else 0
    return Location(where.file, where.line, where.column + quote + column - 1, where.path)


def spec_ltlf_task(spec: Spec, agent: Semiautomaton, environment: Semiautomaton) -> TaskAutomaton:
    """The task of a spec's ``task: {ltlf: ...}`` (a string, or ``{formula, reads}``)."""
    entry = spec.task.ltlf
    assert entry is not None
    path: tuple[str, ...]
    if isinstance(entry, str):
        formula_text, reads, path = entry, "states", ("task", "ltlf")
    else:
        formula_text, reads, path = entry.formula, entry.reads, ("task", "ltlf", "formula")
    try:
        formula = parse_ltlf(formula_text)
    except LtlfSyntaxError as error:
        raise SpecError(f"LTLf: {error}", _formula_location(spec, path, error.column)) from None
    try:
        return ltlf_task(formula, reads, agent, environment)
    except ValueError as error:
        raise SpecError(f"LTLf: {error}", spec.source.locate(path)) from None
