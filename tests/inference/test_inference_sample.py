"""Word files: format rules, line numbers, and errors that name file, line and column."""

from __future__ import annotations

from pathlib import Path

import pytest

from gisynth.errors import SpecError
from gisynth.inference.sample import SampleError, parse_tier, parse_word, read_sample

DATA = Path(__file__).parent / "data"


def write(tmp_path: Path, text: str | bytes, name: str = "words.txt") -> Path:
    path = tmp_path / name
    path.write_bytes(text if isinstance(text, bytes) else text.encode("utf-8"))
    return path


def test_paper_file_keeps_line_numbers_and_skips_comments_and_blank_lines():
    sample = read_sample(DATA / "paper_sl3.txt")
    assert [(line.line, line.word) for line in sample.lines] == [
        (2, ("a", "b", "a")), (3, ("a", "a", "b", "a")), (5, ("a", "a", "a", "b", "a"))]
    assert sample.symbols == ("a", "b")


def test_empty_word_chars_and_stripping(tmp_path):
    path = write(tmp_path, "λ\n  door1   door2 \n\t# a comment\n\n")
    sample = read_sample(path)
    assert sample.words == ((), ("door1", "door2"))
    assert [line.text for line in sample.lines] == ["λ", "door1   door2"]
    chars = read_sample(write(tmp_path, "\ufeffab a\nλ\n", "c.txt"), chars=True)  # BOM dropped
    assert chars.words == (("a", "b", "a"), ())


def test_parse_word():
    assert parse_word("   ") is None and parse_word("# x y") is None
    assert parse_word("a#b") == ("a#b",)  # only a whole line can be a comment


@pytest.mark.parametrize(("text", "chars", "message"), [
    ("a b\nb λ a\n", False, r"words\.txt:2:3: λ stands for the empty word"),
    ("a ⋉\n", False, r"words\.txt:1:3: the boundary symbol '⋉' cannot occur in a word"),
    ("ab⋊\n", True, r"words\.txt:1:3: the boundary symbol '⋊'"),
    (b"a b\nb \xff a\n", False, r"words\.txt:2:3: not UTF-8 text \(byte 0xff\)"),
])
def test_bad_lines(tmp_path, text, chars, message):
    with pytest.raises(SampleError, match=message):
        read_sample(write(tmp_path, text), chars)


def test_missing_file_and_folder(tmp_path):
    with pytest.raises(SampleError, match=r"nope\.txt: no such file"):
        read_sample(tmp_path / "nope.txt")
    with pytest.raises(SampleError, match="is a folder, not a file of words"):
        read_sample(tmp_path)
    assert issubclass(SampleError, SpecError)


def test_parse_tier():
    assert parse_tier("s,S  x") == ("S", "s", "x")
    assert parse_tier("sSs", chars=True) == ("S", "s")
    with pytest.raises(SampleError, match="--tier ' , ' names no symbol"):
        parse_tier(" , ")
    with pytest.raises(SampleError, match="--tier cannot contain '⋊'"):
        parse_tier("a ⋊")
