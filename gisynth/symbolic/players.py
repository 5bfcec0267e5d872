"""Each player as bit vectors with one transition relation per action, built from the spec.

Stage: a spec section -> ``SymbolicPlayer``. A parametric player (``vars``) is one ``Field`` per
variable and its guarded moves compiled by ``symbolic.expressions``: nothing is enumerated, so
its state space may be far past what a table holds. A listed player (``states``, grid maps
included, which the loader expands into listed states) is one field holding the state's index,
its relations read off its ``Semiautomaton`` table, which is as long as the spec lists it.
Each relation ``moves[a]`` is over the player's own current and next bits and holds only
between states (valuations inside ``where`` and the domains).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from gisynth.automata.semiautomaton import Semiautomaton, build_semiautomaton
from gisynth.errors import SpecError
from gisynth.spec.expressions import BOOL, ExpressionError
from gisynth.spec.models import Spec
from gisynth.spec.parametric import Located, ParametricPlayer, located_error, parse_player
from gisynth.symbolic import expressions
from gisynth.symbolic.bdd import BDD, Manager
from gisynth.symbolic.encoding import Field, current


@dataclass(frozen=True, eq=False)
class SymbolicPlayer:
    section: str
    fields: tuple[Field, ...]
    states: BDD                          # the valid current states
    initial: BDD
    actions: tuple[str, ...]
    moves: tuple[BDD, ...]               # per action: own current x next bits
    listed: Semiautomaton | None         # a listed player's table (its names, resources)
    parametric: ParametricPlayer | None

    def name(self, assignment: Mapping[str, bool]) -> str:
        """The state's name as the explicit backend prints it."""
        if self.listed is not None:
            return self.listed.states[self.fields[0].decode(dict(assignment))]
        assert self.parametric is not None
        return valuation_name(self.fields, self.parametric, assignment)

    def where(self, nxt: bool) -> dict[str, tuple[Field, bool]]:
        """Each variable's field, read at the current or the next bits (for expressions)."""
        if self.parametric is None:
            return {}
        return {f.name: (f, nxt) for f in self.fields}


def valuation_name(fields: tuple[Field, ...], player: ParametricPlayer, assignment: Mapping[str, bool]) -> str:
    """``x=3,lit=true``: a parametric state's name, as ``automata.parametric`` writes it."""
    values = [(v, f.decode(dict(assignment))) for f, v in zip(fields, player.variables)]
    return ",".join(f"{v.name}={('true' if x else 'false') if v.kind == BOOL else x}" for v, x in values)


def declare_player(spec: Spec, section: str) -> tuple[tuple[Field, ...], ParametricPlayer | Semiautomaton]:
    """The player's fields (``symbolic.encoding.declare`` puts them in the manager's order)."""
    player = getattr(spec, section)
    if player.vars is not None:
        parsed = parse_player(product_only(spec) if section == "environment" else spec, section)
        fields = tuple(Field(v.name, v.low, v.high) for v in parsed.variables)
        source: ParametricPlayer | Semiautomaton = parsed
    else:
        source = build_semiautomaton(player, section, spec.source)
        fields = (Field(f"{section}#", 0, source.n_states - 1),)
    return fields, source


def product_only(spec: Spec) -> Spec:
    """``spec`` without the joint moves of several environment players (``symbolic.partition``
    compiles each player's own moves; parsing their product would cost 5^k moves)."""
    if spec.environment.players is None:
        return spec
    return spec.model_copy(update={"environment": spec.environment.model_copy(update={"moves": {}})})


def build_player(m: Manager, spec: Spec, section: str, fields: tuple[Field, ...],
                 source: ParametricPlayer | Semiautomaton) -> SymbolicPlayer:
    if isinstance(source, Semiautomaton):
        return _listed(m, section, fields[0], source)
    return _parametric(m, spec, section, fields, source)


