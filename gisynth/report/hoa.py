"""The task automaton A_s as a HOA v1 file: ``gisynth export hoa --what task``.

Stage: ``TaskAutomaton`` -> text. The conventions are the ones ``gisynth.automata.hoa`` reads
(docs/export.md, "HOA"), so ``export`` then ``task: {hoa: FILE}`` gives back the same language:

* one atomic proposition per symbol: the action's name, or ``at_q`` for "the agent enters
  agent state q" when the task reads states (``gisynth-reads:`` says which);
* one edge per defined transition, labelled with the conjunction that selects exactly its
  symbol (``0&!1&!2``), so the automaton stays deterministic for tools that read letters as
  sets of propositions; an undefined transition has no edge (the word is rejected, as in the
  standard product);
* finite-word acceptance as state-based Büchi: ``acc-name: Buchi``, ``Acceptance: 1 Inf(0)``,
  the final states in set 0, and a comment that says the reading is "ends in set 0";
* every task initial state on a ``Start:`` line; when the start depends on the agent's initial
  state (I_s, as for ``visit_all``) the ignorable header ``gisynth-initial:`` maps each agent
  state to its start.
"""

from __future__ import annotations

import numpy as np

from gisynth.automata.hoa import INITIAL_HEADER, READS_HEADER, STATE_PREFIX
from gisynth.automata.task import TaskAutomaton


def quote(text: str) -> str:
    """A HOA (C-like) double-quoted string.

    >>> print(quote('say "hi"'))
    "say \\"hi\\""
    """
    escaped = text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n")
    return f'"{escaped}"'


def _selector(a: int, n: int) -> str:
    return "&".join(str(j) if j == a else f"!{j}" for j in range(n))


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
    lines.append("acc-name: Buchi")
    lines.append("Acceptance: 1 Inf(0)")
    properties = "trans-labels explicit-labels state-acc" + (" deterministic" if len(starts) <= 1 else "")
    lines.append(f"properties: {properties}")
    lines.append(f"{READS_HEADER}: {task.reads}")
    rows = task.initial
    if not all(np.array_equal(rows[j], rows[0]) for j in range(len(rows))):
        pairs = [f"{quote(q1)} {s}" for j, q1 in enumerate(agent_states) for s in np.flatnonzero(rows[j])]
        lines.append(f"{INITIAL_HEADER}: " + " ".join(pairs))
    lines.append("/* finite words: a word is accepted when its run ends in a state of set 0 */")
    lines.append("--BODY--")
    for q in range(n):
        lines.append(f"State: {q} {quote(task.states[q])}" + (" {0}" if task.final[q] else ""))
        for a in range(k):
            target = int(task.next[q, a])
            if target >= 0:
                lines.append(f"[{_selector(a, k)}] {target}")
    lines.append("--END--")
    return "\n".join(lines) + "\n"
