"""The results table: CSV and Parquet hold the same rows, and CSV reads back exactly."""

from __future__ import annotations

import io

import pyarrow.parquet as pq
from hypothesis import given, settings
from hypothesis import strategies as st

from gisynth.sweep.results import COLUMNS, read_results_csv, read_timings_csv, results_csv, results_parquet, timings_csv

TEXT = st.text(st.characters(codec="utf-8", exclude_categories=("Cs",)), max_size=12).filter(lambda s: s != "")
VALUE = {"int": st.one_of(st.none(), st.integers(-2**62, 2**62)), "str": st.one_of(st.none(), TEXT)}
ROWS = st.lists(st.fixed_dictionaries({name: VALUE[kind] for name, kind in COLUMNS}), max_size=4)


@settings(max_examples=25, deadline=None)
@given(ROWS)
def test_csv_reads_back_and_parquet_holds_the_same_rows(rows):
    text = results_csv(rows)
    assert read_results_csv(text) == rows
    assert results_csv(read_results_csv(text)) == text
    assert pq.read_table(io.BytesIO(results_parquet(rows))).to_pylist() == rows


def test_timings_are_in_cell_order_and_read_back():
    text = timings_csv({2: 0.5, 0: 1.25})
    assert text == "cell,compute_seconds\n0,1.250000\n2,0.500000\n"
    assert read_timings_csv(text + "3,garbage\n") == {0: 1.25, 2: 0.5}
