"""Each spec in tests/data/check/ holds one idea; its findings are pinned line for line.

The lines are what ``gisynth check`` prints from that folder (``file:line:col: level: message``),
and the exit code what it returns for that spec alone (docs/check.md).
"""

from pathlib import Path

import pytest
from conftest import DOOR_SPECS

from gisynth.check import (
    ERROR,
    INFO,
    WARNING,
    check_spec,
    check_specs,
    exit_code,
    text_line,
)

CHECK = Path(__file__).parent.parent / "data" / "check"

EXPECTED = [
    ('adjacency_with_blocks', 0, [
        "adjacency_with_blocks.yaml:4:14: warning: agent.adjacency: the agent's adjacency moves use no resource, so the environment's 'blocks' cannot block them (write the moves to block as transitions with 'uses' (or links), or list them in interaction.agent_blocked)",
        "adjacency_with_blocks.yaml:7:15: warning: environment.blocks.x: environment states block '2', which no agent move uses: it blocks nothing (add each to the 'uses' of the agent moves it should block, or remove it)",
        'adjacency_with_blocks.yaml:13:27: info: adversary.k: declared SL_1 fits and is the smallest k',
        'adjacency_with_blocks.yaml:13:12: info: adversary: gisynth learn can run (A2^(0): 2 states, G^(0): 10 states)',
        'adjacency_with_blocks.yaml:12:3: info: task: 4 of 4 initial states are winning',
    ]),
    ('bad_hoa', 1, [
        "bad_hoa.hoa:10:1: error: HOA: nondeterministic: state 0 reads agent state '2' into both 1 (line 9) and 0 (give a deterministic automaton, e.g. from ltl2tgba -D or autfilt -D)",
    ]),
    ('blocks_unused', 0, [
        "blocks_unused.yaml:10:26: warning: environment.blocks.y: environment states block 'key', which no agent move uses: it blocks nothing (add each to the 'uses' of the agent moves it should block, or remove it)",
        'blocks_unused.yaml:16:27: info: adversary.k: declared SL_1 fits and is the smallest k',
        'blocks_unused.yaml:16:12: info: adversary: gisynth learn can run (A2^(0): 2 states, G^(0): 11 states)',
        'blocks_unused.yaml:15:3: info: task: 3 of 4 initial states are winning',
    ]),
    ('broken_yaml', 2, [
        "broken_yaml.yaml:5:12: error: YAML syntax error: expected ',' or ']', but got ':'",
    ]),
    ('clean', 0, [
        'clean.yaml:12:27: info: adversary.k: declared SL_1 fits and is the smallest k',
        'clean.yaml:12:12: info: adversary: gisynth learn can run (A2^(0): 2 states, G^(0): 10 states)',
        'clean.yaml:11:3: info: task: 4 of 4 initial states are winning',
    ]),
    ('dead_ends', 0, [
        'dead_ends.yaml:13:27: info: adversary.k: declared SL_2 fits; the smallest k is 1 (a smaller k needs fewer observations)',
        'dead_ends.yaml:10:11: info: environment.silent: gisynth learn --adversary static and --no-learning blind cannot run: the environment has no silent action',
        'dead_ends.yaml:13:12: info: adversary: gisynth learn can run (A2^(0): 2 states, G^(0): 12 states)',
        'dead_ends.yaml:6:15: warning: environment.states[1]: 2 reachable game states leave the environment without a move, e.g. (1, b, 0, not reached); task.dead_ends: agent-wins: the agent wins there (set task.dead_ends: agent-loses if the task must be done, or give the environment a move there)',
        "dead_ends.yaml:3:18: warning: agent.states[2]: 2 reachable game states leave the agent without a move, e.g. (3, a, 1, reached): the agent loses there (give the agent a move from state '3')",
        'dead_ends.yaml:12:3: info: task: 2 of 3 initial states are winning',
    ]),
    ('grid_beside_listed', 0, [
        "grid_beside_listed.yaml:9:15: warning: environment.blocks.x: environment states block 'key', which no agent move uses: it blocks nothing (the agent's moves are its map's, each using the cell r{row}c{col} it enters: block those, or remove it)",
        "grid_beside_listed.yaml:11:42: warning: environment.transitions[0].uses[0]: environment moves use 'r0c7', which no agent state blocks: those moves are never blocked by them (the agent's states are its map's cells, each blocking its own r{row}c{col}: use those, or remove it from 'uses')",
        "grid_beside_listed.yaml:3:1: info: no adversary class declared; the environment's language is SL_2 (adversary: {class: sl, k: 2} would fit)",
        "grid_beside_listed.yaml:3:1: info: gisynth learn cannot run: the spec has no 'adversary' section (declare the class the agent assumes, or pass --class and --k)",
        'grid_beside_listed.yaml:14:3: info: task: 2 of 2 initial states are winning',
    ]),
    ('grid_players', 0, [  # no finding on the fields the maps expand into
        "grid_players.yaml:3:1: info: no adversary class declared; the environment's language is not Strictly Local (adversary: {class: sl, k: 2, reads: states} would fit, over the cells it enters)",
        "grid_players.yaml:3:1: info: gisynth learn cannot run: the spec has no 'adversary' section (declare the class the agent assumes, or pass --class and --k)",
        'grid_players.yaml:24:3: info: task: the initial state is winning',
    ]),
    ('k_larger_than_needed', 0, [
        'k_larger_than_needed.yaml:11:27: info: adversary.k: declared SL_3 fits; the smallest k is 1 (a smaller k needs fewer observations)',
        'k_larger_than_needed.yaml:11:12: info: adversary: gisynth learn can run (A2^(0): 4 states, G^(0): 18 states)',
        'k_larger_than_needed.yaml:10:3: info: task: 4 of 4 initial states are winning',
    ]),
    ('no_adversary', 0, [
        "no_adversary.yaml:3:1: info: no adversary class declared; the environment's language is SL_2 (adversary: {class: sl, k: 2} would fit)",
        "no_adversary.yaml:3:1: info: gisynth learn cannot run: the spec has no 'adversary' section (declare the class the agent assumes, or pass --class and --k)",
        'no_adversary.yaml:10:3: info: task: 4 of 4 initial states are winning',
    ]),
    ('no_winning_start', 0, [
        'no_winning_start.yaml:13:27: info: adversary.k: declared SL_1 fits and is the smallest k',
        'no_winning_start.yaml:13:12: info: adversary: gisynth learn can run (A2^(0): 1 states, G^(0): 1 states)',
        "no_winning_start.yaml:4:12: warning: agent.states[0]: 1 reachable game state leaves the agent without a move, e.g. (1, x, 1, not reached): the agent loses there (give the agent a move from state '1')",
        'no_winning_start.yaml:12:3: warning: task: no initial state is winning: the agent cannot force the task from its initial state',
    ]),
    ('nondeterministic', 1, [
        "nondeterministic.yaml:5:29: error: agent.transitions[1]: nondeterministic: 1 --go--> goes to both '2' and '1' (first defined at nondeterministic.yaml:5:17: agent.transitions[0])",
    ]),
    ('outside_alphabet', 1, [
        'outside_alphabet.yaml:11:40: error: adversary.alphabet: the environment takes actions outside the declared alphabet: b',
        'outside_alphabet.yaml:11:40: error: adversary.alphabet: gisynth learn cannot run: the environment takes actions outside the declared alphabet: b',
        'outside_alphabet.yaml:10:3: info: task: 4 of 4 initial states are winning',
    ]),
    ('physical_structure', 0, [
        'physical_structure.yaml:13:27: info: adversary.k: declared SL_2 fits; the smallest k is 1 (a smaller k needs fewer observations)',
        'physical_structure.yaml:13:12: info: adversary: gisynth learn can run (A2^(0): 3 states, G^(0): 13 states)',
        'physical_structure.yaml:12:3: info: task: 2 of 2 initial states are winning',
    ]),
    ('repeated_target', 0, [
        "repeated_target.yaml:9:14: warning: task.reach[1]: agent state '2' is listed twice: the targets are a set (remove the repeat)",
        'repeated_target.yaml:10:27: info: adversary.k: declared SL_1 fits and is the smallest k',
        'repeated_target.yaml:10:12: info: adversary: gisynth learn can run (A2^(0): 2 states, G^(0): 10 states)',
        'repeated_target.yaml:9:3: info: task: 4 of 4 initial states are winning',
    ]),
    ('resources_off', 0, [
        "resources_off.yaml:12:14: warning: interaction.resources: interaction.resources is false, so no 'blocks' or 'uses' (links included) blocks any move (remove them, or set resources: true)",
        'resources_off.yaml:15:27: info: adversary.k: declared SL_2 fits; the smallest k is 1 (a smaller k needs fewer observations)',
        'resources_off.yaml:15:12: info: adversary: gisynth learn can run (A2^(0): 2 states, G^(0): 10 states)',
        'resources_off.yaml:14:3: info: task: 4 of 4 initial states are winning',
    ]),
    ('shared_start', 0, [
        "shared_start.yaml:2:1: info: no adversary class declared; the environment's language is SL_2 (adversary: {class: sl, k: 2} would fit)",
        "shared_start.yaml:2:1: info: gisynth learn cannot run: the spec has no 'adversary' section (declare the class the agent assumes, or pass --class and --k)",
        "shared_start.yaml:4:3: warning: agent.states[0]: 2 reachable game states leave the agent without a move, e.g. (A, r0c1, 1, not reached): the agent loses there (give the agent a move from state 'A')",
        "shared_start.yaml:7:9: warning: environment.grid: 1 of 2 initial states puts both players on one cell, e.g. agent A, environment A: the collision rule keeps them from entering each other's cell, not from starting on one (list in environment.initial the cells it may start on, without the agent's)",
        'shared_start.yaml:10:3: info: task: 1 of 2 initial states is winning',
    ]),
    ('sp_class', 0, [
        'sp_class.yaml:12:27: info: adversary.k: declared SP_2 fits; the smallest k is 1 (a smaller k needs fewer observations)',
        'sp_class.yaml:12:12: info: adversary: gisynth learn can run (A2^(0): 4 states, G^(0): 18 states)',
        'sp_class.yaml:11:3: info: task: 4 of 4 initial states are winning',
    ]),
    ('task_never_done', 0, [
        "task_never_done.yaml:10:21: warning: task.fsa.states[1]: task state 'done' is not reachable from the task's initial states",
        'task_never_done.yaml:12:12: warning: task.fsa.final: no final task state is reachable: the task can never be done',
        'task_never_done.yaml:16:27: info: adversary.k: declared SL_1 fits and is the smallest k',
        'task_never_done.yaml:16:12: info: adversary: gisynth learn can run (A2^(0): 1 states, G^(0): 4 states)',
        'task_never_done.yaml:9:3: warning: task: no initial state is winning: the agent cannot force the task from any of its 2 initial states',
    ]),
    ('unknown_field', 1, [
        "unknown_field.yaml:5:11: error: agent.intial: unknown field 'intial' (did you mean 'initial', 'silent'?)",
    ]),
    ('unknown_state', 1, [
        "unknown_state.yaml:5:17: error: agent.transitions[0].to: unknown state '3' (known: 1, 2)",
    ]),
    ('unreachable_agent_state', 0, [
        "unreachable_agent_state.yaml:4:18: warning: agent.states[2]: state '3' is not reachable from the initial states (remove it or add a move into it)",
        'unreachable_agent_state.yaml:11:27: info: adversary.k: declared SL_1 fits and is the smallest k',
        'unreachable_agent_state.yaml:11:12: info: adversary: gisynth learn can run (A2^(0): 1 states, G^(0): 5 states)',
        'unreachable_agent_state.yaml:10:3: info: task: the initial state is winning',
    ]),
    ('unreachable_environment_state', 0, [
        "unreachable_environment_state.yaml:7:18: warning: environment.states[2]: state 'z' is not reachable from the initial states (remove it or add a move into it)",
        'unreachable_environment_state.yaml:12:27: info: adversary.k: declared SL_1 fits and is the smallest k',
        'unreachable_environment_state.yaml:12:12: info: adversary: gisynth learn can run (A2^(0): 2 states, G^(0): 9 states)',
        'unreachable_environment_state.yaml:11:3: info: task: 2 of 2 initial states are winning',
    ]),
    ('unreachable_task_state', 0, [
        "unreachable_task_state.yaml:10:27: warning: task.fsa.states[2]: task state 'lost' is not reachable from the task's initial states",
        'unreachable_task_state.yaml:16:27: info: adversary.k: declared SL_1 fits and is the smallest k',
        'unreachable_task_state.yaml:16:12: info: adversary: gisynth learn can run (A2^(0): 1 states, G^(0): 7 states)',
        'unreachable_task_state.yaml:9:3: info: task: 2 of 2 initial states are winning',
    ]),
    ('uses_unblocked', 0, [
        "uses_unblocked.yaml:5:49: warning: agent.transitions[0].uses[1]: agent moves use 'window', which no environment state blocks: those moves are never blocked by them (add each to the environment's 'blocks', or remove it from 'uses')",
        'uses_unblocked.yaml:16:27: info: adversary.k: declared SL_1 fits and is the smallest k',
        'uses_unblocked.yaml:16:12: info: adversary: gisynth learn can run (A2^(0): 2 states, G^(0): 11 states)',
        'uses_unblocked.yaml:15:3: info: task: 3 of 4 initial states are winning',
    ]),
]


