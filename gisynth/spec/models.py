"""The spec language: frozen pydantic models of a gisynth YAML spec (shape only).

Stage: plain data (from ``spec.source``) -> validated ``Spec``. References between names are
checked in ``spec.references``; determinism is checked where automata are built.
See docs/spec.md for the reference with examples.
"""

from __future__ import annotations

from typing import Annotated, Any, ClassVar, Literal

from pydantic import BaseModel, ConfigDict, Field, PrivateAttr, model_validator

from gisynth.spec.names import Name
from gisynth.spec.scalars import NUMBERS_ONLY, Flag
from gisynth.spec.source import SourceMap
from gisynth.spec.world_spec import WorldSpec

Names = tuple[Name, ...]
LanguageClass = Literal["sl", "sp", "tsl"]  # adversary.class (and a sweep's classes)


def _from_triple(value: Any, label: str) -> Any:
    """The compact form of a transition, ``[from, label, to]``, as its mapping form."""
    if isinstance(value, (list, tuple)):
        if len(value) != 3:
            raise ValueError(f"a transition written as a list is [from, {label}, to]")
        return {"from": value[0], label: value[1], "to": value[2]}
    return value


# The fields of a listed player that a parametric one (whose states are the valuations) may not have.
LISTED_ONLY = ("states", "transitions", "links", "adjacency", "blocks")


def check_player_forms(player: PlayerSpec) -> None:
    """A player is listed (``states`` ...) or parametric (``vars`` + guarded ``moves``), not both."""
    if player.vars is None:
        if not player.states:
            raise ValueError("a player needs 'states' (listed) or 'vars' (parametric)")
        for key in ("where", "blocked_when"):
            if getattr(player, key) is not None:
                raise ValueError(f"'{key}' is for a parametric player: add 'vars'")
        if isinstance(player.moves, dict):
            raise ValueError("guarded moves are for a parametric player: add 'vars', or use moves: complete | swap-one")
        if isinstance(player.initial, (dict, str)) and player.initial != "all":
            raise ValueError("initial is a list of states or 'all' (a valuation or condition needs 'vars')")
        return
    given = [key for key in LISTED_ONLY if getattr(player, key)]
    if given:
        raise ValueError(f"a parametric player (vars) has no '{given[0]}': its states are the valuations")
    if not player.vars:
        raise ValueError("'vars' names at least one variable")
    if isinstance(player.moves, str):
        raise ValueError(f"moves: {player.moves} is for listed states; a parametric player's moves are a mapping")
    if isinstance(player.moves, dict) and player.silent in player.moves:
        raise ValueError(f"the silent action {player.silent!r} is a self-loop everywhere already: rename the move")


class Frozen(BaseModel):
    # Field docstrings become the JSON Schema's descriptions (``gisynth schema``): check.schema reads
    # them from this file, as pydantic's use_attribute_docstrings would at every import.
    model_config = ConfigDict(frozen=True, extra="forbid", populate_by_name=True)


class Transition(Frozen):
    """One move ``from --action--> to``; ``uses`` names the resources the move needs."""

    source: Name = Field(alias="from")
    """The state the move leaves."""
    action: Name
    """The action's name (an action belongs to one player only)."""
    target: Name = Field(alias="to")
    """The state the move enters."""
    uses: Names = ()
    """Resources the move needs; a state of the other player that blocks one blocks the move."""

    @model_validator(mode="before")
    @classmethod
    def _triple(cls, value: Any) -> Any:
        return _from_triple(value, "action")


class GuardedMove(Frozen):
    """One move of a parametric player: enabled where ``when`` holds, it sets each variable of
    ``then`` to its expression (the others keep their values)."""

    when: str = "true"
    """A condition over the player's own variables (and spec constants) where the move is enabled."""
    then: dict[Name, str | int | bool] = Field(default_factory=dict)
    """variable: expression, evaluated on the values before the move (all at once)."""
    blocked_when: str | None = None
    """A condition over the values this move enters and the other player's current values that
    blocks it (interaction), added to the player's own blocked_when."""


class GridSpec(Frozen):
    """A player that walks the free cells of an ASCII map (docs/spec.md "Grid maps")."""

    map: str
    """Rows of the map: '#' a wall, '.' a free cell, a letter or digit a named free cell."""
    stay: Flag = False
    """Add a move 'stay' (prefixed) that keeps the player on its cell."""
    avoid: Names = ()
    """Named cells this player never enters nor starts on."""
    prefix: str | None = None
    """Prefix of the move names N, E, S, W (default: none for the agent, 'o' for the environment)."""


