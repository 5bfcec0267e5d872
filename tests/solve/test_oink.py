"""gisynth's solvers against oink (van Dijk's parity game solver) on exported games: the specs
in specs/ with their objectives, a game of oink's own test set, and random games of each
objective. oink is found through the OINK environment variable; without it these skip
(benchmarks/objectives.py --oink-check runs 1,000 random games per objective)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from conftest import DATA, ROOT
from pgsolver_games import game_of_pgsolver, oink, oink_even_region
from test_objective import acceptance_of, own_task_states

import gisynth
from gisynth.automata.acceptance import Acceptance
from gisynth.game.build import game_from_edges
from gisynth.report.pgsolver import pgsolver_text
from gisynth.solve.gr1_counter import gr1_parity
from gisynth.solve.objective import solve_objective

OINK = oink()
needs_oink = pytest.mark.skipif(OINK is None, reason="oink not found: set OINK to its binary "
                                "(bash /work/shared/tools/oink/build.sh | tail -1)")
SPECS = sorted(p for p in ROOT.glob("specs/**/*.yaml") if p.parent.name != "sweeps")  # sweeps/ holds plans


def test_vb004_from_oinks_test_games_has_its_known_regions():
    # tests/vb004 of oink (Apache-2.0): Even wins nodes 0, 3, 4 and Odd wins 1, 2, as oink
    # --zlk reports ("won by even: 0/0 3/5 4/6"); node 4 keeps its priority-6 self-loop, node 1
    # can only reach Even's region through node 2, which Odd owns and sends back to 1.
    game, acceptance = game_of_pgsolver((DATA / "parity" / "vb004.pg").read_text())
    for backend in ("numpy", "numba"):
        outcome = solve_objective(game, acceptance, backend=backend)
        assert np.flatnonzero(outcome.winning).tolist() == [0, 3, 4]


@needs_oink
@pytest.mark.parametrize("path", SPECS, ids=lambda p: f"{p.parent.name}/{p.stem}")
def test_specs_agree_with_oink(path, tmp_path):
    model = gisynth.build_model(gisynth.load_spec(path))
    game = gisynth.compile_game(model)
    condition = model.task.condition()
    ours = solve_objective(game, condition).winning
    if condition is not None and condition.kind == "gr1":
        # No parity condition on the game's own states: oink solves the parity game of the
        # counter product (solve.gr1_counter), whose every copy of q is won exactly when q is.
        memory, priority = gr1_parity(game, condition)
        product = own_task_states(memory.game)
        acceptance = Acceptance("parity", np.zeros(product.n_states, bool), priority)
        even = set(oink_even_region(OINK, pgsolver_text(product, acceptance, names=False), tmp_path))
        copies = np.arange(product.n_states).reshape(game.n_states, memory.size)
        assert [all(int(p) in even for p in row) for row in copies] == ours.tolist()
        assert [any(int(p) in even for p in row) for row in copies] == ours.tolist()
        return
    even = oink_even_region(OINK, pgsolver_text(game, condition, names=False), tmp_path)
    assert sorted(q for q in even if q < game.n_states) == np.flatnonzero(ours).tolist()


@needs_oink
@pytest.mark.parametrize("kind", ["safety", "buchi", "cobuchi", "parity"])
def test_random_games_agree_with_oink(kind, tmp_path):
    rng = np.random.default_rng(12)
    for _ in range(40):
        n = int(rng.integers(2, 40))
        edges = [(int(rng.integers(n)), int(rng.integers(n))) for _ in range(int(rng.integers(n, 3 * n)))]
        game = own_task_states(game_from_edges(rng.integers(0, 2, n), edges, [False] * n))
        acceptance = acceptance_of(kind, rng.integers(0, 6, n))
        even = oink_even_region(OINK, pgsolver_text(game, acceptance, names=False), tmp_path)
        ours = solve_objective(game, acceptance).winning
        assert sorted(q for q in even if q < n) == np.flatnonzero(ours).tolist()


@needs_oink
def test_oink_reads_our_vb004_round_trip(tmp_path):
    game, acceptance = game_of_pgsolver((DATA / "parity" / "vb004.pg").read_text())
    even = oink_even_region(OINK, pgsolver_text(game, acceptance), tmp_path)
    assert sorted(q for q in even if q < game.n_states) == [0, 3, 4]


def test_oink_helper_says_plainly_when_absent(monkeypatch):
    monkeypatch.setenv("OINK", str(Path("/nonexistent/oink")))
    assert oink() is None
