"""Sweep plans: located errors, the JSON Schema, and the schema accepting what the loader accepts."""

from __future__ import annotations

import json
from pathlib import Path

import jsonschema
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

from gisynth.cli import app
from gisynth.errors import SpecError
from gisynth.spec.source import parse_yaml
from gisynth.check.findings import text_line
from gisynth.sweep.plan import load_plan, plan_findings, plan_from_data, plan_schema

ROOT = Path(__file__).resolve().parents[2]
PLANS = sorted((ROOT / "specs" / "sweeps").glob("*.yaml"))


def plan_of(text: str):
    data, source = parse_yaml(text, Path("p.yaml"))
    return plan_from_data(data, source)


def test_the_committed_schema_is_generated():
    result = CliRunner().invoke(app, ["schema", "--plan"])
    assert result.exit_code == 0, result.output
    assert result.stdout == (ROOT / "docs" / "sweep.schema.json").read_text(encoding="utf-8")


@pytest.mark.parametrize("path", PLANS, ids=[p.name for p in PLANS])
def test_example_plans_load_and_match_the_schema(path):
    plan, _ = load_plan(path)
    data, _ = parse_yaml(path.read_text())
    jsonschema.validate(data, plan_schema())
    assert plan.specs


@pytest.mark.parametrize("path", PLANS, ids=[p.name for p in PLANS])
def test_example_plans_point_editors_at_the_plan_schema(path):
    assert path.read_text().splitlines()[0] == "# yaml-language-server: $schema=../../docs/sweep.schema.json"


def test_one_value_is_a_list_of_one_and_seeds_are_a_range():
    plan = plan_of("specs: a.yaml\nseeds: {first: 3, count: 3}\nagents: learning\ngames: 10\n")
    assert plan.specs == ("a.yaml",) and plan.agents == ("learning",) and plan.games == (10,)
    assert plan.seed_values == (3, 4, 5)
    assert plan_of("specs: a.yaml\nseeds: [7, 2]\n").seed_values == (7, 2)


@pytest.mark.parametrize("text, message", [
    ("specs: a\nagents: [learning, lerning]\n", r"p\.yaml:2:20: agents\[1\]: input should be 'learning'"),
    ("specs: a\nseed: 3\n", r"p\.yaml:2:7: seed: unknown field 'seed' \(did you mean 'seeds'"),
    ("specs: a\nseeds: {first: 3, count: 0}\n", r"p\.yaml:2:26: seeds\.count: input should be greater than or equal to 1"),
    ("specs: a\nk: [2, 13]\n", r"p\.yaml:2:8: k\[1\]: input should be less than or equal to 12"),
    ("agents: learning\n", r"p\.yaml:1:1: specs: missing required field 'specs'"),
    ("specs: []\n", r"p\.yaml:1:8: specs: "),
    ("specs: a\nseeds: [1, 2, 1]\n", r"p\.yaml:2:8: seeds: 1 is listed twice"),
    ("specs: a\ngames: true\n", r"p\.yaml:2:8: games: input should be a valid number"),
    ("- specs\n", r"p\.yaml:1:1: a sweep plan is a mapping"),
])
def test_errors_are_located(text, message):
    with pytest.raises(SpecError, match=message):
        plan_of(text)


VALUES = {
    "specs": st.one_of(st.just("a.yaml"), st.lists(st.sampled_from(["a.yaml", "b/*.yaml"]), max_size=2), st.just(3)),
    "seeds": st.one_of(st.integers(-1, 3), st.lists(st.integers(-1, 3), max_size=2),
                       st.fixed_dictionaries({"first": st.integers(-1, 3), "count": st.integers(0, 3)})),
    "agents": st.one_of(st.sampled_from(["learning", "full-knowledge", "nobody"]),
                        st.lists(st.sampled_from(["learning", "no-learning", "x"]), max_size=2)),
    "classes": st.lists(st.sampled_from(["sl", "sp", None, "regular"]), max_size=2),
    "k": st.one_of(st.integers(0, 13), st.none(), st.lists(st.one_of(st.integers(0, 13), st.none()), max_size=3)),
    "games": st.one_of(st.integers(0, 3), st.sampled_from(["many", "3", True, 2.0]), st.lists(st.integers(1, 2), max_size=3)),
    "max_turns": st.one_of(st.none(), st.integers(0, 2)),
    "objectives": st.one_of(st.just({}), st.lists(st.dictionaries(st.sampled_from(["reach"]), st.just([4])), max_size=2),
                            st.just("reach")),
    "max_states": st.integers(0, 2),
    "seeds_typo": st.just(1),
}


@settings(max_examples=200, deadline=None)
@given(st.dictionaries(st.sampled_from(sorted(VALUES)), st.none(), max_size=5).flatmap(
    lambda keys: st.fixed_dictionaries({key: VALUES[key] for key in keys})))
def test_the_schema_accepts_exactly_what_the_loader_accepts(data):
    schema_ok = jsonschema.Draft202012Validator(plan_schema()).is_valid(data)
    try:
        plan_from_data(json.loads(json.dumps(data)), parse_yaml("{}")[1])
        loader_ok = True
    except SpecError:
        loader_ok = False
    assert schema_ok == loader_ok, data


def test_values_that_change_no_session_are_located_warnings():
    text = ("specs: a\nagents: full-knowledge\nk: [2, 3]\ninitial_hypotheses: [static, full]\n"
            "games: 10\nmax_turns: [5, 600]\n")
    data, source = parse_yaml(text, Path("p.yaml"))
    lines = [text_line(finding) for finding in plan_findings(plan_from_data(data, source), source)]
    assert lines == [
        "p.yaml:4:30: warning: initial_hypotheses[1]: 'full' changes only the learning agent's sessions, and the plan has none",
        "p.yaml:3:4: warning: k: the full-knowledge agent plays the true game: its sessions are the same for every value",
        "p.yaml:6:16: warning: max_turns[1]: 600 turns is never reached (10 games of at most 60 turns)",
    ]
    assert plan_findings(plan_of("specs: a\nk: [2, 3]\ninitial_hypotheses: full\nmax_turns: 5\n"),
                         parse_yaml("{}")[1]) == []


def test_a_folder_given_as_the_plan_is_called_a_folder_not_a_sweep_plan(tmp_path):
    with pytest.raises(SpecError, match=r": is a folder, not a sweep plan$"):
        load_plan(tmp_path)