def _listed(m: Manager, section: str, field: Field, table: Semiautomaton) -> SymbolicPlayer:
    now, then = field.values(m), field.values(m, nxt=True)
    moves = []
    for a in range(len(table.actions)):
        rel = m.false
        for q, r in enumerate(table.next[:, a].tolist()):
            if r >= 0:
                rel = rel | (now[q] & then[r])
        moves.append(rel)
    initial = m.false
    for q in sorted(set(table.initial.tolist())):
        initial = initial | now[q]
    return SymbolicPlayer(section, (field,), field.domain(m), initial, table.actions, tuple(moves), table, None)


def _parametric(m: Manager, spec: Spec, section: str, fields: tuple[Field, ...],
                player: ParametricPlayer) -> SymbolicPlayer:
    by_name = {f.name: f for f in fields}
    now = {f.name: (f, False) for f in fields}

    def states(nxt: bool) -> BDD:
        out = m.true
        for f in fields:
            out = out & f.domain(m, nxt)
        if player.where is not None:
            where = {f.name: (f, nxt) for f in fields}
            out = out & compile_condition(m, spec, player.where, where, out)
        return out

    valid, valid_next = states(False), states(True)
    if valid == m.false:
        raise SpecError(f"{section} has no state: no valuation satisfies 'where'", spec.source.locate((section, "where")))

    def name(region: BDD) -> str:
        return valuation_name(fields, player, next(m.assignments(region, current(fields))))

    actions, moves = [], []
    for move in player.moves:
        enabled = valid & compile_condition(m, spec, move.when, now, valid)
        rel = enabled & valid_next
        updated = dict(move.then)
        for f in fields:
            if f.name not in updated:
                rel = rel & f.unchanged(m)
                continue
            located = updated[f.name]
            if located.expression.kind == BOOL:
                value = compile_condition(m, spec, located, now, enabled)
                bit = f.equals(m, 1, nxt=True)
                rel = rel & ((value & bit) | (~value & ~bit))
                continue
            try:
                vals = expressions.values(m, located.expression, now, enabled)
            except ExpressionError as exc:
                raise located_error(spec.source, located.loc, exc) from None
            step = m.false
            for v, where in vals.items():
                if not f.low <= v <= f.high and (where & enabled) != m.false:
                    variable = by_name[f.name]
                    raise SpecError(f"move {move.name!r} from {name(where & enabled)} sets {f.name} to {v}, outside its "
                                    f"domain {f.low}..{f.high}", spec.source.locate(located.loc),
                                    f"guard the move with 'when' so it stays inside {variable.low}..{variable.high}")
                step = step | (where & f.equals(m, v, nxt=True))
            rel = rel & step
        actions.append(move.name)
        moves.append(rel)
    silent = getattr(spec, section).silent
    if silent is not None:
        identity = valid
        for f in fields:
            identity = identity & f.unchanged(m)
        actions.append(silent)
        moves.append(identity)
    initial = _initial(m, spec, section, player, fields, valid)
    return SymbolicPlayer(section, fields, valid, initial, tuple(actions), tuple(moves), None, player)


def compile_condition(m: Manager, spec: Spec, located: Located, where: Mapping[str, tuple[Field, bool]], care: BDD) -> BDD:
    try:
        return expressions.condition(m, located.expression, where, care)
    except ExpressionError as exc:
        raise located_error(spec.source, located.loc, exc) from None


def _initial(m: Manager, spec: Spec, section: str, player: ParametricPlayer, fields: tuple[Field, ...], valid: BDD) -> BDD:
    if player.initial is None:
        return valid
    if isinstance(player.initial, dict):
        initial = valid
        for f in fields:
            initial = initial & f.equals(m, int(player.initial[f.name]))
    else:
        initial = valid & compile_condition(m, spec, player.initial, {f.name: (f, False) for f in fields}, valid)
    if initial == m.false:
        raise SpecError("no initial state: no state (valuation satisfying 'where') matches 'initial'",
                        spec.source.locate((section, "initial")))
    return initial
