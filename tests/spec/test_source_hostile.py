"""Hostile input to the one reader of input files: special files, sizes, nesting, characters."""

import os
import threading
from pathlib import Path

import pytest

from gisynth import limits
from gisynth.errors import SpecError
from gisynth.spec import input_files
from gisynth.spec.input_files import read_input
from gisynth.spec.source import TextPositions, editor_lines, parse_json, parse_yaml


def test_a_fifo_is_refused_without_blocking(tmp_path):
    fifo = tmp_path / "spec.yaml"
    os.mkfifo(fifo)
    done = threading.Event()
    errors = []

    def read():
        try:
            read_input(fifo)
        except SpecError as error:
            errors.append(str(error))
        done.set()

    threading.Thread(target=read, daemon=True).start()
    assert done.wait(5), "reading a FIFO blocked"
    assert "is not a regular file" in errors[0]


@pytest.mark.skipif(not Path("/dev/zero").exists(), reason="no /dev/zero")
def test_devices_are_refused():
    with pytest.raises(SpecError, match="/dev/zero: is not a regular file"):
        read_input("/dev/zero")


def test_reading_stops_at_the_limit_whatever_stat_says(tmp_path, monkeypatch):
    monkeypatch.setattr(limits, "MAX_INPUT_BYTES", 10)
    big = tmp_path / "big.yaml"
    big.write_text("a: " + "x" * 100)
    calls = []
    real_read = os.read
    monkeypatch.setattr(input_files.os, "read", lambda fd, n: calls.append(n) or real_read(fd, n))
    with pytest.raises(SpecError, match="over the limit of 10 bytes"):
        read_input(big)
    assert sum(calls) <= 11


def test_a_file_name_too_long_is_one_error(tmp_path):
    with pytest.raises(SpecError, match="cannot read"):
        read_input(tmp_path / ("x" * 5000))


@pytest.mark.parametrize("text, line, column", [
    ("a: 1\nb: x\x00y\n", 2, 5),
    ("a: 1\u2028\nb: \x07\n", 2, 4),
    ("a: 'x'\r\nb: \x1b\n", 2, 4),
])
def test_control_characters_are_located_as_editors_count(text, line, column):
    with pytest.raises(SpecError, match=rf"s.yaml:{line}:{column}: control character"):
        parse_yaml(text, Path("s.yaml"))


def test_yaml_positions_after_a_unicode_line_separator_follow_editors():
    _, where = parse_yaml("a: 'x\u2028y'\nb: [1, 2]\n", Path("s.yaml"))
    assert str(where.locate(("b", 1))) == "s.yaml:2:8: b[1]"


def test_deep_yaml_is_refused_before_recursion():
    deep = "a: " + "[" * 5000 + "]" * 5000 + "\n"
    with pytest.raises(SpecError, match=rf"s.yaml:1:\d+: YAML syntax error: collections nested more than {limits.MAX_NESTING} deep"):
        parse_yaml(deep, Path("s.yaml"))
    block = "".join("  " * i + "-\n" for i in range(3000))
    with pytest.raises(SpecError, match="nested more than"):
        parse_yaml(block, Path("s.yaml"))


def test_aliases_cannot_nest_deeper_than_the_limit():
    lines = ["a0: &a0 [x]"] + [f"a{i}: &a{i} [[[[[[[[[[*a{i - 1}]]]]]]]]]]" for i in range(1, 12)]
    with pytest.raises(SpecError, match="nested more than 64 deep"):
        parse_yaml("\n".join(lines) + "\n", Path("s.yaml"))


def test_huge_integers_and_lone_surrogates_are_located():
    with pytest.raises(SpecError, match=r"s.yaml:2:4: b: integer of more than 18 digits"):
        parse_yaml("a: 1\nb: " + "9" * 5000 + "\n", Path("s.yaml"))
    with pytest.raises(SpecError, match=r"s.yaml:1:4: a: a lone UTF-16 surrogate"):
        parse_yaml('a: "\\ud800"\n', Path("s.yaml"))


def test_two_documents_and_undefined_aliases_are_syntax_errors():
    with pytest.raises(SpecError, match="s.yaml:2:1: YAML syntax error: but found another document"):
        parse_yaml("a: 1\n---\nb: 2\n", Path("s.yaml"))
    with pytest.raises(SpecError, match="s.yaml:1:4: YAML syntax error: found undefined alias 'x'"):
        parse_yaml("a: *x\n", Path("s.yaml"))


def test_json_limits_are_checked_before_parsing():
    with pytest.raises(SpecError, match=r"m.json:1:65: arrays and objects nested more than 64 deep"):
        parse_json("[" * 10000 + "]" * 10000, Path("m.json"))
    with pytest.raises(SpecError, match=r"m.json:2:7: integer of more than 18 digits"):
        parse_json('{"a":\n  [1, ' + "7" * 5000 + "]}", Path("m.json"))
    assert parse_json('["[[[[", 1.00000000000000000000001, 1e0000000000000000000002]', None) == ["[[[[", 1.0, 100.0]
    with pytest.raises(SpecError, match=r"m.json:2:3: not valid JSON"):
        parse_json('{"a":\n  x}', Path("m.json"))


def test_editor_lines_break_only_where_editors_do():
    assert editor_lines("a\x0bb\x0cc\x85d\u2028e\rf\r\ng\n") == ["a\x0bb\x0cc\x85d\u2028e", "f", "g"]
    assert TextPositions("ab\ncd\r\nef").at(8) == (3, 2)
