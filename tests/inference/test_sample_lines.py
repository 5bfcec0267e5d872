"""Word files: line numbers as editors show them, control characters located."""

import pytest

from gisynth.inference.sample import SampleError, read_sample


@pytest.mark.parametrize("separator", ["\u2028", "\x85", "\x0b", "\x0c"])
def test_unicode_and_form_feed_separators_do_not_shift_line_numbers(tmp_path, separator):
    path = tmp_path / "words.txt"
    path.write_text(f"a{separator}b\nc\n⋊\n", encoding="utf-8")
    with pytest.raises(SampleError, match=r"words.txt:3:1: the boundary symbol"):
        read_sample(path)
    path.write_text(f"a{separator}b\nc\n", encoding="utf-8")
    assert [(line.line, line.word) for line in read_sample(path).lines] == [(1, ("a", "b")), (2, ("c",))]


def test_a_control_character_in_a_word_is_located(tmp_path):
    path = tmp_path / "words.txt"
    path.write_text("a b\nc d\x00e\n", encoding="utf-8")
    with pytest.raises(SampleError, match=r"words.txt:2:4: control character '\\x00' in a word"):
        read_sample(path)
