"""Spec validation: every malformed spec gets one message with file:line:col and spec path."""

import pytest

from gisynth import build_model, loads_spec
from gisynth.errors import SpecError


def load(text: str):
    spec = loads_spec(text, "t.yaml")
    build_model(spec)  # determinism is checked when the automata are built
    return spec


def test_tiny_spec_loads(two_rooms_text):
    spec = load(two_rooms_text)
    assert spec.agent.states == ("1", "2")
    assert spec.environment.silent == "epsilon"


@pytest.mark.parametrize("old, new, pattern", [
    ("{from: 2, action: back, to: 1}", "{from: 2, action: back, to: q9}",
     r"t.yaml:5:35: agent.transitions\[1\].to: unknown state 'q9' \(known: 1, 2\)"),
    ("states: [x, y]", "states: [x, y]\n  initial: [z]",
     r"t.yaml:8:13: environment.initial\[0\]: unknown initial state 'z'"),
    ("states: [1, 2]", "states: [1, 2, 1]", r"t.yaml:2:18: agent.states\[2\]: duplicate state '1'"),
    ("task:\n  reach: [2]\n", "", r"t.yaml:1:1: task: missing required field 'task'"),
    ("reach: [2]", "reach: {a: 1}", r"t.yaml:12:10: task.reach: input should be a list"),
    ("states: [x, y]", "states: [x, y]\n  intial: [x]",
     r"environment.intial: unknown field 'intial' \(did you mean 'initial'"),
    ("states: [x, y]", 'states: [x, " y"]', r"environment.states\[1\]: the name ' y' begins or ends with a space"),
    ("states: [1, 2]", "states: [1, 2]\n  silent: eps", r"agent: the agent may not give up its turn"),
    ("states: [x, y]", "states: [x, true]", r"environment.states\[1\]: a name must be a string or an integer \(quote 'true'"),
    ("states: [x, y]", "states: [x, [y]]", r"environment.states\[1\]: a name must be a string or an integer, not a list$"),
    ("states: [x, y]", "states: [x, yes]", r"t.yaml:7:15: environment.states\[1\]: yes is a boolean only in YAML 1.1: "
                                           r"write true or false \(a flag\) or 'yes' \(the word\)"),
    ("reach: [2]", "reach: [3]", r"task.reach\[0\]: unknown agent state '3'"),
    ("reach: [2]", "reach: [2]\n  visit_all: [1, 2]", r"task: give exactly one of"),
    ("    - [x, flip, y]", "    - [x, flip, y, z]", r"environment.transitions\[0\]: a transition written as a list is"),
    ("    - [x, flip, y]", "    - [x, go, y]", r"action 'go' belongs to both players"),
])
def test_bad_specs_are_located(two_rooms_text, old, new, pattern):
    assert old in two_rooms_text
    with pytest.raises(SpecError, match=pattern):
        load(two_rooms_text.replace(old, new))


def test_nondeterministic_transition_points_at_both_lines(two_rooms_text):
    text = two_rooms_text.replace("    - {from: 2, action: back, to: 1}\n",
                                  "    - {from: 2, action: back, to: 1}\n    - {from: 1, action: go, to: 1}\n")
    with pytest.raises(SpecError, match=r"t.yaml:6:7: agent.transitions\[2\]: nondeterministic: 1 --go--> goes to "
                                        r"both '2' and '1' \(first defined at t.yaml:4:7"):
        load(text)


def test_silent_action_written_out_is_refused(two_rooms_text):
    with pytest.raises(SpecError, match=r"environment.transitions\[0\].action: the silent action 'epsilon'"):
        load(two_rooms_text.replace("[x, flip, y]", "[x, epsilon, x]"))


def test_top_level_must_be_a_mapping():
    with pytest.raises(SpecError, match="a spec is a mapping"):
        loads_spec("- 1\n- 2\n")


def test_interaction_table_names_are_checked(two_rooms_text):
    text = two_rooms_text + "interaction:\n  agent_blocked:\n    - {agent: 1, environment: x, actions: [fly]}\n"
    with pytest.raises(SpecError, match=r"interaction.agent_blocked\[0\].actions\[0\]: unknown agent action 'fly'"):
        load(text)


def test_adversary_alphabet_is_checked(two_rooms_text):
    text = two_rooms_text + "adversary: {class: sl, k: 2, alphabet: [flop]}\n"
    with pytest.raises(SpecError, match=r"adversary.alphabet\[0\]: unknown environment action 'flop' \(did you mean 'flip'"):
        load(text)


def test_world_section_is_validated_with_lines(opposite_spec):
    text = opposite_spec.read_text() + "world:\n  rooms:\n    1: [[0, 0], [1, 0], [0, x]]\n"
    with pytest.raises(SpecError, match=r"t.yaml:\d+:\d+: world.rooms.1\[2\]\[1\]: input should be a valid number"):
        loads_spec(text, "t.yaml")


SEVERAL = """agent:
  vars: {x: 0..3}
  initial: {x: 0}
  moves:
    up: {when: "x < 3", then: {x: "x + 1"}}
environment:
  players:
    - name: p
      count: 2
      vars: {y: 0..3}
      moves:
        up: {when: "y < 3", then: {y: "y + 1"}, blocked_when: "y == x"}
      silent: stay
task:
  reach: "x == 3"
"""


@pytest.mark.parametrize("old, new, pattern", [
    ('"y < 3"', '"y < 3 and zz"', r"environment.moves.p1.up.when: unknown variable 'zz'"),
    ('"y + 1"', '"y + true"', r"environment.moves.p1.up.then.p1_y: '\+' needs an integer"),
    ('"y == x"', '"y + x"', r"environment.moves.p1.up.blocked_when: .*boolean"),
    ('"y == x"', '"p2_y == x"', None),  # a copy's move may read another copy's variables
])
def test_several_players_moves_are_checked_once_per_copy(old, new, pattern):
    """The joint moves are the copies' moves joined; the check reads each copy's own (k of them, not 2^k)."""
    text = SEVERAL.replace(old, new)
    if pattern is None:
        assert len(loads_spec(text, "t.yaml").environment.moves) == 3
        return
    with pytest.raises(SpecError, match=pattern):
        loads_spec(text, "t.yaml")
