"""The solve report written from arrays equals the plain one: json.dumps of one dict per start."""

import json

import numpy as np
from conftest import DOOR_SPECS
from hypothesis import given, settings
from hypothesis import strategies as st

import gisynth
from gisynth.game.build import game_from_edges
from gisynth.report.solution import play_steps, solution_json
from gisynth.solve.dead_ends import dead_end_states, won_by_dead_ends
from gisynth.solve.solution import Solution, initial_states
from gisynth.solve.strategy import fastest_play

SPEC = gisynth.load_spec(DOOR_SPECS / "opposite.yaml")


def reference_json(solution):
    game, region = solution.game, solution.region
    by_dead_end = won_by_dead_ends(game, region)
    stuck = dead_end_states(game)
    rows = []
    for q in game.initial:
        d = game.describe(int(q))
        win = bool(region.winning[q])
        rows.append({"agent": d["agent"], "environment": d["environment"], "task": d["task"], "winning": win,
                     "rank": int(region.rank[q]) if win else None, "by_dead_end": bool(by_dead_end[q])})
    stuck_agent = sum(1 for q in range(game.n_states) if stuck[q] and game.turn[q] == 1)
    document = {
        "version": 1, "spec": solution.spec.name,
        "game": {"states": game.n_states, "transitions": game.n_transitions, "final_states": int(game.final.sum()),
                 "attractor_states": int(region.winning.sum()), "max_rank": region.max_rank,
                 "dead_ends": region.dead_ends,
                 "dead_end_states": {"agent": stuck_agent, "environment": int(stuck.sum()) - stuck_agent}},
        "initial_states": rows,
        "winning_fraction": sum(r["winning"] for r in rows) / len(rows) if rows else 0.0,
        "start": game.describe(solution.play.states[0]) if solution.play else None,
        "play": play_steps(solution),
        "play_end": None if solution.play is None else ("dead-end" if solution.play.dead_end else "task"),
    }
    return json.dumps(document, indent=2, ensure_ascii=False) + "\n"


def test_door_game_report_is_the_plain_one():
    solution = gisynth.solve_spec(SPEC)
    assert solution_json(solution) == reference_json(solution)


@st.composite
def games(draw):
    n = draw(st.integers(1, 10))
    turn = draw(st.lists(st.integers(0, 1), min_size=n, max_size=n))
    edges = draw(st.lists(st.tuples(st.integers(0, n - 1), st.integers(0, n - 1)), max_size=25))
    final = draw(st.lists(st.booleans(), min_size=n, max_size=n))
    initial = draw(st.lists(st.integers(0, n - 1), min_size=1, max_size=n, unique=True))
    return game_from_edges(turn, sorted(set(edges)), final, initial=initial)


@settings(max_examples=100, deadline=None)
@given(games())
def test_random_reports_are_the_plain_ones(game):
    region = gisynth.solve_game(game)
    rows = initial_states(game, region)
    won = np.flatnonzero(rows.winning)
    play = fastest_play(game, region, int(rows.states[won[0]])) if len(won) else None
    solution = Solution(SPEC, game, region, rows, play)
    assert solution_json(solution) == reference_json(solution)
    for row in rows:  # as a scan in compile order finds it: the winning start of lowest rank, else the first
        def best(same):
            matches = [r for r in rows if same(r)]
            return min(matches, key=lambda r: (not r.winning, r.rank if r.winning else 0))
        assert rows[rows.find(f"{row.agent},{row.environment},{row.task}")] == best(
            lambda r: (r.agent, r.environment, r.task) == (row.agent, row.environment, row.task))
        assert rows[rows.find(f"{row.agent},{row.environment}")] == best(
            lambda r: (r.agent, r.environment) == (row.agent, row.environment))


def test_a_long_play_is_printed_one_step_a_line():
    from rich.console import Console

    from gisynth.report.solution import show_solution
    from gisynth.report.wording import LONG_PLAY
    from gisynth.spec.load import loads_spec

    corridor = loads_spec("agent: {grid: 'S.....G', initial: [S]}\nenvironment: {states: [x], silent: wait}\n"
                          "task: {reach: [G]}\n")
    console = Console(record=True, width=200)
    show_solution(console, gisynth.solve_spec(corridor))
    lines = console.export_text().splitlines()
    at = lines.index("fastest winning play (11 turns):")
    assert 11 > LONG_PLAY and lines[at + 1:at + 13] == [
        f"  {k:>2}  {step}" for k, step in enumerate(
            ["(S, x, 1, not reached)"] + [s for c in range(1, 6) for s in (f"-E-> (r0c{c}, x, 0, not reached)",
                                                                          f"-wait-> (r0c{c}, x, 1, not reached)")]
            + ["-E-> (G, x, 0, reached)"])]


def test_counts_in_the_report_have_thousands_separators():
    from rich.console import Console

    from gisynth.report.solution import show_solution
    from gisynth.spec.load import loads_spec

    wide = loads_spec("agent: {grid: '" + "." * 39 + "G'}\nenvironment: {states: [" + ", ".join(f"x{i}" for i in range(30))
                      + "], silent: wait}\ntask: {reach: [G]}\n")
    console = Console(record=True, width=200)
    show_solution(console, gisynth.solve_spec(wide))
    assert "winning initial states: 1,200 of 1,200 (100%)" in console.export_text()