class PlayerSpec(Frozen):
    """A semiautomaton <Q, Sigma, T> with legitimate initial states, in one or more compact forms.

    The transition forms add up: ``transitions`` (explicit), ``links`` (named two-way links such
    as doors: a move between the two states is named by the state entered and uses the link),
    ``adjacency`` (state -> states it may move to; the action is named by the state entered) and
    ``moves`` (a rule: ``complete`` = every state to every other, ``swap-one`` = to every state
    whose ``blocks`` set differs by exchanging exactly one member).
    """

    states: Names = Field(default=(), min_length=1)
    """The states Q: a non-empty list of unique names (a parametric player has vars instead)."""
    initial: Names | Literal["all"] | dict[Name, int | bool] | str = "all"
    """The legitimate initial states I: a list, or 'all'; for a parametric player also a
    valuation {var: value} or a condition."""
    transitions: tuple[Transition, ...] = ()
    """Explicit moves {from, action, to, uses} or [from, action, to]."""
    links: dict[Name, tuple[Name, Name]] = Field(default_factory=dict)
    """Named two-way links (doors): name: [q, r] gives q -r-> r and r -q-> q, each using the link."""
    adjacency: dict[Name, Names] = Field(default_factory=dict)
    """q: [r, ...] gives the moves q -r-> r (each named by the state entered)."""
    moves: Literal["complete", "swap-one"] | dict[Name, GuardedMove] | None = None
    """A rule: 'complete' (every state to every other) or 'swap-one' (exchange one member of
    blocks); for a parametric player, its guarded moves action: {when, then, blocked_when}."""
    blocks: dict[Name, Names] | Literal["by-name"] | None = None
    """The resources each state holds closed: state: [resources], or 'by-name' (each character)."""
    silent: Name | None = None
    """The silent action, a self-loop at every state (environment only; null for none)."""
    vars: dict[Name, str] | None = None
    """Parametric player: finite-domain variables, each 'lo..hi' (integers) or 'bool'; the states
    are their valuations."""
    where: str | None = None
    """Parametric player: the valuations that are states; a move into any other is not enabled."""
    blocked_when: str | None = None
    """Parametric player: a condition over the values a move enters and the other player's
    current values that blocks the move (interaction)."""
    grid: GridSpec | str | None = None
    """Walk an ASCII map (the map, or {map, stay, avoid, prefix}): states are its free cells,
    moves N/E/S/W (expanded when loaded; the map alone becomes {map: ...})."""

    _grid_prefix: ClassVar[str] = ""

    @model_validator(mode="before")
    @classmethod
    def _grid_cells(cls, value: Any) -> Any:
        from gisynth.spec.grid_map import expand_grid_player

        return expand_grid_player(value, cls._grid_prefix)

    @model_validator(mode="after")
    def _one_form(self) -> PlayerSpec:
        check_player_forms(self)
        return self


class AgentSpec(PlayerSpec):
    """Player 1. It may not give up its turn, so it has no silent action."""

    @model_validator(mode="after")
    def _no_silent(self) -> AgentSpec:
        if self.silent is not None:
            raise ValueError("the agent may not give up its turn: remove 'silent' (only the environment has one)")
        return self


class EnvironmentPlayerSpec(Frozen):
    """One of several environment players (docs/spec.md "Several environment players"): a
    parametric player, or ``count`` identical copies of one, each with its own initial state."""

    name: Name
    """The player's name; with count, the copies are name1 .. namek. Variable v is name_v in the product."""
    count: Annotated[int, Field(ge=1, le=16), NUMBERS_ONLY] | None = None
    """How many copies of this player move in the environment."""
    vars: dict[Name, str] = Field(min_length=1)
    """Finite-domain variables, each 'lo..hi' or 'bool' (its own expressions read them unprefixed)."""
    where: str | None = None
    """The valuations that are states of this player."""
    initial: dict[Name, int | bool] | str | tuple[dict[Name, int | bool] | str, ...] = "all"
    """A valuation, a condition or 'all'; with count, also a list of them, one per copy."""
    moves: dict[Name, GuardedMove] = Field(default_factory=dict)
    """Guarded moves action: {when, then, blocked_when}."""
    silent: Name | None = None
    """This player's stay (it keeps its values); when every player has one, all staying is the environment's silent action."""
    blocked_when: str | None = None
    """A condition over the values a move enters and the agent's current values that blocks the move."""

    @model_validator(mode="after")
    def _per_copy(self) -> EnvironmentPlayerSpec:
        if isinstance(self.initial, tuple) and (self.count is None or len(self.initial) != self.count):
            raise ValueError("a list of initial states gives one per copy: as many as 'count'")
        if self.silent is not None and self.silent in self.moves:
            raise ValueError(f"the stay {self.silent!r} keeps the player's values already: rename the move")
        return self


