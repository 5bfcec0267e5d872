"""HOA acceptance beyond reachability: Büchi, generalized Büchi, co-Büchi and the four parity
conventions, read into task conditions; written back by ``export hoa`` and read again with the
same winning region; unsupported conditions refused on one line."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from conftest import DOOR_SPECS, ROOT

import gisynth
from gisynth.automata.hoa_parser import parse_hoa
from gisynth.automata.hoa_task import parity_condition, task_from_hoa
from gisynth.errors import SpecError
from gisynth.report.hoa import task_hoa
from gisynth.solve.objective import solve_objective


@pytest.fixture(scope="module")
def door():
    return gisynth.build_model(gisynth.load_spec(DOOR_SPECS / "opposite.yaml"))


def read(text, door):
    return task_from_hoa(parse_hoa(text, Path("t.hoa")), door.agent, door.environment)


# GF at_1 & GF at_2 as a deterministic generalized Büchi automaton: the state is the last
# proposition read, set 0 after at_1, set 1 after at_2.
GF1_GF2 = """HOA: v1 States: 3 Start: 0 AP: 2 "at_1" "at_2" Acceptance: 2 Inf(0) & Inf(1)
--BODY-- State: 0 [0] 1 [1] 2 [!0&!1] 0 State: 1 {0} [0] 1 [1] 2 [!0&!1] 0
State: 2 {1} [0] 1 [1] 2 [!0&!1] 0 --END--"""


def test_buchi_with_a_state_left_again_is_read_on_infinite_words(door):
    text = """HOA: v1 States: 2 Start: 0 AP: 1 "at_1" Acceptance: 1 Inf(0)
    --BODY-- State: 0 [0] 1 [!0] 0 State: 1 {0} [0] 1 [!0] 0 --END--"""
    task = read(text, door)
    assert task.condition().kind == "buchi" and task.condition().marks.tolist() == [False, True]
    finite = read(text.replace("Acceptance:", "gisynth-words: finite Acceptance:"), door)
    assert finite.condition().kind == "reach" and finite.final.tolist() == [False, True]


def test_closure_of_the_accepting_states_is_read_on_the_files_edges(door):
    # State 1's edge [0&1] needs the agent in rooms 1 and 2 at once, which no letter is; still it
    # is an edge of the file out of the accepting states, so they are not closed: Büchi.
    text = """HOA: v1 States: 2 Start: 0 AP: 2 "at_1" "at_2" Acceptance: 1 Inf(0)
    --BODY-- State: 0 [0] 1 [!0] 0 State: 1 {0} [!(0&1)] 1 [0&1] 0 --END--"""
    assert read(text, door).condition().kind == "buchi"
    assert read(text.replace(" [0&1] 0", ""), door).condition().kind == "reach"


def test_generalized_buchi_through_a_counter(tmp_path):
    # The HOA automaton of GF at_1 & GF at_2 wins exactly where patrol: [1, 2] does.
    (tmp_path / "gf.hoa").write_text(GF1_GF2)
    patrol = (ROOT / "specs" / "objectives" / "patrol.yaml").read_text()
    spec = tmp_path / "gf.yaml"
    spec.write_text(patrol.replace("patrol: [1, 2]", "hoa: gf.hoa"))
    model = gisynth.build_model(gisynth.load_spec(spec))
    assert model.task.condition().kind == "buchi" and model.task.condition().marks.any()
    by_hoa = {(s.agent, s.environment): s.winning for s in gisynth.solve_spec(model).initial_states}
    by_patrol = {(s.agent, s.environment): s.winning
                 for s in gisynth.solve_spec(ROOT / "specs" / "objectives" / "patrol.yaml").initial_states}
    assert by_hoa == by_patrol and sum(by_hoa.values()) == 5


def test_cobuchi_and_parity_conventions(door):
    text = """HOA: v1 States: 3 Start: 0 AP: 1 "at_1" Acceptance: {acc}
    --BODY-- State: 0 {s0} [0] 1 [!0] 2 State: 1 {s1} [0] 1 [!0] 2 State: 2 {s2} [0] 1 [!0] 0 --END--"""
    co = read(text.format(acc="1 Fin(0)", s0="{0}", s1="", s2="{0}"), door).condition()
    assert co.kind == "cobuchi" and co.marks.tolist() == [False, True, False]
    sets = {"s0": "{0}", "s1": "{1}", "s2": "{2}"}
    for maximum in (True, False):
        for even in (True, False):
            condition = parity_condition(3, maximum, even)
            acc = "3 " + _text(condition)
            parity = read(text.format(acc=acc, **sets), door).condition()
            assert parity.kind == "parity"
            # Colour c is good exactly when its parity is ``even``'s, whatever the order.
            good = [(c % 2 == 0) == even for c in range(3)]
            # Order: the most significant colour wins: compare two colours via the priorities.
            pr = parity.priority.tolist()
            for a in range(3):
                assert (pr[a] % 2 == 0) == good[a]
                for b in range(3):
                    if a != b:
                        more = a > b if maximum else a < b
                        assert (pr[a] > pr[b]) == more


def _text(tree) -> str:
    kind = tree[0]
    if kind in ("Inf", "Fin"):
        return f"{kind}({tree[1]})"
    op = "|" if kind == "or" else "&"
    return f"({_text(tree[1])}) {op} ({_text(tree[2])})"


@pytest.mark.parametrize("acc, sets", [("2 Fin(0) | Fin(1)", ""), ("1 Inf(!0)", ""), ("2 Fin(0) & Inf(1) | Inf(0)", "")])
def test_unsupported_acceptance_is_one_located_line(door, acc, sets):
    text = f"""HOA: v1 States: 1 Start: 0 AP: 1 "at_1"
