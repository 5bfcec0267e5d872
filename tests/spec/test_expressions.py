"""The expression language: parsing, typing, located errors, and numpy evaluation against a
plain Python interpreter of the same trees on random expressions."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gisynth.spec.expressions import (
    BOOL,
    INT,
    ExpressionError,
    constant_value,
    evaluate,
    parse_expression,
    parse_range,
)

KINDS = {"x": INT, "y": INT, "b": BOOL}


def error_of(text: str, kinds=KINDS) -> ExpressionError:
    with pytest.raises(ExpressionError) as info:
        parse_expression(text, kinds)
    return info.value


@pytest.mark.parametrize("text, message, offset", [
    ("x + q > 1", "unknown variable 'q'", 4),
    ("x + b", "'+' needs an integer, got a boolean", 4),
    ("not x", "'not' needs a boolean, got an integer", 4),
    ("x == b", "'==' compares an integer with a boolean", 5),
    ("x <", "the expression ends too early", 3),
    ("x < 1 < 2", "unexpected '<'", 6),
    ("x $ 1", "unexpected character '$'", 2),
    ("", "empty expression", 0),
])
def test_static_errors_point_inside_the_expression(text, message, offset):
    error = error_of(text)
    assert error.message == message and error.offset == offset


def test_unknown_names_get_a_hint():
    assert "did you mean 'x'" in (error_of("xx > 1").hint or "")


def test_expected_kind_is_checked():
    with pytest.raises(ExpressionError, match="expected a boolean expression, got an integer"):
        parse_expression("x + 1", KINDS, expect=BOOL)


def test_keywords_are_not_names_but_prefixes_are():
    assert parse_expression("order > 1", {"order": INT}).names == {"order"}
    assert parse_expression("not b or x == 1", KINDS).kind == BOOL


def test_constants_are_folded_and_ranges_read_them():
    assert parse_expression("x < N", KINDS, {"N": 4}).names == {"x"}
    assert parse_range("0..N-1", {"N": 40}) == (0, 39)
    assert constant_value("3 * N / 10", {"N": 40}) == 12
    with pytest.raises(ExpressionError, match="empty range 3..1"):
        parse_range("3..1")


def test_division_by_zero_names_the_first_valuation():
    expression = parse_expression("10 / x > 1", KINDS)
    with pytest.raises(ExpressionError, match="division by zero") as info:
        evaluate(expression, {"x": np.array([2, 1, 0, 0])}, 4)
    assert info.value.index == 2 and info.value.offset == 5


def test_and_or_short_circuit_guard_a_division():
    guarded = parse_expression("x != 0 and 10 / x > 2", KINDS)
    assert evaluate(guarded, {"x": np.array([0, 1, 4, 5])}, 4).tolist() == [False, True, False, False]
    either = parse_expression("x == 0 or 10 % x == 0", KINDS)
    assert evaluate(either, {"x": np.array([0, 3, 5])}, 3).tolist() == [True, False, True]


# A random typed expression, as text and as a Python function of (x, y, b) that is its meaning.
def _int_exprs():
    leaves = st.one_of(st.integers(-5, 5).map(lambda k: (f"({k})" if k < 0 else str(k), lambda e, k=k: k)),
                       st.sampled_from(["x", "y"]).map(lambda n: (n, lambda e, n=n: e[n])))

    def extend(inner):
        def combine(op, a, b):
            if op in ("/", "%"):  # keep the divisor non-zero: (|b| + 1)
                text = f"({a[0]} {op} ({b[0]} * {b[0]} + 1))"
                return text, (lambda e: a[1](e) // (b[1](e) ** 2 + 1)) if op == "/" else (lambda e: a[1](e) % (b[1](e) ** 2 + 1))
            python = {"+": lambda p, q: p + q, "-": lambda p, q: p - q, "*": lambda p, q: p * q}[op]
            return f"({a[0]} {op} {b[0]})", lambda e: python(a[1](e), b[1](e))
        return st.builds(combine, st.sampled_from(["+", "-", "*", "/", "%"]), inner, inner) | \
            inner.map(lambda a: (f"-{a[0]}", lambda e: -a[1](e)))
    return st.recursive(leaves, extend, max_leaves=6)


def _bool_exprs():
    comparisons = {"==": lambda p, q: p == q, "!=": lambda p, q: p != q, "<": lambda p, q: p < q,
                   "<=": lambda p, q: p <= q, ">": lambda p, q: p > q, ">=": lambda p, q: p >= q}
    leaves = st.one_of(
        st.builds(lambda op, a, c: (f"{a[0]} {op} {c[0]}", lambda e: comparisons[op](a[1](e), c[1](e))),
                  st.sampled_from(sorted(comparisons)), _int_exprs(), _int_exprs()),
        st.just(("b", lambda e: e["b"])), st.just(("true", lambda e: True)))

    def extend(inner):
        return st.one_of(
            st.builds(lambda a, c: (f"({a[0]} and {c[0]})", lambda e: a[1](e) and c[1](e)), inner, inner),
            st.builds(lambda a, c: (f"({a[0]} or {c[0]})", lambda e: a[1](e) or c[1](e)), inner, inner),
            inner.map(lambda a: (f"not {a[0]}", lambda e: not a[1](e))))
    return st.recursive(leaves, extend, max_leaves=5)


@settings(max_examples=150, deadline=None)
@given(_bool_exprs(), st.lists(st.tuples(st.integers(-6, 6), st.integers(-6, 6), st.booleans()), min_size=1, max_size=8))
def test_numpy_evaluation_equals_a_plain_interpreter(expression, rows):
    text, meaning = expression
    env = {"x": np.array([r[0] for r in rows], dtype=np.int64), "y": np.array([r[1] for r in rows], dtype=np.int64),
           "b": np.array([r[2] for r in rows], dtype=bool)}
    got = evaluate(parse_expression(text, KINDS), env, len(rows)).tolist()
    assert got == [bool(meaning({"x": x, "y": y, "b": b})) for x, y, b in rows], text
