"""Spoiling plays: from every lost initial state of the example specs, the environment follows its
counter-strategy and the play is lost for the agent, read plainly from its states; the CLI shows
and reports them, and says so when there is nothing to explain."""

from __future__ import annotations

import json

import numpy as np
import pytest
from conftest import ROOT
from typer.testing import CliRunner

from gisynth.cli import app
from gisynth.explain.spoiling import explain
from gisynth.game.compiled import AGENT
from gisynth.pipeline import builtin_spec_path, solve_spec
from gisynth.solve.counter import counter_strategy
from gisynth.solve.objective import on_states

SPECS = [builtin_spec_path(), *(ROOT / "specs" / "objectives" / f"{n}.yaml" for n in ("avoid", "patrol", "persist", "ltlf")),
         *(ROOT / "specs" / "learning" / f"keeper_{n}.yaml" for n in ("avoid", "patrol", "persist", "parity"))]
runner = CliRunner()


def lost(solution, play) -> bool:
    """Whether the agent loses the play, from its states alone."""
    game, states = solution.game, np.array(play.states)
    kind, outcome = solution.objective, solution.outcome
    if play.end == "agent-stuck":
        return game.turn[states[-1]] == AGENT and not any(True for _ in game.edges(int(states[-1])))
    if play.end == "environment-stuck":
        return solution.spec.task.dead_ends == "agent-loses"
    if play.end == "violation":
        return bool(on_states(game, outcome.acceptance.marks)[states[-1]])
    assert states[-1] == states[play.cycle_start]
    cycle = states[play.cycle_start:]
    if kind == "reach":
        return not game.final[states].any()
    if kind == "safety":
        return False  # a safe cycle is the agent's win
    if kind == "buchi":
        return not on_states(game, outcome.acceptance.marks)[cycle].any()
    if kind == "cobuchi":
        return not on_states(game, outcome.acceptance.marks)[cycle].all()
    return int(on_states(game, outcome.acceptance.priorities())[cycle].max()) % 2 == 1


@pytest.mark.parametrize("path", SPECS, ids=lambda p: p.stem)
def test_every_spoiling_play_follows_the_counter_strategy_and_is_lost(path):
    solution = solve_spec(path)
    counter = counter_strategy(solution.game, solution.region, solution.outcome)
    found = explain(solution)
    assert len(found) == int((~solution.region.winning[solution.game.initial]).sum())
    for q, play in found:
        assert play is not None and play.start == q and play.cause
        assert lost(solution, play), (solution.game.label(q), play)
        for e, s in zip(play.edges, play.states):
            assert solution.game.source[e] == s
            if solution.game.turn[s] != AGENT:
                assert e == counter.move[s]


def test_the_door_game_names_the_adversarys_moves_and_factors():
    (q, play), = explain(solve_spec(builtin_spec_path()), "1,ae")
    assert play.end == "cycle" and set(play.environment_actions) <= {"ad", "ae", "af", "bf", "ce", "ef"}
    assert play.cause.startswith("the target is never reached: the environment (")
    assert "its rule's factors: ⋊ " in play.cause and all(len(f) == 2 for f in play.factors)


def test_cli_explains_in_text_and_json():
    result = runner.invoke(app, ["solve", "--explain"])
    assert result.exit_code == 0, result.output
    assert "why lost" in result.output and "=ad=>" in result.output and "then forever, a cycle of" in result.output
    report = json.loads(runner.invoke(app, ["solve", "--explain", "--json", "-"]).output)
    assert len(report["explain"]) == 18
    first = report["explain"][0]
    assert first["winning"] is False and first["end"] == "cycle" and {m["player"] for m in first["play"]} == {1, 2}
    assert "explain" not in json.loads(runner.invoke(app, ["solve", "--json", "-"]).output)


def test_a_won_start_says_it_is_won_and_bad_starts_are_one_line():
    result = runner.invoke(app, ["solve", "--explain", "--from", "1,ad"])
    assert result.exit_code == 0 and "(1, ad, 1, 1) is won: the winning play above starts there" in result.output
    assert "fastest winning play" in result.output
    result = runner.invoke(app, ["solve", "--explain", "--from", "9,zz"])
    assert result.exit_code == 2 and "'9,zz' is not an initial state" in result.output
    assert "Traceback" not in result.output


def test_nothing_to_explain_when_every_start_is_won():
    result = runner.invoke(app, ["solve", str(ROOT / "specs" / "gallery" / "warehouse.yaml"), "--explain"])
    assert result.exit_code == 0 and "every initial state is won: nothing to explain" in result.output
