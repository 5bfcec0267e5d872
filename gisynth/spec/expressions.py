"""The expression language of parametric players: parsed by lark, typed, evaluated over arrays.

Stage: a spec string (a guard, an update, a condition, a range) -> a typed ``Expression`` that
``evaluate`` computes for a whole array of valuations at once (numpy), never with ``eval``.

The language (docs/spec.md "Parametric players"): integer literals, ``true``/``false``, names
(variables of a player, or spec constants), ``+ - * / %`` on integers (``/`` and ``%`` are floor
division and its remainder, as Python's ``//`` and ``%``), comparisons ``== != < <= > >=`` (not
chained), ``and``/``or``/``not`` on booleans, and parentheses. ``and`` and ``or`` short-circuit:
the right side is only evaluated (and only divides by zero) where the left side leaves it open.
Every problem is an ``ExpressionError`` at an offset into the text, turned into a located
``SpecError`` by the caller.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from functools import cache
from typing import TYPE_CHECKING

import numpy as np

from gisynth.errors import did_you_mean

if TYPE_CHECKING:  # lark is imported by the first parse: a spec without parametric players never needs it
    from lark import Lark, Token, Tree

INT, BOOL = "integer", "boolean"

_GRAMMAR = r"""
?expr: disj
?disj: conj | disj "or" conj -> or_
?conj: neg | conj "and" neg -> and_
?neg: "not" neg -> not_ | cmp
?cmp: sum | sum CMP sum -> compare
?sum: term | sum ADD term -> arith
?term: unary | term MUL unary -> arith
?unary: "-" unary -> minus | atom
?atom: INT -> integer
     | "true" -> true
     | "false" -> false
     | NAME -> name
     | "(" expr ")"
