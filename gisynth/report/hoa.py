"""The task automaton A_s as a HOA v1 file: ``gisynth export hoa --what task``.

Stage: ``TaskAutomaton`` -> text. The conventions are the ones ``gisynth.automata.hoa`` reads
(docs/export.md, "HOA"), so ``export`` then ``task: {hoa: FILE}`` gives back the same task:

* one atomic proposition per symbol: the action's name, or ``at_q`` for "the agent enters
  agent state q" when the task reads states (``gisynth-reads:`` says which);
* compact edge labels: a state's symbols are grouped by target, one edge per group, labelled
  with the disjunction of its propositions and the negations of the groups written before it
  (``(0|3)&!1``); the largest group of a complete state comes last as "none of the others"
  (``!0&!1&!3``). A gisynth letter makes one proposition true, and for any letter at most one
  edge matches, so the automaton stays deterministic for tools that read letters as sets of
  propositions. An undefined transition has no edge (the word is rejected, as in the product);
* the acceptance of the task's condition (``automata.acceptance``), state-based: reach as
  ``Inf(0)`` with ``gisynth-words: finite`` (a word is accepted when its run ends in set 0),
  Büchi as ``Inf(0)``, co-Büchi as ``Fin(0)`` (set 0: the states outside the persist set),
  safety as ``Fin(0)`` (set 0: the unsafe states, which the task builders make absorbing),
  parity as ``parity max even``; GR(1) (patrol beside ``task.assume``) not at all, as its
  assumptions read the environment, which the task automaton does not (a ``CompileError``);
* every task initial state on a ``Start:`` line; when the start depends on the agent's initial
  state (I_s, as for ``visit_all``) the ignorable header ``gisynth-initial:`` maps each agent
  state to its start.
"""

from __future__ import annotations

import numpy as np

from gisynth.automata.hoa import INITIAL_HEADER, READS_HEADER, STATE_PREFIX, WORDS_HEADER
from gisynth.automata.task_automaton import TaskAutomaton
from gisynth.errors import CompileError


def quote(text: str) -> str:
    """A HOA (C-like) double-quoted string.

    >>> print(quote('say "hi"'))
    "say \\"hi\\""
    """
    escaped = text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n")
    return f'"{escaped}"'


def compact_labels(row: np.ndarray) -> list[tuple[str, int]]:
    """(label, target) edges for one task state's row (module docstring); proposition j is
    symbol j.

    >>> compact_labels(np.array([1, 0, 0, 0]))
    [('0', 1), ('!0', 0)]
    >>> compact_labels(np.array([2, -1, 2, 1]))
    [('3', 1), ('(0|2)&!3', 2)]
    """
    return table_labels(np.asarray(row).reshape(1, -1))[0]


def table_labels(table: np.ndarray) -> list[list[tuple[str, int]]]:
    """``compact_labels`` of every row of a task table. The cells are grouped by (state,
    target) and the groups ordered in a few numpy sorts over the whole table; Python only
    writes each group's label, so a table of 10^7 cells costs its groups, not its cells."""
    n, k = table.shape
    q, a = np.nonzero(table >= 0)  # in (state, symbol) order
    t = table[q, a].astype(np.int64)
    order = np.argsort(q * max(n, 1) + t, kind="stable")  # by state, then target; symbols stay ascending
    q, a, t = q[order], a[order], t[order]
    new = np.ones(len(q), dtype=bool)
    new[1:] = (q[1:] != q[:-1]) | (t[1:] != t[:-1])
    starts = np.flatnonzero(new)
    sizes = np.diff(np.append(starts, len(q)))
    group_state, group_target = q[starts], t[starts]
    # Within a state the smaller groups first, ties by target (the largest group last); the
    # groups are in (state, target) order already, so a stable sort by (state, size) does it.
    ranked = np.argsort(group_state.astype(np.int64) * (k + 1) + sizes, kind="stable").tolist()
    per_state = np.bincount(group_state, minlength=n).tolist()
    complete = (np.count_nonzero(table >= 0, axis=1) == k).tolist()
    symbols, starts_, sizes_, targets = a.tolist(), starts.tolist(), sizes.tolist(), group_target.tolist()
    props = [str(j) for j in range(k)]
    negated = ["!" + p for p in props]
    out: list[list[tuple[str, int]]] = []
    position = 0
    for state in range(n):
        edges: list[tuple[str, int]] = []
        earlier: list[int] = []
        count = per_state[state]
        for i, g in enumerate(ranked[position:position + count]):
            members = symbols[starts_[g]:starts_[g] + sizes_[g]]  # ascending: sorted by symbol within a group
            negations = [negated[x] for x in sorted(earlier)]
            if complete[state] and i == count - 1:
                label = "&".join(negations) or "t"
            else:
                first = props[members[0]] if len(members) == 1 else "(" + "|".join(props[x] for x in members) + ")"
                label = "&".join([first] + negations)
            edges.append((label, targets[g]))
            earlier += members
        position += count
        out.append(edges)
    return out


