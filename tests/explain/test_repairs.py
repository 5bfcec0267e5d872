"""Repairs on random games of every objective: each one, checked by a fresh solve, wins its state,
and no proper subset of it does; the door game's (1, ae) has the repairs docs/explain.md shows."""

from __future__ import annotations

import copy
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
from random_specs import hoa_folder, random_specs  # noqa: E402, F401 (a fixture)

import gisynth  # noqa: E402
from gisynth.explain.repair_kinds import Resolver  # noqa: E402
from gisynth.explain.repairs import Repair, repairs  # noqa: E402
from gisynth.families import to_spec  # noqa: E402
from gisynth.pipeline import builtin_spec_path, solve_spec  # noqa: E402
from gisynth.solve.attractor import DEAD_END_RULES, attractor  # noqa: E402
from gisynth.solve.objective import solve_objective  # noqa: E402


@pytest.mark.parametrize("kind", KINDS)
@settings(max_examples=60, deadline=None)  # per objective: 300 random games in all (150 each cost 21 CPU s)
@given(case=objective_games(max_states=7), dead_ends=st.sampled_from(DEAD_END_RULES))
def test_every_repair_wins_and_no_proper_subset_does(kind, case, dead_ends):
    game, acceptance, region, outcome = solved(case[0], kind, case[1], case[2], "numpy", dead_ends)
    solution = SimpleNamespace(game=game, region=region, outcome=outcome)
    check = Resolver(solution)
    names = {name: a for a, name in enumerate(game.action_names)}
    for q in np.flatnonzero(~region.winning)[:3]:
        for repair in repairs(solution, int(q), 3, kinds=("forbid",)):
            assert repair.kind == "forbid"
            ids = frozenset(names[n] for n in repair.changes)
            assert check.wins(int(q), ids)
            for size in range(len(ids)):
                for subset in itertools.combinations(sorted(ids), size):
                    assert not check.wins(int(q), frozenset(subset)), (repair, subset)


@pytest.mark.parametrize("kind", KINDS)
@settings(max_examples=30, deadline=None)
@given(case=objective_games(max_states=7), dead_ends=st.sampled_from(DEAD_END_RULES))
def test_every_switched_off_set_of_moves_wins_by_a_plain_solve_and_no_proper_subset_does(kind, case, dead_ends):
    game, acceptance, region, outcome = solved(case[0], kind, case[1], case[2], "numpy", dead_ends)
    solution = SimpleNamespace(game=game, region=region, outcome=outcome)
    m2 = game.n_environment_actions
    pair = {f"{game.action_names[game.n_agent_actions + b]} at {e}": i * m2 + b
            for i, e in enumerate(game.environment_states) for b in range(m2)}

    def won(q: int, off: tuple[str, ...]) -> bool:
        on = np.ones(len(game.environment_states) * m2, dtype=bool)
        on[[pair[name] for name in off]] = False
        mask = game.switch_mask(on) & (np.ones(game.n_transitions, dtype=bool) if case[2] is None else case[2])
        if outcome is None:
            return bool(attractor(game, None, mask, dead_ends=dead_ends).winning[q])
        return bool(solve_objective(game, acceptance, mask, dead_ends=dead_ends).winning[q])

    for q in np.flatnonzero(~region.winning)[:2]:
        for repair in repairs(solution, int(q), 2, kinds=("switch",)):
            assert repair.kind == "switch" and won(int(q), repair.changes)
            for size in range(len(repair.changes)):
                for subset in itertools.combinations(repair.changes, size):
                    assert not won(int(q), subset), (repair, subset)


def test_the_door_games_lost_start_has_three_minimal_repairs():
    solution = solve_spec(builtin_spec_path())
    q = solution.initial_states[solution.initial_states.find("1,ae")].state
    resolver = Resolver(solution)
    found = repairs(solution, q, 3, resolver)
    assert [r.changes for r in found] == [("af", "ef"), ("ae",), ("af", "ce")]
    assert {r.kind for r in found} == {"forbid"}
    assert resolver.solves <= 20


def test_cli_repairs_in_text_and_json_and_bad_counts_exit_2():
    from typer.testing import CliRunner

    from gisynth.cli import app

    runner = CliRunner()
    result = runner.invoke(app, ["solve", "--explain", "--from", "1,ae", "--repairs", "2"])
    assert result.exit_code == 0, result.output
    assert "repair: forbid the environment's af, ef (checked by re-solving: then won)" in result.output
    import json
    report = json.loads(runner.invoke(app, ["solve", "--explain", "--from", "1,ae", "--repairs", "2", "--json", "-"]).output)
    assert report["explain"][0]["repairs"] == [{"kind": "forbid", "changes": ["af", "ef"]},
                                               {"kind": "forbid", "changes": ["ae"]}]
    for bad in ("0", "-1"):
        result = runner.invoke(app, ["solve", "--explain", "--repairs", bad])
        assert result.exit_code == 2 and "Traceback" not in result.output
    result = runner.invoke(app, ["solve", "--repairs", "1"])
    assert result.exit_code == 2 and "--repairs needs --explain" in result.output


