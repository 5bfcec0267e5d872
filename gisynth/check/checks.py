"""The checks of ``gisynth check``, one function per idea, each returning findings.

Stage: a spec file -> ``SpecCheck`` (its findings, and whether it could be read at all). The
checks run in pipeline order and stop at the first stage that fails, since later ones need its
result: reading (YAML) -> shape and references (schema) -> automata (determinism, HOA task) ->
reachability of each automaton's states -> the declared adversary class and whether learn can
run (``check.learnability``) -> the game (is an
initial state winning?). Levels are chosen so CI fails only on what makes a spec wrong or
misleading (docs/check.md).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from gisynth.automata.dfa import reachable_states
from gisynth.automata.model import Model, build_model
from gisynth.automata.semiautomaton import Semiautomaton
from gisynth.check.dead_ends import dead_end_findings
from gisynth.check.findings import ERROR, INFO, WARNING, Finding
from gisynth.check.learnability import learnability
from gisynth.check.no_ops import repeated_targets, resource_no_ops
from gisynth.errors import GisynthError, Location, SpecError
from gisynth.game.compiled import Game
from gisynth.game.product import DEFAULT_MAX_STATES
from gisynth.game.true_game import compile_game
from gisynth.report.wording import is_are
from gisynth.solve.attractor import attractor
from gisynth.solve.dead_ends import won_by_dead_ends
from gisynth.solve.objective import region_of, solve_objective
from gisynth.spec.load import spec_from_data
from gisynth.spec.models import Spec
from gisynth.spec.source import parse_yaml, read_yaml


@dataclass(frozen=True)
class SpecCheck:
    """The findings for one spec file; ``readable`` is False when it is not even YAML."""

    file: Path
    findings: tuple[Finding, ...]
    readable: bool


def unreachable_player_states(spec: Spec, player: Semiautomaton, section: str) -> list[Finding]:
    """A warning for each state no word reaches from the player's legitimate initial states."""
    seen = reachable_states(player.next, player.initial)
    if player.variables is not None and not seen.all():  # valuations: one finding, not one per state
        lost = np.flatnonzero(~seen)
        return [Finding(WARNING, f"{len(lost):,} of {player.n_states:,} states (valuations) are not reachable from "
                        f"the initial states, e.g. {player.states[int(lost[0])]}", spec.source.locate((section, "vars")),
                        "restrict them with 'where', or check the initial valuation and the guards")]
    return [Finding(WARNING, f"state {player.states[q]!r} is not reachable from the initial states",
                    spec.source.locate((section, "states", int(q))), "remove it or add a move into it")
            for q in np.flatnonzero(~seen)]


def never_enabled_moves(spec: Spec, player: Semiautomaton, section: str) -> list[Finding]:
    """A warning for each guarded move of a parametric player that no state enables (its guard
    never holds, or it always leads outside 'where'): a move written to no effect."""
    if player.variables is None:
        return []
    return [Finding(WARNING, f"move {player.actions[a]!r} is enabled at no state", spec.source.locate((section, "moves", player.actions[a])),
                    "its 'when' never holds, or every move it makes leaves 'where'")
            for a in range(len(player.actions)) if a != player.silent and not (player.next[:, a] >= 0).any()]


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
    from gisynth.automata.hoa_task import read_spec_hoa

    automaton = read_spec_hoa(spec)
    lines = {s.index: automaton.where(s.line, s.column) for s in automaton.states}
    return [lines.get(q, automaton.where(1, 1)) for q in range(n_states)]


def winning_start(spec: Spec, model: Model, max_states: int, game: Game | None = None) -> list[Finding]:
    """Whether some initial state is winning (Thm. win: Attr(F) ∩ Q0 ≠ ∅, or the objective's region)."""
    game = compile_game(model, max_states) if game is None else game
    condition = model.task.condition()
    rule = spec.task.dead_ends
    if condition.kind == "reach":
        region = attractor(game, dead_ends=rule)
    else:
        region = region_of(solve_objective(game, condition, dead_ends=rule), rule)
    won = int(region.winning[game.initial].sum())
    total = len(game.initial)
    where = spec.source.locate(("task",))
    if won == 0:
        starts = "its initial state" if total == 1 else f"any of its {total:,} initial states"
        return [Finding(WARNING, f"no initial state is winning: the agent cannot force the task from {starts}", where)]
    stuck = int(won_by_dead_ends(game, region, condition)[game.initial].sum())
    because = f" ({stuck:,} only because the environment can get stuck)" if stuck else ""
    verdict = "the initial state is winning" if total == 1 else f"{won:,} of {total:,} initial states {is_are(won)} winning"
    return [Finding(INFO, verdict + because, where)]


def shared_cell_starts(spec: Spec, model: Model, game: Game) -> list[Finding]:
    """A warning when two grid players may start on one cell: the collision rule keeps each
    from entering the other's cell, not from starting on it (TuLiP's gridworld counts such
    starts, so its map form keeps them: docs/gallery.md)."""
    if spec.agent.grid is None or spec.environment.grid is None or not spec.interaction.resources:
        return []
    starts = game.components[game.initial]
    agent, env = model.agent, model.environment
    shared = [(int(q1), int(q2)) for q1, q2 in starts[:, :2] if agent.blocks[q1] & env.blocks[q2]]
    if not shared:
        return []
    q1, q2 = shared[0]
    put = "puts" if len(shared) == 1 else "put"
    return [Finding(WARNING, f"{len(shared):,} of {len(game.initial):,} initial states {put} both players on one cell, "
                    f"e.g. agent {agent.states[q1]}, environment {env.states[q2]}: the collision rule keeps them from "
                    "entering each other's cell, not from starting on one", spec.source.locate(("environment", "grid")),
                    "list in environment.initial the cells it may start on, without the agent's")]


def check_spec(path: Path | str, max_states: int = DEFAULT_MAX_STATES, text: str | None = None) -> SpecCheck:
    """All checks of one spec file, in pipeline order (module docstring); ``text``, when given,
    is the spec itself (read from stdin) and ``path`` only names it."""
    path = Path(path)
    try:
        data, source = read_yaml(path) if text is None else parse_yaml(text, path)
    except SpecError as error:
        return SpecCheck(path, (Finding.from_error(error),), readable=False)
    findings: list[Finding] = []
    try:
        spec = spec_from_data(data, source)
        model = build_model(spec)
        findings += unreachable_player_states(spec, model.agent, "agent")
        findings += unreachable_player_states(spec, model.environment, "environment")
        findings += never_enabled_moves(spec, model.agent, "agent")
        findings += never_enabled_moves(spec, model.environment, "environment")
        findings += unreachable_task_states(spec, model)
        findings += resource_no_ops(spec, model)
        findings += repeated_targets(spec)
        findings += learnability(spec, model, max_states)
        game = compile_game(model, max_states)
        findings += dead_end_findings(spec, game)
        findings += shared_cell_starts(spec, model, game)
        findings += winning_start(spec, model, max_states, game)
    except GisynthError as error:  # a load, determinism, HOA or compile problem: stop here
        finding = Finding.from_error(error)
        if finding.location.file is None:  # e.g. an empty Q0: name the spec it is about
            where = finding.location
            finding = Finding(ERROR, finding.message, Location(path, where.line, where.column, where.path), finding.hint,
                              finding.rule)
        findings.append(finding)
    return SpecCheck(path, tuple(findings), readable=True)


def check_specs(paths: Sequence[Path | str], max_states: int = DEFAULT_MAX_STATES) -> tuple[SpecCheck, ...]:
    """``check_spec`` for each path, in the order given."""
    return tuple(check_spec(p, max_states) for p in paths)