def _sets(task: TaskAutomaton) -> tuple[list[str], list[tuple[int, ...]]]:
    """The acceptance header lines and each state's acceptance sets."""
    condition = task.condition()
    n = task.n_states
    if condition.kind == "parity":
        priority = condition.priorities()
        top = int(priority.max(initial=0)) + 1
        return ([f"acc-name: parity max even {top}", f"Acceptance: {top} {_parity_max_even(top)}"],
                [(int(p),) for p in priority])
    marks = condition.marks
    if condition.kind == "gr1":
        raise CompileError("a GR(1) task (task.assume) reads the environment's states in its assumptions, "
                           "which a HOA file of the task automaton cannot say", hint="drop task.assume to export the patrol as Büchi")
    if condition.kind == "reach":
        head = ["acc-name: Buchi", "Acceptance: 1 Inf(0)", f"{WORDS_HEADER}: finite"]
    elif condition.kind == "buchi":
        head = ["acc-name: Buchi", "Acceptance: 1 Inf(0)", f"{WORDS_HEADER}: infinite"]
    elif condition.kind == "cobuchi":
        head, marks = ["acc-name: co-Buchi", "Acceptance: 1 Fin(0)"], ~marks
    else:  # safety: the unsafe states are visited finitely often, i.e. never (they absorb)
        head = ["acc-name: co-Buchi", "Acceptance: 1 Fin(0)"]
    return head, [(0,) if marks[q] else () for q in range(n)]


def _parity_max_even(n_sets: int) -> str:
    text = ""
    for i in range(n_sets):
        atom = f"Inf({i})" if i % 2 == 0 else f"Fin({i})"
        inner = f"({text})" if " " in text else text
        text = atom if not text else f"{atom} {'|' if i % 2 == 0 else '&'} {inner}"
    return text


def task_hoa(task: TaskAutomaton, agent_states: tuple[str, ...], name: str | None = None) -> str:
    """HOA v1 text of ``task``; ``agent_states`` name the rows of ``task.initial``.

    >>> import numpy as np
    >>> t = TaskAutomaton(("s0", "s1"), ("go",), "actions", np.array([[1], [1]]),
    ...                   np.array([[True, False]]), np.array([False, True]))
    >>> print(task_hoa(t, ("q",)).splitlines()[-3])
    State: 1 "s1" {0}
    """
    n, k = task.n_states, len(task.symbols)
    starts = [int(s) for s in np.flatnonzero(task.initial.any(axis=0))]
    lines = ["HOA: v1"]
    if name:
        lines.append(f"name: {quote(name)}")
    lines.append("tool: \"gisynth\"")
    lines.append(f"States: {n}")
    lines.extend(f"Start: {s}" for s in starts)
    propositions = [STATE_PREFIX + s if task.reads == "states" else s for s in task.symbols]
    lines.append(f"AP: {k}" + "".join(f" {quote(p)}" for p in propositions))
    acceptance, sets = _sets(task)
    words = [line for line in acceptance if line.startswith(WORDS_HEADER)]
    lines.extend(line for line in acceptance if line not in words)
    properties = "trans-labels explicit-labels state-acc" + (" deterministic" if len(starts) <= 1 else "")
    lines.append(f"properties: {properties}")
    lines.append(f"{READS_HEADER}: {task.reads}")
    lines.extend(words)
    rows = task.initial
    if not all(np.array_equal(rows[j], rows[0]) for j in range(len(rows))):
        pairs = [f"{quote(q1)} {s}" for j, q1 in enumerate(agent_states) for s in np.flatnonzero(rows[j])]
        lines.append(f"{INITIAL_HEADER}: " + " ".join(pairs))
    if words == [f"{WORDS_HEADER}: finite"]:
        lines.append("/* finite words: a word is accepted when its run ends in a state of set 0 */")
    lines.append("--BODY--")
    for q, edges in enumerate(table_labels(task.next)):
        marks = "".join(f" {{{' '.join(map(str, sets[q]))}}}" for _ in [0] if sets[q])
        lines.append(f"State: {q} {quote(task.states[q])}{marks}")
        lines.extend(f"[{label}] {target}" for label, target in edges)
    lines.append("--END--")
    return "\n".join(lines) + "\n"
