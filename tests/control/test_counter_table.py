"""The exported counter-strategy: the worst-case adversary as a controller. Every play it allows
is lost by the agent (no covered state wins for it, the environment's moves stay in its region),
and the Python form plays in a bare interpreter."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import HANG_SECONDS
from typer.testing import CliRunner

from gisynth.cli import app
from gisynth.control.counter_table import counter_table
from gisynth.game.compiled import AGENT, ENVIRONMENT
from gisynth.pipeline import builtin_spec_path, solve_spec
from gisynth.report.controller import strategy_python
from gisynth.solve.counter import counter_strategy

SPECS = Path(__file__).parents[2] / "specs"
CASES = [builtin_spec_path(), SPECS / "objectives" / "avoid.yaml", SPECS / "objectives" / "patrol.yaml",
         SPECS / "objectives" / "persist.yaml"]


def table_of(path):
    solution = solve_spec(path)
    counter = counter_strategy(solution.game, solution.region, solution.outcome)
    return solution, counter_table(solution.game, counter, solution.spec.task.dead_ends)


@pytest.mark.parametrize("path", CASES, ids=lambda p: p.stem)
def test_the_counter_controller_stays_in_the_environments_region(path):
    solution, table = table_of(path)
    game = solution.game
    assert table.player == ENVIRONMENT and len(table.starts)
    assert not (table.covered & solution.region.winning).any()  # never a state the agent wins
    for q in table.agent_states:
        assert game.turn[q] != AGENT and not solution.region.winning[game.targets[table.move[q]]]


DRIVER = """
import sys
sys.path.insert(0, sys.argv[1])
import adversary
row = adversary.MOVES[adversary.STARTS[0]]
c = adversary.Controller(*row[:3])
print(c.next_move())
"""


def test_the_python_counter_controller_runs_alone(tmp_path):
    _, table = table_of(builtin_spec_path())
    (tmp_path / "adversary.py").write_text(strategy_python(table, "door"))
    (tmp_path / "driver.py").write_text(DRIVER)
    run = subprocess.run([sys.executable, "-I", "-S", str(tmp_path / "driver.py"), str(tmp_path)],
                         capture_output=True, text=True, timeout=HANG_SECONDS)
    assert run.returncode == 0, run.stderr
    assert run.stdout.strip() in table.game.action_names[table.game.n_agent_actions:]


def test_cli_writes_every_form_and_refuses_a_game_the_agent_wins_everywhere():
    runner = CliRunner()
    for form in ("json", "python", "mealy", "dot"):
        result = runner.invoke(app, ["export", "counterstrategy", "--format", form])
        assert result.exit_code == 0, result.output
    data = json.loads(runner.invoke(app, ["export", "counterstrategy"]).output)
    assert "lost by the agent" in data["objective"]["guarantee"] and data["covers"]["environment_states"] == len(data["moves"])
    result = runner.invoke(app, ["export", "counterstrategy", str(SPECS / "gallery" / "warehouse.yaml")])
    assert result.exit_code == 2 and "every initial state is won by the agent" in result.output
