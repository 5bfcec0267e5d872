"""Parametric players: states are valuations, guarded moves are built vectorised, every bad
expression is one located error, and a parametric game equals its listed-states form."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

from gisynth import build_model, loads_spec, solve_spec
from gisynth.cli import app
from gisynth.errors import SpecError

WALK = """\
constants: {N: 3}
agent:
  vars: {x: 0..N-1, lit: bool}
  initial: {x: 0, lit: false}
  moves:
    up: {when: "x < N - 1", then: {x: "x + 1"}}
    flip: {then: {lit: "not lit"}}
environment:
  vars: {o: 0..N-1}
  initial: "o == N - 1"
  moves:
    left: {when: "o > 0", then: {o: "o - 1"}}
  blocked_when: "o == x"
task: {reach: "x == N - 1 and lit"}
"""


def load(text: str):
    spec = loads_spec(text, "p.yaml")
    return spec, build_model(spec)


def test_states_are_valuations_named_by_their_values():
    _, model = load(WALK)
    agent = model.agent
    assert agent.states == ("x=0,lit=false", "x=0,lit=true", "x=1,lit=false", "x=1,lit=true", "x=2,lit=false", "x=2,lit=true")
    assert agent.actions == ("up", "flip")
    assert agent.next[0].tolist() == [2, 1] and agent.next[4].tolist() == [-1, 5]
    assert agent.initial.tolist() == [0]
    assert model.environment.initial.tolist() == [2]
    assert model.environment.actions == ("left", "epsilon")


def test_where_removes_valuations_and_moves_into_them():
    text = WALK.replace("  initial: {x: 0, lit: false}\n", "  initial: {x: 0, lit: false}\n  where: \"x != 1 or lit\"\n")
    _, model = load(text)
    assert "x=1,lit=false" not in model.agent.states
    up = model.agent.actions.index("up")
    assert model.agent.next[model.agent.states.index("x=0,lit=false"), up] == -1
    assert model.agent.states[model.agent.next[model.agent.states.index("x=0,lit=true"), up]] == "x=1,lit=true"


def test_blocked_when_reads_the_entered_state_and_the_other_players_state():
    _, model = load(WALK)
    agent, env = model.agent, model.environment
    q = np.array([agent.states.index("x=1,lit=false")] * 2)
    p = np.array([env.states.index("o=2"), env.states.index("o=1")])
    assert model.interaction.agent_blocked(q, p, agent.actions.index("up")).tolist() == [False, False]
    # the environment's move left from o=2 enters o=1, where the agent is: blocked
    blocked = model.interaction.environment_blocked(q, p, env.actions.index("left"))
    assert blocked.tolist() == [True, False]


def test_reach_condition_is_solved():
    solution = solve_spec(loads_spec(WALK, "p.yaml"))
    assert [s.winning for s in solution.initial_states] == [True]


@pytest.mark.parametrize("old, new, pattern", [
    ('"x < N - 1"', '"x < M - 1"', r"p.yaml:6:21: agent.moves.up.when: unknown variable 'M'"),
    ('"x < N - 1"', '"x + lit"', r"p.yaml:6:21: agent.moves.up.when: '\+' needs an integer, got a boolean"),
    ('"x < N - 1"', '"x + 1"', r"p.yaml:6:17: agent.moves.up.when: expected a boolean expression, got an integer"),
    ('{x: "x + 1"}', '{x: "x + 2"}', r"p.yaml:6:39: agent.moves.up.then.x: move 'up' from x=1,lit=false sets x to 3, outside its domain 0..2"),
    ('{x: "x + 1"}', '{x: "x + 1 / (x - 1)"}', r"p.yaml:6:49: agent.moves.up.then.x: division by zero at x=1,lit=false"),
    ('"o == x"', '"o == z"', r"p.yaml:13:23: environment.blocked_when: unknown variable 'z'"),
    ('"x < N - 1"', '"x < N - 1 and o > 0"', r"unknown variable 'o' \(a guard reads agent variables only; interaction is blocked_when\)"),
    ("0..N-1, lit", "0..N-, lit", r"p.yaml:3:18: agent.vars.x: the expression ends too early"),
    ('"x == N - 1 and lit"', '"x == N - 1 and o"', r"p.yaml:14:31: task.reach: unknown variable 'o'"),
    ("{x: 0, lit: false}", "{x: 5, lit: false}", r"agent.initial.x: x = 5 is outside its domain 0..2"),
    ('"o == N - 1"', '"o == 7"', r"environment.initial: no initial state"),
    ("  vars: {o: 0..N-1}", "  vars: {x: 0..N-1}", r"variable 'x' belongs to both players"),
    ("  vars: {o: 0..N-1}", "  vars: {N: 0..2}", r"environment.vars.N: variable 'N' has the name of a constant"),
    ("  vars: {o: 0..N-1}", "  vars: {or: 0..2}", r"variable name 'or' is not a name expressions can use"),
    ("{then: {lit: \"not lit\"}}", "{then: {of: \"not lit\"}}", r"move 'flip' sets unknown variable 'of'"),
])
def test_bad_expressions_are_one_located_error(old, new, pattern):
    assert old in WALK
    with pytest.raises(SpecError, match=pattern):
        load(WALK.replace(old, new))


def test_forms_do_not_mix():
    with pytest.raises(SpecError, match="a parametric player \\(vars\\) has no 'states'"):
        load(WALK.replace("  vars: {o: 0..N-1}", "  vars: {o: 0..N-1}\n  states: [a]"))
    with pytest.raises(SpecError, match="the silent action 'epsilon' is a self-loop everywhere already"):
        load(WALK.replace("    left:", "    epsilon:"))
    with pytest.raises(SpecError, match="'where' is for a parametric player"):
        load("agent: {states: [a], where: 'true', transitions: [[a, go, a]]}\nenvironment: {states: [b]}\ntask: {reach: [a]}\n")
    with pytest.raises(SpecError, match="a task written as a condition needs a parametric agent"):
        load("agent: {states: [a], transitions: [[a, go, a]]}\nenvironment: {states: [b]}\ntask: {reach: 'x > 1'}\n")


def test_a_bad_expression_exits_2_with_one_line(tmp_path):
    path = tmp_path / "p.yaml"
    path.write_text(WALK.replace('{x: "x + 1"}', '{x: "x + 2"}'))
    for command in (["solve", str(path)], ["export", "json", str(path), "-o", str(tmp_path / "g.json")]):
        result = CliRunner().invoke(app, command)
        assert result.exit_code == 2, result.output
        assert "outside its domain 0..2" in result.output and "Traceback" not in result.output
        assert len(result.output.strip().splitlines()) == 1
    assert not (tmp_path / "g.json").exists()


# Parametric and listed-states forms of one random game: an agent and an obstacle lit a small
# grid with random walls, random extra guards lit the agent's moves, and a random interaction.
STEPS = {"N": (-1, 0), "S": (1, 0), "E": (0, 1), "W": (0, -1)}
GUARDS = {  # text, meaning (r, c)
    "none": ("true", lambda r, c: True),
    "even": ("(r + c) % 2 == 0", lambda r, c: (r + c) % 2 == 0),
    "top": ("r < 2", lambda r, c: r < 2),
    "not-corner": ("not (r == 0 and c == 0)", lambda r, c: not (r == 0 and c == 0)),
}
BLOCKS = {  # the agent's move, entering (r, c), is blocked by the obstacle at (i, j) when:
    "same-cell": ("r == i and c == j", lambda r, c, i, j: r == i and c == j),
    "same-row": ("r == i", lambda r, c, i, j: r == i),
    "near": ("(r - i) * (r - i) + (c - j) * (c - j) <= 1", lambda r, c, i, j: (r - i) ** 2 + (c - j) ** 2 <= 1),
}


def _parametric(rows, cols, walls, guards, block, goal):
    free = " and ".join(f"not (r == {r} and c == {c})" for r, c in sorted(walls)) or "true"
    obstacle_free = free.replace("r ==", "i ==").replace("c ==", "j ==")
    moves = {"N": ("r > 0", "r", "r - 1"), "S": (f"r < {rows - 1}", "r", "r + 1"),
             "E": (f"c < {cols - 1}", "c", "c + 1"), "W": ("c > 0", "c", "c - 1")}
    lines = ["agent:", f"  vars: {{r: 0..{rows - 1}, c: 0..{cols - 1}}}", f"  where: \"{free}\"", "  moves:"]
    for name, (bound, var, update) in moves.items():
        lines.append(f"    {name}: {{when: \"{bound} and ({GUARDS[guards[name]][0]})\", then: {{{var}: \"{update}\"}}}}")
    lines += [f"  blocked_when: \"{BLOCKS[block][0]}\"", "environment:", f"  vars: {{i: 0..{rows - 1}, j: 0..{cols - 1}}}",
              f"  where: \"{obstacle_free}\"", "  moves:"]
    for name, (bound, var, update) in moves.items():
        o = {"r": "i", "c": "j"}
        lines.append(f"    o{name}: {{when: \"{bound.replace(var, o[var])}\", then: {{{o[var]}: \"{update.replace(var, o[var])}\"}}}}")
    lines += ["  blocked_when: \"i == r and j == c\"", f"task: {{reach: \"r == {goal[0]} and c == {goal[1]}\"}}"]
    return "\n".join(lines) + "\n"


def _listed(rows, cols, walls, guards, block, goal):
    cells = [(r, c) for r in range(rows) for c in range(cols) if (r, c) not in walls]
    name = {rc: f"r={rc[0]},c={rc[1]}" for rc in cells}
    oname = {rc: f"i={rc[0]},j={rc[1]}" for rc in cells}
    agent_moves, env_moves, agent_blocked, env_blocked = [], [], [], []
    for (r, c) in cells:
        for step, (dr, dc) in STEPS.items():
            target = (r + dr, c + dc)
            if target in name and GUARDS[guards[step]][1](r, c):
                agent_moves.append([name[(r, c)], step, name[target]])
            if target in name:
                env_moves.append([oname[(r, c)], "o" + step, oname[target]])
    for (r, c) in cells:
        for (i, j) in cells:
            agent = [s for s, (dr, dc) in STEPS.items() if (r + dr, c + dc) in name and GUARDS[guards[s]][1](r, c)
                     and BLOCKS[block][1](r + dr, c + dc, i, j)]
            if agent:
                agent_blocked.append({"agent": name[(r, c)], "environment": oname[(i, j)], "actions": agent})
            env = ["o" + s for s, (dr, dc) in STEPS.items() if (i + dr, j + dc) == (r, c)]
            if env:
                env_blocked.append({"agent": name[(r, c)], "environment": oname[(i, j)], "actions": env})
    return {"agent": {"states": [name[x] for x in cells], "transitions": agent_moves},
            "environment": {"states": [oname[x] for x in cells], "transitions": env_moves},
            "interaction": {"resources": False, "agent_blocked": agent_blocked, "environment_blocked": env_blocked},
            "task": {"reach": [name[goal]]}}


@settings(max_examples=25, deadline=None)
@given(st.integers(2, 4), st.integers(2, 4), st.data())
def test_parametric_and_listed_forms_win_the_same_initial_states(rows, cols, data):
    from gisynth.families import to_spec

    cells = [(r, c) for r in range(rows) for c in range(cols)]
    walls = set(data.draw(st.lists(st.sampled_from(cells), max_size=len(cells) // 3)))
    free = [x for x in cells if x not in walls]
    if len(free) < 2:
        return
    goal = data.draw(st.sampled_from(free))
    guards = {s: data.draw(st.sampled_from(sorted(GUARDS))) for s in STEPS}
    block = data.draw(st.sampled_from(sorted(BLOCKS)))
    parametric = solve_spec(loads_spec(_parametric(rows, cols, walls, guards, block, goal), "p.yaml"))
    listed = solve_spec(to_spec(_listed(rows, cols, walls, guards, block, goal)))
    verdict = lambda solution: {(s.agent, s.environment): s.winning for s in solution.initial_states}  # noqa: E731
    got = {(a, e.replace("i=", "r=").replace("j=", "c=")): w for (a, e), w in verdict(parametric).items()}
    want = {(a, e.replace("i=", "r=").replace("j=", "c=")): w for (a, e), w in verdict(listed).items()}
    assert got == want
    assert parametric.game.n_states == listed.game.n_states


def test_check_sums_up_unreachable_valuations(tmp_path):
    from gisynth.check.checks import check_spec

    path = tmp_path / "p.yaml"
    path.write_text(WALK.replace('initial: "o == N - 1"', 'initial: "o == 0"'))
    unreachable = [f for f in check_spec(path).findings if "not reachable" in f.message]
    assert [(f.message, f.location.path) for f in unreachable] == [
        ("2 of 3 states (valuations) are not reachable from the initial states, e.g. o=1", "environment.vars")]


@pytest.mark.parametrize("old, new, message", [
    ('"x < N - 1"', '"x < M - 1"', "unknown variable 'M'"),
    ('"x < N - 1"', '"x + lit"', "'+' needs an integer, got a boolean"),
    ('"x < N - 1"', '"x + 1"', "expected a boolean expression, got an integer"),
    ('{x: "x + 1"}', '{x: "x + 1 / (x - 1)"}', "division by zero at x=1,lit=false"),
])
def test_every_kind_of_bad_expression_exits_2_with_one_line(tmp_path, old, new, message):
    path = tmp_path / "p.yaml"
    path.write_text(WALK.replace(old, new))
    for command in (["solve", str(path)], ["check", str(path)]):
        result = CliRunner().invoke(app, command)
        assert result.exit_code == 2 if command[0] == "solve" else result.exit_code != 0, result.output
        lines = result.output.strip().splitlines()
        assert len(lines) == 1 and message in lines[0] and f"{path}:6:" in lines[0], result.output


def test_from_names_a_start_by_its_values_and_json_is_stable(tmp_path):
    path = tmp_path / "p.yaml"
    path.write_text(WALK)
    outputs = []
    for _ in range(2):
        result = CliRunner().invoke(app, ["solve", str(path), "--from", "x=0,lit=false,o=2", "--json", "-"])
        assert result.exit_code == 0, result.output
        outputs.append(result.output)
    assert outputs[0] == outputs[1] and '"agent": "x=0,lit=false"' in outputs[0]


def test_learn_on_a_parametric_adversary_is_one_located_line(tmp_path):
    path = tmp_path / "p.yaml"
    path.write_text(WALK + "adversary: {class: sl, k: 2}\n")
    result = CliRunner().invoke(app, ["learn", str(path), "--games", "2"])
    assert "Traceback" not in result.output and result.exit_code in (0, 2), result.output
    if result.exit_code == 2:
        assert len(result.output.strip().splitlines()) == 1


def test_check_warns_about_a_move_no_state_enables(tmp_path):
    from gisynth.check.checks import check_spec

    path = tmp_path / "p.yaml"
    path.write_text(WALK.replace('left: {when: "o > 0"', 'left: {when: "o > N"'))
    warnings = [(f.message, f.location.path) for f in check_spec(path).findings if "enabled at no state" in f.message]
    assert warnings == [("move 'left' is enabled at no state", "environment.moves.left")]


def test_a_parametric_player_past_the_table_limit_is_refused_before_its_table(monkeypatch):
    # As for a listed player (issue 29, item 7): four obstacles on an 8 x 8 grid made a table of
    # 16.7 million states x 17 moves and a numpy memory error; here the limit is made small.
    from gisynth import limits
    monkeypatch.setattr(limits, "MAX_PLAYER_CELLS", 3 * 2 * 2 - 1)
    with pytest.raises(SpecError, match=r"t.yaml:3:9: agent.vars: 6 states x 2 actions is over the limit of 11 "
                                        r"table cells \(shrink the domains"):
        build_model(loads_spec(WALK, "t.yaml"))
