"""Plays on BDDs: ``gisynth solve --from STATE --backend symbolic`` walks one play of the game.

Stage: ``SymbolicGame`` + the agent's ``SymbolicStrategy`` (``symbolic.strategy``) and, from a
lost start, the environment's (``symbolic.counter``) + an initial state -> ``SymbolicPlay``, the
states as the explicit backend names them and the actions between them. The winner of the start
plays its strategy: the agent's down the rings (reach), inside its region (safety) or its
infinite objective's moves; the environment's out of Attr(F), down its attractor of the unsafe
states, or its dual objective's moves. The loser takes any move, but for the environment of a
won reach start, which holds the play off as long as it can (into the highest ring it has). The
play ends at the target, in an avoided (or unsafe) state, at a dead end, or where it repeats a
state (a lasso). Nothing is enumerated but the play: each step is a few conjunctions of one
state's cube with the partitioned relation, and where several successors qualify the least is
taken (the least values of the agent's, then the environment's, then the task's fields, as the
explicit backend orders its states; a field's bits are most significant first), so a play is
the same on every run. The environment's joint moves of several players have no name on this
backend (``JOINT``). Against GR(1) with several assumptions a lost start has no play (no
symbolic counter-strategy: ``symbolic.counter`` refuses in one line). The tests check every play
against the explicit game: each step is one of its edges, and the play ends as reported.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

from gisynth.errors import Location, SolveError, did_you_mean
from gisynth.spec.models import Spec
from gisynth.symbolic.bdd import BDD
from gisynth.symbolic.encoding import Field, current, to_current
from gisynth.symbolic.game import TURN, SymbolicGame, compile_symbolic
from gisynth.symbolic.interaction import blocked
from gisynth.symbolic.solution import MAX_LISTED, SymbolicSolution, solve_symbolic
from gisynth.symbolic.counter import counter_strategy
from gisynth.symbolic.strategy import SymbolicStrategy, bounded, winning_strategy
from gisynth.symbolic.strategy_moves import union

JOINT = "(joint move)"
ENDS = ("target", "cycle", "violation", "agent-stuck", "environment-stuck")


@dataclass(frozen=True)
class SymbolicPlay:
    """A play ``states[0] -actions[0]-> states[1] ...`` (states as (agent, environment, turn,
    task) names); ``won`` for the agent or not; with ``end`` "cycle", the last state repeats
    ``states[cycle_start]`` and the play goes on from there forever."""

    states: tuple[tuple[str, str, int, str], ...]
    actions: tuple[str, ...]
    won: bool
    end: str
    cycle_start: int | None = None

    def label(self, i: int) -> str:
        a, e, c, t = self.states[i]
        return f"({a}, {e}, {c}, {t})"


def _least(game: SymbolicGame, states: BDD) -> dict[str, bool]:
    """The least state of ``states`` (module docstring), as a full assignment of the state bits."""
    m = game.manager
    picked: dict[str, bool] = {}
    for field in (TURN,) + game.agent.fields + game.environment.fields + game.task.fields:
        for bit in field.bits():
            low = states & ~m.var(bit)
            picked[bit] = low == m.false
            states = states & m.var(bit) if picked[bit] else low
    return picked


class _Stepper:
    """One state's successors, by action: the cube conjoined with the mover's relations and that
    action's move where the other player does not block it (``symbolic.interaction.blocked``, so
    that of two actions with one effect the one taken is one the state allows)."""

    def __init__(self, spec: Spec, game: SymbolicGame):
        self.game = game
        self.joint = spec.environment.players is not None
        m = game.manager
        self.unblocked = {agent: tuple(move & ~stop for move, stop in zip(player.moves, blocked(m, spec, player, other, False)))
                          for agent, player, other in ((True, game.agent, game.environment),
                                                       (False, game.environment, game.agent))
                          if not (self.joint and not agent)}

    def successors(self, cube: BDD, agent: bool) -> list[tuple[str, BDD]]:
        game, m = self.game, self.game.manager
        player = game.agent if agent else game.environment
        moved: tuple[Field, ...] = game.agent.fields + game.task.fields if agent else game.environment.fields
        steps = game.agent_steps if agent else game.environment_steps
        here = m.restrict(cube, {TURN.bits()[0]: agent})
        for relation in steps.relations:
            here = here & relation
        flip = ~game.turn if agent else game.turn

        def entered(move: BDD) -> BDD:
            return m.rename(m.and_exists(here, move, current(moved)), to_current(moved)) & flip

        if self.joint and not agent:   # several environment players: their joint moves are not named
            return [(JOINT, entered(m.true))]
        return [(name, entered(via)) for name, via in zip(player.actions, self.unblocked[agent])]


def _ring(rings: Iterable[BDD], cube: BDD, false: BDD) -> int:
    return next((i for i, ring in enumerate(rings) if (ring & cube) != false), -1)


def symbolic_play(spec: Spec, strategy: SymbolicStrategy, counter: SymbolicStrategy | None, start: dict[str, bool],
                  max_turns: int = 100_000) -> SymbolicPlay:
    """The play of ``spec``'s game from the initial state ``start`` (a full assignment; module
    docstring), under the agent's ``strategy`` where it wins and the environment's ``counter``
    (``symbolic.counter``, needed only from a lost start) where it loses."""
    game, m = strategy.game, strategy.game.manager
    reach = game.task.kind == "reach"
    stepper = _Stepper(spec, game)
    cube = m.cube(start)
    won = (strategy.winning & cube) != m.false
    winner = strategy if won else counter
    assert winner is not None, "a lost start needs the environment's counter-strategy"
    violated = game.task.marks | game.task.lost if game.task.kind == "safety" else game.task.lost
    states = [_named(game, start)]
    actions: list[str] = []
    seen = {tuple(sorted(start.items())): 0}
    assignment = start
    while len(actions) < max_turns:
        agent = assignment[TURN.bits()[0]]
        if reach and (game.task.final & ~game.turn & cube) != m.false:   # F: V_0 (``symbolic.strategy``)
            return SymbolicPlay(tuple(states), tuple(actions), True, "target")
        if (violated & cube) != m.false:
            return SymbolicPlay(tuple(states), tuple(actions), False, "violation")
        moves = [(name, after) for name, after in stepper.successors(cube, agent) if after != m.false]
        if not moves:
            end = "agent-stuck" if agent else "environment-stuck"
            return SymbolicPlay(tuple(states), tuple(actions), not agent and game.dead_ends == "agent-wins", end)
        name, after = _choose(winner, moves, cube, agent, won, reach)
        assignment = _least(game, after)
        cube = m.cube(assignment)
        actions.append(name)
        states.append(_named(game, assignment))
        key = tuple(sorted(assignment.items()))
        if key in seen:
            return SymbolicPlay(tuple(states), tuple(actions), won, "cycle", seen[key])
        seen[key] = len(states) - 1
    raise SolveError(f"the play from {states[0]} is longer than {max_turns:,} turns", Location(path="start"))


def _choose(strategy: SymbolicStrategy, moves: list[tuple[str, BDD]], cube: BDD, agent: bool, won: bool,
            reach: bool) -> tuple[str, BDD]:
    """The move taken (the first action, in the spec's order, that enters the chosen successors)
    under the winner's ``strategy``: its own move where it is to move, the other's delay (reach
    won: into the highest ring) or any move else."""
    m = strategy.game.manager
    if agent == won:   # the winner moves
        wanted = strategy.entered(cube)
    elif won and reach:   # the environment delays: its successors of the highest ring
        rings = strategy.rings
        wanted = rings[max(_ring(rings, after, m.false) for _, after in moves)]
    else:
        wanted = m.true
    allowed = [(name, after & wanted) for name, after in moves if (after & wanted) != m.false] or moves
    least = _least(strategy.game, union([after for _, after in allowed], m.false))
    target = m.cube(least)
    return next((name, target) for name, after in allowed if (after & target) != m.false)


def _named(game: SymbolicGame, assignment: dict[str, bool]) -> tuple[str, str, int, str]:
    a, e, t = game.describe(assignment)
    return a, e, int(assignment[TURN.bits()[0]]), t


def play_from(spec: Spec, start: str) -> tuple[SymbolicSolution, SymbolicPlay]:
    """``solve --from START --backend symbolic``: the solution and the play from ``start``.

    Raises
    ------
    SolveError
        For a task other than reach or safety (no symbolic strategy to play yet), or a start that
        names no initial state.
    """
    game = compile_symbolic(spec)
    solution = solve_symbolic(spec, game)
    chosen = find_start(game, solution, start)
    strategy = bounded(winning_strategy, game)
    won = (strategy.winning & game.manager.cube(chosen)) != game.manager.false
    return solution, symbolic_play(spec, strategy, None if won else bounded(counter_strategy, game), chosen)


def find_start(game: SymbolicGame, solution: SymbolicSolution, start: str) -> dict[str, bool]:
    """The initial state named ``agent,environment`` or ``agent,environment,task`` (of several,
    the winning one of lowest rank, then the first in the explicit backend's order), as a full
    assignment.

    Raises
    ------
    SolveError
        If it names no initial state.
    """
    if solution.n_initial and not solution.initial:
        raise SolveError(f"the game has {solution.n_initial:,} initial states, more than the {MAX_LISTED:,} the symbolic "
                         "backend lists to find --from among", Location(path="start"), "use --backend explicit")
    rows = [r for r in solution.initial if start in (f"{r.agent},{r.environment}", f"{r.agent},{r.environment},{r.task}")]
    if not rows:
        names = [f"{r.agent},{r.environment}" for r in solution.initial[:1000]]
        raise SolveError(f"{start!r} is not an initial state (write agent,environment)", Location(path="start"),
                         did_you_mean(start, names))
    row = min(rows, key=lambda r: (not r.winning, r.rank or 0))
    return next(a for a in game.manager.assignments(game.initial, game.state_bits)
                if game.describe(a) == (row.agent, row.environment, row.task))
