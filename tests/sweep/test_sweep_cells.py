"""Cells: the plan crossed in a fixed order, one session each, run as ``gisynth learn`` runs it."""

from __future__ import annotations

import itertools

import pytest

from gisynth.errors import SpecError
from gisynth.learn.experiment import Experiment, prepare
from gisynth.pipeline import load_spec
from gisynth.sweep.cells import COUNTS, SetupCache, expand, run_cell
from gisynth.sweep.plan import load_plan
from sweep_fixtures import door_plan  # noqa: F401  (a fixture)


def cells_of(path):
    return expand(*load_plan(path))


def test_cells_cross_every_axis_in_order(door_plan):
    plan = door_plan(seeds={"first": 0, "count": 3}, agents=["learning", "no-learning"], games=[5, 7],
                     adversaries=["optimal", "random"], k=[2, 3])
    cells = cells_of(plan)
    reference = [(k, adversary, games, seed, agent) for k, adversary, games, seed, agent
                 in itertools.product([2, 3], ["optimal", "random"], [5, 7], [0, 1, 2], ["learning", "no-learning"])]
    assert [(c.k, c.adversary, c.games, c.seed, c.agent) for c in cells] == reference
    assert [c.index for c in cells] == list(range(len(reference)))
    assert {c.spec.name for c in cells} == {"opposite.yaml"}


def test_globs_are_sorted_relative_and_each_file_once(opposite_spec, tmp_path):
    (tmp_path / "more").mkdir()
    for name in ("b.yaml", "a.yaml"):
        (tmp_path / "more" / name).write_text(opposite_spec.read_text())
    plan = tmp_path / "p.yaml"
    plan.write_text("specs: [more/*.yaml, more/a.yaml]\nagents: learning\n")
    assert [c.spec.name for c in cells_of(plan)] == ["more/a.yaml", "more/b.yaml"]
    plan.write_text("specs: [nothing/*.yaml]\n")
    with pytest.raises(SpecError, match=r"p\.yaml:1:9: specs\[0\]: 'nothing/\*\.yaml' matches no file"):
        cells_of(plan)
    plan.write_text(f"specs: [{'x' * 300}.yaml]\n")  # too long for the file system: not there, no crash
    with pytest.raises(SpecError, match=r"p\.yaml:1:9: specs\[0\]: no such spec file: x{300}\.yaml"):
        cells_of(plan)


def test_an_objective_that_breaks_the_spec_is_located_in_the_plan(door_plan):
    good = door_plan(objectives=[{}, {"visit_all": None, "reach": ["4"]}], agents="full-knowledge")
    cells = cells_of(good)
    assert [c.objective for c in cells] == ["{}", '{"reach":["4"],"visit_all":null}']
    assert run_cell(cells[1]).counts["wins"] > run_cell(cells[0]).counts["wins"]  # reaching 4 is easier
    bad = door_plan(objectives=[{}, {"reach": ["4"]}])
    with pytest.raises(SpecError, match=r"plan\.yaml:\d+:\d+: objectives\[1\]: laid over opposite\.yaml: give exactly one of"):
        cells_of(bad)


@pytest.mark.parametrize("agent", ["learning", "no-learning", "full-knowledge"])
@pytest.mark.parametrize("initial", ["static", "full"])
def test_a_cell_is_the_session_gisynth_learn_runs(door_plan, opposite_spec, agent, initial):
    cell = cells_of(door_plan(seeds=[3], agents=agent, games=40, initial_hypotheses=initial))[0]
    setup = prepare(load_spec(opposite_spec))
    start = setup.hypothesis.full_switching() if initial == "full" else None
    expected = Experiment(setup, seed=3, initial_switching=start).run(40).agents[agent]
    assert run_cell(cell, SetupCache()).counts == {name: getattr(expected, name) for name in COUNTS}


def test_a_spec_is_compiled_once_per_worker(door_plan):
    cache = SetupCache()
    cells = cells_of(door_plan(seeds={"first": 0, "count": 4}, games=3, k=[2, 3]))
    for cell in cells:
        assert run_cell(cell, cache).error is None
    assert cache.builds == 1 and len(cells) == 24


def test_an_axis_value_the_learner_cannot_run_is_the_cells_located_error(door_plan):
    plan = door_plan(classes=[None, "sp", "tsl"], agents="learning", games=3)
    results = [run_cell(cell, SetupCache()) for cell in cells_of(plan)]
    assert all(r.error is None for r in results)  # the learner runs every class (issue 10), tsl learning the tier
    full = door_plan("full.yaml", classes=["tsl"], initial_hypotheses=["full"], agents="learning", games=3)
    refused = run_cell(cells_of(full)[0], SetupCache())
    assert "full.yaml:3:3: error: classes[0]: an initial switching function" in refused.error
    assert "needs the tier" in refused.error and refused.counts is None
