"""The HOA format (Hanoi Omega-Automata v1): a frozen ``HoaAutomaton`` whose states and edges
keep their lines, and the conventions gisynth reads and writes (``automata.hoa_parser`` reads
one, ``automata.hoa_task`` turns it into a task, ``report.hoa`` writes one). The conventions
(docs/export.md, "HOA"), so that a task survives the round trip:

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

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TypeAlias

from gisynth import limits
from gisynth.automata.hoa_tokens import Token
from gisynth.errors import Location

STATE_PREFIX = "at_"
READS_HEADER = "gisynth-reads"
INITIAL_HEADER = "gisynth-initial"
# Depth of a label's tree once aliases are expanded and chains balanced; the evaluators recurse.
MAX_LABEL_DEPTH = 4 * limits.MAX_NESTING

WORDS_HEADER = "gisynth-words"

# A label is a small tree: ("t",), ("f",), ("ap", i), ("not", x), ("and", x, y), ("or", x, y),
# or ("val", i) for the i-th implicit label (exactly the propositions of bitset i hold); the
# acceptance condition's atoms are ("Inf", n, negated) and ("Fin", n, negated). The operator says
# what the items are, as for an LTLf formula.
Label: TypeAlias = tuple[Any, ...]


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
