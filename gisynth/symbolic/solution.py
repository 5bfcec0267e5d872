"""Solve a spec on the symbolic backend: what ``gisynth solve --backend symbolic`` reports.

Stage: ``Spec`` -> ``SymbolicSolution`` (counts, and the initial states with their verdicts and
ranks, listed while there are at most ``MAX_LISTED`` of them; the counts are exact however many
there are). The explicit backend's ``solve.solution.Solution`` says the same for the same spec; the
tests in tests/symbolic check that they agree.
"""

from __future__ import annotations

from dataclasses import dataclass

from gisynth.spec.models import Spec
from gisynth.symbolic.bdd import full_table_is_an_error
from gisynth.symbolic.game import SymbolicGame, compile_symbolic
from gisynth.symbolic.solve import solve_game

MAX_LISTED = 10_000


@dataclass(frozen=True)
class SymbolicInitialState:
    agent: str
    environment: str
    task: str
    winning: bool
    rank: int | None


@dataclass(frozen=True)
class SymbolicSolution:
    name: str | None
    objective: str                 # reach, safety, buchi, cobuchi, parity or gr1
    states: int                    # reachable states of the game
    winning_states: int            # of them, won by the agent
    n_initial: int
    n_winning_initial: int
    max_rank: int | None
    initial: tuple[SymbolicInitialState, ...]   # empty when there are more than MAX_LISTED
    dead_ends: str

    @property
    def winning_fraction(self) -> float:
        return self.n_winning_initial / self.n_initial if self.n_initial else 0.0


def solve_symbolic(spec: Spec, game: SymbolicGame | None = None) -> SymbolicSolution:
    """Compile (unless ``game`` is given) and solve ``spec``'s game for its task.

    Raises
    ------
    SolveError
        When the BDDs outgrow the manager's node table (``symbolic.bdd.node_capacity``).
    """
    with full_table_is_an_error():
        return _solve(spec, compile_symbolic(spec) if game is None else game)


def _solve(spec: Spec, game: SymbolicGame) -> SymbolicSolution:
    m = game.manager
    states = game.reachable()
    won, rings = solve_game(game, states)
    n_initial = game.count(game.initial)
    listed: list[SymbolicInitialState] = []
    if n_initial <= MAX_LISTED:
        fields = game.agent.fields + game.environment.fields + game.task.fields
        picked = sorted(m.assignments(game.initial, game.state_bits), key=lambda a: [f.decode(a) for f in fields])
        for assignment in picked:  # in the explicit backend's compile order: agent, environment, task
            cube = m.cube(assignment)
            rank = next((i for i, ring in enumerate(rings) if (ring & cube) != m.false), None)
            winning = (won & cube) != m.false
            listed.append(SymbolicInitialState(*game.describe(assignment), winning, rank if winning else None))
    return SymbolicSolution(spec.name, game.task.kind, game.count(states), game.count(won), n_initial,
                            game.count(game.initial & won), len(rings) - 1 if rings else None,
                            tuple(listed), game.dead_ends)
