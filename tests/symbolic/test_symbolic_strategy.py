"""The symbolic backend's winning strategy: the same table as the explicit one, and a BDD file that evaluates."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest
import yaml
from conftest import ROOT
from typer.testing import CliRunner

from gisynth import pipeline
from gisynth.cli import app
from gisynth.control.counter_table import counter_table
from gisynth.control.strategy_table import strategy_table
from gisynth.control.symbolic_table import symbolic_strategy_table
from gisynth.errors import SolveError
from gisynth.families.obstacles import obstacle_spec
from gisynth.report.controller import strategy_json
from gisynth.solve.counter import counter_strategy
from gisynth.spec.load import load_spec
from gisynth.symbolic.counter import counter_strategy as symbolic_counter
from gisynth.symbolic.game import compile_symbolic
from gisynth.symbolic.strategy import bounded, winning_strategy

pytest.importorskip("oxidd")
runner = CliRunner()
GRID = ROOT / "specs" / "grid" / "grid_5x5.yaml"
AVOID = ROOT / "specs" / "objectives" / "avoid.yaml"
OBJECTIVES = ROOT / "specs" / "objectives"
COUNTERED = [ROOT / "specs" / "door_robot" / "opposite.yaml"] + sorted(OBJECTIVES.glob("*.yaml"))
GR1 = ROOT / "specs" / "gallery" / "patrol_assume.yaml"


def _canonical(text: str) -> tuple[Any, ...]:
    """A strategy json without its row order: each row by its state's names."""
    data = json.loads(text)
    moves, replies = data["moves"], data["replies"]

    def key(row: dict[str, Any]) -> tuple[str, str, str]:
        return row["agent"], row["environment"], row["task"]

    return (data["objective"], data["covers"], sorted(key(moves[i]) for i in data["starts"]),
            sorted((key(r), r["rank"], r["move"], None if r["after"] is None else key(replies[r["after"]])) for r in moves),
            sorted((key(r), r["done"], sorted((a, None if i is None else key(moves[i])) for a, i in r["next"].items()))
                   for r in replies))


@pytest.mark.parametrize("path", [GRID, AVOID], ids=["reach", "safety"])
def test_the_symbolic_strategy_table_is_the_explicit_one(path: Path) -> None:
    spec = load_spec(path)
    solution = pipeline.solve_spec(spec)
    explicit = strategy_json(strategy_table(solution.game, solution.region, solution.outcome), spec.name)
    symbolic = strategy_json(symbolic_strategy_table(winning_strategy(compile_symbolic(spec)), 10_000), spec.name)
    assert _canonical(symbolic) == _canonical(explicit)


@pytest.mark.parametrize("path", COUNTERED, ids=lambda p: p.stem)
def test_the_symbolic_counter_strategy_table_is_the_explicit_one(path: Path) -> None:
    spec = load_spec(path)
    solution = pipeline.solve_spec(spec)
    counter = counter_strategy(solution.game, solution.region, solution.outcome)
    explicit = strategy_json(counter_table(solution.game, counter, spec.task.dead_ends), spec.name)
    symbolic = strategy_json(symbolic_strategy_table(symbolic_counter(compile_symbolic(spec)), 10_000), spec.name)
    assert _canonical(symbolic) == _canonical(explicit)


@pytest.mark.parametrize("path", sorted(OBJECTIVES.glob("*.yaml")) + [GR1], ids=lambda p: p.stem)
def test_every_objective_exports_its_symbolic_strategy(path: Path, tmp_path: Path) -> None:
    for output_format in ("json", "bdd"):   # python and mealy are written from the same table as json
        out = tmp_path / f"strategy.{output_format}"
        result = runner.invoke(app, ["export", "strategy", str(path), "--backend", "symbolic", "--format", output_format,
                                     "-o", str(out)])
        assert result.exit_code == 0, result.output
    if path != GR1:   # every initial state of it is won: no counter-strategy
        for output_format in ("json", "dot"):
            result = runner.invoke(app, ["export", "counterstrategy", str(path), "--backend", "symbolic",
                                         "--format", output_format])
            assert result.exit_code == 0 and "digraph" in result.output if output_format == "dot" else result.exit_code == 0


