"""Parametric players: their variables, domains and guarded moves, parsed and typed, located.

Stage: ``PlayerSpec`` with ``vars`` (+ spec constants) -> ``ParametricPlayer`` (domains and typed
``Expression``s, each with its spec path), or one located ``SpecError``. The same parse serves
``spec.references`` (static errors at load) and ``automata.parametric`` (the tables).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from gisynth.errors import Location, SpecError, did_you_mean
from gisynth.spec.expressions import (
    BOOL,
    INT,
    Expression,
    ExpressionError,
    constant_value,
    is_identifier,
    parse_expression,
    parse_range,
)
from gisynth.spec.models import PlayerSpec, Spec
from gisynth.spec.source import SourceMap

Loc = tuple[str | int, ...]


@dataclass(frozen=True)
class Variable:
    name: str
    kind: str          # INT or BOOL
    low: int
    high: int

    @property
    def size(self) -> int:
        return self.high - self.low + 1

    def describe(self) -> str:
        return "bool" if self.kind == BOOL else f"{self.low}..{self.high}"


@dataclass(frozen=True)
class Located:
    """An expression with the spec path of its text (for messages)."""

    expression: Expression
    loc: Loc


@dataclass(frozen=True)
class GuardedAction:
    name: str
    when: Located
    then: tuple[tuple[str, Located], ...]
    blocked_when: Located | None


@dataclass(frozen=True)
class ParametricPlayer:
    section: str
    variables: tuple[Variable, ...]
    where: Located | None
    moves: tuple[GuardedAction, ...]
    initial: Located | dict[str, int | bool] | None   # None: every state
    blocked_when: Located | None

    def kinds(self) -> dict[str, str]:
        return {v.name: v.kind for v in self.variables}


def expression_location(source: SourceMap, loc: Loc, offset: int) -> Location:
    """The place of character ``offset`` of the expression at ``loc``: the scalar's line and its
    column plus the offset (one more when the scalar is quoted)."""
    where = source.locate(loc)
    if where.line is None or where.column is None or tuple(loc) not in source.marks:
        return where
    shift = offset + (1 if tuple(loc) in source.quoted else 0)
    return Location(where.file, where.line, where.column + shift, where.path)


def located_error(source: SourceMap, loc: Loc, error: ExpressionError, message: str | None = None) -> SpecError:
    """``error`` as a ``SpecError`` at its column inside the expression at ``loc``."""
    return SpecError(message or error.message, expression_location(source, loc, error.offset), error.hint)


def spec_constants(spec: Spec) -> dict[str, int | bool]:
    """The spec's constants, each evaluated over the ones before it."""
    values: dict[str, int | bool] = {}
    for name, value in spec.constants.items():
        try:
            values[name] = constant_value(value, values)
        except ExpressionError as exc:
            raise located_error(spec.source, ("constants", name), exc) from None
    return values


def _variable(name: str, text: str, constants: Mapping[str, int | bool], source: SourceMap, loc: Loc) -> Variable:
    if not is_identifier(name):
        raise SpecError(f"variable name {name!r} is not a name expressions can use",
                        source.locate(loc), "letters, digits and _, not starting with a digit, not and/or/not/true/false")
    if name in constants:
        raise SpecError(f"variable {name!r} has the name of a constant", source.locate(loc))
    if str(text).strip() in ("bool", "boolean"):
        return Variable(name, BOOL, 0, 1)
    try:
        low, high = parse_range(str(text), constants)
    except ExpressionError as exc:
        raise located_error(source, loc, exc, f"{exc.message} (a domain is 'lo..hi' or 'bool')") from None
    return Variable(name, INT, low, high)


def _parse(source: SourceMap, loc: Loc, text: str | int | bool, kinds: Mapping[str, str],
           constants: Mapping[str, int | bool], expect: str | None, what: str) -> Located:
    text = ("true" if text else "false") if isinstance(text, bool) else str(text)
    try:
        expression = parse_expression(text, kinds, constants, expect)
    except ExpressionError as exc:
        message = exc.message
        if message.startswith("unknown variable") and what:
            message += f" ({what})"
        raise located_error(source, loc, exc, message) from None
    return Located(expression, loc)


