"""Safe YAML reading: positions, refusals of unsafe or oversize input."""

from pathlib import Path

import pytest

from gisynth import limits
from gisynth.errors import SpecError
from gisynth.spec import compose, source
from gisynth.spec.source import format_path, parse_yaml, read_yaml


def test_positions_are_recorded_by_path():
    data, where = parse_yaml("agent:\n  states: [1, 2]\n", Path("s.yaml"))
    assert data == {"agent": {"states": [1, 2]}}
    assert str(where.locate(("agent", "states", 1))) == "s.yaml:2:15: agent.states[1]"


def test_locate_falls_back_to_nearest_known_ancestor():
    _, where = parse_yaml("agent:\n  states: [1]\n", Path("s.yaml"))
    assert str(where.locate(("agent", "transitions"))) == "s.yaml:2:3: agent.transitions"


def test_format_path():
    assert format_path(("a", 0, "b", 2)) == "a[0].b[2]"


def test_python_tags_are_refused_and_nothing_runs(tmp_path):
    marker = tmp_path / "ran"
    text = f"x: !!python/object/apply:os.system ['touch {marker}']\n"
    with pytest.raises(SpecError, match=r"YAML tag .*python/object/apply:os.system.* is not allowed"):
        parse_yaml(text)
    assert not marker.exists()


def test_syntax_error_names_the_line():
    with pytest.raises(SpecError, match=r"s.yaml:2:\d+: YAML syntax error"):
        parse_yaml("a: [1, 2\nb: 3\n", Path("s.yaml"))


def test_duplicate_keys_are_refused():
    with pytest.raises(SpecError, match=r"line 2:1: a: duplicate key 'a'"):
        parse_yaml("a: 1\na: 2\n")


def test_alias_bomb_is_refused_with_the_limit_named(monkeypatch):
    monkeypatch.setattr(limits, "MAX_SPEC_NODES", 1000)
    levels = ["a0: &a0 [x, x, x, x, x, x, x, x, x, x]"]
    for i in range(1, 6):
        levels.append(f"a{i}: &a{i} [" + ", ".join([f"*a{i-1}"] * 10) + "]")
    with pytest.raises(SpecError, match=r"more than 1,000 YAML nodes"):
        parse_yaml("\n".join(levels) + "\n")


def test_missing_file_and_folder(tmp_path):
    with pytest.raises(SpecError, match=r"nope.yaml: no such file"):
        read_yaml(tmp_path / "nope.yaml")
    with pytest.raises(SpecError, match=r"is a folder"):
        read_yaml(tmp_path)


def test_oversize_file_is_refused_before_parsing(tmp_path, monkeypatch):
    monkeypatch.setattr(limits, "MAX_INPUT_BYTES", 100)
    big = tmp_path / "big.yaml"
    big.write_text("a: " + "x" * 200 + "\n")
    with pytest.raises(SpecError, match=r"over the limit of 100"):
        read_yaml(big)


def test_empty_and_undecodable_files(tmp_path):
    empty = tmp_path / "e.yaml"
    empty.write_text("")
    with pytest.raises(SpecError, match="empty"):
        read_yaml(empty)
    binary = tmp_path / "b.yaml"
    binary.write_bytes(b"\xff\xfe\x00a")
    with pytest.raises(SpecError, match="not UTF-8"):
        read_yaml(binary)


def test_fast_and_pure_python_composers_agree(monkeypatch):
    text = "agent:\n  states: [1, 2]\n  links: {a: [1, 2]}\nx: &v [1, {y: 2}]\nz: *v\n"
    fast, fast_where = parse_yaml(text, Path("s.yaml"))
    monkeypatch.setattr(compose, "FAST_LOADER", source.yaml.SafeLoader)
    slow, slow_where = parse_yaml(text, Path("s.yaml"))
    assert slow == fast and slow_where.marks == fast_where.marks and slow_where.quoted == fast_where.quoted
