"""The page states what ``solve`` states: its data against the solution, for every shipped spec;
the page's bytes are deterministic; bad input leaves no file."""

import json
import re
from pathlib import Path

import pytest
from conftest import ROOT
from typer.testing import CliRunner

import gisynth
from gisynth.automata.model import build_model
from gisynth.cli import app
from gisynth.game.compiled import AGENT
from gisynth.solve.strategies import agent_moves
from gisynth.view.data import page_data
from gisynth.view.html import page_html

runner = CliRunner()
SPECS = [pytest.param(p, marks=pytest.mark.slow) if p.stem == "tulip_gridworld_40" else p  # 3.8 M states
         for p in sorted(p for p in (ROOT / "specs").rglob("*.yaml") if "sweeps" not in p.parts)]


def _page(path: Path, start: str | None = None):
    model = build_model(gisynth.load_spec(path))
    solution = gisynth.solve_spec(model, start=start)
    return solution, page_data(solution, model, start)


def _embedded(text: str) -> dict:
    raw = re.search(r'<script type="application/json" id="gisynth-data">(.*?)</script>', text, re.S)[1]
    return json.loads(raw)


@pytest.mark.parametrize("path", SPECS, ids=lambda p: p.stem)
def test_the_page_states_what_solve_states(path):
    solution, data = _page(path)
    game = solution.game
    summary = data["summary"]
    assert summary["winning"] == sum(r.winning for r in solution.initial_states)
    assert summary["initial"] == len(solution.initial_states)
    assert (summary["states"], summary["transitions"]) == (game.n_states, game.n_transitions)
    rows = data["initial_states"]
    assert [(r[0], r[1], r[2], r[3], r[4]) for r in rows] == [
        (s.agent, s.environment, s.task, s.winning, s.rank) for s in list(solution.initial_states)[:len(rows)]]
    first = data["plays"][0]
    if solution.play is not None:  # the page's first play is solve's play, move for move
        steps = first["play"]["steps"]
        assert [s["action"] for s in steps] == [game.action_names[game.actions[e]] for e in solution.play.edges]
        assert first["play"]["cycle_start"] == solution.cycle_start


@pytest.mark.parametrize("path", SPECS, ids=lambda p: p.stem)
def test_every_strategy_row_is_a_winning_move(path):
    solution, data = _page(path)
    game, region = solution.game, solution.region
    edges = agent_moves(game, region, solution.outcome)
    for q in range(game.n_states):
        e = int(edges[q])
        if e < 0:
            continue
        assert game.turn[q] == AGENT and region.winning[q] and game.source[e] == q
        assert region.winning[game.targets[e]]  # the move stays in the winning region
    assert data["strategy"]["total"] == int((edges >= 0).sum())


def test_heat_map_positions_are_the_agents_turn_states():
    solution, data = _page(ROOT / "specs" / "gallery" / "robot_and_obstacle.yaml")
    positions = data["positions"]
    assert positions["total"] == int((solution.game.turn == AGENT).sum())
    won = sum(1 for row in positions["rows"] if row[3] >= 0)
    assert won == int((solution.region.winning & (solution.game.turn == AGENT)).sum())


def test_door_world_has_the_rooms_and_doors():
    _, data = _page(ROOT / "specs" / "door_robot" / "opposite.yaml", start="1,ad")
    world = data["world"]
    assert world["kind"] == "rooms"
    assert sorted(r["name"] for r in world["rooms"]) == ["1", "2", "3", "4"]
    assert sorted(d["name"] for d in world["doors"]) == list("abcdef")
    assert world["environment"]["ad"] == ["a", "d"]
    play = data["plays"][0]["play"]
    assert len(play["steps"]) == 7 and play["end"] == "task"
    assert data["plays"][0]["from"] == {"agent": "1", "environment": "ad", "turn": 1, "task": "1"}


def test_page_is_deterministic_and_self_contained(tmp_path):
    out = [tmp_path / "a.html", tmp_path / "b.html"]
    for path in out:
        result = runner.invoke(app, ["view", str(ROOT / "specs" / "gallery" / "patrol.yaml"), "-o", str(path)])
        assert result.exit_code == 0, result.output
    text = out[0].read_text()
    assert text == out[1].read_text()
    assert not re.search(r'\b(src|href)="(https?:)?//', text)  # nothing fetched from a network
    assert _embedded(text)["summary"]["name"] == "patrol"


