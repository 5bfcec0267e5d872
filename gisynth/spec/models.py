"""The spec language: frozen pydantic models of a gisynth YAML spec (shape only).

Stage: plain data (from ``spec.source``) -> validated ``Spec``. References between names are
checked in ``spec.references``; determinism is checked where automata are built.
See docs/spec.md for the reference with examples.
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, PrivateAttr, model_validator

from gisynth.hybrid.world import WorldSpec
from gisynth.spec.names import Name
from gisynth.spec.source import SourceMap

Names = tuple[Name, ...]


def _from_triple(value: Any, label: str) -> Any:
    """The compact form of a transition, ``[from, label, to]``, as its mapping form."""
    if isinstance(value, (list, tuple)):
        if len(value) != 3:
            raise ValueError(f"a transition written as a list is [from, {label}, to]")
        return {"from": value[0], label: value[1], "to": value[2]}
    return value


class Frozen(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid", populate_by_name=True)


class Transition(Frozen):
    """One move ``from --action--> to``; ``uses`` names the resources the move needs."""

    source: Name = Field(alias="from")
    action: Name
    target: Name = Field(alias="to")
    uses: Names = ()

    @model_validator(mode="before")
    @classmethod
    def _triple(cls, value: Any) -> Any:
        return _from_triple(value, "action")


class PlayerSpec(Frozen):
    """A semiautomaton <Q, Sigma, T> with legitimate initial states, in one or more compact forms.

    The transition forms add up: ``transitions`` (explicit), ``links`` (named two-way links such
    as doors: a move between the two states is named by the state entered and uses the link),
    ``adjacency`` (state -> states it may move to; the action is named by the state entered) and
    ``moves`` (a rule: ``complete`` = every state to every other, ``swap-one`` = to every state
    whose ``blocks`` set differs by exchanging exactly one member).
    """

    states: Names = Field(min_length=1)
    initial: Names | Literal["all"] = "all"
    transitions: tuple[Transition, ...] = ()
    links: dict[Name, tuple[Name, Name]] = Field(default_factory=dict)
    adjacency: dict[Name, Names] = Field(default_factory=dict)
    moves: Literal["complete", "swap-one"] | None = None
    blocks: dict[Name, Names] | Literal["by-name"] | None = None
    silent: Name | None = None


class AgentSpec(PlayerSpec):
    """Player 1. It may not give up its turn, so it has no silent action."""

    @model_validator(mode="after")
    def _no_silent(self) -> AgentSpec:
        if self.silent is not None:
            raise ValueError("the agent may not give up its turn: remove 'silent' (only the environment has one)")
        return self


class EnvironmentSpec(PlayerSpec):
    """Player 2. ``silent`` (default ``epsilon``) is a self-loop at every state; null disables it."""

    silent: Name | None = "epsilon"


class BlockedActions(Frozen):
    """One row of an explicit interaction table: at (agent, environment) these actions are blocked."""

    agent: Name
    environment: Name
    actions: Names = Field(min_length=1)


class InteractionSpec(Frozen):
    """The interaction functions U1 and U2.

    ``resources`` (default on): a move is blocked when the other player's state ``blocks`` one of
    the resources it ``uses``. ``agent_blocked`` is the explicit table of U2 (agent actions that
    may not be taken), ``environment_blocked`` that of U1. The forms add up.
    """

    resources: bool = True
    agent_blocked: tuple[BlockedActions, ...] = ()
    environment_blocked: tuple[BlockedActions, ...] = ()


class SymbolTransition(Frozen):
    source: Name = Field(alias="from")
    symbol: Name
    target: Name = Field(alias="to")

    @model_validator(mode="before")
    @classmethod
    def _triple(cls, value: Any) -> Any:
        return _from_triple(value, "symbol")


class TaskFSASpec(Frozen):
    """A task automaton written out. ``initial`` is a list of states, or a mapping from the
    agent's initial state to the task state it starts in (the paper's I_s). ``reads`` says whether
    symbols are actions or the agent states entered; ``missing: stay`` makes every undefined
    transition a self-loop, ``reject`` (default, the standard product) blocks the move."""

    states: Names = Field(min_length=1)
    initial: Names | dict[Name, Name]
    final: Names = Field(min_length=1)
    transitions: tuple[SymbolTransition, ...] = ()
    reads: Literal["actions", "states"] = "actions"
    missing: Literal["reject", "stay"] = "reject"


class TaskSpec(Frozen):
    """Exactly one of: ``visit_all`` (any order; the starting state counts as visited),
    ``visit_in_order``, ``reach`` (agent states), ``fsa`` (written out) or ``hoa`` (a file)."""

    visit_all: Names | None = Field(default=None, min_length=1)
    visit_in_order: Names | None = Field(default=None, min_length=1)
    reach: Names | None = Field(default=None, min_length=1)
    fsa: TaskFSASpec | None = None
    hoa: str | None = None

    @model_validator(mode="after")
    def _exactly_one(self) -> TaskSpec:
        given = [k for k in ("visit_all", "visit_in_order", "reach", "fsa", "hoa") if getattr(self, k) is not None]
        if len(given) != 1:
            raise ValueError("give exactly one of visit_all, visit_in_order, reach, fsa, hoa"
                             + (f" (got {', '.join(given)})" if given else ""))
        return self


class AdversarySpec(Frozen):
    """The class the agent assumes of the environment's language, used by learning."""

    language_class: Literal["sl", "sp", "tsl"] = Field(alias="class")
    k: int = Field(ge=1, le=12)
    alphabet: Names | None = None
    tier: Names | None = None

    @model_validator(mode="after")
    def _tier(self) -> AdversarySpec:
        if (self.tier is not None) != (self.language_class == "tsl"):
            raise ValueError("'tier' is given exactly when class is tsl")
        return self


class Spec(Frozen):
    """A whole gisynth spec: the two players, how they interact, the task, the adversary class."""

    name: str | None = None
    description: str | None = None
    agent: AgentSpec
    environment: EnvironmentSpec
    interaction: InteractionSpec = InteractionSpec()
    task: TaskSpec
    adversary: AdversarySpec | None = None
    world: WorldSpec | None = None

    _source: SourceMap = PrivateAttr(default_factory=lambda: SourceMap(None))

    @property
    def source(self) -> SourceMap:
        """Where each value of this spec came from (for messages)."""
        return self._source
