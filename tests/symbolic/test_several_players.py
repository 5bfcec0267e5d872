"""Several environment players (``environment.players``): the symbolic backend's partitioned
relations against the explicit backend's product of the players, on random small specs."""

from __future__ import annotations

from typing import Any

from agreement import verdicts
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gisynth.families import to_spec

SETTINGS = settings(max_examples=8, deadline=None, suppress_health_check=[HealthCheck.too_slow])


@st.composite
def several_player_specs(draw: st.DrawFn) -> dict[str, Any]:
    """An agent x on a line against one or two kinds of environment players (copies under count),
    each with guarded moves, a stay or none, its own where and blocked_when, and shared ones."""
    hi = draw(st.integers(1, 3))
    players = []
    for kind in draw(st.lists(st.sampled_from(["p", "q"]), min_size=1, max_size=2, unique=True)):
        count = draw(st.sampled_from([None, 1, 2]))
        player: dict[str, Any] = {
            "name": kind, "vars": {"y": f"0..{hi}"},
            "moves": {"up": {"when": f"y < {hi}", "then": {"y": "y + 1"}},
                      "back": {"when": draw(st.sampled_from(["y > 0", "y > 1", "y > 0 and y != 2"])), "then": {"y": "y - 1"},
                               "blocked_when": draw(st.sampled_from(["y == x", "false", "x * 2 > y"]))}},
            "where": draw(st.sampled_from(["true", f"y != {hi}", "y >= 0"])),
            "initial": draw(st.sampled_from(["all", "y == 0", {"y": 0}])),
        }
        if count is not None:
            player["count"] = count
        if draw(st.booleans()):
            player["silent"] = "stay"
        if draw(st.booleans()):
            player["blocked_when"] = "y == x"
        players.append(player)
    names = [f"{p['name']}{i + 1}" if "count" in p else p["name"] for p in players for i in range(p.get("count", 1))]
    environment: dict[str, Any] = {"players": players}
    if len(names) > 1 and draw(st.booleans()):
        environment["where"] = f"not ({names[0]}_y == {hi} and {names[1]}_y == {hi})"
    if len(names) > 1 and draw(st.booleans()):
        environment["blocked_when"] = f"{names[0]}_y + {names[-1]}_y == x"
    agent: dict[str, Any] = {"vars": {"x": f"0..{hi}"}, "initial": {"x": 0},
                             "moves": {"up": {"when": f"x < {hi}", "then": {"x": "x + 1"}},
                                       "down": {"when": "x > 0", "then": {"x": "x - 1"}}},
                             "blocked_when": " or ".join(f"x == {n}_y" for n in names)}
    task = {draw(st.sampled_from(["reach", "avoid"])): f"x == {hi}",
            "dead_ends": draw(st.sampled_from(["agent-wins", "agent-loses"]))}
    return {"agent": agent, "environment": environment, "task": task}


@SETTINGS
@given(several_player_specs())
def test_several_players_agree(data: dict[str, Any]) -> None:
    explicit, symbolic = verdicts(to_spec(data))
    assert symbolic == explicit