def test_a_name_cannot_end_the_script_early():
    solution, data = _page(ROOT / "specs" / "door_robot" / "opposite.yaml")
    data["summary"]["name"] = "</script><script>alert(1)</script>"
    text = page_html(data)
    assert text.count("<script") == 2
    assert _embedded(text)["summary"]["name"] == data["summary"]["name"]


def test_page_with_learning_charts_each_agent(tmp_path):
    out = tmp_path / "learn.html"
    result = runner.invoke(app, ["view", "--learn", "20", "--seed", "1", "-o", str(out)])
    assert result.exit_code == 0, result.output
    learning = _embedded(out.read_text())["learning"]["runs"][0]
    assert sorted(learning["agents"]) == ["full-knowledge", "learning", "no-learning"]
    for agent in learning["agents"].values():
        assert len(agent["cumulative_wins"]) == agent["games"] == 20
        assert agent["cumulative_wins"][-1] == agent["wins"]
    assert learning["factors"], "the learner met new adversary moves in 20 games"


def test_a_spec_that_does_not_load_writes_no_file(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: x\nagent: [\n")
    out = tmp_path / "page.html"
    result = runner.invoke(app, ["view", str(bad), "-o", str(out)])
    assert result.exit_code == 2
    assert re.match(rf"{re.escape(str(bad))}:\d+:\d+: error: ", result.output)
    assert not out.exists()


def test_an_unwritable_output_is_an_error_and_leaves_nothing(tmp_path):
    out = tmp_path / "missing-folder" / "page.html"
    result = runner.invoke(app, ["view", "-o", str(out)])
    assert result.exit_code == 2
    assert "error:" in result.output and "Traceback" not in result.output
    assert not out.parent.exists()


def test_learn_writes_the_session_page(tmp_path):
    out = tmp_path / "session.html"
    result = runner.invoke(app, ["--quiet", "learn", "--games", "10", "--repeat", "2", "--html", str(out)])
    assert result.exit_code == 0, result.output
    learning = _embedded(out.read_text())["learning"]
    assert [run["seed"] for run in learning["runs"]] == [0, 1]
    assert all(len(a["cumulative_wins"]) == 10 for run in learning["runs"] for a in run["agents"].values())


def test_sweep_page_states_the_medians(tmp_path):
    from gisynth.view.sweep_page import sweep_page

    rows = [{"agent": agent, "seed": seed, "spec": "s", "wins": wins, "identified_at_turn": 5, "error": None,
             **{axis: 1 for axis in ("objective", "class", "k", "initial_hypothesis", "adversary", "games",
                                     "max_turns_per_game", "max_turns")}}
            for agent, seed, wins in [("learning", 0, 3), ("learning", 1, 5), ("learning", 2, 10),
                                      ("no-learning", 0, 1), ("no-learning", 1, 1), ("no-learning", 2, 2)]]
    page = sweep_page(rows, "t")
    assert page == sweep_page(rows, "t")
    assert page.count('class="session"') == 6
    assert "<td>all</td><td>learning</td><td class=\"num\">3</td><td class=\"num\">5</td>" in page


def test_a_parametric_grid_is_a_map_with_its_goal():
    _, data = _page(ROOT / "specs" / "gallery" / "tulip_gridworld_10.yaml")
    world = data["world"]
    assert (world["kind"], world["rows"], world["cols"]) == ("grid", 10, 10)
    assert len(world["free"]) == 64  # 4 walled columns, but the tube row
    assert world["goal"] == [[0, 9]] and world["labels"] == {}
    assert world["environment"]["obs_r=5,obs_c=4"] == [[5, 4]]


def test_a_lost_start_shows_solve_explains_spoiling_play():
    from gisynth.explain.spoiling import explain

    solution, data = _page(ROOT / "specs" / "door_robot" / "opposite.yaml", start="1,ae")
    entry = data["plays"][0]
    assert entry["from"]["environment"] == "ae" and not entry["winning"]
    [(_, spoiling)] = explain(solution, "1,ae")
    game = solution.game
    assert [s["action"] for s in entry["play"]["steps"]] == [game.action_names[game.actions[e]] for e in spoiling.edges]
    assert entry["play"]["cycle_start"] == spoiling.cycle_start and entry["play"]["cause"] == spoiling.cause
    assert all(p["play"]["steps"] or p["play"]["end"] != "task" for p in data["plays"])