class EnvironmentSpec(PlayerSpec):
    """Player 2. ``silent`` (default ``epsilon``) is a self-loop at every state; null disables it."""

    silent: Name | None = "epsilon"
    """The silent action, a self-loop at every state (environment only; null for none)."""
    players: tuple[EnvironmentPlayerSpec, ...] | None = Field(default=None, min_length=1)
    """Several environment players moving at once (their product is this player's vars and moves)."""

    _grid_prefix: ClassVar[str] = "o"

    @model_validator(mode="before")
    @classmethod
    def _players(cls, value: Any) -> Any:
        from gisynth.spec.environment_players import expand_environment_players

        return expand_environment_players(value)


class BlockedActions(Frozen):
    """One row of an explicit interaction table: at (agent, environment) these actions are blocked."""

    agent: Name
    """The agent's state."""
    environment: Name
    """The environment's state."""
    actions: Names = Field(min_length=1)
    """The actions blocked there."""


class InteractionSpec(Frozen):
    """The interaction functions U1 and U2.

    ``resources`` (default on): a move is blocked when the other player's state ``blocks`` one of
    the resources it ``uses``. ``agent_blocked`` is the explicit table of U2 (agent actions that
    may not be taken), ``environment_blocked`` that of U1. The forms add up.
    """

    resources: Flag = True
    """Attribute form: a move is blocked when the other player's state blocks a resource it uses."""
    agent_blocked: tuple[BlockedActions, ...] = ()
    """Explicit U2: agent actions blocked at (agent, environment)."""
    environment_blocked: tuple[BlockedActions, ...] = ()
    """Explicit U1: environment actions blocked at (agent, environment)."""


class SymbolTransition(Frozen):
    source: Name = Field(alias="from")
    """The task state the move leaves."""
    symbol: Name
    """The symbol read: an action, or an agent state when the task reads states."""
    target: Name = Field(alias="to")
    """The task state entered."""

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
    """The task states Q_s."""
    initial: Names | dict[Name, Name]
    """The initial states I_s: a list, or a mapping agent initial state -> task state."""
    final: Names = Field(min_length=1)
    """The final states F_s."""
    transitions: tuple[SymbolTransition, ...] = ()
    """Moves {from, symbol, to} or [from, symbol, to]."""
    reads: Literal["actions", "states"] = "actions"
    """'actions' (symbols are actions of either player) or 'states' (agent states entered)."""
    missing: Literal["reject", "stay"] = "reject"
    """'reject' (an undefined transition blocks the move) or 'stay' (a self-loop)."""


class LtlfSpec(Frozen):
    """An LTLf formula with what its propositions name (docs/objectives.md, "LTLf")."""

    formula: str
    """The formula: X, WX, F, G, U, R, !, &, |, ->, <->, true, false, propositions."""
    reads: Literal["actions", "states"] = "states"
    """'states' (a proposition is an agent state, or at_q for state q) or 'actions'."""


