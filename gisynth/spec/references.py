"""Check that every name a spec uses is defined where it must be, with "did you mean" hints.

Stage: ``Spec`` (shape valid) -> ``Spec`` (references valid), or one ``SpecError``.
"""

from __future__ import annotations

from collections.abc import Iterable

from gisynth.errors import SpecError, did_you_mean
from gisynth.spec.expand import expand_transitions, player_actions
from gisynth.spec.models import PlayerSpec, Spec


class _Checker:
    def __init__(self, spec: Spec):
        self.spec = spec

    def fail(self, loc: tuple, message: str, hint: str | None = None) -> None:
        raise SpecError(message, self.spec.source.locate(loc), hint)

    def known(self, name: str, choices: Iterable[str], what: str, loc: tuple) -> None:
        choices = list(choices)
        if name not in set(choices):
            self.fail(loc, f"unknown {what} {name!r}", did_you_mean(name, choices))

    def unique(self, names: Iterable[str], what: str, loc: tuple) -> None:
        seen: set[str] = set()
        for index, name in enumerate(names):
            if name in seen:
                self.fail(loc + (index,), f"duplicate {what} {name!r}")
            seen.add(name)

    def player(self, player: PlayerSpec, section: str) -> None:
        states = player.states
        self.unique(states, "state", (section, "states"))
        if player.initial != "all":
            if not player.initial:
                self.fail((section, "initial"), "no initial state", "list at least one, or write 'all'")
            for i, q in enumerate(player.initial):
                self.known(q, states, "initial state", (section, "initial", i))
        for i, t in enumerate(player.transitions):
            self.known(t.source, states, "state", (section, "transitions", i, "from"))
            self.known(t.target, states, "state", (section, "transitions", i, "to"))
            if player.silent is not None and t.action == player.silent:
                self.fail((section, "transitions", i, "action"),
                          f"the silent action {player.silent!r} is a self-loop everywhere already",
                          "remove this transition")
        for link, ends in player.links.items():
            for j, q in enumerate(ends):
                self.known(q, states, "state", (section, "links", link, j))
            if ends[0] == ends[1]:
                self.fail((section, "links", link), f"link {link!r} joins state {ends[0]!r} to itself")
        for source, targets in player.adjacency.items():
            self.known(source, states, "state", (section, "adjacency", source))
            for j, q in enumerate(targets):
                self.known(q, states, "state", (section, "adjacency", source, j))
        if isinstance(player.blocks, dict):
            for q in player.blocks:
                self.known(q, states, "state", (section, "blocks", q))
        if player.moves == "swap-one" and player.blocks is None:
            self.fail((section, "moves"), "moves: swap-one needs 'blocks' (the set each state holds)",
                      "add blocks: by-name, or a mapping state -> resources")
        if not expand_transitions(player, section) and player.silent is None:
            self.fail((section,), "empty alphabet: no transitions and no silent action")

    def interaction(self, agent_actions: list[str], env_actions: list[str]) -> None:
        spec = self.spec
        tables = (("agent_blocked", agent_actions, "agent action"), ("environment_blocked", env_actions, "environment action"))
        for key, actions, what in tables:
            for i, row in enumerate(getattr(spec.interaction, key)):
                loc = ("interaction", key, i)
                self.known(row.agent, spec.agent.states, "agent state", loc + ("agent",))
                self.known(row.environment, spec.environment.states, "environment state", loc + ("environment",))
                for j, action in enumerate(row.actions):
                    self.known(action, actions, what, loc + ("actions", j))

    def task(self, symbols: list[str]) -> None:
        task, agent_states = self.spec.task, self.spec.agent.states
        for key in ("visit_all", "visit_in_order", "reach", "patrol", "persist", "avoid"):
            names = getattr(task, key)
            if names is not None:
                for i, q in enumerate(names):
                    self.known(q, agent_states, "agent state", ("task", key, i))
                if key != "visit_in_order":
                    self.unique(names, "agent state", ("task", key))
        fsa = task.fsa
        if fsa is None:
            return
        loc = ("task", "fsa")
        self.unique(fsa.states, "task state", loc + ("states",))
        if isinstance(fsa.initial, dict):
            for q1, qs in fsa.initial.items():
                self.known(q1, agent_states, "agent state", loc + ("initial", q1))
                self.known(qs, fsa.states, "task state", loc + ("initial", q1))
        else:
            for i, qs in enumerate(fsa.initial):
                self.known(qs, fsa.states, "task state", loc + ("initial", i))
        for i, qs in enumerate(fsa.final):
            self.known(qs, fsa.states, "task state", loc + ("final", i))
        alphabet = agent_states if fsa.reads == "states" else symbols
        for i, t in enumerate(fsa.transitions):
            self.known(t.source, fsa.states, "task state", loc + ("transitions", i, "from"))
            self.known(t.target, fsa.states, "task state", loc + ("transitions", i, "to"))
            self.known(t.symbol, alphabet, "symbol", loc + ("transitions", i, "symbol"))

    def adversary(self, env_actions: list[str]) -> None:
        adversary = self.spec.adversary
        if adversary is None:
            return
        silent = self.spec.environment.silent
        observable = [a for a in env_actions if a != silent]
        for key in ("alphabet", "tier"):
            names = getattr(adversary, key)
            for i, a in enumerate(names or ()):
                self.known(a, observable, "environment action", ("adversary", key, i))


def check_references(spec: Spec) -> None:
    """Raise ``SpecError`` at the first name used but not defined (or defined twice)."""
    checker = _Checker(spec)
    checker.player(spec.agent, "agent")
    checker.player(spec.environment, "environment")
    agent_actions = player_actions(spec.agent, "agent")
    env_actions = player_actions(spec.environment, "environment")
    overlap = sorted(set(agent_actions) & set(env_actions))
    if overlap:
        checker.fail(("environment",), f"action {overlap[0]!r} belongs to both players",
                     "the two alphabets must be disjoint (Sec. III-A)")
    checker.interaction(agent_actions, env_actions)
    checker.task(agent_actions + env_actions)
    checker.adversary(env_actions)
