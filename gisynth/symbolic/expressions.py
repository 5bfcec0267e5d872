"""Expressions of parametric players compiled to BDDs, never evaluated state by state.

Stage: a typed ``Expression`` (``spec.expressions``) + where each variable lives (a ``Field``,
current or next bits) -> a BDD (a condition) or a value map ``{value: BDD where it is taken}``
(an integer). The value map makes every operator of the language, ``/`` and ``%`` included, one
loop over pairs of values, exactly as ``spec.expressions.evaluate`` computes it on arrays; the
maps stay as small as the ranges the expression takes. ``care`` is where the value matters:
``and``/``or`` narrow it as they short-circuit, so a division by zero is an error only where the
array evaluator would meet it too.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping

from gisynth.errors import CompileError
from gisynth.spec.expressions import BOOL, Expression, ExpressionError, Node
from gisynth.symbolic.bdd import BDD, Manager
from gisynth.symbolic.encoding import Field

MAX_PAIRS = 1 << 18   # value pairs one operator may combine before the backend refuses the expression

Values = dict[int, BDD]
Where = Mapping[str, tuple[Field, bool]]   # variable -> its field and whether it reads the next bits

_ARITH: dict[str, Callable[[int, int], int]] = {"+": lambda a, b: a + b, "-": lambda a, b: a - b, "*": lambda a, b: a * b,
          "/": lambda a, b: a // b, "%": lambda a, b: a % b}
_COMPARE: dict[str, Callable[[int, int], bool]] = {"==": lambda a, b: a == b, "!=": lambda a, b: a != b, "<": lambda a, b: a < b,
            "<=": lambda a, b: a <= b, ">": lambda a, b: a > b, ">=": lambda a, b: a >= b}


def condition(m: Manager, expression: Expression, where: Where, care: BDD | None = None) -> BDD:
    """Where the boolean ``expression`` holds; ``ExpressionError`` for a division by zero in ``care``."""
    return _bool(m, expression.root, where, m.true if care is None else care)


def values(m: Manager, expression: Expression, where: Where, care: BDD | None = None) -> Values:
    """The integer ``expression`` as a value map (module docstring)."""
    return _int(m, expression.root, where, m.true if care is None else care)


def _bool(m: Manager, node: Node, where: Where, care: BDD) -> BDD:
    op = node.op
    if op == "const":
        return m.true if node.value else m.false
    if op == "var":
        field, nxt = where[str(node.value)]
        return field.equals(m, 1, nxt)
    if op == "not":
        return ~_bool(m, node.children[0], where, care)
    if op in ("and", "or"):
        left = _bool(m, node.children[0], where, care)
        right = _bool(m, node.children[1], where, care & (left if op == "and" else ~left))
        return left & right if op == "and" else left | right
    a, b = node.children
    if a.kind == BOOL:  # == and != on booleans
        x, y = _bool(m, a, where, care), _bool(m, b, where, care)
        same = (x & y) | (~x & ~y)
        return same if op == "==" else ~same
    left, right = _int(m, a, where, care), _int(m, b, where, care)
    test = _COMPARE[op]
    _check_pairs(left, right, node)
    out = m.false
    for u, fu in left.items():
        for v, fv in right.items():
            if test(u, v):
                out = out | (fu & fv)
    return out


def _int(m: Manager, node: Node, where: Where, care: BDD) -> Values:
    op = node.op
    if op == "const":
        assert isinstance(node.value, int)  # a constant is an int or a bool
        return {int(node.value): m.true}
    if op == "var":
        field, nxt = where[str(node.value)]
        return field.values(m, nxt)
    if op == "neg":
        return {-v: f for v, f in _int(m, node.children[0], where, care).items()}
    left, right = _int(m, node.children[0], where, care), _int(m, node.children[1], where, care)
    if op in ("/", "%") and 0 in right:
        if (right[0] & care) != m.false:
            raise ExpressionError("division by zero", node.children[1].offset)
        right = {v: f for v, f in right.items() if v != 0}
    _check_pairs(left, right, node)
    combine = _ARITH[op]
    out: Values = {}
    for u, fu in left.items():
        for v, fv in right.items():
            both = fu & fv
            if both != m.false:
                w = combine(u, v)
                out[w] = out[w] | both if w in out else both
    return out


def _check_pairs(left: Values, right: Values, node: Node) -> None:
    if len(left) * len(right) > MAX_PAIRS:
        raise CompileError(f"an expression combines {len(left):,} x {len(right):,} values at offset {node.offset}, "
                           f"over the symbolic backend's {MAX_PAIRS:,}", hint="use --backend explicit")
