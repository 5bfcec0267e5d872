"""Task automata of the infinite and safety task forms: ``patrol``, ``persist``, ``avoid``.

Stage: ``TaskSpec`` entries + the agent's semiautomaton -> ``TaskAutomaton`` with its
``Acceptance`` (``automata.acceptance``). Like the built finite tasks they read the agent states
entered, and the starting state counts as entered.

* ``patrol: [r_0, ..., r_{k-1}]``: generalized Büchi (each r_j infinitely often) through a
  counter: state j waits for r_j; entering it moves to j + 1, and the last one to the marked
  state "round", which waits for r_0 again. A run is marked infinitely often exactly when it
  enters every r_j infinitely often.
  Beside ``assume: [A...]`` (environment states or conditions) it is GR(1): the mark infinitely
  often, unless the environment sees some A_i only finitely often (``solve.gr1``).
* ``persist: [P...]``: co-Büchi: the task state says whether the agent is inside P.
* ``avoid: [U...]``: every task gets one more state, "violated", entered (for good) by entering
  a state of U. It is unsafe for safety and never accepting for the other objectives, and it is
  ``lost``: a play that enters it is lost even where a player is then stuck, whatever
  ``task.dead_ends`` says (the violation decides, as for ``avoid`` alone).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from gisynth.arrays import readonly
from gisynth.automata.acceptance import Acceptance
from gisynth.automata.semiautomaton import Semiautomaton
from gisynth.automata.task_automaton import TaskAutomaton

VIOLATED = "violated"


def _starts(table: np.ndarray, agent: Semiautomaton, start: int) -> np.ndarray:
    """I_s: the task state after the agent's starting state is read from ``start``."""
    initial = np.zeros((agent.n_states, table.shape[0]), dtype=bool)
    initial[np.arange(agent.n_states), table[start]] = True
    return initial


def patrol_task(agent: Semiautomaton, targets: list[tuple[str, np.ndarray]],
                assume: tuple[np.ndarray, ...] = ()) -> TaskAutomaton:
    """Visit each of ``targets`` (name, agent states) infinitely often (module docstring); with
    ``assume`` (environment states, per assumption), only while every assumption holds
    infinitely often (GR(1))."""
    k = len(targets)
    table = np.empty((k + 1, agent.n_states), dtype=np.int32)
    for j in range(k + 1):
        awaited = 0 if j == k else j
        table[j] = awaited
        table[j, targets[awaited][1]] = awaited + 1
    names = tuple(f"next {name}" for name, _ in targets) + ("round",)
    marks = np.zeros(k + 1, dtype=bool)
    marks[k] = True
    condition = Acceptance("gr1", marks, assume=assume) if assume else Acceptance("buchi", marks)
    return TaskAutomaton(names, agent.states, "states", table, _starts(table, agent, 0),
                         np.zeros(k + 1, dtype=bool), condition)


def persist_task(agent: Semiautomaton, inside: np.ndarray) -> TaskAutomaton:
    """Eventually stay inside the agent states ``inside`` forever (module docstring)."""
    table = np.vstack([inside, inside]).astype(np.int32)
    return TaskAutomaton(("outside", "inside"), agent.states, "states", table, _starts(table, agent, 0),
                         np.zeros(2, dtype=bool), Acceptance("cobuchi", np.array([False, True])))


def safe_task(agent: Semiautomaton) -> TaskAutomaton:
    """``avoid`` alone: one state, always safe, that ``with_avoid`` gives its unsafe sink."""
    table = np.zeros((1, agent.n_states), dtype=np.int32)
    return TaskAutomaton(("safe",), agent.states, "states", table, np.ones((agent.n_states, 1), dtype=bool),
                         np.zeros(1, dtype=bool), Acceptance("safety", np.zeros(1, dtype=bool)))


def with_avoid(task: TaskAutomaton, agent: Semiautomaton, bad: np.ndarray) -> TaskAutomaton:
    """``task`` with the absorbing, lost sink "violated", entered by entering an agent state of ``bad``."""
    n = task.n_states
    table = np.vstack([task.next, np.full((1, task.next.shape[1]), n, dtype=np.int32)])
    table[:, bad] = n
    initial = np.hstack([task.initial, np.zeros((agent.n_states, 1), dtype=bool)])
    initial[bad] = False
    initial[bad, n] = True
    condition = task.condition()
    marks = np.append(condition.marks, condition.kind == "safety")
    priority = None if condition.priority is None else np.append(condition.priority, 1).astype(np.int32)
    lost = np.zeros(n, dtype=bool) if task.lost is None else task.lost
    return TaskAutomaton(task.states + (VIOLATED,), task.symbols, task.reads, table, initial,
                         np.append(task.final, False), replace(condition, marks=marks, priority=priority),
                         readonly(np.append(lost, True)), task.parts,
                         None if task.visited is None else np.append(task.visited, 0))
