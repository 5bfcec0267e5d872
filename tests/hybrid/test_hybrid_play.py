"""Plays: reading the solver's report, option text, and refusing impossible moves (pinned)."""

from __future__ import annotations

import json

import pytest

from gisynth.hybrid.play import (
    Plan,
    PlayError,
    check_play,
    letters_as_doors,
    load_play,
    parse_closed,
    parse_moves,
    plan_from_report,
)
from gisynth.spec.world import compile_world
from gisynth.spec.world_file import default_door_world, world_spec_from_data

WORLD = default_door_world()


def opposite_report() -> dict:
    """The 7-turn winning play of the Opposite game in the format of ``gisynth solve --json``."""
    def state(agent: str, env: str, turn: int, task: str) -> dict:
        return {"agent": agent, "environment": env, "turn": turn, "task": task}

    return {
        "start": state("1", "ad", 1, "1"),
        "play": [
            {"player": 1, "action": "4", "state": state("4", "ad", 0, "14")},
            {"player": 2, "action": "ae", "state": state("4", "ae", 1, "14")},
            {"player": 1, "action": "2", "state": state("2", "ae", 0, "124")},
            {"player": 2, "action": "ce", "state": state("2", "ce", 1, "124")},
            {"player": 1, "action": "1", "state": state("1", "ce", 0, "124")},
            {"player": 2, "action": "ef", "state": state("1", "ef", 1, "124")},
            {"player": 1, "action": "3", "state": state("3", "ef", 0, "1234")},
        ],
    }


def test_plan_from_the_solver_report():
    plan = plan_from_report(opposite_report(), WORLD)
    assert plan.start_room == "1"
    assert plan.moves == ("4", "2", "1", "3")
    assert plan.closed == (frozenset("ad"), frozenset("ae"), frozenset("ce"), frozenset("ef"))
    assert plan.where == ("play[0]", "play[2]", "play[4]", "play[6]")
    assert check_play(WORLD, plan.start_room, plan.moves, plan.closed) == ("e", "f", "a", "b")


def test_load_play_from_a_file(tmp_path):
    path = tmp_path / "solve.json"
    path.write_text(json.dumps({"version": 1, **opposite_report()}))
    plan = load_play(path, WORLD)
    assert plan.source == path and plan.moves == ("4", "2", "1", "3")
    path.write_text("{\n  \"play\": [,]\n}")
    with pytest.raises(PlayError, match=r"solve\.json:2:12: not valid JSON: Expecting value$"):
        load_play(path, WORLD)


def test_closed_doors_from_a_custom_map():
    closed_of = {"ad": {"a", "d"}, "ae": {"a"}, "ce": {"c"}, "ef": set()}
    plan = plan_from_report(opposite_report(), WORLD, closed_doors_of=lambda s: closed_of[s])
    assert plan.closed == (frozenset("ad"), frozenset("a"), frozenset("c"), frozenset())


@pytest.mark.parametrize(("change", "message"), [
    (lambda r: r.pop("play"), r"^play: the report has no 'play' \(write it with gisynth solve --json"),
    (lambda r: r.__setitem__("play", None), r"^play: the report has no 'play'"),
    (lambda r: r.__setitem__("start", None), r"^start: the report has no 'start'"),
    (lambda r: r["play"][1]["state"].__setitem__("environment", "az"),
     r"^play\[1\]\.state\.environment: environment state 'az' does not name closed doors: 'z' is not a door$"),
    (lambda r: r["play"][2]["state"].pop("agent"), r"^play\[2\]\.state: a state needs 'agent'$"),
    (lambda r: r["play"].__setitem__(3, "ce"), r"^play\[3\]: a move needs 'player', 'action' and 'state'$"),
])
def test_report_errors(change, message):
    report = opposite_report()
    change(report)
    with pytest.raises(PlayError, match=message):
        plan_from_report(report, WORLD)


def test_letters_need_one_letter_doors():
    data = world_spec_from_data({
        "rooms": {"A": [[0, 0], [1, 0], [1, 1], [0, 1]], "B": [[1, 0], [2, 0], [2, 1], [1, 1]]},
        "doors": {"front": {"between": ["A", "B"], "segment": [[1, 0.3], [1, 0.7]]}}})
    with pytest.raises(PlayError, match=r"^the world's doors are not named by single letters"):
        letters_as_doors(compile_world(data))


@pytest.mark.parametrize(("moves", "closed", "message"), [
    (["4", "2"], [set("ad"), set("af")], r"^moves\[1\]: move 4 -> 2 goes through closed door f \(closed: a, f\)$"),
    (["2"], [set("a")], r"^moves\[0\]: move 1 -> 2 goes through closed door a \(closed: a\)$"),
    (["1"], [set()], r"^moves\[0\]: move 1 -> 1 does not leave room 1$"),
    (["5"], [set()], r"^moves\[0\]: unknown room '5' \(known: 1, 2, 3, 4\)$"),
    (["2"], [{"z"}], r"^moves\[0\]: unknown door 'z' among the closed doors"),
    (["2", "3"], [set()], r"^closed: closed doors are given for 1 moves, but the play has 2 moves$"),
])
def test_impossible_moves_are_refused(moves, closed, message):
    with pytest.raises(PlayError, match=message):
        check_play(WORLD, "1", moves, closed)


def test_rooms_without_a_door_are_refused_and_named_by_the_plan():
    row = compile_world(world_spec_from_data({
        "rooms": {i: [[i - 1, 0], [i, 0], [i, 1], [i - 1, 1]] for i in (1, 2, 3)},
        "doors": {"p": {"between": [1, 2], "segment": [[1, 0.3], [1, 0.7]]}}}))
    with pytest.raises(PlayError, match=r"^play\[4\]: move 1 -> 3: rooms 1 and 3 share no door$"):
        check_play(row, "1", ["3"], [set()], where=["play[4]"])
    with pytest.raises(PlayError, match=r"^start: unknown room '9'"):
        check_play(row, "9", [], [])


def test_plan_names_moves_by_default():
    assert Plan("1", ("2", "3"), (frozenset(), frozenset())).where == ("moves[0]", "moves[1]")


def test_option_text():
    assert parse_moves("4,2,1,3") == ("4", "2", "1", "3")
    assert parse_closed("ad,ae,ce,ef", 4, WORLD) == tuple(frozenset(g) for g in ("ad", "ae", "ce", "ef"))
    assert parse_closed("ad", 3, WORLD) == (frozenset("ad"),) * 3
    assert parse_closed("-,,a+b", 3, WORLD) == (frozenset(), frozenset(), frozenset("ab"))
    assert parse_closed(None, 2, WORLD) == (frozenset(), frozenset())
    with pytest.raises(PlayError, match=r"^--moves '4,,1': write the rooms entered"):
        parse_moves("4,,1")
    with pytest.raises(PlayError, match=r"^--closed 'ad,ae' gives 2 groups of closed doors for 3 moves"):
        parse_closed("ad,ae", 3, WORLD)
    with pytest.raises(PlayError, match=r"^--closed 'ax': group 1 names unknown door 'x'"):
        parse_closed("ax", 1, WORLD)
