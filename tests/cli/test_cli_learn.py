"""``gisynth learn`` at the edge."""

import json
from pathlib import Path
from typing import get_args

from typer.testing import CliRunner

from gisynth.cli import app

runner = CliRunner()


def test_learn_prints_the_comparison_table_and_writes_files(tmp_path):
    out = tmp_path / "r.json"
    result = runner.invoke(app, ["learn", "--games", "40", "--seed", "1", "--json", str(out), "--csv",
                                 str(tmp_path / "r.csv"), "--plot", str(tmp_path / "c.png"),
                                 "--save-model", str(tmp_path / "m.json")])
    assert result.exit_code == 0, result.output
    assert "learning" in result.output and "full-kn" in result.output  # rich may shorten the name
    report = json.loads(out.read_text())
    assert report["seed"] == 1 and report["games"] == 40
    learning = report["agents"]["learning"]
    for key in ("wins", "resigned", "timeouts", "turns", "identified_at_turn", "identified_at_game", "curve"):
        assert key in learning
    assert learning["curve"][0] == [0, 0.0]
    assert (tmp_path / "c.png").read_bytes()[:4] == b"\x89PNG"
    assert (tmp_path / "r.csv").read_text().startswith("seed,agent,game,outcome,turns\n")
    model = json.loads((tmp_path / "m.json").read_text())
    assert model["k"] == 2 and ["ad", "epsilon"] in model["switched_on"]


def test_same_seed_gives_byte_identical_json(tmp_path):
    paths = [tmp_path / "a.json", tmp_path / "b.json"]
    for path in paths:
        assert runner.invoke(app, ["learn", "--games", "30", "--seed", "5", "--json", str(path)]).exit_code == 0
    assert paths[0].read_bytes() == paths[1].read_bytes()


def test_load_model_resumes(tmp_path):
    model = tmp_path / "m.json"
    assert runner.invoke(app, ["learn", "--games", "300", "--agent", "learning", "--save-model", str(model)]).exit_code == 0
    result = runner.invoke(app, ["learn", "--games", "20", "--agent", "learning", "--load-model", str(model),
                                 "--json", "-"])
    assert result.exit_code == 0, result.output
    report = json.loads(result.stdout)
    assert report["agents"]["learning"]["curve"][0] == [0, 1.0]  # starts fully identified
    assert list(report["agents"]) == ["learning"]


def test_repeat_reports_medians(tmp_path):
    result = runner.invoke(app, ["learn", "--games", "20", "--repeat", "3", "--json", "-"])
    assert result.exit_code == 0, result.output
    report = json.loads(result.stdout)
    assert report["seeds"] == [0, 1, 2] and len(report["runs"]) == 3
    wins = sorted(run["agents"]["learning"]["wins"] for run in report["runs"])
    assert report["median"]["learning"]["wins"] == wins[1]


def test_bad_model_and_spec_without_adversary_exit_2(tmp_path):
    bad = tmp_path / "m.json"
    bad.write_text("[]")
    result = runner.invoke(app, ["learn", "--load-model", str(bad)])
    assert result.exit_code == 2 and "not a gisynth model" in result.output
    spec = tmp_path / "s.yaml"
    spec.write_text("agent: {states: [1, 2], adjacency: {1: [2], 2: [1]}}\n"
                    "environment: {states: [x]}\ntask: {reach: [2]}\n")
    result = runner.invoke(app, ["learn", str(spec)])
    assert result.exit_code == 2 and "no 'adversary' section" in result.output


def test_ctrl_c_writes_the_report_and_model_so_far(tmp_path, monkeypatch):
    from gisynth.learn import session as session_module

    original = session_module.Session.play_game
    calls = {"n": 0}

    def interrupted_after_four(self, max_turns=None):
        calls["n"] += 1
        if calls["n"] == 5:
            raise KeyboardInterrupt
        return original(self, max_turns)

    monkeypatch.setattr(session_module.Session, "play_game", interrupted_after_four)
    report, model = tmp_path / "r.json", tmp_path / "m.json"
    result = runner.invoke(app, ["learn", "--agent", "learning", "--json", str(report), "--save-model", str(model)])
    assert result.exit_code == 130
    document = json.loads(report.read_text())
    assert document["interrupted"] is True and document["agents"]["learning"]["games"] == 4
    monkeypatch.undo()
    resumed = runner.invoke(app, ["learn", "--agent", "learning", "--games", "1", "--load-model", str(model)])
    assert resumed.exit_code == 0, resumed.output


def test_a_k_below_the_spec_warns_and_the_over_general_model_is_not_identified():
    spec = Path(__file__).resolve().parents[2] / "specs" / "learning" / "ring_guard.yaml"
    result = runner.invoke(app, ["learn", str(spec), "--games", "40", "--k", "2", "--agent", "learning"])
    assert result.exit_code == 0, result.output
    assert "warning: adversary.k: --k 2 is below the k the spec declares for its adversary (3)" in result.stderr
    assert ("learning: not identified: its model is consistent with every move seen but over-general, allowing 16 "
            "moves the adversary cannot make, e.g. to2 after to1 from g2") in result.stdout
    report = json.loads(runner.invoke(app, ["learn", str(spec), "--games", "40", "--k", "2", "--agent", "learning",
                                            "--json", "-"]).stdout)["agents"]["learning"]
    assert report["identified_at_turn"] is None and report["over_general"] == 16
    assert report["over_general_example"] == {"start": "g2", "history": ["to1"], "state": "g1", "move": "to2"}


def test_the_choices_are_the_sessions_values():
    # The CLI spells the choices out for the type checker; learn.session's tuples are the truth.
    from gisynth.cli.learn import AdversaryChoice, AgentChoice, ClassChoice, NoLearningChoice
    from gisynth.learn.outcomes import ADVERSARIES, AGENTS, NO_LEARNING
    from gisynth.spec.models import LanguageClass

    assert [c.value for c in AgentChoice] == [*AGENTS, "all"]
    assert [c.value for c in AdversaryChoice] == list(ADVERSARIES)
    assert [c.value for c in NoLearningChoice] == list(NO_LEARNING)
    assert tuple(c.value for c in ClassChoice) == get_args(LanguageClass)
