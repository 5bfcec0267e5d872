"""Both players' winning strategies for the infinite objectives on BDDs: Büchi, co-Büchi, parity, GR(1).

Stage: ``SymbolicGame`` + its reachable states -> ``Split`` (each player's region and moves, as
``symbolic.strategy_moves`` relations), memoryless on the product (the task state is the memory:
patrol's counter says which target the play heads for). First the dead ends, as
``symbolic.solve.settle_dead_ends`` settles them: the agent attracts to the stuck environment
states it wins, the environment to its seeds (a stuck agent, a lost state, a stuck environment
under ``agent-loses``), and from a lost state anywhere (every move stays lost). Then, on the total
subgame left:

* Büchi for player p (the agent's patrol; ``symbolic.counter`` ranks the environment's against persist): attract to B inside
  p's region, and from B stay in it;
* co-Büchi for p (the agent's persist, the environment against patrol), from the opponent's
  Büchi rounds (``symbolic.buchi.buchi_rounds``): in each round's trap T stay in T (T avoids the
  opponent's marks), and attract to T from the rest of what the round removed; a play only ever
  moves to a round removed earlier, so it ends in one trap;
* parity: Zielonka's strategies (``symbolic.parity.zielonka_split``);
* GR(1), the agent: from J, stay in Z; elsewhere, at the least ring Y_r and the least i with
  the state in X_{r,i}, from the ring's start move down into Y_{r-1}, else stay in X_{r,i}
  (where assumption i is violated), as omega and slugs extract it (``symbolic.gr1.gr1_rings``).
  The rank (r, i) never grows until J, so a play that stops seeing J stays outside A_i. The
  environment, against one assumption A: Zielonka's strategy for the parity game J 2, A 1, else 0
  (see J finitely often, A infinitely often: memoryless); against several it must remember the
  assumption it owes next, which the product's states do not hold, so it is refused.
"""

from __future__ import annotations

from gisynth.errors import CompileError
from gisynth.symbolic.attractor import PLAYERS
from gisynth.symbolic.bdd import BDD
from gisynth.symbolic.buchi import buchi_rounds
from gisynth.symbolic.game import SymbolicGame
from gisynth.symbolic.gr1 import gr1_rings
from gisynth.symbolic.parity import Split, zielonka_split
from gisynth.symbolic.solve import settle_dead_ends
from gisynth.symbolic.strategy_moves import Mover, attract_rings, union


def infinite_split(game: SymbolicGame, states: BDD, player: str) -> Split:
    """Both regions of the reachable ``states``, and ``player``'s strategy in its region (the
    other player's moves are left false; module docstring).

    Raises
    ------
    CompileError
        For the environment's strategy against GR(1) with several assumptions, which needs a
        memory the product lacks.
    """
    m, task = game.manager, game.task
    if player == "environment" and task.kind == "gr1" and len(task.assume) > 1:
        raise CompileError("the environment's winning strategy against GR(1) with several assumptions (task.assume) "
                           "needs a memory of the assumption it owes next, which the symbolic backend does not build yet",
                           hint="keep one assumption for a counter-strategy")
    mover = Mover(game, player)
    won, rest = settle_dead_ends(game, states)
    stuck = states & ~(game.pre("agent", states) | game.pre("environment", states))
    spoiling = attract_rings(game, "environment", (stuck | task.lost) & ~won, states & ~won)
    lost = union(spoiling, m.false)
    if player == "agent":
        moves = mover.descend(attract_rings(game, "agent", won & stuck, states))
    else:
        moves = mover.descend(spoiling) | mover.stay(spoiling[0], lost)
    if task.kind == "gr1" and player == "agent":
        region, core = _gr1(game, mover, rest)
    elif task.kind in ("gr1", "parity"):
        split = zielonka_split(game, task.priorities if task.kind == "parity" else _one_assumption(game), rest)
        region, core = split.won["agent"], split.moves[player]
    else:
        buchi_player, marks = ("agent", task.marks) if task.kind == "buchi" else ("environment", ~task.marks)
        within, rounds = buchi_rounds(game, buchi_player, marks, rest)
        region = within if buchi_player == "agent" else rest & ~within
        core = _buchi_moves(game, mover, marks, within) if player == buchi_player else _cobuchi_moves(game, mover, rounds)
    won_by = {"agent": won | region, "environment": lost | (rest & ~region)}
    moves_by = {p: moves | core if p == player else m.false for p in PLAYERS}
    return Split(won_by, moves_by)


def _one_assumption(game: SymbolicGame) -> tuple[tuple[int, BDD], ...]:
    """GR(1) with one assumption A as max-parity: J 2, A outside J 1, the rest 0 (the environment
    wins by seeing J finitely often and A infinitely often), so Zielonka's strategy is its own."""
    guarantee, (assumption,) = game.task.marks, game.task.assume
    return (2, guarantee), (1, assumption & ~guarantee), (0, ~assumption & ~guarantee)


def _buchi_moves(game: SymbolicGame, mover: Mover, accepting: BDD, region: BDD) -> BDD:
    """Attract to ``accepting`` inside ``region`` (the mover's Büchi region, a trap for the
    opponent), and stay in the region from it."""
    rings = attract_rings(game, mover.player, accepting & region, region)
    return mover.descend(rings) | mover.stay(rings[0], region)


def _cobuchi_moves(game: SymbolicGame, mover: Mover, rounds: list[tuple[BDD, BDD]]) -> BDD:
    """The mover's co-Büchi strategy from the opponent's Büchi rounds (module docstring)."""
    moves = game.manager.false
    for trap, within in rounds:
        moves = moves | mover.stay(trap, trap) | mover.descend(attract_rings(game, mover.player, trap, within))
    return moves


def _gr1(game: SymbolicGame, agent: Mover, rest: BDD) -> tuple[BDD, BDD]:
    """The agent's GR(1) region and strategy from the fixpoint's rings (module docstring)."""
    task = game.task
    rings = gr1_rings(game, task.marks, task.assume, rest)
    z = rings.ys[-1]
    done = z & task.marks & game.turn
    moves = agent.stay(done, z)
    for r in range(1, len(rings.ys)):
        start = rings.starts[r - 1]
        for x in rings.xs[r - 1]:
            here = x & rings.ys[r] & game.turn & ~done
            moves = moves | agent.stay(here & start, rings.ys[r - 1]) | agent.stay(here & ~start, x)
            done = done | here
    return z, moves