class TaskSpec(Frozen):
    """Exactly one of: ``visit_all`` (any order; the starting state counts as visited),
    ``visit_in_order``, ``reach`` (agent states), ``fsa`` (written out), ``hoa`` (a file),
    ``patrol``, ``persist`` or ``ltlf``; ``avoid`` alone (safety) or beside any of them that
    reads agent states (reach-avoid, patrol-avoid, ...); and ``dead_ends``, the rule for a play that
    ends because a player cannot move."""

    visit_all: Names | None = Field(default=None, min_length=1)
    """Visit all these agent states in any order (the starting state counts)."""
    visit_in_order: Names | None = Field(default=None, min_length=1)
    """Visit these agent states in this order."""
    reach: Annotated[Names, Field(min_length=1)] | Annotated[str, Field(min_length=1)] | None = None
    """Reach one of these agent states, or (parametric agent) a state where this condition holds."""
    fsa: TaskFSASpec | None = None
    """A task automaton written out."""
    hoa: str | None = None
    """A task automaton in a HOA v1 file (path relative to this spec), e.g. from Spot or Owl."""
    dead_ends: Literal["agent-wins", "agent-loses"] = "agent-wins"
    """Who wins where the environment cannot move: 'agent-wins' (the paper's eq. attractor) or 'agent-loses'."""
    patrol: Names | None = Field(default=None, min_length=1)
    """Visit each of these agent states infinitely often (generalized Büchi)."""
    persist: Annotated[Names, Field(min_length=1)] | Annotated[str, Field(min_length=1)] | None = None
    """Eventually stay inside these agent states forever (co-Büchi), or (parametric agent) where this condition holds."""
    ltlf: str | LtlfSpec | None = None
    """An LTLf formula over finite traces (a string: propositions are agent states)."""
    avoid: Annotated[Names, Field(min_length=1)] | Annotated[str, Field(min_length=1)] | None = None
    """Never enter these agent states (or, parametric agent, where this condition holds): safety
    alone, or beside a task that reads agent states."""
    assume: Names | None = Field(default=None, min_length=1)
    """Beside patrol (GR(1)): environment states (or, parametric environment, valuations or
    conditions) each of which a behaving environment enters infinitely often; the agent must
    patrol only while every one of them holds infinitely often."""

    @model_validator(mode="after")
    def _exactly_one(self) -> TaskSpec:
        forms = ("visit_all", "visit_in_order", "reach", "fsa", "hoa", "patrol", "persist", "ltlf")
        given = [k for k in forms if getattr(self, k) is not None]
        if len(given) > 1 or (not given and self.avoid is None):
            raise ValueError(f"give exactly one of {', '.join(forms)} (or avoid alone)"
                             + (f" (got {', '.join(given)})" if given else ""))
        if self.assume is not None and self.patrol is None:
            raise ValueError("assume (the environment's liveness, GR(1)) goes beside patrol only")
        return self


class AdversarySpec(Frozen):
    """The class the agent assumes of the environment's language, used by learning."""

    language_class: LanguageClass = Field(alias="class")
    """The language class: sl (Strictly k-Local), sp (Strictly k-Piecewise) or tsl (Tier-based SL)."""
    k: Annotated[int, Field(ge=1, le=12), NUMBERS_ONLY]
    """The k of the class."""
    alphabet: Names | None = Field(default=None, min_length=1)
    """The adversary's alphabet; default: the environment's actions other than the silent one."""
    tier: Names | None = None
    """The tier of a tsl class; without it the agent learns the tier (and a rule's tier is the symbols its factors name)."""
    reads: Literal["actions", "states"] = "actions"
    """What the adversary's words are over: its actions, or the environment states its moves enter."""
    permitted: tuple[Names, ...] | None = None
    """The true rule as a grammar of the class: the factors the adversary may complete (⋊ and ⋉ mark the ends)."""
    forbidden: tuple[Names, ...] | None = None
    """The true rule as the factors the adversary never completes (everything else is permitted)."""

    @model_validator(mode="after")
    def _tier(self) -> AdversarySpec:
        if self.tier is not None and self.language_class != "tsl":
            raise ValueError("'tier' is given only when class is tsl")
        if self.permitted is not None and self.forbidden is not None:
            raise ValueError("give the true rule as 'permitted' or as 'forbidden', not both")
        return self


class Spec(Frozen):
    """A whole gisynth spec: the two players, how they interact, the task, the adversary class."""

    name: str | None = None
    """Shown in reports."""
    description: str | None = None
    """Free text about the game."""
    constants: dict[Name, int | bool | str] = Field(default_factory=dict)
    """Named constants for the expressions of parametric players (a value, or an expression over
    the constants before it)."""
    agent: AgentSpec
    """Player 1: the agent's semiautomaton A1 with its legitimate initial states I1."""
    environment: EnvironmentSpec
    """Player 2: the environment's semiautomaton A2 with its legitimate initial states I2."""
    interaction: InteractionSpec = InteractionSpec()
    """The interaction functions U1 and U2: how one player's state blocks the other's moves."""
    task: TaskSpec
    """The task automaton A_s the agent must satisfy."""
    adversary: AdversarySpec | None = None
    """The class the agent assumes of its adversary's language (gisynth learn, gisynth check)."""
    world: WorldSpec | None = None
    """Room geometry for gisynth simulate."""

    _source: SourceMap = PrivateAttr(default_factory=lambda: SourceMap(None))

    @property
    def source(self) -> SourceMap:
        """Where each value of this spec came from (for messages)."""
        return self._source
