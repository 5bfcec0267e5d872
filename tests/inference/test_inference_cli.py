"""``gisynth infer`` at the edge: golden JSON and DOT, tables, and one-line errors with exit 2."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from gisynth.cli import app

DATA = Path(__file__).parent / "data"
PAPER = [str(DATA / "paper_sl3.txt"), "--class", "sl", "--k", "3", "--test", str(DATA / "paper_sl3_test.txt")]


def infer(*args: str):
    return CliRunner().invoke(app, ["infer", *args])


def test_paper_example_matches_the_golden_json_and_dot(tmp_path):
    outputs = []
    for run in ("first", "second"):
        json_path, dot_path = tmp_path / f"{run}.json", tmp_path / f"{run}.dot"
        result = infer(*PAPER, "--json", str(json_path), "--dot", str(dot_path))
        assert result.exit_code == 0, result.output
        outputs.append((json_path.read_bytes(), dot_path.read_bytes()))
    assert outputs[0] == outputs[1]  # byte-identical across runs
    assert outputs[0][0] == (DATA / "paper_sl3.json").read_bytes()
    assert outputs[0][1] == (DATA / "paper_sl3.dot").read_bytes()
    document = json.loads(outputs[0][0])
    assert document["grammar"][0] == ["⋊", "a", "a"] and document["membership"]["a a b a b a"] is False


def test_tables_show_grammar_and_a_summary_of_the_test_lines():
    result = infer(*PAPER)
    assert result.exit_code == 0, result.output
    for text in ("SL-3 grammar from", "6 factors, 3 words", "⋊aa", "ba⋉", "2 of 4 in L(G)", "first rejections (of 2)"):
        assert text in result.stdout
    rows = [[cell.strip() for cell in line.split("│")[1:-1]] for line in result.stdout.splitlines() if "│" in line]
    assert ["in L(G)", "2"] in rows and ["not in L(G)", "2"] in rows
    assert ["3", "a a b a b a", "bab"] in rows and ["4", "λ", "⋊⋉"] in rows
    assert ["5", "a b a", "yes"] not in rows  # the per-line table only with --lines


def test_lines_shows_every_verdict():
    result = infer(*PAPER, "--lines")
    assert result.exit_code == 0, result.output
    lines = {line.split("│")[2].strip(): line.split("│")[3].strip()
             for line in result.stdout.splitlines() if line.count("│") == 4 and "a" in line.split("│")[2]}
    assert lines == {"a a b a": "yes", "a a b a b a": "no", "a b a": "yes"}


def test_json_to_stdout_stays_parseable():
    result = infer(*PAPER, "--json", "-")
    assert result.exit_code == 0, result.output
    assert json.loads(result.stdout)["k"] == 3
    assert "SL-3 grammar" in result.stderr


def test_sp_and_tsl_write_their_automata(tmp_path):
    sp_dot = tmp_path / "sp.dot"
    result = infer(str(DATA / "sibilants.txt"), "--class", "sp", "--k", "2", "--chars", "--dot", str(sp_dot))
    assert result.exit_code == 0, result.output
    assert '"q0" ["label"="{λ}", "shape"="doublecircle"];' in sp_dot.read_text(encoding="utf-8")
    result = infer(str(DATA / "sibilants.txt"), "--class", "tsl", "--k", "2", "--chars", "--tier", "sS",
                   "--json", "-")
    assert result.exit_code == 0, result.output
    assert json.loads(result.stdout)["tier"] == ["S", "s"]


@pytest.mark.parametrize(("file", "tier", "identified", "heading"), [
    ("sibilant_harmony.txt", ["S", "s"], True, "TSL-2 grammar on learned tier {S, s} (identified by the data)"),
    ("sibilants.txt", ["S", "o", "s"], False, "on learned tier {S, o, s} (not yet identified by the data)"),
])
def test_tsl_without_a_tier_learns_it(file, tier, identified, heading):
    result = infer(str(DATA / file), "--class", "tsl", "--k", "2", "--chars", "--json", "-")
    assert result.exit_code == 0, result.output
    document = json.loads(result.stdout)
    assert document["tier"] == tier and document["tier_identified"] is identified
    assert heading in result.stderr


@pytest.mark.parametrize(("args", "message"), [
    (["missing.txt", "--class", "sl", "--k", "2"], "missing.txt: error: no such file"),
    ([".", "--class", "sl", "--k", "2"], "is a folder"),
    ([str(DATA / "paper_sl3.txt"), "--class", "sl", "--k", "0"], "gisynth: error: --k: should be greater than or equal to 1"),
    ([str(DATA / "paper_sl3.txt"), "--class", "sl", "--k", "2", "--tier", "a"], "a tier applies only to the tsl class"),
    ([str(DATA / "empty_words.txt"), "--class", "tsl", "--k", "2"],
     "empty_words.txt: error: a tier is learned from the symbols of the data, and it has none"),
    ([str(DATA / "paper_sl3.txt"), "--class", "tsl", "--k", "2", "--tier", "a,c"],
     "paper_sl3.txt: error: tier symbol 'c' does not occur in the data"),
])
def test_user_errors_are_one_line_with_exit_code_2(args, message):
    result = infer(*args)
    assert result.exit_code == 2, result.output
    assert message in result.stderr
    assert result.stderr.count("\n") == 1 and ": error: " in result.stderr


def test_labels_give_the_accuracy(tmp_path):
    labeled = tmp_path / "labeled.txt"
    labeled.write_text("a a b a\t1\na b a b a\tTRUE\nλ\tfalse\nb\n", encoding="utf-8")
    result = infer(str(DATA / "paper_sl3.txt"), "--class", "sl", "--k", "3", "--test", str(labeled), "--json", "-")
    assert result.exit_code == 0, result.output
    assert json.loads(result.stdout)["membership"] == {"a a b a": True, "a b a b a": False, "b": False, "λ": False}
    rows = [[cell.strip() for cell in line.split("│")[1:-1]] for line in result.stderr.splitlines() if "│" in line]
    assert ["labeled", "3"] in rows and ["accuracy", "66.67% (2 of 3)"] in rows


@pytest.mark.parametrize(("text", "message"), [
    ("a a b a\tyes\n", "bad.txt:1:9: error: label 'yes' is not one of 1, true, 0, false"),
    ("a a b a\n\t1\n", "bad.txt:2: error: a label needs a word before it"),
])
def test_a_bad_label_is_one_line_with_exit_code_2(tmp_path, text, message):
    bad = tmp_path / "bad.txt"
    bad.write_text(text, encoding="utf-8")
    result = infer(str(DATA / "paper_sl3.txt"), "--class", "sl", "--k", "3", "--test", str(bad))
    assert result.exit_code == 2, result.output
    assert message in result.stderr and result.stderr.count("\n") == 1


def test_undecodable_file_names_the_line(tmp_path):
    bad = tmp_path / "bad.txt"
    bad.write_bytes(b"a b\n\xfe\n")
    result = infer(str(bad), "--class", "sp", "--k", "2")
    assert result.exit_code == 2, result.output
    assert "bad.txt:2:1: error: not UTF-8 text (byte 0xfe)" in result.stderr


def test_unwritable_output_is_a_user_error(tmp_path):
    result = infer(*PAPER, "--json", str(tmp_path / "no" / "such" / "dir.json"))
    assert result.exit_code == 2, result.output
    assert "cannot write" in result.stderr
