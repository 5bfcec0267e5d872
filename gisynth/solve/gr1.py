"""GR(1) with one guarantee: the agent wins a play that sees J infinitely often or, for some
assumption A_i, sees A_i only finitely often; the three-nested fixpoint on arrays.

Stage: ``Subgame`` (total; ``solve.objective`` removes the dead ends first) + J and the A_i as
masks over game states -> the agent's winning states, its strategy in ``Subgame.strategy``.
``task.patrol`` beside ``task.assume`` is this objective with J the patrol counter's "round"
(the counter makes "every guarantee infinitely often" one Büchi mark), read as TuLiP, slugs and
Spectra read GR(1) (Piterman, Pnueli, Sa'ar, "Synthesis of reactive(1) designs", VMCAI 2006):

    W = νZ. μY. ∨_i νX. (J ∧ cpre(Z)) ∨ cpre(Y) ∨ (¬A_i ∧ cpre(X))

cpre(S) holds at an agent state with a move into S and at an environment state whose every move
goes into S. The agent's objective is a Rabin condition, so a memoryless strategy wins: from J,
any move that stays in Z; elsewhere, with (r, i) the least ring Y_r and the least i with the state
in X_{r,i}, a move into Y_{r-1} if it has one, else into X_{r,i}. Along a play the rank (r, i) never
grows until J, so a play that does not see J infinitely often ends in one X_{r,i} outside A_i.

The innermost νX is "stay outside A_i until R" (R the ring's start), the complement of the
environment's attractor of A_i ∖ R in which no state of R may join: one linear attractor (the
``Subgame`` kernel, on a copy whose edges out of R are switched off) instead of a fixpoint of
cpre steps, each a pass over every edge.
"""

from __future__ import annotations

import numpy as np

from gisynth.game.compiled import AGENT, ENVIRONMENT
from gisynth.solve.subgame import Subgame


def cpre(sub: Subgame, target: np.ndarray) -> np.ndarray:
    """The alive states whose player to move can force the next state into ``target``."""
    game = sub.game
    live = sub.enabled & sub.alive[game.source] & sub.alive[game.targets]
    moves = np.bincount(game.source[live], minlength=game.n_states)
    into = np.bincount(game.source[live & target[game.targets]], minlength=game.n_states)
    return sub.alive & np.where(sub.turn == AGENT, into > 0, (into == moves) & (moves > 0))


def _until(work: Subgame, base: np.ndarray, reach: np.ndarray, avoided: np.ndarray) -> np.ndarray:
    """νX. reach ∨ (¬avoided ∧ cpre(X)): the alive states outside Attr_env(avoided ∖ reach), with
    the edges out of ``reach`` switched off so that no state of it joins (module docstring)."""
    work.enabled[:] = base & ~reach[work.game.source]
    spoiled = work.attract(ENVIRONMENT, np.flatnonzero(work.alive & avoided & ~reach))
    x = work.alive.copy()
    x[spoiled] = False
    return x


def _rings(sub: Subgame, work: Subgame, z: np.ndarray, guarantee: np.ndarray,
           assumptions: list[np.ndarray]) -> tuple[list[np.ndarray], list[list[np.ndarray]]]:
    """μY of the fixpoint under a fixed Z: the rings Y_0 = ∅ ⊆ Y_1 ⊆ ... and each ring's X_i."""
    start = guarantee & cpre(sub, z)
    ys, xs = [np.zeros_like(z)], list[list[np.ndarray]]()
    while True:
        reach = start | cpre(sub, ys[-1])
        level = [reach] if not assumptions else []   # no assumption: Büchi
        level += [_until(work, sub.enabled, reach, avoided) for avoided in assumptions]
        y = np.logical_or.reduce(level)
        if (y == ys[-1]).all():
            return ys, xs
        ys.append(y)
        xs.append(level)


def gr1(sub: Subgame, guarantee: np.ndarray, assumptions: list[np.ndarray]) -> np.ndarray:
    """The alive states the agent wins (module docstring); its strategy goes to ``sub.strategy``."""
    z = sub.alive.copy()
    work = Subgame(sub.game, sub.enabled.copy(), sub.backend, track_degrees=False)
    work.remove(np.flatnonzero(~sub.alive).astype(np.int32))
    while True:
        ys, xs = _rings(sub, work, z, guarantee, assumptions)
        if (ys[-1] == z).all():
            break
        z = ys[-1]
    agents = z & (sub.turn == AGENT)
    sub.keep_inside(np.flatnonzero(agents & guarantee), z)
    done = agents & guarantee
    for r in range(1, len(ys)):
        for x in xs[r - 1]:
            here = agents & x & ys[r] & ~done
            sub.keep_inside(np.flatnonzero(here), x)
            down = here & cpre(sub, ys[r - 1])
            sub.keep_inside(np.flatnonzero(down), ys[r - 1])
            done |= here
    return z
