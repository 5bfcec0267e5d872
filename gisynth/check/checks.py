"""The checks of ``gisynth check``, one function per idea, each returning findings.

Stage: a spec file -> ``SpecCheck`` (its findings, and whether it could be read at all). The
checks run in pipeline order and stop at the first stage that fails, since later ones need its
result: reading (YAML) -> shape and references (schema) -> automata (determinism, HOA task) ->
reachability of each automaton's states -> the declared adversary class -> the game (is an
initial state winning?). Levels are chosen so CI fails only on what makes a spec wrong or
misleading (docs/check.md).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from gisynth.automata.dfa import reachable_states
from gisynth.automata.semiautomaton import Semiautomaton, observable_alphabet
from gisynth.check.findings import ERROR, INFO, WARNING, Finding
from gisynth.errors import GisynthError, Location, SpecError
from gisynth.game.product import DEFAULT_MAX_STATES
from gisynth.pipeline import Model, build_model, compile_game
from gisynth.solve.objective import solve_objective
from gisynth.spec.load import spec_from_data
from gisynth.spec.models import Spec
from gisynth.spec.source import read_yaml


@dataclass(frozen=True)
class SpecCheck:
    """The findings for one spec file; ``readable`` is False when it is not even YAML."""

    file: Path
    findings: tuple[Finding, ...]
    readable: bool


def unreachable_player_states(spec: Spec, player: Semiautomaton, section: str) -> list[Finding]:
    """A warning for each state no word reaches from the player's legitimate initial states."""
    seen = reachable_states(player.next, player.initial)
    return [Finding(WARNING, f"state {player.states[q]!r} is not reachable from the initial states",
                    spec.source.locate((section, "states", int(q))), "remove it or add a move into it")
            for q in np.flatnonzero(~seen)]


def unreachable_task_states(spec: Spec, model: Model) -> list[Finding]:
    """For a task written out (``fsa``) or read from HOA: states no symbol sequence reaches
    from the initial states of the agent's initial states, and a task that cannot be done.

    The built tasks (``visit_all`` ...) are left alone: they have every subset or prefix as a
    state by construction, whatever the agent can start in.
    """
    task = model.task
    if spec.task.fsa is None and spec.task.hoa is None:
        return []
    starts = np.flatnonzero(task.initial[model.agent.initial].any(axis=0))
    seen = reachable_states(task.next, starts)
    if spec.task.fsa is not None:
        where = [spec.source.locate(("task", "fsa", "states", q)) for q in range(task.n_states)]
        whole = spec.source.locate(("task", "fsa", "final"))
    else:
        where = _hoa_state_locations(spec, task.n_states)
        whole = spec.source.locate(("task", "hoa"))
    findings = [Finding(WARNING, f"task state {task.states[q]!r} is not reachable from the task's initial states",
                        where[q]) for q in np.flatnonzero(~seen)]
    if not (seen & task.condition().hopeful()).any():
        findings.append(Finding(WARNING, "no final task state is reachable: the task can never be done", whole))
    return findings


def _hoa_state_locations(spec: Spec, n_states: int) -> list[Location]:
    # The HOA file parsed once more, for the line of each "State:" (the task keeps no lines).
    from gisynth.automata.hoa import read_hoa

    path = Path(spec.task.hoa or "")
    if not path.is_absolute() and spec.source.file is not None:
        path = spec.source.file.parent / path
    automaton = read_hoa(path)
    lines = {s.index: Location(path, s.line, s.column) for s in automaton.states}
    return [lines.get(q, Location(path, 1, 1)) for q in range(n_states)]


