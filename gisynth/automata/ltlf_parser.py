"""The LTLf formula syntax: text -> a formula tree, parsed by lark (never eval).

Stage: a spec's ``task.ltlf`` string -> ``Formula`` (tuples), consumed by ``automata.ltlf``.
Grammar, loosest binding first (docs/objectives.md, "LTLf"):

    formula := formula "<->" formula | formula "->" formula      (-> groups to the right)
             | formula "|" formula | formula "&" formula
             | formula "U" formula | formula "R" formula           (group to the right)
             | "!" formula | "X" formula | "WX" formula | "F" formula | "G" formula
             | "true" | "false" | name | "quoted name" | "(" formula ")"

A name is letters, digits and ``_`` (``at_3``, ``ad``, ``3``); any other name is written in
double quotes. The keywords are names only when quoted (``"F"``). A syntax error is a
``SpecError`` at the column where the formula stops making sense.
"""

from __future__ import annotations

from functools import cache
from typing import Any, TypeAlias

from lark import Lark, Token, Transformer, UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken

# A formula is a tuple: ("true",), ("false",), ("ap", name), ("not", f), ("and", f, g), ("or", f, g),
# ("X", f), ("WX", f), ("F", f), ("G", f), ("U", f, g), ("R", f, g). The operator says whether an item
# is a name or a formula; a union per operator would make every reader narrow what the operator says.
Formula: TypeAlias = tuple[Any, ...]

GRAMMAR = r"""
?start: equiv
?equiv: implies | equiv "<->" implies -> iff
?implies: disj | disj "->" implies -> implies
?disj: conj | disj "|" conj -> or_
?conj: binary | conj "&" binary -> and_
?binary: unary | unary "U" binary -> until | unary "R" binary -> release
?unary: atom | "!" unary -> not_ | "X" unary -> next | "WX" unary -> weak_next
      | "F" unary -> eventually | "G" unary -> always
?atom: "true" -> true | "false" -> false | NAME -> ap | STRING -> quoted | "(" equiv ")"
NAME: /(?!(?:X|WX|F|G|U|R|true|false)(?![A-Za-z0-9_]))[A-Za-z0-9_]+/
STRING: /"[^"]*"/
%ignore /[ \t\r\n]+/
"""


class _ToTuples(Transformer[Token, Formula]):
    def true(self, _: list[Token]) -> Formula:
        return ("true",)

    def false(self, _: list[Token]) -> Formula:
        return ("false",)

    def ap(self, items: list[Token]) -> Formula:
        return ("ap", str(items[0]))

    def quoted(self, items: list[Token]) -> Formula:
        return ("ap", str(items[0])[1:-1])

    def not_(self, items: list[Formula]) -> Formula:
        return ("not", items[0])

    def and_(self, items: list[Formula]) -> Formula:
        return ("and", items[0], items[1])

    def or_(self, items: list[Formula]) -> Formula:
        return ("or", items[0], items[1])

    def implies(self, items: list[Formula]) -> Formula:
        return ("or", ("not", items[0]), items[1])

    def iff(self, items: list[Formula]) -> Formula:
        a, b = items
        return ("and", ("or", ("not", a), b), ("or", a, ("not", b)))

    def until(self, items: list[Formula]) -> Formula:
        return ("U", items[0], items[1])

    def release(self, items: list[Formula]) -> Formula:
        return ("R", items[0], items[1])

    def next(self, items: list[Formula]) -> Formula:
        return ("X", items[0])

    def weak_next(self, items: list[Formula]) -> Formula:
        return ("WX", items[0])

    def eventually(self, items: list[Formula]) -> Formula:
        return ("F", items[0])

    def always(self, items: list[Formula]) -> Formula:
        return ("G", items[0])


@cache
def _parser() -> Lark:
    return Lark(GRAMMAR, parser="lalr", maybe_placeholders=False)


class LtlfSyntaxError(ValueError):
    """A syntax error at ``column`` (1-based) of the formula text."""

    def __init__(self, message: str, column: int):
        super().__init__(message)
        self.column = column


def parse_ltlf(text: str) -> Formula:
    """The formula tree of ``text``.

    >>> parse_ltlf('F at_1 & G !"2"')
    ('and', ('F', ('ap', 'at_1')), ('G', ('not', ('ap', '2'))))

    Raises
    ------
    LtlfSyntaxError
        With the 1-based column of the first token that does not fit.
    """
    try:
        return _ToTuples().transform(_parser().parse(text))
    except UnexpectedEOF:
        raise LtlfSyntaxError("the formula ends too early", len(text) + 1) from None
    except UnexpectedCharacters as error:
        at = error.pos_in_stream or 0  # set for this kind; lark's class attribute says None
        raise LtlfSyntaxError(f"unexpected character {text[at]!r}", error.column) from None
    except UnexpectedToken as error:
        if error.token.type == "$END":
            raise LtlfSyntaxError("the formula ends too early", len(text) + 1) from None
        raise LtlfSyntaxError(f"unexpected {str(error.token)!r}", error.column) from None
    except UnexpectedInput as error:  # pragma: no cover - the three above are all lark raises here
        raise LtlfSyntaxError("syntax error", max(error.column, 1)) from None
