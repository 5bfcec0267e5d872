"""The commands agree on an infinite objective: ``solve`` prints and reports a lasso,
``export json`` marks the objective's winning region, ``export pgsolver`` its priorities,
``check`` counts its winning initial states; a bad LTLf formula is one located line, exit 2."""

import json

import pytest

from conftest import ROOT
from typer.testing import CliRunner

from gisynth.cli import app

runner = CliRunner()
PERSIST = str(ROOT / "specs" / "objectives" / "persist.yaml")


def test_solve_prints_and_reports_a_lasso():
    result = runner.invoke(app, ["solve", PERSIST])
    assert result.exit_code == 0, result.output
    assert "winning initial states: 3 of 6 (50%)" in result.output
    assert "prefix of 1 turns: (2, open, 1, outside) -3-> (3, open, 0, inside)" in result.output
    assert "then forever, a cycle of 4 turns" in result.output
    report = json.loads(runner.invoke(app, ["solve", PERSIST, "--json", "-"]).output)
    assert report["objective"] == "cobuchi" and report["cycle_start"] == 1
    steps = report["play"]
    assert steps[-1]["state"] == steps[report["cycle_start"] - 1]["state"]  # the cycle closes


def test_exports_and_check_agree_with_solve():
    report = json.loads(runner.invoke(app, ["solve", PERSIST, "--json", "-"]).output)
    game = json.loads(runner.invoke(app, ["export", "json", PERSIST]).output)
    winning = sorted(n["id"] for n in game["nodes"] if n.get("winning"))
    assert len(winning) == report["game"]["attractor_states"] == 5
    text = runner.invoke(app, ["export", "pgsolver", PERSIST]).output
    priorities = {line.split()[1] for line in text.splitlines()[1:]}
    assert priorities == {"0", "1"}
    check = runner.invoke(app, ["check", PERSIST])
    assert "3 of 6 initial states are winning" in check.output


def test_bad_ltlf_formula_is_one_line_with_exit_code_2(tmp_path):
    spec = tmp_path / "bad.yaml"
    spec.write_text((ROOT / "specs" / "objectives" / "ltlf.yaml").read_text().replace("F at_1", "F U at_1"))
    result = runner.invoke(app, ["solve", str(spec)])
    assert result.exit_code == 2, result.output
    assert result.output.strip().count("\n") == 0 and "bad.yaml:25:21: error: task.ltlf: LTLf: unexpected 'U'" in result.output


@pytest.mark.parametrize("name, won", [("avoid", 3), ("patrol", 5), ("persist", 3)])
def test_dot_and_json_draw_and_mark_the_objectives_strategy(name, won):
    spec = str(ROOT / "specs" / "objectives" / f"{name}.yaml")
    for what in ("strategy", "game"):
        dot = runner.invoke(app, ["export", "dot", spec, "--what", what])
        assert dot.exit_code == 0, dot.output
        assert f"{won} of 6 initial states winning" in dot.output
        assert '"penwidth"="2.5"' in dot.output.split("subgraph")[0]  # a strategy edge, outside the legend
    game = json.loads(runner.invoke(app, ["export", "json", spec]).output)
    strategy = json.loads(runner.invoke(app, ["export", "strategy", spec]).output)
    marked = {(e["source"], e["action"]) for e in game["edges"] if e["optimal"]}
    label = {(n["agent"], n["environment"], n["task"], n["turn"]): n["id"] for n in game["nodes"]}
    moves = {(label[m["agent"], m["environment"], m["task"], 1], m["move"]) for m in strategy["moves"]}
    assert moves and moves <= marked
    assert all(game["nodes"][s]["winning"] for s, _ in marked)
