"""The three written forms of a controller agree with the game, and the Python one runs alone."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from conftest import HANG_SECONDS
from hypothesis import given, settings
from hypothesis import strategies as st
from plain_controller import plain_strategy_json, plain_strategy_mealy, plain_strategy_python
from typer.testing import CliRunner

from gisynth.cli import app
from gisynth.control.strategy_table import strategy_table
from gisynth.game.build import game_from_edges
from gisynth.game.compiled import AGENT
from gisynth.game.true_game import compile_game
from gisynth.pipeline import builtin_spec_path, load_spec, solve
from gisynth.report.controller import strategy_json, strategy_mealy, strategy_python

SPECS = Path(__file__).parents[2] / "specs"


def door_table():
    game = compile_game(load_spec(builtin_spec_path()))
    return strategy_table(game, solve(game))


def all_plays(table):
    """Every play the controller can meet: from each start, every environment reply, as
    (start agent, start environment, [(agent move, environment reply), ...]) with the expected moves."""
    game = table.game
    plays = []

    def walk(q, start, steps):
        e = int(table.move[q])
        after = int(game.targets[e])
        agent_move = game.action_names[game.actions[e]]
        if table.ends[after]:
            plays.append((start, steps + [(agent_move, None)]))
            return
        for r in game.edges(after):
            nxt = int(game.targets[r])
            step = steps + [(agent_move, game.action_names[game.actions[r]])]
            if table.ends[nxt]:
                plays.append((start, step))
            else:
                assert game.turn[nxt] == AGENT
                walk(nxt, start, step)

    for q in table.starts:
        d = game.describe(int(q))
        walk(int(q), (d["agent"], d["environment"]), [])
    return plays


DRIVER = """
import json, sys
sys.path.insert(0, sys.argv[1])
import controller
plays = json.load(open(sys.argv[2]))
out = []
for (agent, environment), steps in plays:
    c = controller.Controller(agent, environment)
    moves = []
    for expected, reply in steps:
        moves.append(c.next_move())
        if reply is not None:
            c.observe(reply)
    out.append([moves, c.done])
print(json.dumps(out))
"""


def test_the_python_controller_replays_every_play_in_a_bare_interpreter(tmp_path):
    table = door_table()
    (tmp_path / "controller.py").write_text(strategy_python(table, "door"))
    plays = all_plays(table)
    assert len(plays) > 50
    (tmp_path / "plays.json").write_text(json.dumps(plays))
    (tmp_path / "driver.py").write_text(DRIVER)
    # -I -S: no site-packages, no environment, no current folder: only the standard library.
    run = subprocess.run([sys.executable, "-I", "-S", str(tmp_path / "driver.py"), str(tmp_path),
                          str(tmp_path / "plays.json")], capture_output=True, text=True, timeout=HANG_SECONDS)
    assert run.returncode == 0, run.stderr
    results = json.loads(run.stdout)
    for (start, steps), (moves, done) in zip(plays, results):
        assert moves == [m for m, _ in steps], start
        assert done
    assert "import gisynth" not in (tmp_path / "controller.py").read_text()


def test_json_and_mealy_describe_the_same_machine():
    table = door_table()
    data = json.loads(strategy_json(table, "door"))
    assert (data["format"], data["version"], data["objective"]["kind"]) == ("gisynth-strategy", 1, "reach")
    assert data["covers"]["agent_states"] == len(data["moves"])
    lines = strategy_mealy(table, "door").splitlines()
    assert lines[0] == "gisynth-mealy 1"
    edges = {}
    for line in lines:
        word, *rest = line.split(" ")
        if word == "edge" and rest[2] != "done":
            edges[(int(rest[0]), json.loads(rest[1]))] = (json.loads(rest[2]), int(rest[3]))
    expected = {}
    for i, m in enumerate(data["moves"]):
        for action, j in data["replies"][m["after"]]["next"].items():
            if j is not None:
                expected[(i, action)] = (data["moves"][j]["move"], j)
    assert edges == expected and edges
    starts = [line.split(" ") for line in lines if line.startswith("start ")]
    assert [int(s[1]) for s in starts] == data["starts"]
    assert [json.loads(s[2]) for s in starts] == [data["moves"][s]["move"] for s in data["starts"]]


def test_cli_writes_each_form_and_refuses_a_game_without_a_winning_start(tmp_path):
    runner = CliRunner()
    for form in ("json", "python", "mealy"):
        out = tmp_path / f"strategy.{form}"
        result = runner.invoke(app, ["export", "strategy", "--format", form, "-o", str(out)])
        assert result.exit_code == 0, result.output
        assert out.read_text()
    first = (tmp_path / "strategy.json").read_bytes()
    runner.invoke(app, ["export", "strategy", "-o", str(tmp_path / "again.json")])
    assert (tmp_path / "again.json").read_bytes() == first
    result = runner.invoke(app, ["export", "strategy", str(SPECS / "door_robot" / "adjacent.yaml")])
    assert result.exit_code == 2
    assert "no initial state is winning" in result.output


@st.composite
def alternating_games(draw):
    """Random games whose moves alternate between the players, as a spec's game does, with dead
    ends, several moves to one state and an edge mask (a learner's switched-off moves)."""
    n = draw(st.integers(2, 12))
    turn = [q % 2 for q in range(n)]
    pairs = st.tuples(st.integers(0, n - 1), st.integers(0, n - 1)).filter(lambda e: turn[e[0]] != turn[e[1]])
    edges = sorted(set(draw(st.lists(pairs, max_size=30))))
    final = draw(st.lists(st.booleans(), min_size=n, max_size=n))
    initial = draw(st.lists(st.integers(0, n - 1), min_size=1, max_size=n, unique=True))
    game = game_from_edges(turn, edges, final, initial=initial)
    mask = draw(st.none() | st.lists(st.booleans(), min_size=len(edges), max_size=len(edges)))
    return game, None if mask is None else np.array(mask, dtype=bool)


WRITERS = [(strategy_json, plain_strategy_json), (strategy_python, plain_strategy_python),
           (strategy_mealy, plain_strategy_mealy)]


@settings(max_examples=150, deadline=None)
@given(alternating_games(), st.sampled_from([None, "g", 'say "hi"\n']))
def test_array_writers_equal_the_per_row_ones_on_random_games(case, name):
    game, mask = case
    region = solve(game, mask)
    if not region.winning[game.initial].any():
        return
    table = strategy_table(game, region)
    for ours, plain in WRITERS:
        assert ours(table, name) == plain(table, name)


@pytest.mark.parametrize("path", sorted((SPECS / "door_robot").glob("*.yaml")) + [SPECS.parent / "tests" / "data" / "export" / "evil.yaml"],
                         ids=lambda p: p.stem)
def test_array_writers_equal_the_per_row_ones_on_specs(path):
    spec = load_spec(path)
    game = compile_game(spec)
    region = solve(game, dead_ends=spec.task.dead_ends)
    if not region.winning[game.initial].any():
        pytest.skip("no winning start: nothing to export")
    table = strategy_table(game, region)
    for ours, plain in WRITERS:
        assert ours(table, spec.name) == plain(table, spec.name)
