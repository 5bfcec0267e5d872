"""The game automaton G = (A1 ∘ A2) x A_s as BDDs, its relation kept partitioned by player.

Stage: ``Spec`` -> ``SymbolicGame``. A state is the bits of the turn (true: the agent moves),
the task, and the players' variables interleaved bit by bit (``symbolic.encoding.declare``),
every current bit beside its next bit. There is no monolithic relation: an agent move changes
the agent and the task, an environment move the environment only, so each player's step is a
``symbolic.partition.Schedule`` over its own current and next bits, the task bits, and the other
player's current bits (which it reads for blocking), and a predecessor or successor renames only
the bits the mover changes. The moves are those of the turn-based product of docs/spec.md "The game".
"""

from __future__ import annotations

from dataclasses import dataclass

from gisynth.errors import CompileError
from gisynth.spec.models import Spec
from gisynth.spec.parametric import parse_player
from gisynth.symbolic.bdd import BDD, Manager
from gisynth.symbolic.encoding import Field, current, declare, following, to_current, to_next
from gisynth.symbolic.partition import Schedule, several, single
from gisynth.symbolic.players import SymbolicPlayer, build_player, declare_player, product_only
from gisynth.symbolic.task import SymbolicTask, build_task, check_task, plan_task

TURN = Field("turn#", 0, 1)
MAX_DOMAIN = 1 << 16


@dataclass(frozen=True, eq=False)
class SymbolicGame:
    manager: Manager
    agent: SymbolicPlayer
    environment: SymbolicPlayer
    task: SymbolicTask
    agent_steps: Schedule        # agent current/next, task current/next, environment current
    environment_steps: Schedule  # environment current/next, agent current
    initial: BDD             # Q0 = I1 x I2 x {agent to move} x I_s
    dead_ends: str

    @property
    def turn(self) -> BDD:
        """The states where the agent moves."""
        return self.manager.var(TURN.bits()[0])

    @property
    def state_bits(self) -> list[str]:
        return current((TURN,) + self.agent.fields + self.task.fields + self.environment.fields)

    def _moved(self, who: str) -> tuple[Field, ...]:
        return self.agent.fields + self.task.fields if who == "agent" else self.environment.fields

    def pre(self, who: str, target: BDD) -> BDD:
        """The states where ``who`` is to move and has a move into ``target``."""
        m, fields = self.manager, self._moved(who)
        agent = who == "agent"
        after = m.rename(m.restrict(target, {TURN.bits()[0]: not agent}), to_next(fields))
        steps = self.agent_steps if agent else self.environment_steps
        return steps.pre(m, after) & self.agent.states & self.environment.states & (self.turn if agent else ~self.turn)

    def post(self, who: str, source: BDD) -> BDD:
        """The states ``who`` moves to from ``source``."""
        m, fields = self.manager, self._moved(who)
        agent = who == "agent"
        before = m.restrict(source, {TURN.bits()[0]: agent})
        steps = self.agent_steps if agent else self.environment_steps
        moved = steps.post(m, before & self.agent.states & self.environment.states)
        return m.rename(moved, to_current(fields)) & (~self.turn if agent else self.turn)

    def reachable(self) -> BDD:
        """The states reachable from Q0 (the explicit backend builds exactly these), breadth first.
        Each step takes the image of the states new in the last one, or of the whole last image
        when its BDD is the smaller (its other states' successors are seen already: 25-35% less
        time on the obstacle family)."""
        seen = frontier = self.initial
        while True:
            image = self.post("agent", frontier) | self.post("environment", frontier)
            new = image & ~seen
            if new == self.manager.false:
                return seen
            seen = seen | new
            frontier = image if image.node_count() < new.node_count() else new

    def count(self, states: BDD) -> int:
        return self.manager.count(states, self.state_bits)

    def describe(self, assignment: dict[str, bool]) -> tuple[str, str, str]:
        """(agent, environment, task) names of one state."""
        return self.agent.name(assignment), self.environment.name(assignment), self.task.name(assignment)


def check_supported(spec: Spec) -> None:
    """A ``CompileError`` naming the first spec feature this backend lacks."""
    check_task(spec)
    rule = spec.adversary is not None and (spec.adversary.permitted is not None or spec.adversary.forbidden is not None)
    if rule:
        raise CompileError("the symbolic backend does not play an adversary's true rule (permitted/forbidden) yet",
                           spec.source.locate(("adversary",)), "use --backend explicit")
    for section in ("agent", "environment"):
        if getattr(spec, section).vars is None:
            continue
        for v in parse_player(product_only(spec), section).variables:
            if v.size > MAX_DOMAIN:
                raise CompileError(f"{section} variable {v.name!r} has {v.size:,} values, more than the symbolic backend's "
                                   f"{MAX_DOMAIN:,} (its value maps list a domain's values)",
                                   spec.source.locate((section, "vars", v.name)), "narrow the domain, or use --backend explicit")


def compile_symbolic(spec: Spec) -> SymbolicGame:
    """Compile ``spec`` into a ``SymbolicGame``.

    Raises
    ------
    CompileError
        For a spec feature the symbolic backend does not support (named, with its place), or
        when oxidd is not installed.
    """
    check_supported(spec)
    plan = plan_task(spec)
    agent_fields, agent_source = declare_player(spec, "agent")
    env_fields, env_source = declare_player(spec, "environment")
    m = Manager(sum(f.width for f in (TURN,) + plan.fields + agent_fields + env_fields))
    declare(m, [(TURN,), plan.fields, agent_fields + env_fields])
    agent = build_player(m, spec, "agent", agent_fields, agent_source)
    env = build_player(m, spec, "environment", env_fields, env_source)
    task = build_task(m, spec, agent, env, plan)
    steps = several(m, spec, env, agent) if spec.environment.players is not None else single(m, spec, env, agent, env.fields, m.true)
    return SymbolicGame(m, agent, env, task, single(m, spec, agent, env, agent.fields + task.fields, task.step), steps,
                        m.var(TURN.bits()[0]) & agent.initial & env.initial & task.initial, spec.task.dead_ends)