def test_every_spec_in_the_folder_is_pinned():
    assert sorted(p.stem for p in CHECK.glob("*.yaml")) == sorted(name for name, _, _ in EXPECTED)


@pytest.mark.parametrize("name, code, lines", EXPECTED, ids=[case[0] for case in EXPECTED])
def test_findings_line_for_line(monkeypatch, name, code, lines):
    monkeypatch.chdir(CHECK)
    result = check_spec(f"{name}.yaml")
    assert [text_line(f) for f in result.findings] == lines
    assert exit_code(result.findings, not result.readable) == code


def test_door_specs_are_clean_and_opposite_is_winnable():
    results = check_specs(sorted(DOOR_SPECS.glob("*.yaml")))
    findings = [f for r in results for f in r.findings]
    assert exit_code(findings, False) == 0
    assert {f.level for f in findings} <= {INFO, WARNING}
    winnable = {r.file.stem: not any(f.level == WARNING for f in r.findings) for r in results}
    assert winnable == {"adjacent": False, "general": False, "opposite": True}  # as in the paper


def test_levels_order_and_exit_codes():
    result = check_spec(CHECK / "outside_alphabet.yaml")
    error, _, info = result.findings
    assert error.level == ERROR and error.at_least(WARNING) and not info.at_least(WARNING)
    assert exit_code([info], unreadable=False) == 0 and exit_code([error], unreadable=False) == 1
    assert exit_code([], unreadable=True) == 2


def test_the_sl_decision_is_bounded_and_says_when_it_does_not_decide(monkeypatch):
    """The exact SL test of an environment with no adversary class is quadratic in the language's
    DFA: past its budget check says it did not decide (TuLiP's N = 40 obstacle once took 24 GiB
    here)."""
    from gisynth.check import learnability

    spec = CHECK / "no_adversary.yaml"
    decided = [f.message for f in check_spec(spec).findings]
    assert "no adversary class declared; the environment's language is SL_2" in decided
    monkeypatch.setattr(learnability, "SL_DECISION_MAX_STATES", 1)
    bounded = [f.message for f in check_spec(spec).findings]
    assert "the environment's language class is not decided: the language's DFA has more than 1 states" in bounded
