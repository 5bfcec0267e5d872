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

from gisynth.arrays import csr_positions
from gisynth.game.compiled import AGENT, ENVIRONMENT
from gisynth.solve.subgame import Subgame


class _Forcing:
    """cpre over the subgame's live edges (fixed while ``gr1`` runs): per state, how many of its
    moves go into the target; ``grow`` counts the edges into new target states only, so the rings
    of one μY cost the edges into them, not a pass over every edge per ring."""

    def __init__(self, sub: Subgame):
        game = sub.game
        self.sub = sub
        self.live = sub.enabled & sub.alive[game.source] & sub.alive[game.targets]
        self.moves = np.bincount(game.source[self.live], minlength=game.n_states)
        self.into = np.zeros(game.n_states, dtype=np.int64)

    def of(self, target: np.ndarray) -> np.ndarray:
        """cpre(target), from scratch; the count starts again from ``target``."""
        game = self.sub.game
        self.into = np.bincount(game.source[self.live & target[game.targets]], minlength=game.n_states)
        return self.forced()

    def grow(self, new: np.ndarray) -> None:
        """The target gains the states of mask ``new``."""
        game = self.sub.game
        rindptr, order = game.reverse
        edges = order[csr_positions(rindptr, np.flatnonzero(new))]
        self.into += np.bincount(game.source[edges[self.live[edges]]], minlength=game.n_states)

    def forced(self) -> np.ndarray:
        sub = self.sub
        return sub.alive & np.where(sub.turn == AGENT, self.into > 0, (self.into == self.moves) & (self.moves > 0))


def _until(work: Subgame, base: np.ndarray, reach: np.ndarray, avoided: np.ndarray) -> np.ndarray:
    """νX. reach ∨ (¬avoided ∧ cpre(X)): the alive states outside Attr_env(avoided ∖ reach), with
    the edges out of ``reach`` switched off so that no state of it joins (module docstring)."""
    work.enabled[:] = base & ~reach[work.game.source]
    spoiled = work.attract(ENVIRONMENT, np.flatnonzero(work.alive & avoided & ~reach))
    x = work.alive.copy()
    x[spoiled] = False
    return x


class _Rings:
    """μY of the fixpoint under a fixed Z: the rings Y_0 = ∅ ⊆ Y_1 ⊆ ..., each ring's start
    (J ∧ cpre(Z), or a forced move into the ring below) and its X_i."""

    def __init__(self, sub: Subgame, work: Subgame, z: np.ndarray, guarantee: np.ndarray,
                 assumptions: list[np.ndarray]):
        forcing = _Forcing(sub)
        start = guarantee & forcing.of(z)
        forcing.into[:] = 0   # the rings count from Y_0 = ∅
        self.ys, self.starts, self.xs = [np.zeros_like(z)], list[np.ndarray](), list[list[np.ndarray]]()
        while True:
            reach = start | forcing.forced()
            level = [reach] if not assumptions else []   # no assumption: Büchi
            level += [_until(work, sub.enabled, reach, avoided) for avoided in assumptions]
            y = np.logical_or.reduce(level)
            if (y == self.ys[-1]).all():
                return
            forcing.grow(y & ~self.ys[-1])
            self.ys.append(y)
            self.starts.append(reach)
            self.xs.append(level)


def gr1(sub: Subgame, guarantee: np.ndarray, assumptions: list[np.ndarray]) -> np.ndarray:
    """The alive states the agent wins (module docstring); its strategy goes to ``sub.strategy``."""
    z = sub.alive.copy()
    work = Subgame(sub.game, sub.enabled.copy(), sub.backend, track_degrees=False)
    work.remove(np.flatnonzero(~sub.alive).astype(np.int32))
    while True:
        rings = _Rings(sub, work, z, guarantee, assumptions)
        if (rings.ys[-1] == z).all():
            break
        z = rings.ys[-1]
    agents = z & (sub.turn == AGENT)
    sub.keep_inside(np.flatnonzero(agents & guarantee), z)
    done = agents & guarantee   # J ∧ Z is in the first ring's start: it plays into Z
    for r in range(1, len(rings.ys)):
        for x in rings.xs[r - 1]:
            here = agents & x & rings.ys[r] & ~done
            sub.keep_inside(np.flatnonzero(here), x)
            sub.keep_inside(np.flatnonzero(here & rings.starts[r - 1]), rings.ys[r - 1])
            done |= here
    return z