def test_the_counter_strategy_against_gr1_of_several_assumptions_is_refused_in_one_line(tmp_path: Path) -> None:
    spec = tmp_path / "two.yaml"
    spec.write_text(GR1.read_text().replace("assume: [H]", "assume: [H, r1c4]"))
    result = runner.invoke(app, ["export", "counterstrategy", str(spec), "--backend", "symbolic"])
    assert result.exit_code == 2 and len(result.output.strip().splitlines()) == 1
    assert "against GR(1) with several assumptions" in result.output


def _evaluate(data: dict[str, Any], root: str, bits: dict[str, bool]) -> bool:
    node = data["roots"][root]
    while node > 1:
        var, low, high = data["nodes"][node - 2]
        node = high if bits[var] else low
    return node == 1


def test_the_bdd_file_holds_the_strategy(tmp_path: Path) -> None:
    out = tmp_path / "strategy.bdd.json"
    result = runner.invoke(app, ["export", "strategy", str(GRID), "--format", "bdd", "-o", str(out)])
    assert result.exit_code == 0, result.output
    data = json.loads(out.read_text())
    fields = {f["name"]: f for f in data["fields"]}
    spec = load_spec(GRID)
    game = compile_symbolic(spec)
    start = next(game.manager.assignments(game.initial, game.state_bits))
    assert all(b in start for f in fields.values() for b in f["bits"])
    assert _evaluate(data, "winning", start) and _evaluate(data, "covered", start)
    moved = [f for f in data["fields"] if f["owner"] in ("agent", "task")]
    allowed = 0
    for values in _next_values(moved):
        allowed += _evaluate(data, "moves", {**start, **values})
    assert allowed == 2   # from the corner, both moves toward the goal are WS1*


def _next_values(fields: list[dict[str, Any]]) -> list[dict[str, bool]]:
    bits = [b for f in fields for b in f["next_bits"]]
    return [{b: bool(n >> i & 1) for i, b in enumerate(bits)} for n in range(1 << len(bits))]


def test_bdd_needs_the_symbolic_backend() -> None:
    result = runner.invoke(app, ["export", "strategy", str(GRID), "--format", "bdd", "--backend", "explicit"])
    assert result.exit_code == 2 and len(result.output.strip().splitlines()) == 1
    assert "--format bdd writes the symbolic backend's strategy" in result.output


@pytest.mark.parametrize("command", ["learn", "control"])
def test_the_learner_commands_refuse_the_symbolic_backend_in_one_line(command: str) -> None:
    result = runner.invoke(app, [command, "--backend", "symbolic"], input="")
    assert result.exit_code == 2 and len(result.output.strip().splitlines()) == 1
    assert f"gisynth {command} runs on the explicit backend only" in result.output


def test_the_environment_parks_against_a_gr1_patrol_of_one_assumption(tmp_path: Path) -> None:
    # the obstacle waits between A and B for ever: on the cell the assumption says it visits
    spec = tmp_path / "parked.yaml"
    spec.write_text("agent:\n  grid: {map: &map \"#####\\n#A.B#\\n#####\\n\", stay: true}\n  initial: [A]\n"
                    "environment:\n  grid: {map: *map}\n  silent: wait\n  initial: [r1c2]\n"
                    "task:\n  patrol: [A, B]\n  assume: [r1c2]\n")
    result = runner.invoke(app, ["export", "counterstrategy", str(spec), "--backend", "symbolic"])
    assert result.exit_code == 0, result.output
    data = json.loads(result.output)
    assert data["objective"]["kind"] == "gr1" and {row["move"] for row in data["moves"]} == {"wait"}


@pytest.mark.parametrize("command", ["strategy", "counterstrategy"])
def test_a_table_among_several_obstacles_is_refused_in_one_line(command: str, tmp_path: Path) -> None:
    # their joint moves are never named; before, a spec whose obstacles all stay silently listed
    # only that reply (the one action the environment's player has)
    data = obstacle_spec(3, 2)
    spec = tmp_path / "obstacles.yaml"
    spec.write_text(yaml.safe_dump(json.loads(json.dumps({**data, "agent": {**data["agent"], "initial": "all"}}))))
    result = runner.invoke(app, ["export", command, str(spec), "--backend", "symbolic"])
    assert result.exit_code == 2 and len(result.output.strip().splitlines()) == 1
    assert "several environment players needs their joint moves" in result.output


def test_a_full_node_table_is_the_one_line_error() -> None:
    def outgrow(game: Any) -> Any:
        raise MemoryError("DDMemoryError")

    with pytest.raises(SolveError, match="outgrew the BDD manager's node table"):
        bounded(outgrow, compile_symbolic(load_spec(GRID)))