range: expr ".." expr
CMP: "==" | "!=" | "<=" | ">=" | "<" | ">"
ADD: "+" | "-"
MUL: "*" | "/" | "%"
NAME: /(?!(and|or|not|true|false)\b)[A-Za-z_][A-Za-z0-9_]*/
INT: /[0-9]+/
%ignore /[ \t]+/
"""

_KEYWORDS = {"and", "or", "not", "true", "false"}


def is_identifier(name: str) -> bool:
    """Can ``name`` be a variable or constant of an expression?

    >>> is_identifier("obs_r"), is_identifier("or"), is_identifier("2x")
    (True, False, False)
    """
    return name.isidentifier() and name.isascii() and name not in _KEYWORDS


class ExpressionError(ValueError):
    """A problem at ``offset`` (0-based, into the expression text); ``index`` is the position in
    the evaluated batch where it happened (for run-time errors such as division by zero)."""

    def __init__(self, message: str, offset: int = 0, hint: str | None = None, index: int | None = None):
        super().__init__(message)
        self.message, self.offset, self.hint, self.index = message, offset, hint, index


@dataclass(frozen=True)
class Node:
    """One typed node: ``op`` is a literal kind, a name, or an operator; ``offset`` into the text."""

    op: str
    children: tuple[Node, ...]
    value: int | bool | str | None
    kind: str
    offset: int


@dataclass(frozen=True)
class Expression:
    """A parsed, typed expression and the names it reads (for messages and dependency checks)."""

    text: str
    root: Node
    names: frozenset[str]

    @property
    def kind(self) -> str:
        return self.root.kind


@cache
def _parser() -> Lark:
    from lark import Lark

    return Lark(_GRAMMAR, start=["expr", "range"], parser="lalr", propagate_positions=True)


def _syntax(text: str, start: str) -> Tree[Token]:
    from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken

    try:
        return _parser().parse(text, start=start)
    except UnexpectedEOF:
        raise ExpressionError("the expression ends too early", len(text)) from None
    except UnexpectedToken as exc:
        if exc.token.type == "$END":
            raise ExpressionError("the expression ends too early", len(text)) from None
        raise ExpressionError(f"unexpected {exc.token.value!r}", exc.token.start_pos or 0) from None
    except UnexpectedCharacters as exc:
        at = exc.pos_in_stream or 0  # set for this kind; lark's class attribute says None
        raise ExpressionError(f"unexpected character {text[at]!r}", at) from None
    except UnexpectedInput as exc:  # any other lark complaint still has a position
        raise ExpressionError("invalid expression", getattr(exc, "pos_in_stream", 0) or 0) from None


def _offset(tree: Tree[Token] | Token) -> int:
    from lark import Token

    if isinstance(tree, Token):
        return tree.start_pos or 0
    return tree.meta.start_pos if not tree.meta.empty else 0


class _Typer:
    """Tree -> typed ``Node``: names resolved (variables kept, constants folded), types checked."""

    def __init__(self, variables: Mapping[str, str], constants: Mapping[str, int | bool]):
        self.variables, self.constants = variables, constants
        self.names: set[str] = set()

    def need(self, node: Node, kind: str, what: str) -> Node:
        if node.kind != kind:
            raise ExpressionError(f"{what} needs {'an' if kind == INT else 'a'} {kind}, got {'an' if node.kind == INT else 'a'} {node.kind}", node.offset)
        return node

    def node(self, tree: Tree[Token] | Token) -> Node:
        from lark import Tree

        assert isinstance(tree, Tree), "the grammar wraps every token in a rule"
        at = _offset(tree)
        rule, kids = tree.data, tree.children  # the grammar wraps every token in a rule
        if rule == "integer":
            return Node("const", (), int(str(kids[0])), INT, at)
        if rule in ("true", "false"):
            return Node("const", (), rule == "true", BOOL, at)
        if rule == "name":
            name = str(kids[0])
            if name in self.variables:
                self.names.add(name)
                return Node("var", (), name, self.variables[name], at)
            if name in self.constants:
                value = self.constants[name]
                return Node("const", (), value, BOOL if isinstance(value, bool) else INT, at)
            raise ExpressionError(f"unknown variable {name!r}", at,
                                  did_you_mean(name, [*self.variables, *self.constants]))
        if rule == "minus":
            child = self.need(self.node(kids[0]), INT, "'-'")
            return Node("neg", (child,), None, INT, at)
        if rule == "not_":
            child = self.need(self.node(kids[0]), BOOL, "'not'")
            return Node("not", (child,), None, BOOL, at)
        if rule in ("and_", "or_"):
            word = rule[:-1]
            left, right = (self.need(self.node(k), BOOL, f"'{word}'") for k in kids)
            return Node(word, (left, right), None, BOOL, at)
        if rule == "arith":
            op = str(kids[1])
            left, right = (self.need(self.node(k), INT, f"'{op}'") for k in (kids[0], kids[2]))
            return Node(op, (left, right), None, INT, at)
        if rule == "compare":
            op = str(kids[1])
            left, right = self.node(kids[0]), self.node(kids[2])
            if op in ("==", "!="):
                if left.kind != right.kind:
                    raise ExpressionError(f"'{op}' compares {'an' if left.kind == INT else 'a'} {left.kind} with {'an' if right.kind == INT else 'a'} {right.kind}", right.offset)
            else:
                self.need(left, INT, f"'{op}'")
                self.need(right, INT, f"'{op}'")
            return Node(op, (left, right), None, BOOL, at)
        raise ExpressionError(f"unsupported construct {rule!r}", at)


def parse_expression(text: str, variables: Mapping[str, str], constants: Mapping[str, int | bool] | None = None,
                     expect: str | None = None) -> Expression:
    """Parse and type ``text`` over ``variables`` (name -> ``INT`` or ``BOOL``) and ``constants``.

    >>> parse_expression("x + 1 < 3", {"x": INT}).kind
    'boolean'
    """
    if not isinstance(text, str) or not text.strip():
        raise ExpressionError("empty expression", 0)
    typer = _Typer(variables, constants or {})
    root = typer.node(_syntax(text, "expr"))
    if expect is not None and root.kind != expect:
        raise ExpressionError(f"expected {'an' if expect == INT else 'a'} {expect} expression, got {'an' if root.kind == INT else 'a'} {root.kind}", root.offset)
    return Expression(text, root, frozenset(typer.names))


def parse_range(text: str, constants: Mapping[str, int | bool] | None = None) -> tuple[int, int]:
    """The bounds ``lo..hi`` (both included) of an integer range over constants.

    >>> parse_range("0..N - 1", {"N": 10})
    (0, 9)
    """
    typer = _Typer({}, constants or {})
    tree = _syntax(text, "range")
    low, high = (typer.need(typer.node(k), INT, "a range") for k in tree.children)
    lo, hi = (int(evaluate(Expression(text, n, frozenset()), {}, 1)[0]) for n in (low, high))
    if lo > hi:
        raise ExpressionError(f"empty range {lo}..{hi}", 0)
    return lo, hi


def constant_value(value: int | bool | str, constants: Mapping[str, int | bool]) -> int | bool:
    """A constant given as a YAML integer or boolean, or as an expression over earlier constants."""
    if isinstance(value, (bool, int)):
        return value
    expression = parse_expression(str(value), {}, constants)
    result = evaluate(expression, {}, 1)[0]
    return bool(result) if expression.kind == BOOL else int(result)


def evaluate(expression: Expression, env: Mapping[str, np.ndarray], size: int) -> np.ndarray:
    """The value of ``expression`` for each of ``size`` valuations (``env``: name -> array).

    Raises ``ExpressionError`` with ``index`` set at the first valuation that divides by zero.

    >>> evaluate(parse_expression("x / 2", {"x": INT}), {"x": np.array([3, -3])}, 2).tolist()
    [1, -2]
    """
    return _eval(expression.root, env, np.ones(size, dtype=bool), size)


def _eval(node: Node, env: Mapping[str, np.ndarray], active: np.ndarray, size: int) -> np.ndarray:
    op = node.op
    if op == "const":
        return np.full(size, node.value, dtype=bool if node.kind == BOOL else np.int64)
    if op == "var":
        return env[str(node.value)]
    if op == "neg":
        return -_eval(node.children[0], env, active, size)
    if op == "not":
        return ~_eval(node.children[0], env, active, size)
    left = _eval(node.children[0], env, active, size)
    if op == "and":
        both: np.ndarray = left & _eval(node.children[1], env, active & left, size)
        return both
    if op == "or":
        either: np.ndarray = left | _eval(node.children[1], env, active & ~left, size)
        return either
    right = _eval(node.children[1], env, active, size)
    if op in ("/", "%"):
        zero = (right == 0) & active
        if zero.any():
            raise ExpressionError("division by zero", node.children[1].offset, index=int(np.argmax(zero)))
        safe = np.where(right == 0, 1, right)
        quotient: np.ndarray = left // safe if op == "/" else left % safe
        return quotient
    value: np.ndarray = _BINARY[op](left, right)
    return value


_BINARY = {
    "+": np.add, "-": np.subtract, "*": np.multiply,
    "==": np.equal, "!=": np.not_equal, "<": np.less, "<=": np.less_equal, ">": np.greater, ">=": np.greater_equal,
}
