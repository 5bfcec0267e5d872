"""``by_dead_end`` marks exactly the starts won under the spec's rule and lost under
``dead_ends: agent-loses``, for every objective (issue 29, item 2), against the plain reference
solvers; and the reported play does not rest on a dead end when some winning play does not."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from objective_reference import buchi_reference, cobuchi_reference, parity_reference, safety_reference
from random_specs import random_specs, hoa_folder  # noqa: F401 (a fixture)

import gisynth
from gisynth.families import to_spec
from gisynth.game.compiled import Game
from gisynth.solve.objective import on_states
from gisynth.solve.reference import fixed_point_attractor

REFERENCES = {"safety": safety_reference, "buchi": buchi_reference, "cobuchi": cobuchi_reference,
              "parity": parity_reference}


def reference_winning(game: Game, acceptance, stuck_wins: bool) -> np.ndarray:
    """The plain fixed point of ``acceptance`` on ``game`` under either dead-end rule."""
    if acceptance.kind == "reach":
        return fixed_point_attractor(game, dead_ends="agent-wins" if stuck_wins else "agent-loses").winning
    values = acceptance.priority if acceptance.kind == "parity" else acceptance.marks
    return REFERENCES[acceptance.kind](game, on_states(game, values), stuck_wins=stuck_wins)


@settings(max_examples=80, deadline=None)
@given(data=st.data())
def test_by_dead_end_is_won_under_the_rule_and_lost_under_agent_loses(hoa_folder, data):
    spec, form, _ = data.draw(random_specs(hoa_folder, avoiding=data.draw(st.booleans())))
    spec["task"]["dead_ends"] = "agent-wins"
    model = gisynth.build_model(to_spec(spec))
    solution = gisynth.solve_spec(model)
    game, acceptance = solution.game, model.task.condition()
    strict = reference_winning(game, acceptance, stuck_wins=False)[game.initial]
    expected = reference_winning(game, acceptance, stuck_wins=True)[game.initial] & ~strict
    marks = solution.initial_states.by_dead_end
    assert marks.tolist() == expected.tolist(), (form, acceptance.kind)
    assert [row.by_dead_end for row in solution.initial_states] == expected.tolist()
    play = solution.play
    if play is not None and (play.dead_end if solution.outcome is None else solution.cycle_start is None):
        assert not strict.any(), (form, "the play rests on a dead end, but a play that does not exists")


KEEPER = """
agent:
  states: [1, 2, 3]
  transitions: [[1, wait, 1], [1, go, 2], [1, hide, 3], [3, back, 1]]
  blocks: {3: [r]}
environment:
  states: [x]
  transitions: [{from: x, action: m, to: x, uses: [r]}]
  silent: null
task:
  avoid: [2]
"""


def test_a_start_kept_safe_forever_is_not_won_by_a_dead_end():
    # Hiding in 3 leaves the environment stuck, but waiting in 1 is safe forever without that.
    solution = gisynth.solve_spec(gisynth.loads_spec(KEEPER))
    rows = {row.agent: (row.winning, row.by_dead_end) for row in solution.initial_states}
    assert rows == {"1": (True, False), "2": (False, False), "3": (True, False)}
    assert solution.cycle_start is not None  # the lasso waits in 1; it does not hide in 3
