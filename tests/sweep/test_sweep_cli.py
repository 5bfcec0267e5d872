"""``gisynth sweep`` at the edge, and the acceptance: a sweep gives the numbers of separate
``gisynth learn`` runs."""

from __future__ import annotations

import csv
import json

from typer.testing import CliRunner

from gisynth.cli import app
from sweep_fixtures import door_plan  # noqa: F401  (a fixture)

runner = CliRunner()
LEARN_COUNTS = ("games", "wins", "resigned", "timeouts", "turns", "winning_starts", "wins_from_winning_starts",
                "identified_at_turn", "identified_at_game", "solves", "over_general")


def rows_of(folder):
    with open(folder / "results.csv", newline="") as handle:
        return list(csv.DictReader(handle))


def test_the_paper_comparison_on_two_workers_equals_separate_learn_runs(door_plan, tmp_path):
    # small (2 seeds, 60 games): the equality is per session, and the paper's 300 x 100 is docs/sweep.md's slow block
    plan = door_plan(seeds={"first": 0, "count": 2}, agents=["learning", "no-learning", "full-knowledge"], games=60)
    result = runner.invoke(app, ["sweep", str(plan), "-o", str(tmp_path / "out"), "--workers", "2"])
    assert result.exit_code == 0, result.output
    assert "full-knowledge" in result.stdout and "6 cells run now" in result.stderr
    rows = rows_of(tmp_path / "out")
    assert len(rows) == 6
    for seed in range(2):
        learned = runner.invoke(app, ["learn", str(tmp_path / "opposite.yaml"), "--games", "60", "--seed", str(seed),
                                      "--json", "-"])
        assert learned.exit_code == 0, learned.output
        for agent, report in json.loads(learned.stdout)["agents"].items():
            row = next(r for r in rows if r["seed"] == str(seed) and r["agent"] == agent)
            swept = {name: row["games_played" if name == "games" else name] for name in LEARN_COUNTS}
            assert swept == {name: "" if report[name] is None else str(report[name]) for name in LEARN_COUNTS}


def test_a_second_run_resumes_and_plots(door_plan, tmp_path):
    plan = door_plan(seeds=[0, 1], agents="learning", games=20)
    out = tmp_path / "out"
    assert runner.invoke(app, ["sweep", str(plan), "-o", str(out), "--workers", "1"]).exit_code == 0
    again = runner.invoke(app, ["sweep", str(plan), "-o", str(out), "--workers", "1", "--plot", str(tmp_path / "w.png"),
                                "--plot-axis", "seed"])
    assert again.exit_code == 0, again.output
    assert "0 cells run now, 2 from an earlier run" in again.stderr
    assert (tmp_path / "w.png").read_bytes()[:4] == b"\x89PNG"
    by_agent = runner.invoke(app, ["sweep", str(plan), "-o", str(out), "--plot", str(tmp_path / "a.png")])
    assert by_agent.exit_code == 0 and (tmp_path / "a.png").read_bytes()[:4] == b"\x89PNG"


def test_bad_plans_and_options_are_one_line_and_exit_2(door_plan, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("specs: opposite.yaml\nagents: [learning, robot]\n")
    result = runner.invoke(app, ["sweep", str(bad), "-o", str(tmp_path / "out")])
    assert result.exit_code == 2
    assert result.stderr.strip().startswith(f"{bad}:2:20: error: agents[1]: input should be")
    assert len(result.stderr.strip().splitlines()) == 1
    both = runner.invoke(app, ["sweep", str(door_plan()), "--workers", "2", "--scheduler", "tcp://127.0.0.1:9"])
    assert both.exit_code == 2 and "give --workers or --scheduler, not both" in both.stderr
    (tmp_path / "a-file").write_text("")
    onto_file = runner.invoke(app, ["sweep", str(door_plan()), "-o", str(tmp_path / "a-file")])
    assert onto_file.exit_code == 2
    assert f"{tmp_path / 'a-file'}: error: is not a folder" in " ".join(onto_file.stderr.split())


def test_cells_the_learner_cannot_run_are_reported_and_exit_2(door_plan, tmp_path):
    plan = door_plan(classes=["tsl"], initial_hypotheses=["static", "full"], agents="learning", games=5)
    result = runner.invoke(app, ["sweep", str(plan), "-o", str(tmp_path / "out"), "--workers", "1"])
    assert result.exit_code == 2
    assert f"{plan}:" in result.stderr and ": error: classes[0]: an initial switching function" in result.stderr
    rows = rows_of(tmp_path / "out")
    assert [row["error"] == "" for row in rows] == [True, False]


def test_warnings_are_printed_and_the_sweep_runs(door_plan, tmp_path):
    plan = door_plan(agents="full-knowledge", games=5, max_turns=1000)
    result = runner.invoke(app, ["sweep", str(plan), "-o", str(tmp_path / "out"), "--workers", "1"])
    assert result.exit_code == 0, result.output
    assert f"{plan}:" in result.stderr and "warning: max_turns[0]: 1000 turns is never reached" in result.stderr


def test_the_plot_axes_are_the_summarys():
    # The CLI spells them out for the type checker; sweep.summary's PLOT_AXES is the truth.
    from gisynth.cli.sweep import PlotAxis
    from gisynth.sweep.summary import PLOT_AXES

    assert tuple(a.value for a in PlotAxis) == PLOT_AXES
