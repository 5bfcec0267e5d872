"""The agent's winning strategy as a BDD, and the states a play reaches under it.

Stage: ``SymbolicGame`` -> ``SymbolicStrategy``. ``moves`` relates each winning agent state to
the states its winning moves enter (current bits x the agent's and the task's next bits): for
reach a move from ring i into W_{i-1} (WS1*, eq. shortestws), for safety a move that stays in
the winning region. ``covered`` are the states a play reaches from the winning initial states
when the agent moves so and the environment any way, up to where the play is over (``ends``: the
target, or a stuck environment), as ``control.strategy_table`` covers the explicit strategy.
Nothing is enumerated; ``control.symbolic_table`` lists ``covered`` when a table is asked for.
"""

from __future__ import annotations

from dataclasses import dataclass

from gisynth.symbolic.bdd import BDD
from gisynth.symbolic.encoding import current, to_current, to_next
from gisynth.symbolic.game import TURN, SymbolicGame
from gisynth.errors import CompileError
from gisynth.symbolic.attractor import attractor, safety


@dataclass(frozen=True, eq=False)
class SymbolicStrategy:
    game: SymbolicGame
    winning: BDD                # the agent's winning states (reachable ones)
    rings: tuple[BDD, ...]      # reach: V_0 = F, V_1, ...; safety: none
    moves: BDD                  # turn, current bits x the agent's and task's next bits
    ends: BDD                   # winning states where the play is over
    covered: BDD

    def entered(self, source: BDD, via: BDD | None = None) -> BDD:
        """The states the strategy's moves from ``source`` (agent states) enter, by the action
        whose relation is ``via`` (``SymbolicPlayer.moves``) or by any."""
        m, game = self.game.manager, self.game
        moved = game.agent.fields + game.task.fields
        turn = {TURN.bits()[0]: True}
        moves = m.restrict(self.moves, turn) if via is None else m.restrict(self.moves, turn) & via
        after = m.and_exists(m.restrict(source, turn), moves, current(moved))
        return m.rename(after, to_current(moved)) & ~game.turn


def winning_strategy(game: SymbolicGame) -> SymbolicStrategy:
    """The strategy of the game's task (reach or safety) and its covered states (module docstring).

    Raises
    ------
    CompileError
        For another objective, whose strategy this module does not build yet.
    """
    m = game.manager
    if game.task.kind not in ("reach", "safety"):
        raise CompileError(f"the symbolic backend exports the strategy of reach and safety tasks only, not {game.task.kind}",
                           hint="use --backend explicit")
    states = game.reachable()
    moved = game.agent.fields + game.task.fields
    step = game.turn & game.agent.states & game.environment.states
    for relation in game.agent_steps.relations:
        step = step & relation

    def into(target: BDD) -> BDD:
        return step & m.rename(m.restrict(target, {TURN.bits()[0]: False}), to_next(moved))

    stuck = ~game.turn & ~game.pre("environment", m.true)
    if game.task.kind == "reach":
        rings = tuple(attractor(game, states & ~game.turn & game.task.final, states))
        won, moves = rings[0], m.false
        for ring in rings[1:]:
            moves = moves | (ring & into(won))
            won = won | ring
        ends = rings[0] | (won & stuck)
    else:
        rings = ()
        won = safety(game, game.task.marks, states)
        moves, ends = won & into(won), won & stuck
    strategy = SymbolicStrategy(game, won, rings, moves, ends, m.false)
    covered = frontier = game.initial & won
    while frontier != m.false:
        live = frontier & ~ends
        frontier = (strategy.entered(live) | game.post("environment", live)) & ~covered
        covered = covered | frontier
    return SymbolicStrategy(game, won, rings, moves, ends, covered)
