"""The agent's model on BDDs: G^(0) compiled once with a switch per factor, re-solved as sets.

Stage: ``Spec`` + ``Hypothesis`` -> ``SymbolicModel`` (compiled once per hypothesis) ->
``SymbolicPlanner``, the ``learn.planner.Planner`` of ``learn --backend symbolic``. A hypothesis
is the factors known: their switch variables set in the environment's relation (a cofactor,
``symbolic.adversary``), the switching function as a conjunction, so learning compiles nothing.
Each change re-solves the attractor as onion rings on the cofactored relation. Bounding that by
the last winning region (it only shrinks, as learning only switches moves on) was measured slower,
not faster (docs/symbolic.md), so what is incremental is the compile. The play is still tracked in the explicit G^(0), over whose state indices the session's
one loop runs: a state is asked as the cube of its components, so the agent's answers (resign,
its moves and ranks) are the explicit planner's, tie-breaks included. Reach and safety tasks.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from itertools import product

import numpy as np

from gisynth.automata.model import Model
from gisynth.errors import LearnError
from gisynth.game.compiled import AGENT, Game
from gisynth.learn.hypothesis import Hypothesis
from gisynth.learn.planner import Planner
from gisynth.learn.switching import FactorSwitching
from gisynth.solve.attractor import DeadEnds, Region
from gisynth.spec.models import Spec
from gisynth.symbolic.adversary import HistoryPlan, HistoryPlayer, plan_history, switch_values
from gisynth.symbolic.attractor import attractor, safety
from gisynth.symbolic.bdd import BDD
from gisynth.symbolic.choice import Choice, choose_backend
from gisynth.symbolic.encoding import Field
from gisynth.symbolic.game import TURN, SymbolicGame, compile_symbolic
from gisynth.symbolic.partition import Schedule
from gisynth.symbolic.task_table import state_codes


OBJECTIVES = ("reach", "safety")   # those of ``symbolic.strategy``


def _bits(fields: tuple[Field, ...], code: int) -> dict[str, bool]:
    """The current bits of ``fields`` holding ``code`` (the first field's most significant)."""
    bits = [b for f in fields for b in f.bits()]
    return {b: bool(code >> (len(bits) - 1 - i) & 1) for i, b in enumerate(bits)}


@dataclass(eq=False)
class SymbolicModel:
    """G^(0) of one hypothesis on BDDs, and each state of the explicit G^(0) as a cube."""

    game: SymbolicGame
    plan: HistoryPlan
    explicit: Game
    agent_codes: np.ndarray
    environment_codes: np.ndarray       # per physical environment state
    tasks: dict[str, list[dict[str, bool]]]   # a task state's name -> the task bits it may be
    reachable: BDD = None               # every switch on: the states of the explicit G^(0)
    _cubes: dict[int, BDD] = field(default_factory=dict)

    def __post_init__(self) -> None:
        self.reachable = self.under(np.ones(len(self.plan.switches), dtype=bool)).reachable()

    def cube(self, p: int) -> BDD:
        if p not in self._cubes:
            g, m, plan = self.game, self.game.manager, self.plan
            q1, u, c, qs = (int(x) for x in self.explicit.components[p])
            env = g.environment
            assert isinstance(env, HistoryPlayer)
            physical = int(self.environment_codes[plan.product.projection[u]])
            base = m.cube({**_bits(g.agent.fields, int(self.agent_codes[q1])), **_bits(env.physical.fields, physical),
                           **_bits((plan.field,), int(plan.history[u])), TURN.bits()[0]: c == AGENT})
            # a task state's name may stand for several values ("violated"), one of them reachable
            cubes = (base & m.cube(t) for t in self.tasks[self.explicit.task_states[qs]])
            self._cubes[p] = next((cube for cube in cubes if (cube & self.reachable) != m.false), m.false)
        return self._cubes[p]

    def under(self, known: np.ndarray) -> SymbolicGame:
        """The game with the factors ``known`` switched on and the others off."""
        m, steps = self.game.manager, self.game.environment_steps
        values = switch_values(self.plan, known)
        relations = tuple(m.restrict(r, values) for r in steps.relations)
        return replace(self.game, environment_steps=Schedule(relations, steps.drop_now, steps.drop_next))


def symbolic_model(spec: Spec, model: Model, h: Hypothesis) -> SymbolicModel:
    """Compile G^(0) of ``h`` on BDDs, every factor a switch."""
    plan = plan_history(h.product, model.environment, switches=True)
    game = compile_symbolic(spec, plan)
    tasks: dict[str, list[dict[str, bool]]] = {}
    fields = game.task.fields
    for values in product(*(range(f.low, f.high + 1) for f in fields)):
        bits: dict[str, bool] = {}
        for f, v in zip(fields, values):
            bits.update(_bits((f,), v - f.low))
        tasks.setdefault(game.task.name(bits), []).append(bits)
    env = game.environment
    assert isinstance(env, HistoryPlayer)
    return SymbolicModel(game, plan, h.game, state_codes(game.agent, model.agent),
                         state_codes(env.physical, model.environment), tasks)


@dataclass
class SymbolicPlanner(Planner):
    """``Planner`` on a ``SymbolicModel``: the same answers, from the rings (reach) or the safety
    region (module docstring)."""

    model: SymbolicModel | None = None
    _won: BDD = None
    _rings: list[BDD] = field(default_factory=list)

    def solve(self) -> Region:
        raise TypeError("a symbolic planner has no explicit region: ask wins, rank, choose or move")

    def _solved(self) -> None:
        if self._won is not None and not self._pending:
            return
        assert self.model is not None and self.switching is not None
        self.solves += 1
        game, states = self.model.under(self._known()), self.model.reachable
        if self.reach:
            self._rings = attractor(game, states & ~game.turn & game.task.final, states)
            self._won = game.manager.false
            for ring in self._rings:
                self._won = self._won | ring
        else:
            self._won = safety(game, game.task.marks, states)
        self._pending.clear()

    def _known(self) -> np.ndarray:
        """The factors the switching function knows, checked to say no more than they do."""
        assert self.model is not None and self.switching is not None
        p = self.model.plan.product
        sw = self.switching.reshape(-1)
        owner = np.repeat(np.arange(sw.size), np.diff(p.factor_indptr))
        known = np.zeros(len(p.factors), dtype=bool)
        known[p.factor_ids[sw[owner]]] = True
        missing = np.bincount(owner[~known[p.factor_ids]], minlength=sw.size)
        exists = p.environment.next.reshape(-1) >= 0
        if (((missing == 0) & exists) != (sw & exists)).any():
            raise LearnError("the symbolic backend reads the switching function as the factors it knows, and this one "
                             "switches moves off whose factors are all known (a model saved by hand?)",
                             hint="use --backend explicit")
        return known

    def _in(self, region: BDD, p: int) -> bool:
        assert self.model is not None
        return bool((region & self.model.cube(p)) != self.model.game.manager.false)

    def _ring(self, p: int) -> int:
        return next((i for i, ring in enumerate(self._rings) if self._in(ring, p)), -1)

    def _edges(self, p: int) -> range:
        return range(int(self.game.indptr[p]), int(self.game.indptr[p + 1]))

    def wins(self, p: int) -> bool:
        self._solved()
        return self._in(self._won, p)

    def rank(self, p: int) -> int:
        """As ``Planner.rank``: -1 outside the attractor, and everywhere for safety."""
        self._solved()
        return self._ring(p)

    def choose(self, p: int, rng: np.random.Generator) -> int:
        """A move of WS1* at agent state ``p``, as ``solve.strategy.best_moves`` picks them; for
        safety the strategy's move (``rng`` unused)."""
        if not self.reach:
            return self.move(p)
        r = self.rank(p)
        options = [e for e in self._edges(p) if r >= 1 and self._ring(int(self.game.targets[e])) == r - 1]
        return options[int(rng.integers(len(options)))]

    def move(self, p: int) -> int:
        """Safety's move at agent state ``p``: its first edge into the winning region, as
        ``solve.subgame.Subgame.keep_inside`` picks it (-1 where the agent does not win)."""
        if self.reach:
            raise ValueError("a reachability planner plays a move of WS1*: use choose")
        if not self.wins(p):
            return -1
        return next((e for e in self._edges(p) if self._in(self._won, int(self.game.targets[e]))), -1)


def learn_choice(spec: Spec, backend: str) -> Choice:
    """The backend ``learn`` and ``control`` plan on: as ``solve`` picks (``symbolic.choice``),
    except that ``auto`` stays explicit where solve's rule would go symbolic: this planner still
    follows the play in the explicit G^(0), so it costs the explicit compile and more (module docstring)."""
    choice = choose_backend(spec, backend)
    if backend == "auto" and choice.backend == "symbolic":
        return Choice("explicit", choice.reason.replace("backend: symbolic", "backend: explicit", 1).rstrip(")")
                      + ", but the symbolic learner also builds the explicit G^(0), so it is the slower one)")
    return choice


@dataclass(eq=False)
class SymbolicModels:
    """The planners of ``learn --backend symbolic``, one ``SymbolicModel`` per hypothesis planned on."""

    spec: Spec
    model: Model
    _compiled: dict[Hypothesis, SymbolicModel] = field(default_factory=dict)

    def __post_init__(self) -> None:
        kind = self.model.task.condition().kind
        if kind not in OBJECTIVES:
            raise LearnError(f"the symbolic backend learns on reach and safety tasks only yet, and this task's objective "
                             f"is {kind}", self.spec.source.locate(("task",)), "use --backend explicit")

    def compiled(self, h: Hypothesis) -> SymbolicModel:
        if h not in self._compiled:
            try:
                self._compiled[h] = symbolic_model(self.spec, self.model, h)
            except MemoryError:  # oxidd's DDMemoryError: its node table is full
                raise LearnError("the hypothesis' game outgrew the BDD manager's node table",
                                 hint="use --backend explicit") from None
        return self._compiled[h]

    def planner(self, h: Hypothesis, switching: np.ndarray, learner: FactorSwitching | None,
                dead_ends: DeadEnds) -> SymbolicPlanner:
        acceptance = self.model.task.condition()
        planner = SymbolicPlanner(h.game, switching, learner, dead_ends=dead_ends, model=self.compiled(h),
                                  acceptance=None if acceptance.kind == "reach" else acceptance)
        planner._known()  # a model it cannot read is refused now, in one line
        return planner
