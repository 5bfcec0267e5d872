"""Repairs on random games of every objective: each one, checked by a fresh solve, wins its state,
and no proper subset of it does; the door game's (1, ae) has the repairs docs/explain.md shows."""

from __future__ import annotations

import itertools
import sys
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

sys.path.insert(0, str(Path(__file__).parents[1] / "solve"))
from test_counter import KINDS, solved  # noqa: E402
from test_objective import objective_games  # noqa: E402

from gisynth.explain.repairs import Resolver, repairs  # noqa: E402
from gisynth.pipeline import builtin_spec_path, solve_spec  # noqa: E402
from gisynth.solve.attractor import DEAD_END_RULES  # noqa: E402


@pytest.mark.parametrize("kind", KINDS)
@settings(max_examples=60, deadline=None)  # per objective: 300 random games in all (150 each cost 21 CPU s)
@given(case=objective_games(max_states=7), dead_ends=st.sampled_from(DEAD_END_RULES))
def test_every_repair_wins_and_no_proper_subset_does(kind, case, dead_ends):
    game, acceptance, region, outcome = solved(case[0], kind, case[1], case[2], "numpy", dead_ends)
    solution = SimpleNamespace(game=game, region=region, outcome=outcome)
    check = Resolver(solution)
    names = {name: a for a, name in enumerate(game.action_names)}
    for q in np.flatnonzero(~region.winning)[:3]:
        for repair in repairs(solution, int(q), 3):
            ids = frozenset(names[n] for n in repair)
            assert check.wins(int(q), ids)
            for size in range(len(ids)):
                for subset in itertools.combinations(sorted(ids), size):
                    assert not check.wins(int(q), frozenset(subset)), (repair, subset)


def test_the_door_games_lost_start_has_three_minimal_repairs():
    solution = solve_spec(builtin_spec_path())
    q = solution.initial_states[solution.initial_states.find("1,ae")].state
    resolver = Resolver(solution)
    found = repairs(solution, q, 3, resolver)
    assert found == [("af", "ef"), ("ae",), ("af", "ce")]
    assert resolver.solves <= 30


def test_cli_repairs_in_text_and_json_and_bad_counts_exit_2():
    from typer.testing import CliRunner

    from gisynth.cli import app

    runner = CliRunner()
    result = runner.invoke(app, ["solve", "--explain", "--from", "1,ae", "--repairs", "2"])
    assert result.exit_code == 0, result.output
    assert "repair: forbid the environment's af, ef (checked by re-solving: then won)" in result.output
    import json
    report = json.loads(runner.invoke(app, ["solve", "--explain", "--from", "1,ae", "--repairs", "2", "--json", "-"]).output)
    assert report["explain"][0]["repairs"] == [["af", "ef"], ["ae"]]
    for bad in ("0", "-1"):
        result = runner.invoke(app, ["solve", "--explain", "--repairs", bad])
        assert result.exit_code == 2 and "Traceback" not in result.output
    result = runner.invoke(app, ["solve", "--repairs", "1"])
    assert result.exit_code == 2 and "--repairs needs --explain" in result.output
