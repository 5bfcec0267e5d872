"""The summary: per agent, the medians of ``gisynth learn --repeat``; other axes split by agent."""

from __future__ import annotations

from gisynth.learn.experiment import Experiment, prepare
from gisynth.pipeline import load_spec
from gisynth.report.learning import medians
from gisynth.sweep.engines import LocalEngine
from gisynth.sweep.run import run_sweep
from gisynth.sweep.summary import MEDIANS, group_medians, summary_groups
from sweep_fixtures import OPPOSITE, door_plan  # noqa: F401  (fixtures)


def test_agent_medians_are_those_of_learn_repeat(door_plan, tmp_path):
    outcome = run_sweep(door_plan(seeds={"first": 0, "count": 5}, games=60), tmp_path / "out", LocalEngine(1))
    setup = prepare(load_spec(OPPOSITE))
    expected = medians([Experiment(setup, seed=seed).run(60) for seed in range(5)])
    groups = summary_groups(outcome.rows)
    assert [(axis, agent) for axis, _, agent, _ in groups] == [(None, a) for a in expected]
    for _, _, agent, rows in groups:
        entry = group_medians(rows, outcome.seconds)
        assert {name: entry[name] for name in MEDIANS} == {name: expected[agent][name] for name in MEDIANS}
        assert entry["cells"] == 5 and entry["failed"] == 0 and entry["seconds"] > 0


def test_other_axes_are_split_by_agent_and_failures_left_out(door_plan, tmp_path):
    outcome = run_sweep(door_plan(classes=["sl", "tsl"], agents=["learning", "full-knowledge"], games=5,
                                  initial_hypotheses=["full"]),
                        tmp_path / "out", LocalEngine(1))  # a full model of tsl without a tier cannot run
    labels = [(axis, value, agent) for axis, value, agent, _ in summary_groups(outcome.rows)]
    assert labels == [(None, None, "learning"), (None, None, "full-knowledge"), ("class", "sl", "learning"),
                      ("class", "sl", "full-knowledge"), ("class", "tsl", "learning"), ("class", "tsl", "full-knowledge")]
    failed = group_medians(summary_groups(outcome.rows)[-2][3], outcome.seconds)
    assert failed["failed"] == 1 and failed["wins"] is None
