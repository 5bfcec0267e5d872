"""``gisynth learn`` on every spec of the repository, with each agent and adversary policy:
it plays or refuses in one line (exit 2), never a traceback; and it refuses exactly where
``gisynth check`` says it cannot run (the agreement of issue 10)."""

import functools
from pathlib import Path

import pytest
from typer.testing import CliRunner

from gisynth.check.checks import check_spec
from gisynth.cli.app import app

# Slow: a whole-pipeline cross-check of many specs; `.ci/run` runs it with -m slow (the default suite's budget).
pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parent.parent.parent
SPECS = sorted([*ROOT.glob("specs/**/*.yaml"), *ROOT.glob("tests/data/**/*.yaml")])
LARGE = "tulip_gridworld_40"  # 3.8 M states: its check alone is 20 s of CPU, so its cases are slow
POLICIES = [["--adversary", "optimal"], ["--adversary", "random"], ["--adversary", "static"],
            ["--agent", "no-learning", "--no-learning", "blind"]]
runner = CliRunner()


def learn(spec: Path, *options: str):
    return runner.invoke(app, ["learn", str(spec), "--games", "3", "--max-turns-per-game", "20", *options])


def one_line_error(result) -> bool:
    lines = result.output.strip().splitlines()
    return result.exit_code == 2 and len(lines) == 1 and (": error: " in lines[0] or lines[0].startswith("gisynth: error:"))


@functools.cache
def refusals(spec: Path) -> tuple[list[str], bool]:
    """What check says learn cannot do: the messages, and whether it refuses only the policies
    that need a silent action."""
    findings = check_spec(spec).findings
    verdicts = [f.message for f in findings if f.message.startswith("gisynth learn ")]
    cannot = [m.removeprefix("gisynth learn cannot run: ") for m in verdicts if m.startswith("gisynth learn cannot run")]
    static_only = any(m.startswith("gisynth learn --adversary static and --no-learning blind cannot run")
                      for m in verdicts)
    if not verdicts:  # the spec itself is broken: check stopped before learnability
        cannot = [f.message for f in findings if f.level == "error"]
    return cannot, static_only


def test_the_specs_cover_every_reason_learn_can_refuse():
    specs = [spec for spec in SPECS if spec.stem != LARGE]  # its own (slow) case checks it
    assert len(specs) >= 20
    reasons = {m for spec in specs for m in refusals(spec)[0]}
    for expected in ("no 'adversary' section", "actions outside the declared alphabet", "states outside the declared",
                     "more than k", "not on the tier",
                     "⋊ may only open", "unknown environment state", "YAML syntax error"):
        assert any(expected in r for r in reasons), expected
    assert any(refusals(spec)[1] for spec in specs)


@pytest.mark.parametrize("spec", [pytest.param(p, marks=pytest.mark.slow) if p.stem == LARGE else p for p in SPECS],
                         ids=[str(p.relative_to(ROOT)) for p in SPECS])
def test_learn_runs_or_refuses_in_one_line_where_check_says(spec):
    cannot, static_only = refusals(spec)
    for options in POLICIES:
        result = learn(spec, *options)
        assert result.exception is None or isinstance(result.exception, SystemExit), result.output
        refused = bool(cannot) or (static_only and ("static" in options or "blind" in options))
        if refused:
            assert one_line_error(result), result.output
            if cannot:
                assert any(m.split(" (")[0] in result.output.replace("\n", " ") for m in cannot), result.output
        else:
            assert result.exit_code == 0, result.output


def test_class_k_and_tier_on_the_command_line_override_the_spec():
    spec = ROOT / "specs" / "learning" / "tsl_doors.yaml"
    as_sl = learn(spec, "--class", "sl", "--k", "2", "--agent", "learning")
    assert as_sl.exit_code == 0, as_sl.output
    no_tier = runner.invoke(app, ["learn", str(ROOT / "specs" / "door_robot" / "opposite.yaml"), "--class", "tsl",
                                  "--games", "1"])
    assert no_tier.exit_code == 0 and "learning: learned tier {" in no_tier.output, no_tier.output  # the tier learned
    tier = runner.invoke(app, ["learn", str(ROOT / "specs" / "door_robot" / "opposite.yaml"), "--class", "tsl",
                               "--tier", "ad,ae", "--k", "2", "--games", "1"])
    assert tier.exit_code == 0, tier.output


def test_a_game_past_the_state_budget_is_refused_by_both():
    spec = ROOT / "specs" / "learning" / "tsl_doors.yaml"
    verdicts = [f.message for f in check_spec(spec, max_states=50).findings if f.message.startswith("gisynth learn")]
    assert verdicts == ["gisynth learn cannot run: the game has more than 50 reachable states"]
    result = learn(spec, "--max-states", "50")
    assert one_line_error(result) and "the game has more than 50 reachable states" in result.output
