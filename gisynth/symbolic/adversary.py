"""The adversary's history as bits: its true rule, and the learner's A2^(0) with a switch per factor.

Stage: ``Spec`` (+ an ``EnvironmentProduct``) -> ``HistoryPlan`` -> ``HistoryPlayer``. Both the
true rule (``adversary.permitted`` / ``forbidden``) and the learner's hypothesis are the physical
environment crossed with the class's acceptor (``automata.environment_product``); its state (SL-k:
the last k-1 symbols; SP-k: the subsequences read; TSL-k: the last tier symbols) is one more
field, the history, moved with the environment's bits. The product is listed (the environment
times the acceptor, never the agent), its moves read off per action and history: a move of the
physical relation goes from history h to h' where the product says so, and is absent where the
rule forbids it. For the learner (``switches``) every move of A2^(0) is there, guarded by one
switch variable per factor it completes: the game is compiled once, and a hypothesis is the
switches' values (a cofactor, ``learn.symbolic_planner``), as the paper switches moves on.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from gisynth.automata.adversary import true_environment
from gisynth.automata.environment_product import EnvironmentProduct
from gisynth.automata.model import build_player as build_table
from gisynth.automata.semiautomaton import Semiautomaton
from gisynth.errors import CompileError
from gisynth.spec.models import Spec
from gisynth.symbolic.bdd import BDD, Manager
from gisynth.symbolic.encoding import Field, current
from gisynth.symbolic.players import SymbolicPlayer
from gisynth.symbolic.task_table import code_set, state_codes

HISTORY = "adversary#history"


@dataclass(frozen=True, eq=False)
class HistoryPlan:
    """What the history needs before the manager exists: the product, the physical table, the
    history field with each pair's value in it, and the switches (one per factor; none for a rule)."""

    product: EnvironmentProduct
    physical: Semiautomaton
    field: Field
    history: np.ndarray
    switches: tuple[Field, ...] = ()


def has_rule(spec: Spec) -> bool:
    adversary = spec.adversary
    return adversary is not None and (adversary.permitted is not None or adversary.forbidden is not None)


def check_rule(spec: Spec) -> None:
    """Refuse a true rule beside what the history field cannot stand with yet."""
    if not has_rule(spec):
        return
    if spec.environment.players is not None:
        raise CompileError("the symbolic backend does not play an adversary's true rule over several environment "
                           "players yet", spec.source.locate(("adversary",)), "use --backend explicit")
    if spec.task.assume is not None:
        raise CompileError("the symbolic backend does not read task.assume beside an adversary's true rule yet",
                           spec.source.locate(("task", "assume")), "use --backend explicit")


def plan_rule(spec: Spec) -> HistoryPlan | None:
    """The true rule's history (None without a rule: the physical environment is the truth)."""
    if not has_rule(spec):
        return None
    physical = build_table(spec, "environment")
    truth = true_environment(spec, physical)
    assert truth is not None  # has_rule
    return plan_history(truth, physical)


def plan_history(product: EnvironmentProduct, physical: Semiautomaton, switches: bool = False) -> HistoryPlan:
    index: dict[object, int] = {}
    history = np.array([index.setdefault(h, len(index)) for h in product.histories], dtype=np.int64)
    fields = tuple(Field(f"switch#{i}", 0, 1) for i in range(len(product.factors))) if switches else ()
    return HistoryPlan(product, physical, Field(HISTORY, 0, max(len(index) - 1, 0)), history, fields)


@dataclass(frozen=True, eq=False)
class HistoryPlayer(SymbolicPlayer):
    """The environment with its history field last; named as the explicit product names its pairs."""

    physical: SymbolicPlayer
    plan: HistoryPlan
    pair: Mapping[tuple[int, int], int]   # (physical code, history) -> pair

    def name(self, assignment: Mapping[str, bool]) -> str:
        code = physical_code(self.physical, assignment)
        return self.plan.product.environment.states[self.pair[(code, self.plan.field.decode(dict(assignment)))]]


def physical_code(player: SymbolicPlayer, assignment: Mapping[str, bool]) -> int:
    """The player's state code (``task_table.state_codes``) in ``assignment``."""
    code = 0
    for f in player.fields:
        code = (code << f.width) | (f.decode(dict(assignment)) - f.low)
    return code


def with_history(m: Manager, plan: HistoryPlan, physical: SymbolicPlayer) -> HistoryPlayer:
    """``physical`` with the history field, its moves those of the product (module docstring)."""
    product, table, field = plan.product, plan.physical, plan.field
    assert tuple(table.actions) == tuple(physical.actions)  # both list the moves, then the silent one
    codes = state_codes(physical, table)
    bits = current(physical.fields)
    projection, history, moves = product.projection, plan.history, product.environment.next
    n_actions = len(table.actions)
    moved = []
    for b, relation in enumerate(physical.moves):
        # per history h: (h', the factors the move completes, or None where it is absent) -> physical states
        groups: dict[int, dict[tuple[int, tuple[int, ...]] | None, list[int]]] = defaultdict(lambda: defaultdict(list))
        for u in range(len(projection)):
            t = int(projection[u])
            if table.next[t, b] < 0:
                continue
            v = int(moves[u, b])
            key = None if v < 0 else (int(history[v]), _factors(product, u * n_actions + b) if plan.switches else ())
            groups[int(history[u])][key].append(t)
        on = m.false
        for h, by_key in groups.items():
            for key, states in by_key.items():
                if key is None:
                    continue
                part = field.equals(m, h) & field.equals(m, key[0], nxt=True)
                for f in key[1]:
                    part = part & plan.switches[f].equals(m, 1)
                if len(by_key) > 1:  # the history alone does not say: the physical state does
                    part = part & code_set(m, bits, np.unique(codes[states]))
                on = on | part
        moved.append(relation & on)
    initial = m.false
    for u in product.environment.initial.tolist():
        initial = initial | (code_set(m, bits, codes[[projection[u]]]) & field.equals(m, int(history[u])))
    states = physical.states & field.domain(m)
    pair = {(int(codes[projection[u]]), int(history[u])): u for u in range(len(projection))}
    return HistoryPlayer(physical.section, physical.fields + (field,), states, initial & states, physical.actions,
                         tuple(moved), physical.listed, physical.parametric, physical, plan, pair)


def _factors(product: EnvironmentProduct, move: int) -> tuple[int, ...]:
    lo, hi = int(product.factor_indptr[move]), int(product.factor_indptr[move + 1])
    return tuple(int(f) for f in product.factor_ids[lo:hi])


def switch_values(plan: HistoryPlan, known: np.ndarray) -> dict[str, bool]:
    """The switches' values for the factors ``known`` (a hypothesis, as ``Manager.restrict`` reads it)."""
    return {f.bits()[0]: bool(k) for f, k in zip(plan.switches, known.tolist())}

