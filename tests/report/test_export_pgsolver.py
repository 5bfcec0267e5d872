"""The PGSolver export, checked by an independent parity game solver written here.

The solver reads only the exported text (not gisynth's arrays) and runs Zielonka's recursive
algorithm for max-parity games, so agreement with ``gisynth solve`` checks the encoding of
reachability (priorities, absorbing F, dead-end sinks) as well as the attractor.
"""

import re
from pathlib import Path

import numpy as np
import pytest
from conftest import DOOR_SPECS
from hypothesis import given, settings
from hypothesis import strategies as st

import gisynth
from gisynth.game.build import game_from_edges
from gisynth.game.compiled import AGENT
from gisynth.report.pgsolver import pgsolver_text
from gisynth.solve.attractor import DEAD_END_RULES

LINE = re.compile(r'^(\d+) (\d+) ([01]) (\d+(?:,\d+)*)(?: "([^"]*)")?;$')


def reference_pgsolver(game, dead_ends="agent-wins"):
    """The encoding written the plain way, one state at a time (the vectorised writer must agree)."""
    def name(text):
        return '"' + text.replace('"', "'").replace("\\", "/").replace("\n", " ").replace("\r", " ").replace("\0", " ") + '"'

    n = game.n_states
    lines = [f"parity {n + 1};"]
    for q in range(n):
        agent = game.turn[q] == AGENT
        succ = list(dict.fromkeys(int(t) for t in game.targets[game.indptr[q]:game.indptr[q + 1]]))
        if game.final[q]:
            priority, succ = 2, [q]
        else:
            priority, succ = 1, succ or [n if agent or dead_ends == "agent-loses" else n + 1]
        lines.append(f"{q} {priority} {0 if agent else 1} {','.join(map(str, succ))} {name(game.label(q))};")
    lines += [f'{n} 1 1 {n} "lose";', f'{n + 1} 2 0 {n + 1} "win";']
    return "\n".join(lines) + "\n"


def parse_pgsolver(text):
    """(priority, owner, successors) per node id, from PGSolver text; strict about the syntax."""
    lines = text.splitlines()
    header = re.fullmatch(r"parity (\d+);", lines[0])
    assert header, lines[0]
    top = int(header.group(1))
    priority, owner, successors = {}, {}, {}
    for line in lines[1:]:
        match = LINE.match(line)
        assert match, line
        v = int(match.group(1))
        assert v not in priority, f"node {v} twice"
        priority[v], owner[v] = int(match.group(2)), int(match.group(3))
        successors[v] = [int(s) for s in match.group(4).split(",")]
    assert sorted(priority) == list(range(top + 1))
    assert all(s in priority for succ in successors.values() for s in succ)
    return priority, owner, successors


def _attract(nodes, target, player, owner, successors):
    """Attr_player(target) inside the subgame ``nodes`` (a trap: every node keeps a successor)."""
    region = set(target)
    changed = True
    while changed:
        changed = False
        for v in nodes - region:
            inside = [s for s in successors[v] if s in nodes]
            if (owner[v] == player and any(s in region for s in inside)) or \
               (owner[v] != player and all(s in region for s in inside)):
                region.add(v)
                changed = True
    return region


def zielonka(nodes, priority, owner, successors):
    """Winning regions (Even, Odd) of the max-parity game on ``nodes``."""
    if not nodes:
        return set(), set()
    top = max(priority[v] for v in nodes)
    player = top % 2
    attracted = _attract(nodes, {v for v in nodes if priority[v] == top}, player, owner, successors)
    won = list(zielonka(nodes - attracted, priority, owner, successors))
    if not won[1 - player]:
        result = [set(), set()]
        result[player] = set(nodes)
        return tuple(result)
    back = _attract(nodes, won[1 - player], 1 - player, owner, successors)
    rest = list(zielonka(nodes - back, priority, owner, successors))
    rest[1 - player] |= back
    return tuple(rest)


def even_region(text):
    priority, owner, successors = parse_pgsolver(text)
    even, odd = zielonka(set(priority), priority, owner, successors)
    assert even | odd == set(priority) and not even & odd
    return even


@pytest.mark.parametrize("name", ["opposite", "adjacent", "general"])
def test_door_games_agree_with_gisynth_solve(name):
    game = gisynth.compile_game(gisynth.load_spec(DOOR_SPECS / f"{name}.yaml"))
    region = gisynth.solve_game(game)
    assert pgsolver_text(game) == reference_pgsolver(game)
    even = even_region(pgsolver_text(game))
    assert sorted(q for q in even if q < game.n_states) == np.flatnonzero(region.winning).tolist()


@st.composite
def games(draw):
    """Random games with dead ends of both players, self-loops and parallel edges."""
    n = draw(st.integers(1, 12))
    turn = draw(st.lists(st.integers(0, 1), min_size=n, max_size=n))
    edges = draw(st.lists(st.tuples(st.integers(0, n - 1), st.integers(0, 2), st.integers(0, n - 1)), max_size=30))
    final = draw(st.lists(st.booleans(), min_size=n, max_size=n))
    return game_from_edges(turn, [(s, t) for s, _, t in sorted(set(edges))], final, initial=list(range(n)))


@settings(max_examples=150, deadline=None)
@given(games(), st.sampled_from(DEAD_END_RULES))
def test_random_games_agree_with_the_attractor(game, dead_ends):
    region = gisynth.solve_game(game, dead_ends=dead_ends)
    text = pgsolver_text(game, dead_ends=dead_ends)
    assert text == reference_pgsolver(game, dead_ends)
    even = even_region(text)
    assert sorted(q for q in even if q < game.n_states) == np.flatnonzero(region.winning).tolist()


def test_encoding_of_targets_and_dead_ends():
    # 0 (agent) -> 1 (environment, dead end) ; 2 (agent, dead end) ; 3 final with a move away.
    game = game_from_edges([1, 0, 1, 0], [(0, 1), (3, 0)], [False, False, False, True])
    priority, owner, successors = parse_pgsolver(pgsolver_text(game))
    assert successors[3] == [3] and priority[3] == 2          # F: absorbing, priority 2
    assert successors[1] == [5] and priority[5] == 2 and successors[5] == [5]  # env dead end: won
    assert successors[2] == [4] and priority[4] == 1 and successors[4] == [4]  # agent dead end: lost
    assert owner[0] == 0 and owner[1] == 1


def test_names_cannot_break_the_line():
    spec = gisynth.load_spec(Path(__file__).parent.parent / "data" / "export" / "evil.yaml")
    text = pgsolver_text(gisynth.compile_game(spec))
    parse_pgsolver(text)  # every line still matches the strict grammar
    assert text == reference_pgsolver(gisynth.compile_game(spec))
    assert "\"(']; evil [, {x|y}, 1, not reached)\";" in text
    assert "\"(new line, {x|y}, 0, reached)\";" in text


OBJECTIVE_SPECS = sorted((Path(__file__).parent.parent.parent / "specs" / "objectives").glob("*.yaml"))


@pytest.mark.parametrize("path", OBJECTIVE_SPECS, ids=lambda p: p.stem)
def test_objective_priorities_agree_with_the_objective_solvers(path):
    from gisynth.solve.objective import solve_objective

    model = gisynth.build_model(gisynth.load_spec(path))
    game = gisynth.compile_game(model)
    condition = model.task.condition()
    even = even_region(pgsolver_text(game, condition))
    assert sorted(q for q in even if q < game.n_states) == np.flatnonzero(solve_objective(game, condition).winning).tolist()