@settings(max_examples=40, deadline=None)
@given(data=st.data())
def test_every_relaxation_wins_in_a_fresh_solve_and_no_proper_subset_does(hoa_folder, data):
    spec, form, _ = data.draw(random_specs(hoa_folder, ("visit_all",), avoiding=data.draw(st.booleans())))
    solution = gisynth.solve_spec(to_spec(spec))
    game = solution.game

    def won_without(q: int, dropped: set[str]) -> bool:
        """From a fresh compile of the spec with ``dropped`` left out of its targets."""
        relaxed = copy.deepcopy(spec)
        relaxed["task"][form] = [t for t in spec["task"][form] if t not in dropped]
        fresh = gisynth.solve_spec(to_spec(relaxed))
        name = game.describe(q)
        row = fresh.initial_states[fresh.initial_states.find(f"{name['agent']},{name['environment']}")]
        return bool(fresh.region.winning[row.state])

    for q in [int(q) for q in game.initial[~solution.region.winning[game.initial]]][:2]:
        for repair in repairs(solution, q, 2, kinds=("drop",)):
            assert repair.kind == "drop"
            if len(repair.changes) == len(spec["task"][form]):
                continue  # no targets left: not a spec
            assert won_without(q, set(repair.changes)), (spec, repair)
            for size in range(len(repair.changes)):
                for subset in itertools.combinations(repair.changes, size):
                    assert not won_without(q, set(subset)), (spec, repair, subset)


def test_the_door_games_lost_start_wins_if_it_need_not_visit_rooms_2_and_4():
    solution = solve_spec(builtin_spec_path())
    q = solution.initial_states[solution.initial_states.find("1,ae")].state
    assert repairs(solution, q, 3, kinds=("drop",)) == [Repair("drop", ("2", "4"))]
    assert Repair("drop", ("2", "4")).sentence() == "drop the task's targets 2, 4"


def _won_in_fresh(data: dict, name: str) -> bool:
    """Whether the initial state ``name`` (``agent,environment``) is won, by a fresh compile of ``data``."""
    fresh = gisynth.solve_spec(to_spec(data))
    return bool(fresh.initial_states[fresh.initial_states.find(name)].winning)


def _check_in_fresh(found: list[Repair], name: str, changed) -> None:
    """Each repair wins ``name`` in a fresh compile of the spec ``changed`` makes of it; no proper subset does."""
    for repair in found:
        assert _won_in_fresh(changed(set(repair.changes)), name), repair
        for size in range(len(repair.changes)):
            for subset in itertools.combinations(repair.changes, size):
                assert not _won_in_fresh(changed(set(subset)), name), (repair, subset)


@settings(max_examples=40, deadline=None)
@given(data=st.data())
def test_every_allowed_set_of_avoided_states_wins_in_a_fresh_solve_and_no_proper_subset_does(hoa_folder, data):
    spec, form, avoid = data.draw(random_specs(hoa_folder, avoiding=True))
    solution = gisynth.solve_spec(to_spec(spec))
    game = solution.game

    def allowing(allowed: set[str]) -> dict:
        relaxed = copy.deepcopy(spec)
        relaxed["task"]["avoid"] = [s for s in avoid if s not in allowed]
        if not relaxed["task"]["avoid"]:
            del relaxed["task"]["avoid"]
        return relaxed

    for q in [int(q) for q in game.initial[~solution.region.winning[game.initial]]][:2]:
        found = repairs(solution, q, 2, kinds=("allow",))
        assert {r.kind for r in found} <= {"allow"}
        if form == "avoid":  # allowing every avoided state leaves no task to compile
            found = [r for r in found if len(r.changes) < len(avoid)]
        name = game.describe(q)
        _check_in_fresh(found, f"{name['agent']},{name['environment']}", allowing)


def test_the_worlds_doors_the_agent_lacks_are_repairs_checked_in_a_fresh_solve():
    import yaml

    spec = yaml.safe_load(builtin_spec_path().read_text(encoding="utf-8"))
    spec["world"] = yaml.safe_load((builtin_spec_path().parent / "door_world.yaml").read_text(encoding="utf-8"))["world"]
    world_doors = spec["world"]["doors"]
    for door in ("d", "e"):
        del spec["agent"]["links"][door]
    solution = gisynth.solve_spec(to_spec(spec))
    game = solution.game

    def adding(doors: set[str]) -> dict:
        wider = copy.deepcopy(spec)
        wider["agent"]["links"] |= {door: world_doors[door]["between"] for door in doors}
        return wider

    resolver = Resolver(solution)
    seen = set()
    for q in [int(q) for q in game.initial[~solution.region.winning[game.initial]]]:
        found = repairs(solution, q, 3, resolver, kinds=("add",))
        seen |= {r.changes for r in found}
        name = game.describe(q)
        _check_in_fresh(found, f"{name['agent']},{name['environment']}", adding)
    assert seen == {("d", "e"), ("d",), ("e",)}
    assert Repair("add", ("d",)).sentence() == "give the agent the world's door d (the moves through it)"


def test_the_door_games_switched_off_moves_are_the_opposite_rules_2_factors():
    solution = solve_spec(builtin_spec_path())
    q = solution.initial_states[solution.initial_states.find("1,ae")].state
    found = repairs(solution, q, 1, kinds=("switch",))
    assert found == [Repair("switch", ("ad at af", "ce at ef"))]
    assert found[0].sentence() == "switch off the environment's moves ad at af, ce at ef"
