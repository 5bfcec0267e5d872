"""Hostile HOA files: every one is a located error (or parses) quickly and without recursion."""

import re

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gisynth.automata.hoa_parser import parse_hoa
from gisynth.automata.hoa_task import evaluate
from gisynth.errors import SpecError

HEAD = 'HOA: v1 States: 1 Start: 0 AP: 1 "x" Acceptance: 1 Inf(0) --BODY-- State: 0 {0} '


@pytest.mark.parametrize("text, message", [
    ("HOA: v1 States: 2000000000 Start: 0 AP: 0 Acceptance: 0 t --BODY-- --END--", "line 1:9: HOA: States: 2,000,000,000 is over the limit"),
    ("HOA: v1 AP: 0 Acceptance: 0 t --BODY-- State: 2000000000 --END--", "over the limit of 1,000,000 states"),
    (HEAD + "[" + "(" * 5000 + "0" + ")" * 5000 + "] 0 --END--", "nested more than 64 deep"),
    (HEAD + "[" + "!" * 5000 + "0] 0 --END--", "nested more than 64 deep"),
    ("HOA: v1 States: " + "9" * 5000, "line 1:17: HOA: integer of 5,000 digits is not below 2\\^31"),
    ('HOA: v1 States: 1 AP: 1 "x" Alias: @a0 0 ' + " ".join(f"Alias: @a{i} @a{i - 1} & @a{i - 1}" for i in range(1, 60))
     + " Acceptance: 1 Inf(0) --BODY-- State: 0 [@a59] 0 --END--", "label expressions have more than"),
    ('HOA: v1 States: 1 AP: 1 "x" Alias: @a0 0 ' + " ".join(f"Alias: @a{i} !!!!!!!!@a{i - 1}" for i in range(1, 40))
     + " Acceptance: 1 Inf(0) --BODY-- State: 0 [@a39] 0 --END--", "deep once aliases are expanded"),
])
def test_hostile_headers_and_labels_are_located_errors(text, message):
    with pytest.raises(SpecError, match=message):
        parse_hoa(text)


def test_a_long_flat_conjunction_is_a_shallow_tree():
    n = 50_000
    automaton = parse_hoa(HEAD + "[" + " & ".join(["0"] * n) + "] 0 --END--")
    label = automaton.states[0].edges[0].label
    assert evaluate(label, 1) and not evaluate(label, 0)
    depth, stack = 0, [(label, 1)]
    while stack:
        node, d = stack.pop()
        depth = max(depth, d)
        stack.extend((child, d + 1) for child in node[1:] if isinstance(child, tuple))
    assert depth <= 17


def test_a_long_flat_acceptance_parses():
    automaton = parse_hoa("HOA: v1 States: 1 Start: 0 AP: 0 Acceptance: 1 " + " | ".join(["Inf(0)"] * 20_000)
                          + " --BODY-- State: 0 {0} [t] 0 --END--")
    assert automaton.acceptance[0] == "or"


def test_nested_comments_are_read_in_one_pass():
    with pytest.raises(SpecError, match="missing header 'Acceptance:'"):
        parse_hoa("HOA: v1 " + "/*" * 200_000 + "*/" * 200_000 + " States: 1")


def test_a_hoa_task_table_over_the_limit_is_refused_before_allocation(tmp_path, monkeypatch):
    import gisynth
    from gisynth import limits
    from conftest import DOOR_SPECS

    monkeypatch.setattr(limits, "MAX_TASK_CELLS", 1000)
    (tmp_path / "task.hoa").write_text("HOA: v1\nStates: 999999\nStart: 0\nAP: 0\nAcceptance: 0 t\n--BODY--\n--END--\n")
    text = (DOOR_SPECS / "opposite.yaml").read_text().replace("  visit_all: [1, 2, 3, 4]", "  hoa: task.hoa")
    (tmp_path / "spec.yaml").write_text(text)
    with pytest.raises(SpecError, match=r"task.hoa:2:1: a task of 999,999 states over \d+ symbols is over the limit"):
        gisynth.build_model(gisynth.load_spec(tmp_path / "spec.yaml"))


@settings(max_examples=200, deadline=None)
@given(st.recursive(st.sampled_from(["0", "1", "2", "t", "f"]),
                    lambda inner: st.one_of(st.builds(lambda x: f"!{x}", inner),
                                            st.builds(lambda xs, op: "(" + f" {op} ".join(xs) + ")",
                                                      st.lists(inner, min_size=2, max_size=6), st.sampled_from("&|"))),
                    max_leaves=30),
       st.integers(0, 7))
def test_balanced_labels_mean_what_the_text_says(label, bits):
    automaton = parse_hoa('HOA: v1 States: 1 Start: 0 AP: 3 "a" "b" "c" Acceptance: 1 Inf(0) --BODY-- State: 0 {0} '
                          f"[{label}] 0 --END--")
    words = {"!": " not ", "&": " and ", "|": " or ", "t": " True ", "f": " False "}
    python = re.sub(r"[012tf!&|]", lambda m: words.get(m.group(), f" bool(bits >> {m.group()} & 1) "), label)
    assert evaluate(automaton.states[0].edges[0].label, bits) == eval(python, {"bits": bits})  # generated text
