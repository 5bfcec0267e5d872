"""Strategy and counter-strategy tables of a spec with several environment players (the shipped
``specs/grid/two_obstacles.yaml``: ``count: 2`` obstacles): the environment's move is the joint
move of both, every reply lists each joint move it has, the agent's table wins within the rank
whatever the obstacles do, the counter table never lets the agent in, and the standalone Python
controller plays the joint moves by their names."""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from gisynth.cli import app
from gisynth.control.counter_table import counter_table
from gisynth.control.strategy_table import strategy_table
from gisynth.game.compiled import AGENT
from gisynth.pipeline import solve_spec
from gisynth.solve.counter import counter_strategy

SPEC = Path(__file__).parents[2] / "specs" / "grid" / "two_obstacles.yaml"
runner = CliRunner()


@pytest.fixture(scope="module")
def solution():
    return solve_spec(SPEC)


def _replies(game, q):
    return [int(game.targets[e]) for e in game.edges(int(q))]


def test_the_agents_table_wins_against_every_joint_move(solution):
    game, region = solution.game, solution.region
    table = strategy_table(game, region, solution.outcome)
    assert len(table.starts) == 5 and len(table.environment_states)
    joint = [game.action_names[game.actions[e]] for q in table.environment_states for e in game.edges(int(q))]
    assert any("+" in name for name in joint)   # both obstacles move in one turn
    for q in np.flatnonzero(table.covered & ~table.ends):
        successors = [int(game.targets[table.move[q]])] if game.turn[q] == AGENT else _replies(game, q)
        for t in successors:
            assert table.covered[t] and region.rank[t] < region.rank[q]


def test_the_counter_table_keeps_the_agent_out_against_every_agent_move(solution):
    game, region = solution.game, solution.region
    counter = counter_strategy(game, region, solution.outcome)
    table = counter_table(game, counter, solution.spec.task.dead_ends)
    assert len(table.starts) and not (table.covered & region.winning).any()
    for q in table.agent_states:   # the environment's rows: its joint move stays in its region
        assert game.turn[q] != AGENT and not region.winning[game.targets[table.move[q]]]
    for q in table.environment_states:   # the agent's replies: every move of it, all still lost
        assert all(table.covered[t] for t in _replies(game, q))


@pytest.mark.parametrize("command", ["strategy", "counterstrategy"])
@pytest.mark.parametrize("output_format", ["json", "python", "mealy"])
def test_both_tables_export_in_every_format(command, output_format, tmp_path):
    out = tmp_path / f"table.{output_format}"
    result = runner.invoke(app, ["export", command, str(SPEC), "--format", output_format, "-o", str(out)])
    assert result.exit_code == 0, result.output
    if output_format == "json":
        table = json.loads(out.read_text())
        assert table["covers"]["environment_states"] > 0
        names = [a for row in table["replies"] for a in row["next"]] + [row["move"] for row in table["moves"]]
        assert any("+" in name for name in names)


def test_the_python_controller_plays_the_joint_moves(tmp_path):
    out = tmp_path / "robot.py"
    assert runner.invoke(app, ["export", "strategy", str(SPEC), "--format", "python", "-o", str(out)]).exit_code == 0
    spec = importlib.util.spec_from_file_location("robot", out)
    assert spec is not None and spec.loader is not None
    robot = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(robot)
    for start in robot.STARTS:
        agent, environment, _, rank, *_ = robot.MOVES[start]
        controller = robot.Controller(agent, environment)
        for _ in range(rank):   # the obstacles' last joint move each time: done within the rank (in turns)
            controller.next_move()
            if controller.done:
                break
            controller.observe(list(robot.REPLIES[controller.after][4])[-1])
        assert controller.done
