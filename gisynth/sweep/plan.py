"""The sweep plan: which specs, and which values of each axis, to cross into learning sessions.

Stage: plan YAML -> validated, frozen ``Plan`` (read with the spec reader, so every problem is one
located ``SpecError``). The plan only names values; ``gisynth.sweep.cells`` crosses them. Each
axis is a list of values, and a single value stands for a list of one. Axes whose value is
``null`` (class, k, max_turns) mean "what the spec, or ``gisynth learn``, does by default".
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any, Literal, TypeAlias, TypeVar

from pydantic import AfterValidator, BaseModel, BeforeValidator, ConfigDict, Field, ValidationError
from pydantic_core import ErrorDetails

from gisynth.check.findings import WARNING, Finding
from gisynth.errors import SpecError, did_you_mean
from gisynth.game.product import DEFAULT_MAX_STATES
from gisynth.learn.outcomes import AGENTS, DEFAULT_MAX_TURNS_PER_GAME, Adversary, Agent
from gisynth.spec.load import _data_path, _describe
from gisynth.spec.models import LanguageClass
from gisynth.spec.scalars import NUMBERS_ONLY
from gisynth.spec.source import SourceMap, read_yaml

SCHEMA_DIALECT = "https://json-schema.org/draft/2020-12/schema"
SCHEMA_ID = "urn:gisynth:sweep-plan:1"
InitialHypothesis = Literal["static", "full"]  # gisynth learn --initial-hypothesis
MAX_CELLS = 1_000_000


def _one_or_many(value: Any) -> Any:
    """A single value is a list of one (``games: 300`` is ``games: [300]``)."""
    return value if isinstance(value, (list, tuple)) else [value]


def _distinct(values: tuple[object, ...]) -> tuple[object, ...]:
    """An axis lists each value once (a value listed twice would count its sessions twice)."""
    seen: set[str] = set()
    for value in values:
        key = json.dumps(value, sort_keys=True)
        if key in seen:
            raise ValueError(f"{key} is listed twice")
        seen.add(key)
    return values


def axis(value_type: Any) -> Any:
    """The type of an axis: a non-empty list of distinct ``value_type``, or one value."""
    listed = Annotated[list[value_type], Field(min_length=1, json_schema_extra={"uniqueItems": True})]
    return Annotated[tuple[value_type, ...], Field(min_length=1), AfterValidator(_distinct),
                     BeforeValidator(_one_or_many, json_schema_input_type=value_type | listed)]


if TYPE_CHECKING:
    _Value = TypeVar("_Value")
    Axis: TypeAlias = tuple[_Value, ...]  # what a validated axis holds
else:
    class Axis:
        """``Axis[T]`` is ``axis(T)``: pydantic reads the annotation when the model is built."""

        def __class_getitem__(cls, value_type: Any) -> Any:
            return axis(value_type)


PositiveInt = Annotated[int, Field(ge=1), NUMBERS_ONLY]  # numbers only: YAML true or "3" is no count (2.0 is 2, as in JSON Schema)


class PlanModel(BaseModel):
    # Field docstrings become the JSON Schema's descriptions (``gisynth schema --plan``).
    model_config = ConfigDict(frozen=True, extra="forbid", populate_by_name=True, use_attribute_docstrings=True)


class SeedRange(PlanModel):
    """``count`` consecutive seeds from ``first`` (a count, not a last seed, so that the JSON
    Schema can say everything the loader checks)."""

    first: Annotated[int, Field(ge=0), NUMBERS_ONLY] = 0
    """The first seed."""
    count: Annotated[int, Field(ge=1), NUMBERS_ONLY]
    """How many seeds: first, first + 1, ..., first + count - 1."""


class Plan(PlanModel):
    """A sweep: every combination of the axes' values, for every spec, is one learning session."""

    name: str | None = None
    """Shown in the summary."""
    description: str | None = None
    """Free text about the sweep."""
    specs: Axis[str]
    """Spec files or globs (``specs/*.yaml``), relative to the plan file."""
    seeds: SeedRange | Axis[Annotated[int, Field(ge=0), NUMBERS_ONLY]] = (0,)
    """Seeds as a range ``{first: 0, count: 100}`` or a list; each seed is one session per agent."""
    agents: Axis[Agent] = AGENTS
    """The agents that play (as ``gisynth learn --agent``)."""
    adversaries: Axis[Adversary] = ("optimal",)
    """How the adversary plays the true game (as ``gisynth learn --adversary``)."""
    classes: Axis[LanguageClass | None] = (None,)
    """The class the agent assumes of its adversary; null: the spec's ``adversary.class``."""
    k: Axis[Annotated[int, Field(ge=1, le=12), NUMBERS_ONLY] | None] = (None,)
    """The k of that class; null: the spec's ``adversary.k``."""
    games: Axis[PositiveInt] = (300,)
    """Games per session."""
    max_turns_per_game: Axis[PositiveInt] = (DEFAULT_MAX_TURNS_PER_GAME,)
    """Cut a game after this many turns (both players)."""
    max_turns: Axis[PositiveInt | None] = (None,)
    """Stop a session after this many turns in all; null: no limit."""
    initial_hypotheses: Axis[InitialHypothesis] = ("static",)
    """The learner's first hypothesis (as ``gisynth learn --initial-hypothesis``)."""
    objectives: Axis[dict[str, Any]] = ({},)
    """Mappings laid over each spec's ``task`` section: a key replaces the spec's, null removes it."""
    max_states: PositiveInt = DEFAULT_MAX_STATES
    """Refuse games with more reachable states (a cell error)."""

    @property
    def seed_values(self) -> tuple[int, ...]:
        seeds = self.seeds
        return tuple(range(seeds.first, seeds.first + seeds.count)) if isinstance(seeds, SeedRange) else seeds