Acceptance: {acc}
--BODY-- State: 0 [t] 0 --END--"""
    with pytest.raises(SpecError) as error:
        read(text, door)
    line = str(error.value)
    assert "\n" not in line and line.startswith("t.hoa:2:1: HOA: this acceptance condition is not supported")
    assert "co-Büchi" in line and "parity min/max even/odd" in line


def test_nondeterministic_automaton_is_refused(door):
    text = """HOA: v1 States: 2 Start: 0 AP: 1 "at_1" Acceptance: 1 Inf(0)
--BODY-- State: 0 [0] 0 [0] 1 State: 1 {0} [t] 1 --END--"""
    with pytest.raises(SpecError, match=r"t.hoa:2:25: HOA: nondeterministic: .*give a deterministic automaton"):
        read(text, door)


OBJECTIVE_SPECS = sorted((ROOT / "specs" / "objectives").glob("*.yaml"))


@pytest.mark.parametrize("path", OBJECTIVE_SPECS + [DOOR_SPECS / "opposite.yaml"], ids=lambda p: p.stem)
def test_export_then_import_gives_the_same_winning_region(path, tmp_path):
    model = gisynth.build_model(gisynth.load_spec(path))
    text = task_hoa(model.task, model.agent.states, model.spec.name)
    back = task_from_hoa(parse_hoa(text), model.agent, model.environment)
    assert np.array_equal(back.next, model.task.next)
    original = gisynth.compile_game(model)
    imported = gisynth.compile_game(gisynth.Model(model.spec, model.agent, model.environment,
                                                  model.interaction, back))
    a = solve_objective(original, model.task.condition()).winning
    b = solve_objective(imported, back.condition()).winning
    assert a.tolist() == b.tolist()


def test_compact_labels_are_linear_for_a_25_cell_task():
    model = gisynth.build_model(gisynth.load_spec(ROOT / "specs" / "grid" / "grid_5x5.yaml"))
    text = task_hoa(model.task, model.agent.states)
    body = text.split("--BODY--")[1]
    # The old writer wrote every edge as a conjunction of all 25 propositions (O(n^2) per state).
    assert len(body) < 40 * model.task.n_states * 3
    back = task_from_hoa(parse_hoa(text), model.agent, model.environment)
    assert np.array_equal(back.next, model.task.next)
