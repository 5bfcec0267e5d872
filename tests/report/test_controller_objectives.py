"""Controllers of infinite objectives: every play a standalone controller allows is a lasso that
keeps the objective, replayed in a bare interpreter; the three forms agree with the per-row ones."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from conftest import HANG_SECONDS
from plain_controller import plain_strategy_json, plain_strategy_mealy, plain_strategy_python
from typer.testing import CliRunner

from gisynth.cli import app
from gisynth.control.strategy_table import strategy_table
from gisynth.game.compiled import AGENT
from gisynth.pipeline import solve_spec
from gisynth.report.controller import strategy_json, strategy_mealy, strategy_python
from gisynth.solve.objective import on_states

SPECS = Path(__file__).parents[2] / "specs"
SMALL = [SPECS / "objectives" / f"{name}.yaml" for name in ("avoid", "patrol", "persist")]
INFINITE = SMALL + [SPECS / "learning" / f"keeper_{name}.yaml" for name in ("avoid", "patrol", "persist", "parity")]


def _replies(table, after):
    game, mask = table.game, table.region.edge_mask
    return [r for r in game.edges(after) if mask is None or mask[r]]


def lassos(table, rng=None, tries=20):
    """The plays the controller allows from each start, cut where an agent state repeats (a
    lasso: the cycle is the part after its first visit) or where the environment is stuck:
    (start names, [(agent move, reply)], the game states in order, index where the cycle starts).
    All of them, or with ``rng`` ``tries`` plays per start of random replies (a large game)."""
    game = table.game
    out = []

    def walk(q, start, steps, states, seen):
        if q in seen:
            out.append((start, steps, states, seen[q]))
            return
        seen = {**seen, q: len(states)}
        e = int(table.move[q])
        after = int(game.targets[e])
        agent_move = game.action_names[game.actions[e]]
        if table.ends[after]:
            out.append((start, steps + [(agent_move, None)], states + [q, after], None))
            return
        replies = _replies(table, after)
        for r in replies if rng is None else [replies[rng.integers(len(replies))]]:
            nxt = int(game.targets[r])
            assert game.turn[nxt] == AGENT
            walk(nxt, start, steps + [(agent_move, game.action_names[game.actions[r]])], states + [q, after], seen)

    for q in table.starts:
        d = game.describe(int(q))
        for _ in range(1 if rng is None else tries):
            walk(int(q), (d["agent"], d["environment"], d["task"]), [], [], {})
    return out


def keeps_objective(game, acceptance, states, cycle, dead_ends):
    """The objective on one lasso, from its game states (a plain reading of each condition)."""
    if cycle is None:  # the environment is stuck: won under the paper's rule only
        return dead_ends == "agent-wins" and not (acceptance.kind == "safety" and on_states(game, acceptance.marks)[states].any())
    loop = states[cycle:]
    if acceptance.kind == "safety":
        return not on_states(game, acceptance.marks)[states].any()
    if acceptance.kind == "buchi":
        return bool(on_states(game, acceptance.marks)[loop].any())
    if acceptance.kind == "cobuchi":
        return bool(on_states(game, acceptance.marks)[loop].all())
    return int(on_states(game, acceptance.priorities())[loop].max()) % 2 == 0


DRIVER = """
import json, sys
sys.path.insert(0, sys.argv[1])
import controller
plays = json.load(open(sys.argv[2]))
out = []
for (agent, environment, task), steps in plays:
    c = controller.Controller(agent, environment, task)
    moves, seen = [], []
    for expected, reply in steps:
        seen.append(list(c.state))
        moves.append(c.next_move())
        if reply is not None:
            c.observe(reply)
    out.append([moves, seen, c.done])
print(json.dumps(out))
"""


@pytest.mark.parametrize("path", INFINITE, ids=lambda p: f"{p.parent.name}/{p.stem}")
def test_every_lasso_of_a_standalone_controller_keeps_the_objective(tmp_path, path):
    solution = solve_spec(path)
    table = strategy_table(solution.game, solution.region, solution.outcome)
    game, acceptance = solution.game, solution.outcome.acceptance
    plays = lassos(table, None if path in SMALL else np.random.default_rng(7))
    assert plays
    for _, _, states, cycle in plays:
        assert keeps_objective(game, acceptance, np.array(states), cycle, solution.spec.task.dead_ends)
    (tmp_path / "controller.py").write_text(strategy_python(table, solution.spec.name))
    (tmp_path / "plays.json").write_text(json.dumps([(start, steps) for start, steps, _, _ in plays]))
    (tmp_path / "driver.py").write_text(DRIVER)
    # -I -S: no site-packages, no environment, no current folder: only the standard library.
    run = subprocess.run([sys.executable, "-I", "-S", str(tmp_path / "driver.py"), str(tmp_path),
                          str(tmp_path / "plays.json")], capture_output=True, text=True, timeout=HANG_SECONDS)
    assert run.returncode == 0, run.stderr
    for (_, steps, states, cycle), (moves, seen, done) in zip(plays, json.loads(run.stdout), strict=True):
        assert moves == [m for m, _ in steps]
        assert seen == [list(map(str, game.describe(q).values()))[:2] + [game.describe(q)["task"]]
                        for q in states[0::2][:len(seen)]]
        assert done == (cycle is None)


@pytest.mark.parametrize("path", INFINITE, ids=lambda p: f"{p.parent.name}/{p.stem}")
def test_array_writers_equal_the_per_row_ones_on_infinite_objectives(path):
    solution = solve_spec(path)
    table = strategy_table(solution.game, solution.region, solution.outcome)
    assert table.objective == solution.objective != "reach"
    for ours, plain in ((strategy_json, plain_strategy_json), (strategy_python, plain_strategy_python),
                        (strategy_mealy, plain_strategy_mealy)):
        assert ours(table, "s") == plain(table, "s")


@pytest.mark.parametrize("name, kind, starts", [("avoid", "safety", 3), ("patrol", "buchi", 5), ("persist", "cobuchi", 3)])
def test_export_strategy_writes_the_objectives_controller(name, kind, starts):
    result = CliRunner().invoke(app, ["export", "strategy", str(SPECS / "objectives" / f"{name}.yaml")])
    assert result.exit_code == 0, result.output
    data = json.loads(result.output)
    assert data["objective"]["kind"] == kind and len(data["starts"]) == starts
    assert {m["rank"] for m in data["moves"]} == {None}