PLAN_AXES = ("objectives", "classes", "k", "initial_hypotheses", "adversaries", "games",
             "max_turns_per_game", "max_turns", "seeds", "agents")


def _field_names() -> list[str]:
    return sorted({name for model in (Plan, SeedRange) for name in model.model_fields})


def plan_from_data(data: Any, source: SourceMap) -> Plan:
    """Validate plain data as a ``Plan``; one located ``SpecError`` for the deepest problem."""
    if not isinstance(data, dict):
        raise SpecError("a sweep plan is a mapping with at least 'specs'", source.locate(()))
    try:
        plan = Plan.model_validate(data)
    except ValidationError as exc:
        # The deepest error (union tags dropped); at equal depth, not the union branch of the
        # other shape (a list of seeds is not a mistaken range).
        errors: list[ErrorDetails] = [{**e, "loc": tuple(part for part in e["loc"] if part != SeedRange.__name__)}
                                      for e in exc.errors()]
        best = max(errors, key=lambda e: (len(_data_path(data, e["loc"])), e["type"] != "model_type"))
        path = _data_path(data, best["loc"])
        message, hint = _describe(best, path)
        if best["type"] == "extra_forbidden":
            hint = did_you_mean(str(path[-1]), _field_names())
        raise SpecError(message, source.locate(path), hint) from None
    cells = len(plan.specs) * len(plan.seed_values) * _product(plan)
    if cells > MAX_CELLS:
        raise SpecError(f"the plan crosses into more than {MAX_CELLS:,} cells per spec pattern", source.locate(()))
    return plan


def _product(plan: Plan) -> int:
    count = 1
    for axis in PLAN_AXES:
        if axis != "seeds":
            count *= len(getattr(plan, axis))
    return count


def plan_findings(plan: Plan, source: SourceMap) -> list[Finding]:
    """Warnings for axis values that change no session (nothing in a plan is ignored silently)."""
    found: list[Finding] = []
    if "full" in plan.initial_hypotheses and "learning" not in plan.agents:
        index = plan.initial_hypotheses.index("full")
        found.append(Finding(WARNING, "'full' changes only the learning agent's sessions, and the plan has none",
                             source.locate(("initial_hypotheses", index))))
    if set(plan.agents) == {"full-knowledge"}:
        for name in ("classes", "k"):
            if len(getattr(plan, name)) > 1:
                found.append(Finding(WARNING, "the full-knowledge agent plays the true game: its sessions are the "
                                     "same for every value", source.locate((name,))))
    longest = max(plan.games) * max(plan.max_turns_per_game)
    for index, limit in enumerate(plan.max_turns):
        if limit is not None and limit >= longest:
            found.append(Finding(WARNING, f"{limit} turns is never reached ({max(plan.games)} games of at most "
                                 f"{max(plan.max_turns_per_game)} turns)", source.locate(("max_turns", index))))
    return found


def load_plan(path: Path | str) -> tuple[Plan, SourceMap]:
    """Read and validate the plan at ``path``; its ``SourceMap`` locates later (cell) errors.

    Raises
    ------
    SpecError
        With file, line, column and plan path for any problem.
    """
    data, source = read_yaml(path, "sweep plan")
    return plan_from_data(data, source), source


def plan_schema() -> dict[str, Any]:
    """The JSON Schema of a sweep plan, as plain data."""
    generated = Plan.model_json_schema(by_alias=True)
    return {
        "$schema": SCHEMA_DIALECT,
        "$id": SCHEMA_ID,
        "title": "gisynth sweep plan",
        "description": "Specs and axes crossed into learning sessions by gisynth sweep (docs/sweep.md).",
        **{k: v for k, v in generated.items() if k not in ("title", "description")},
    }


def plan_schema_json() -> str:
    """``plan_schema()`` as the bytes of docs/sweep.schema.json."""
    return json.dumps(plan_schema(), indent=2, ensure_ascii=False) + "\n"
