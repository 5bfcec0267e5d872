"""Check that every name a spec uses is defined where it must be, with "did you mean" hints.

Stage: ``Spec`` (shape valid) -> ``Spec`` (references valid), or one ``SpecError``.
"""

from __future__ import annotations

from collections.abc import Iterable

from gisynth import limits
from gisynth.errors import SpecError, did_you_mean
from gisynth.spec.expand import ExpandedTransition, expand_transitions, player_actions
from gisynth.spec.marks import SpecPath
from gisynth.spec.models import GuardedMove, PlayerSpec, Spec


class _Checker:
    def __init__(self, spec: Spec):
        self.spec = spec

    def fail(self, loc: SpecPath, message: str, hint: str | None = None) -> None:
        raise SpecError(message, self.spec.source.locate(loc), hint)

    def known(self, name: str, choices: dict[str, None], what: str, loc: SpecPath) -> None:
        """``choices`` is an ordered dict (``dict.fromkeys``): membership in O(1), so checking a
        spec is linear in its size, and hints in spec order."""
        if name not in choices:
            self.fail(loc, f"unknown {what} {name!r}", did_you_mean(name, choices))

    def unique(self, names: Iterable[str], what: str, loc: SpecPath) -> None:
        seen: set[str] = set()
        for index, name in enumerate(names):
            if name in seen:
                self.fail(loc + (index,), f"duplicate {what} {name!r}")
            seen.add(name)

    def player(self, player: PlayerSpec, section: str) -> None:
        if player.vars is not None:
            from gisynth.spec.parametric import parse_player  # late: it imports the models' users

            parse_player(_own_moves(self.spec) if section == "environment" else self.spec, section)
            if not player.moves and player.silent is None:
                self.fail((section,), "empty alphabet: no moves and no silent action")
            return
        states = dict.fromkeys(player.states)
        self.unique(player.states, "state", (section, "states"))
        if player.initial != "all":
            if not player.initial:
                self.fail((section, "initial"), "no initial state", "list at least one, or write 'all'")
            for i, q in enumerate(player.initial):
                self.known(q, states, "initial state", (section, "initial", i))
        for i, written in enumerate(player.transitions):
            self.known(written.source, states, "state", (section, "transitions", i, "from"))
            self.known(written.target, states, "state", (section, "transitions", i, "to"))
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
        if player.moves is not None and len(states) > limits.MAX_MOVES_STATES:
            self.fail((section, "moves"), f"moves: {player.moves} over {len(states):,} states, over the limit of "
                      f"{limits.MAX_MOVES_STATES:,}", "write the moves as adjacency or transitions")
        expanded = expand_transitions(player, section)
        if player.moves == "complete" and player.silent in states and len(states) > 1:
            other = next(q for q in player.states if q != player.silent)
            expanded.append(ExpandedTransition(other, player.silent, player.silent, (), (section, "moves")))
        for move in expanded:
            if player.silent is not None and move.action == player.silent:
                # A move with the silent action's name would be read as the self-loop.
                explicit = move.loc[1] == "transitions"
                self.fail(move.loc + (("action",) if explicit else ()),
                          f"the silent action {player.silent!r} is a self-loop everywhere already"
                          + ("" if explicit else f", but this names a move {move.source} -> {move.target} by it"),
                          "remove this transition" if explicit else "rename the silent action")

    def interaction(self, agent_actions: list[str], env_actions: list[str]) -> None:
        spec = self.spec
        agent_states, env_states = dict.fromkeys(spec.agent.states), dict.fromkeys(spec.environment.states)
        tables = (("agent_blocked", dict.fromkeys(agent_actions), "agent action"),
                  ("environment_blocked", dict.fromkeys(env_actions), "environment action"))
        for key, actions, what in tables:
            for i, row in enumerate(getattr(spec.interaction, key)):
                loc = ("interaction", key, i)
                self.known(row.agent, agent_states, "agent state", loc + ("agent",))
                self.known(row.environment, env_states, "environment state", loc + ("environment",))
                for j, action in enumerate(row.actions):
                    self.known(action, actions, what, loc + ("actions", j))

    def task(self, symbols: list[str]) -> None:
        task, agent_states = self.spec.task, dict.fromkeys(self.spec.agent.states)
        for key in ("visit_all", "visit_in_order", "reach", "patrol", "persist", "avoid"):
            names = getattr(task, key)
            if isinstance(names, str):
                self.condition(key, names)
            elif names is not None and self.spec.agent.vars is None:
                # a parametric agent's states are known once built: automata.conditions checks them
                for i, q in enumerate(names):
                    self.known(q, agent_states, "agent state", ("task", key, i))
        if task.assume is not None and self.spec.environment.vars is None:
            env_states = dict.fromkeys(self.spec.environment.states)
            for i, q in enumerate(task.assume):
                self.known(q, env_states, "environment state", ("task", "assume", i))
        fsa = task.fsa
        if fsa is None:
            return
        loc = ("task", "fsa")
        self.unique(fsa.states, "task state", loc + ("states",))
        task_states = dict.fromkeys(fsa.states)
        if isinstance(fsa.initial, dict):
            for q1, qs in fsa.initial.items():
                self.known(q1, agent_states, "agent state", loc + ("initial", q1))
                self.known(qs, task_states, "task state", loc + ("initial", q1))
        else:
            for i, qs in enumerate(fsa.initial):
                self.known(qs, task_states, "task state", loc + ("initial", i))
        for i, qs in enumerate(fsa.final):
            self.known(qs, task_states, "task state", loc + ("final", i))
        alphabet = agent_states if fsa.reads == "states" else dict.fromkeys(symbols)
        for i, t in enumerate(fsa.transitions):
            self.known(t.source, task_states, "task state", loc + ("transitions", i, "from"))
            self.known(t.target, task_states, "task state", loc + ("transitions", i, "to"))
            self.known(t.symbol, alphabet, "symbol", loc + ("transitions", i, "symbol"))

    def condition(self, key: str, text: str) -> None:
        """``task.<key>`` written as a condition: a boolean over a parametric agent's variables."""
        from gisynth.spec.expressions import BOOL, ExpressionError, parse_expression
        from gisynth.spec.parametric import located_error, parse_player, spec_constants

        if self.spec.agent.vars is None:
            self.fail(("task", key), "a task written as a condition needs a parametric agent (vars)",
                      "list the agent states instead")
        kinds = parse_player(self.spec, "agent").kinds()
        try:
            parse_expression(text, kinds, spec_constants(self.spec), BOOL)
        except ExpressionError as exc:
            raise located_error(self.spec.source, ("task", key), exc) from None

    def adversary(self, env_actions: list[str]) -> None:
        adversary = self.spec.adversary
        if adversary is None:
            return
        silent = self.spec.environment.silent
        observable = dict.fromkeys(a for a in env_actions if a != silent)
        what = "environment action"
        if adversary.reads == "states":  # the adversary's words are over the states it enters
            observable, what = dict.fromkeys(self.spec.environment.states), "environment state"
        for key in ("alphabet", "tier"):
            names = getattr(adversary, key)
            for i, a in enumerate(names or ()):
                self.known(a, observable, what, ("adversary", key, i))
        for key in ("permitted", "forbidden"):
            for i, factor in enumerate(getattr(adversary, key) or ()):
                for j, a in enumerate(factor):
                    if a not in ("⋊", "⋉"):  # the word boundaries of automata.slk
                        self.known(a, observable, what, ("adversary", key, i, j))


def _own_moves(spec: Spec) -> Spec:
    """``spec`` with the joint moves of several environment players replaced by each copy's own
    moves (``p1.up``): a joint move's guard, updates and ``blocked_when`` are these joined, so they
    type-check when these do, and checking costs k players' moves, not their 5^k combinations."""
    from gisynth.spec.environment_players import copies

    env = spec.environment
    if env.players is None:
        return spec
    moves = {f"{c['name']}.{action}": GuardedMove.model_validate({k: v for k, v in move.items() if v is not None})
             for player in env.players for c in copies(player.model_dump(exclude_none=True))
             for action, move in c["moves"].items()}
    return spec.model_copy(update={"environment": env.model_copy(update={"moves": moves})})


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