def adversary_fit(spec: Spec, model: Model) -> list[Finding]:
    """Does the declared class fit the true environment (Sec. IV-C), and what is the smallest k?

    The language is the environment's admissible language from its initial states over the
    adversary's alphabet (silent action excluded), decided exactly by
    ``sl_class_of_semiautomaton``. A declared SL_k that does not fit is an error: the learner
    would never identify the environment (Thm. sl needs the true class).
    """
    from gisynth.inference.sl_class import sl_class_of_semiautomaton

    env = model.environment
    adversary = spec.adversary
    declared = adversary.alphabet if adversary is not None and adversary.alphabet else None
    alphabet, undeclared = observable_alphabet(env, declared)
    if undeclared:
        return [Finding(ERROR, "the environment takes actions outside the declared alphabet: "
                        + ", ".join(undeclared), spec.source.locate(("adversary", "alphabet")))]
    if adversary is not None and adversary.language_class != "sl":
        return [Finding(INFO, f"class {adversary.language_class} is not checked (only sl is decided)",
                        spec.source.locate(("adversary", "class")))]
    verdict = sl_class_of_semiautomaton(env.n_states, [env.actions[b] for b in alphabet],
                                        env.next[:, alphabet], env.initial)
    if adversary is None:
        found = f"SL_{verdict.k}" if verdict.is_sl else "not Strictly Local"
        hint = f"adversary: {{class: sl, k: {verdict.k}}} would fit" if verdict.is_sl else None
        return [Finding(INFO, f"no adversary class declared; the environment's language is {found}",
                        spec.source.locate(()), hint)]
    where = spec.source.locate(("adversary", "k"))
    k = adversary.k
    if not verdict.is_sl:
        return [Finding(ERROR, f"declared SL_{k}, but the environment's language is not Strictly Local "
                        "for any k", where, "a string extension learner for SL cannot identify it")]
    if verdict.k is not None and verdict.k > k:
        return [Finding(ERROR, f"declared SL_{k} does not fit: the environment's language is SL_{verdict.k} "
                        f"and not SL_{verdict.k - 1}", where, f"use k: {verdict.k}")]
    if verdict.k is not None and verdict.k < k:
        return [Finding(INFO, f"declared SL_{k} fits; the smallest k is {verdict.k}", where,
                        "a smaller k needs fewer observations")]
    return [Finding(INFO, f"declared SL_{k} fits and is the smallest k", where)]


def winning_start(spec: Spec, model: Model, max_states: int) -> list[Finding]:
    """Whether some initial state is winning (Thm. win: Attr(F) ∩ Q0 ≠ ∅, or the objective's region)."""
    game = compile_game(model, max_states)
    won = int(solve_objective(game, model.task.condition()).winning[game.initial].sum())
    total = len(game.initial)
    where = spec.source.locate(("task",))
    if won == 0:
        starts = "its initial state" if total == 1 else f"any of its {total} initial states"
        return [Finding(WARNING, f"no initial state is winning: the agent cannot force the task from {starts}", where)]
    return [Finding(INFO, f"{won} of {total} initial states are winning", where)]


def check_spec(path: Path | str, max_states: int = DEFAULT_MAX_STATES) -> SpecCheck:
    """All checks of one spec file, in pipeline order (module docstring)."""
    path = Path(path)
    try:
        data, source = read_yaml(path)
    except SpecError as error:
        return SpecCheck(path, (Finding.from_error(error),), readable=False)
    findings: list[Finding] = []
    try:
        spec = spec_from_data(data, source)
        model = build_model(spec)
        findings += unreachable_player_states(spec, model.agent, "agent")
        findings += unreachable_player_states(spec, model.environment, "environment")
        findings += unreachable_task_states(spec, model)
        findings += adversary_fit(spec, model)
        findings += winning_start(spec, model, max_states)
    except GisynthError as error:  # a load, determinism, HOA or compile problem: stop here
        finding = Finding.from_error(error)
        if finding.location.file is None:  # e.g. an empty Q0: name the spec it is about
            where = finding.location
            finding = Finding(ERROR, finding.message, Location(path, where.line, where.column, where.path), finding.hint)
        findings.append(finding)
    return SpecCheck(path, tuple(findings), readable=True)


def check_specs(paths: Sequence[Path | str], max_states: int = DEFAULT_MAX_STATES) -> tuple[SpecCheck, ...]:
    """``check_spec`` for each path, in the order given."""
    return tuple(check_spec(p, max_states) for p in paths)