def parse_player(spec: Spec, section: str, constants: Mapping[str, int | bool] | None = None) -> ParametricPlayer:
    """The typed form of the parametric player at ``section`` (``agent`` or ``environment``)."""
    player: PlayerSpec = getattr(spec, section)
    assert player.vars is not None
    source = spec.source
    constants = spec_constants(spec) if constants is None else constants
    variables = tuple(_variable(name, text, constants, source, (section, "vars", name))
                      for name, text in player.vars.items())
    kinds = {v.name: v.kind for v in variables}
    own = f"a guard reads {section} variables only; interaction is blocked_when"
    where = (_parse(source, (section, "where"), player.where, kinds, constants, BOOL, own)
             if player.where is not None else None)
    other = "environment" if section == "agent" else "agent"
    both = {**kinds, **_other_kinds(spec, other, constants)}
    shared = sorted(set(kinds) & set(_other_kinds(spec, other, constants)))
    if shared:
        raise SpecError(f"variable {shared[0]!r} belongs to both players", source.locate((section, "vars", shared[0])),
                        "give each player its own variable names")
    moves = []
    assert not isinstance(player.moves, str)  # the spec model keeps rule moves for listed players
    for action, move in (player.moves or {}).items():
        base = (section, "moves", action)
        when = _parse(source, base + ("when",), move.when, kinds, constants, BOOL, own)
        updates = []
        for name, text in move.then.items():
            if name not in kinds:
                raise SpecError(f"move {action!r} sets unknown variable {name!r}", source.locate(base + ("then", name)),
                                did_you_mean(name, kinds))
            updates.append((name, _parse(source, base + ("then", name), text, kinds, constants, kinds[name],
                                         "an update reads the player's own variables")))
        blocked = (_parse(source, base + ("blocked_when",), move.blocked_when, both, constants, BOOL, "")
                   if move.blocked_when is not None else None)
        moves.append(GuardedAction(action, when, tuple(updates), blocked))
    blocked_when = (_parse(source, (section, "blocked_when"), player.blocked_when, both, constants, BOOL, "")
                    if player.blocked_when is not None else None)
    initial: Located | dict[str, int | bool] | None = None
    if isinstance(player.initial, dict):
        initial = _valuation(spec, section, variables, player.initial)
    elif isinstance(player.initial, str) and player.initial != "all":
        initial = _parse(source, (section, "initial"), player.initial, kinds, constants, BOOL, own)
    elif not isinstance(player.initial, str):
        raise SpecError("a parametric player's initial is a valuation {var: value}, a condition or 'all'",
                        source.locate((section, "initial")))
    return ParametricPlayer(section, variables, where, tuple(moves), initial, blocked_when)


def _other_kinds(spec: Spec, section: str, constants: Mapping[str, int | bool]) -> dict[str, str]:
    player: PlayerSpec = getattr(spec, section)
    if player.vars is None:
        return {}
    return {name: _variable(name, text, constants, spec.source, (section, "vars", name)).kind
            for name, text in player.vars.items()}


def _valuation(spec: Spec, section: str, variables: tuple[Variable, ...], given: Mapping[str, int | bool]) -> dict[str, int | bool]:
    by_name = {v.name: v for v in variables}
    for name, value in given.items():
        loc = (section, "initial", name)
        if name not in by_name:
            raise SpecError(f"unknown variable {name!r}", spec.source.locate(loc), did_you_mean(name, by_name))
        var = by_name[name]
        if (var.kind == BOOL) != isinstance(value, bool):
            raise SpecError(f"{name} is {'a boolean' if var.kind == BOOL else 'an integer'}, got {value!r}", spec.source.locate(loc))
        if var.kind == INT and not var.low <= value <= var.high:
            raise SpecError(f"{name} = {value} is outside its domain {var.describe()}", spec.source.locate(loc))
    missing = [v.name for v in variables if v.name not in given]
    if missing:
        raise SpecError(f"the initial valuation gives no value to {missing[0]!r}", spec.source.locate((section, "initial")),
                        "give every variable, or write a condition")
    return dict(given)
