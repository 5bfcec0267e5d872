"""Build the ``Semiautomaton`` of a parametric player, vectorised over all its valuations.

Stage: ``ParametricPlayer`` -> ``Semiautomaton`` whose ``variables`` hold each state's values.
The states are the valuations of the variables (mixed radix, the first variable most
significant) that satisfy ``where``; each guarded move's guard and updates are evaluated once
over the whole array of states with numpy, so building costs a few array operations per move,
not Python per state. An update that leaves a variable's domain is an error naming the move and
the state (never a wrap-around); a move into a valuation outside ``where`` is not enabled.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from gisynth.arrays import readonly
from gisynth.automata.semiautomaton import Semiautomaton, check_player_cells
from gisynth.automata.valuations import Valuations
from gisynth.errors import CompileError, SpecError
from gisynth.spec.expressions import BOOL, ExpressionError, evaluate
from gisynth.spec.models import Spec
from gisynth.spec.parametric import GuardedAction, Located, ParametricPlayer, Variable, located_error, parse_player

MAX_VALUATIONS = 1 << 24   # int64 per variable per valuation: 128 MiB a variable at most


def _all_valuations(variables: tuple[Variable, ...], section: str) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    space = 1
    for v in variables:
        space *= v.size
    if space > MAX_VALUATIONS:
        raise CompileError(f"{section} has {space:,} valuations, more than the {MAX_VALUATIONS:,} this compiler builds",
                           hint="shrink the domains")
    code = np.arange(space, dtype=np.int64)
    values, stride = {}, space
    for v in variables:
        stride //= v.size
        digit = (code // stride) % v.size
        values[v.name] = digit.astype(bool) if v.kind == BOOL else digit + v.low
    return code, values


def _holds(spec: Spec, located: Located, env: dict[str, np.ndarray], size: int,
           describe: Callable[[int], str]) -> np.ndarray:
    try:
        return evaluate(located.expression, env, size)
    except ExpressionError as exc:
        state = describe(exc.index) if exc.index is not None else None
        raise located_error(spec.source, located.loc, exc,
                            exc.message + (f" at {state}" if state else "")) from None


def build_parametric(spec: Spec, section: str) -> Semiautomaton:
    """The semiautomaton of the parametric player at ``section``.

    Raises
    ------
    SpecError
        For a bad expression, a run-time error in one (division by zero) naming the state, an
        update out of its variable's domain naming the move and the state, or no initial state.
    """
    player = parse_player(spec, section)
    variables = player.variables
    code, values = _all_valuations(variables, section)
    everything = Valuations(variables, values)
    if player.where is not None:
        keep = _holds(spec, player.where, values, len(code), lambda i: everything.name(int(i)))
        code = code[keep]
        values = {k: v[keep] for k, v in values.items()}
    state_of = np.full(everything.size, -1, dtype=np.int64)
    state_of[code] = np.arange(len(code))
    n = len(code)
    if n == 0:
        raise SpecError(f"{section} has no state: no valuation satisfies 'where'", spec.source.locate((section, "where")))
    valuations = Valuations(variables, {k: readonly(v) for k, v in values.items()})
    actions = [m.name for m in player.moves]
    spec_player = getattr(spec, section)
    silent = spec_player.silent
    if silent is not None:
        actions.append(silent)
    check_player_cells(n, len(actions), spec.source.locate((section, "vars")),
                       "shrink the domains, cut valuations with 'where', or write fewer moves; or solve it with "
                       "'gisynth solve --backend symbolic' (docs/symbolic.md), which never lists the states")
    table = np.full((n, len(actions)), -1, dtype=np.int32)
    for a, move in enumerate(player.moves):
        table[:, a] = _successors(spec, player, move, valuations, state_of)
    if silent is not None:
        table[:, len(actions) - 1] = np.arange(n, dtype=np.int32)
    initial = _initial(spec, player, valuations)
    names = tuple(valuations.name(q) for q in range(n))
    return Semiautomaton(names, tuple(actions), readonly(table), readonly(initial), None if silent is None else len(actions) - 1,
                         {}, tuple(frozenset() for _ in range(n)), valuations)


def _successors(spec: Spec, player: ParametricPlayer, move: GuardedAction, valuations: Valuations, state_of: np.ndarray) -> np.ndarray:
    """next[:, move]: the state each state enters by ``move`` (-1: not enabled)."""
    n = valuations.size
    enabled = _holds(spec, move.when, valuations.values, n, valuations.name)
    rows = np.flatnonzero(enabled)
    env = valuations.env(rows)
    new = dict(env)
    for name, located in move.then:
        new[name] = _holds(spec, located, env, len(rows), lambda i: valuations.name(int(rows[i])))
    code = np.zeros(len(rows), dtype=np.int64)
    for v in player.variables:
        value = new[v.name]
        if v.kind != BOOL:
            out = (value < v.low) | (value > v.high)
            if out.any():
                i = int(np.argmax(out))
                loc = dict(move.then)[v.name].loc
                raise SpecError(f"move {move.name!r} from {valuations.name(int(rows[i]))} sets {v.name} to {int(value[i])}, "
                                f"outside its domain {v.describe()}", spec.source.locate(loc),
                                f"guard the move with 'when' so it stays inside {v.describe()}")
        code = code * v.size + (value.astype(np.int64) - v.low)
    out = np.full(n, -1, dtype=np.int32)
    out[rows] = state_of[code]
    return out


def _initial(spec: Spec, player: ParametricPlayer, valuations: Valuations) -> np.ndarray:
    n = valuations.size
    section = player.section
    if player.initial is None:
        return np.arange(n, dtype=np.int32)
    if isinstance(player.initial, dict):
        match = np.ones(n, dtype=bool)
        for v in player.variables:
            match &= valuations.values[v.name] == player.initial[v.name]
    else:
        match = _holds(spec, player.initial, valuations.values, n, valuations.name)
    initial = np.flatnonzero(match).astype(np.int32)
    if len(initial) == 0:
        raise SpecError("no initial state: no state (valuation satisfying 'where') matches 'initial'",
                        spec.source.locate((section, "initial")))
    return initial
