"""Every task form that names agent states reads a parametric agent's states by name, by
valuation (in any order) or by condition, and means what the same task over the listed form
of that agent means (issue 29, item 3)."""

import numpy as np
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from gisynth import build_model, loads_spec
from gisynth.errors import SpecError

FORMS = ("avoid", "persist", "reach", "patrol", "visit_all", "visit_in_order")
SETS = ("avoid", "persist", "reach")  # an entry may name several states


def states(n: int) -> list[tuple[int, bool]]:
    return [(x, b) for x in range(n) for b in (False, True)]  # the parametric order: x, then b


def name(x: int, b: bool) -> str:
    return f"x={x},b={'true' if b else 'false'}"


def parametric(n: int, task: dict) -> str:
    return yaml.safe_dump({
        "agent": {"vars": {"x": f"0..{n - 1}", "b": "bool"}, "initial": "all",
                  "moves": {"R": {"when": f"x < {n - 1}", "then": {"x": "x + 1"}},
                            "F": {"then": {"b": "not b"}}}},
        "environment": {"states": ["e"], "silent": "wait"}, "task": task}, sort_keys=False)


def listed(n: int, task: dict) -> str:
    moves = [{"from": name(x, b), "action": "R", "to": name(x + 1, b)} for x, b in states(n) if x < n - 1]
    moves += [{"from": name(x, b), "action": "F", "to": name(x, not b)} for x, b in states(n)]
    return yaml.safe_dump({
        "agent": {"states": [name(x, b) for x, b in states(n)], "initial": "all", "transitions": moves},
        "environment": {"states": ["e"], "silent": "wait"}, "task": task}, sort_keys=False)


def written(draw, chosen: list[tuple[int, bool]], as_set: bool) -> str:
    """One entry for ``chosen`` (one state unless ``as_set``): a name, a valuation, a condition."""
    if len(chosen) == 1 and not as_set or len(chosen) == 1 and draw(st.booleans()):
        (x, b), = chosen
        return draw(st.sampled_from([name(x, b), f"b={'true' if b else 'false'}, x={x}",
                                     f"x == {x} and {'b' if b else 'not b'}"]))
    return " or ".join(f"(x == {x} and {'b' if b else 'not b'})" for x, b in chosen) or "false"


@settings(max_examples=60, deadline=None)
@given(st.data())
def test_a_parametric_agent_is_named_as_its_listed_form(data):
    n = data.draw(st.integers(2, 4))
    every = states(n)
    form = data.draw(st.sampled_from(FORMS))
    size = 1 if form in SETS else data.draw(st.integers(1, 3))
    entries = []
    for _ in range(size):
        chosen = data.draw(st.lists(st.sampled_from(every), min_size=1, max_size=4 if form in SETS else 1, unique=True))
        entries.append(chosen)
    task_p = {form: [written(data.draw, chosen, form in SETS) for chosen in entries]}
    task_l = {form: [name(x, b) for chosen in entries for x, b in chosen]}
    if form != "avoid" and data.draw(st.booleans()):
        avoided = data.draw(st.sampled_from(every))
        task_p["avoid"], task_l["avoid"] = [written(data.draw, [avoided], False)], [name(*avoided)]
    got = build_model(loads_spec(parametric(n, task_p))).task
    want = build_model(loads_spec(listed(n, task_l))).task
    assert got.symbols == want.symbols
    assert np.array_equal(got.next, want.next) and np.array_equal(got.initial, want.initial)
    assert np.array_equal(got.final, want.final)
    assert np.array_equal(got.condition().marks, want.condition().marks)


@pytest.mark.parametrize("form", ["avoid", "persist", "reach"])
def test_a_whole_condition_is_the_set_it_holds_on(form):
    got = build_model(loads_spec(parametric(3, {form: "x >= 1 and b"}))).task
    want = build_model(loads_spec(listed(3, {form: [name(1, True), name(2, True)]}))).task
    assert np.array_equal(got.next, want.next) and np.array_equal(got.initial, want.initial)


@pytest.mark.parametrize("form", FORMS)
@pytest.mark.parametrize("entry, message", [
    ("x=7,b=true", r"task\.{form}\[0\]: no agent state has the values 'x=7,b=true'"),
    ("x=1", r"task\.{form}\[0\]: the valuation 'x=1' gives no value to 'b'"),
    ("y=1,b=true", r"task\.{form}\[0\]: the valuation 'y=1,b=true' names 'y', no variable of the agent"),
    ("x >", r"task\.{form}\[0\]: "),
])
def test_a_bad_entry_is_located_and_never_lists_no_states(form, entry, message):
    with pytest.raises(SpecError, match=message.format(form=form)) as raised:
        build_model(loads_spec(parametric(3, {form: [entry]})))
    assert "(known: )" not in str(raised.value)
