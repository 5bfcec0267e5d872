"""Vectorised text rows against the plain reference: one Python f-string per row."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gisynth.report.columns import Choice, Const, Ints, text_chunks, text_rows

names = st.binary(max_size=6).filter(lambda b: b"\0" not in b)


@st.composite
def tables(draw):
    n = draw(st.integers(0, 40))
    fields, reference = [], []
    for _ in range(draw(st.integers(1, 6))):
        where = draw(st.none() | st.lists(st.booleans(), min_size=n, max_size=n))
        mask = None if where is None else np.array(where, dtype=bool)
        kind = draw(st.sampled_from(["const", "ints", "choice"]))
        if kind == "const":
            text = draw(names)
            fields.append(Const(text, mask))
            cells = [text] * n
        elif kind == "ints":
            values = draw(st.lists(st.integers(0, 10**12), min_size=n, max_size=n))
            fields.append(Ints(np.array(values, dtype=np.int64), mask))
            cells = [str(v).encode() for v in values]
        else:
            table = draw(st.lists(names, min_size=1, max_size=5))
            codes = draw(st.lists(st.integers(0, len(table) - 1), min_size=n, max_size=n))
            fields.append(Choice(np.array(codes, dtype=np.int64), table, mask))
            cells = [table[c] for c in codes]
        reference.append([c if where is None or where[i] else b"" for i, c in enumerate(cells)])
    expected = b"".join(b"".join(column[i] for column in reference) for i in range(n))
    return fields, n, expected


@settings(max_examples=100, deadline=None)  # 40 ms each (numpy tables of up to 5 columns)
@given(tables(), st.integers(1, 64))
def test_rows_equal_the_per_row_reference(case, chunk_bytes):
    fields, n, expected = case  # small chunks: many of them, the last one short, the buffer reused
    assert text_rows(fields, n, chunk_bytes) == expected
    assert b"".join(text_chunks(fields, n, chunk_bytes)) == expected


def test_a_nul_in_a_name_is_a_bug_not_silent_loss():
    with pytest.raises(ValueError, match="NUL"):
        text_rows([Choice(np.array([0]), [b"a\0b"])], 1)


@settings(max_examples=200, deadline=None)
@given(st.lists(st.text(max_size=5), max_size=6))
def test_json_strings_equal_json_dumps(names):
    import json

    from gisynth.report.columns import json_strings

    assert json_strings(names) == [json.dumps(n, ensure_ascii=False).encode() for n in names]
    assert json_strings(names, quoted=False) == [json.dumps(n, ensure_ascii=False)[1:-1].encode() for n in names]
