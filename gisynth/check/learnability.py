"""Learnability findings of ``gisynth check``: does the declared class fit the true adversary,
with which smallest k, and can ``gisynth learn`` run on this spec?

Stage: ``Spec`` + ``Model`` -> findings. The true adversary is the physical environment or,
with a rule in ``adversary``, the product the rule allows (``automata.adversary``); its language is over
what the adversary reads (actions, or the states it enters).

* A declared class (SL, SP or TSL) fits at k when the adversary's moves depend only on the
  acceptor's state, relative to the physical environment the learner knows: over the pairs
  (true state, acceptor state) reachable from the announced starts, a symbol the environment
  could read there but the adversary does not completes a factor it never completes. Then the
  string extension learner, once it has seen every move, switches on exactly the true moves
  (``learn.exactness``: ``learn`` reports it identified). A move the environment cannot make at
  all needs no such factor: the learner's game has only the environment's own moves. k runs
  from 1 to the declared k. The true adversary is built with the declared class and k
  (``automata.adversary``), so it fits there: what check finds is the smallest k, and with no rule (the
  physical environment is the truth) that is 1. (Deciding SL on the adversary's language alone,
  as check once did, rejected adversaries the learner identifies: the learner knows the
  physical environment, so its structure needs no factor.)
* No class declared: whether the environment's own language is SL, and its smallest k, decided
  exactly (``inference.sl_class``); for a grid environment that is not, whether the language
  of the cells it enters is (then ``reads: states`` is the hint).

"learn can run" is decided by running what ``learn`` runs before its first game (``prepare``),
so check and learn cannot disagree.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from gisynth.automata.acceptors import Acceptor, Factor, forbids
from gisynth.automata.adversary import adversary_symbols, rule_tier, spec_acceptor, true_environment
from gisynth.automata.environment_product import announced, environment_product
from gisynth.automata.model import Model
from gisynth.check.findings import ERROR, INFO, WARNING, Finding
from gisynth.errors import CompileError, GisynthError
from gisynth.spec.models import Spec

if TYPE_CHECKING:
    from gisynth.inference.sl_class import SLVerdict

FIT_LIMIT = 20_000  # pairs explored per k before the SP/TSL fit is left undecided


def adversary_language(model: Model, reads: str | None = None) -> tuple[tuple[str, ...], np.ndarray, np.ndarray,
                                                                      list[str | None], np.ndarray]:
    """The true adversary as a deterministic table over its symbols: (symbols, next[t, symbol],
    initial states, the announced first symbol of each state (None where not initial), and
    possible[t, symbol]: whether the environment itself has that move where t stands).
    ``reads`` overrides what the adversary reads (the spec's, else actions)."""
    spec, env = model.spec, model.environment
    adversary = spec.adversary
    reads = reads or (adversary.reads if adversary is not None else "actions")
    symbols = env.states if adversary is None and reads == "states" else adversary_symbols(spec, env, adversary)
    truth = true_environment(spec, env)
    true_env = env if truth is None else truth.environment
    physical = np.arange(env.n_states) if truth is None else truth.projection
    index = {s: i for i, s in enumerate(symbols)}

    def symbol_of(b: int, target: int) -> int:
        return index.get(env.states[target] if reads == "states" else env.actions[b], -1)

    table = np.full((true_env.n_states, len(symbols)), -1, dtype=np.int32)
    for t, b in zip(*np.nonzero(true_env.next >= 0)):
        if b != true_env.silent:
            target = int(true_env.next[t, b])
            a = symbol_of(int(b), int(physical[target]))
            if a >= 0:
                table[t, a] = target
    moves = np.zeros((env.n_states, len(symbols)), dtype=bool)
    for p, b in zip(*np.nonzero(env.next >= 0)):
        a = symbol_of(int(b), int(env.next[p, b])) if b != env.silent else -1
        if a >= 0:
            moves[p, a] = True
    first: list[str | None] = [None] * true_env.n_states
    for t in true_env.initial:
        first[t] = announced(env, reads, symbols, int(physical[t]))
    return symbols, table, true_env.initial, first, moves[physical]


def moves_follow_acceptor(table: np.ndarray, initial: np.ndarray, first: list[str | None], possible: np.ndarray,
                          acceptor: Acceptor, limit: int = FIT_LIMIT) -> bool | None:
    """Whether the adversary's moves depend only on ``acceptor``'s state (module docstring);
    None when more than ``limit`` pairs would have to be explored. ``possible`` says which
    moves the environment has at all (``adversary_language``)."""
    symbols = acceptor.symbols
    starts = [(int(t), acceptor.initial if (s := first[t]) is None else acceptor.step(acceptor.initial, s)[0])
              for t in initial]
    seen, stack, grammar = set(starts), list(starts), set[Factor]()
    absent: list[tuple[Factor, ...]] = []
    while stack:
        t, state = stack.pop()
        for a, symbol in enumerate(symbols):
            if table[t, a] < 0 and not possible[t, a]:
                continue  # not a move of the environment's: never in the learner's game
            after, factors = acceptor.step(state, symbol)
            if table[t, a] < 0:
                absent.append(factors)
                continue
            grammar.update(factors)
            pair = (int(table[t, a]), after)
            if pair not in seen:
                if len(seen) >= limit:
                    return None
                seen.add(pair)
                stack.append(pair)
    return all(not set(f) <= grammar for f in absent)


# The exact SL decision builds the pair graph of the language's DFA, quadratic in its states.
SL_DECISION_MAX_STATES = 2_000


def _environment_sl(model: Model, reads: str | None = None) -> SLVerdict:
    """Whether the environment's own language (over ``reads``) is SL; ``CompileError`` past
    ``SL_DECISION_MAX_STATES``."""
    from gisynth.inference.sl_class import sl_class_of_semiautomaton

    symbols, table, initial, _, _ = adversary_language(model, reads)
    return sl_class_of_semiautomaton(len(table), symbols, table, [int(q) for q in initial], SL_DECISION_MAX_STATES)


def class_fit(spec: Spec, model: Model) -> list[Finding]:
    """Whether the declared class fits the true adversary, and its smallest k."""
    adversary = spec.adversary
    if adversary is None:
        try:
            verdict = _environment_sl(model)
        except CompileError:  # its DFA is too large for the quadratic pair graph: say so, decide nothing
            return [Finding(INFO, "the environment's language class is not decided: the language's DFA has more "
                            f"than {SL_DECISION_MAX_STATES:,} states", spec.source.locate(()))]
        found = f"SL_{verdict.k}" if verdict.is_sl else "not Strictly Local"
        hint = f"adversary: {{class: sl, k: {verdict.k}}} would fit" if verdict.is_sl else _cells_hint(spec, model)
        return [Finding(INFO, f"no adversary class declared; the environment's language is {found}",
                        spec.source.locate(()), hint)]
    symbols, table, initial, first, possible = adversary_language(model)
    where = spec.source.locate(("adversary", "k"))
    k, name = adversary.k, adversary.language_class.upper()
    # The tier learned: the fit is that of the rule's tier (what the learner should find), or of
    # every symbol when there is no rule (a TSL language on the whole alphabet is SL).
    tier = rule_tier(adversary) or (symbols if adversary.language_class == "tsl" else None)
    learned = adversary.language_class == "tsl" and adversary.tier is None
    label = f"{name}_{k}" + (f" (tier learned; fit checked on {{{', '.join(tier or ())}}})" if learned else "")
    smallest = None
    for j in range(1, k + 1):
        fits = moves_follow_acceptor(table, initial, first, possible,
                                     spec_acceptor(spec, symbols, adversary.language_class, j, tier))
        if fits is None:
            return [Finding(INFO, f"declared {label}: not decided (more than {FIT_LIMIT:,} histories "
                            f"at k = {j})", where)]
        if fits:
            smallest = j
            break
    if smallest is None:  # a rule written in the class fits it (module docstring): checked, not assumed
        return [Finding(ERROR, f"declared {label} does not fit", where,
                        "the learner would switch on moves the adversary never makes")]
    if smallest < k:
        return [Finding(INFO, f"declared {label} fits; the smallest k is {smallest}", where,
                        "a smaller k needs fewer observations")]
    return [Finding(INFO, f"declared {label} fits and is the smallest k", where)]


def _cells_hint(spec: Spec, model: Model) -> str | None:
    """For a grid environment whose moves (N, E, ...) are not Strictly Local (where a wall stops
    it depends on more than its last moves), the SL class of the cells it enters, if there is one."""
    if spec.environment.grid is None:
        return None
    try:
        verdict = _environment_sl(model, "states")
    except CompileError:
        return None
    return f"adversary: {{class: sl, k: {verdict.k}, reads: states}} would fit, over the cells it enters" if verdict.is_sl else None


def idle_rule_factors(spec: Spec, model: Model) -> list[Finding]:
    """A warning for each factor of the rule that no move of the environment can complete (a
    forbidden factor no completed factor contains, a permitted one never completed): it has no
    effect, and is usually a typo."""
    adversary = spec.adversary
    if adversary is None or (adversary.permitted is None and adversary.forbidden is None):
        return []
    env = model.environment
    acceptor = spec_acceptor(spec, adversary_symbols(spec, env, adversary), adversary.language_class,
                             adversary.k, rule_tier(adversary))
    completed = set(environment_product(env, acceptor, adversary.reads).factors)
    key = "permitted" if adversary.permitted is not None else "forbidden"
    findings = []
    for i, factor in enumerate(getattr(adversary, key)):
        g = tuple(factor)
        used = g in completed if key == "permitted" else forbids(tuple(completed), frozenset({g}))
        if not used:
            findings.append(Finding(WARNING, f"no move of the environment completes {' '.join(g)}: this factor has "
                                    "no effect", spec.source.locate(("adversary", key, i))))
    return findings


def learn_readiness(spec: Spec, max_states: int) -> list[Finding]:
    """Whether ``gisynth learn`` can run on this spec: what it compiles before its first game."""
    from gisynth.learn.experiment import prepare

    if spec.adversary is None:
        return [Finding(INFO, "gisynth learn cannot run: the spec has no 'adversary' section",
                        spec.source.locate(()), "declare the class the agent assumes, or pass --class and --k")]
    findings = []
    if spec.environment.silent is None:
        findings.append(Finding(INFO, "gisynth learn --adversary static and --no-learning blind cannot run: the "
                                "environment has no silent action", spec.source.locate(("environment", "silent"))))
    try:
        setup = prepare(spec, max_states)
    except GisynthError as error:
        # An error with a line says where; one that only names the spec (a size limit) is the adversary's.
        where = error.location if error.location.line is not None else spec.source.locate(("adversary",))
        return [Finding(ERROR, f"gisynth learn cannot run: {error.message}", where, error.hint)]
    return findings + [Finding(INFO, f"gisynth learn can run (A2^(0): {setup.hypothesis.environment.n_states:,} states, "
                    f"G^(0): {setup.hypothesis.game.n_states:,} states)", spec.source.locate(("adversary",)))]


def learnability(spec: Spec, model: Model, max_states: int) -> list[Finding]:
    """The class fit, then whether learn can run. A rule that cannot be built is raised: it
    breaks every command (``game.true_game.compile_game`` builds it), so ``check_spec`` stops there."""
    true_environment(spec, model.environment)
    try:
        fit = class_fit(spec, model)
    except GisynthError as error:  # e.g. an action outside the declared alphabet
        fit = [Finding.from_error(error)]
    return fit + idle_rule_factors(spec, model) + learn_readiness(spec, max_states)
