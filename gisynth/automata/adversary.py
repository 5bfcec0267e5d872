"""The adversary's true rule, written in the spec's ``adversary`` section, as a true environment.

Stage: ``Spec`` + the environment's ``Semiautomaton`` -> ``EnvironmentProduct`` | None. The ``environment`` section is the physical
model; ``adversary.permitted`` (the grammar G of the declared class, as in the paper) or
``adversary.forbidden`` (the factors it never completes) restrict which of its moves the
adversary really makes. The true environment is the physical one crossed with the class's
acceptor, keeping the moves the rule allows: the same construction as the learner's A2^(0)
(``automata.environment_product``). With no rule the physical environment is the truth.
``game.true_game.compile_game`` compiles the true game from it, so solve, check and learn agree.
"""

from __future__ import annotations

from gisynth.automata.acceptors import Acceptor, allowed, forbids
from gisynth.automata.environment_product import EnvironmentProduct, environment_product
from gisynth.automata.semiautomaton import Semiautomaton, observable_alphabet
from gisynth.automata.slk import LEFT, RIGHT
from gisynth.errors import LearnError, SpecError
from gisynth.spec.models import AdversarySpec, Spec


def adversary_symbols(spec: Spec, env: Semiautomaton, adversary: AdversarySpec | None) -> tuple[str, ...]:
    """What the adversary's words are over: its declared alphabet, else every non-silent action
    (``reads: actions``) or every environment state (``reads: states``)."""
    if adversary is not None and adversary.reads == "states":
        if not adversary.alphabet:
            return env.states
        moves = env.next[:, [b for b in range(len(env.actions)) if b != env.silent]]
        entered = {env.states[t] for t in moves[moves >= 0]}
        undeclared = sorted(entered - set(adversary.alphabet))
        if undeclared:
            raise LearnError(f"the environment enters states outside the declared alphabet: {', '.join(undeclared)}",
                             spec.source.locate(("adversary", "alphabet")))
        return tuple(adversary.alphabet)
    declared = adversary.alphabet if adversary is not None and adversary.alphabet else None
    alphabet, undeclared = observable_alphabet(env, declared)
    if undeclared:
        raise LearnError(f"the environment takes actions outside the declared alphabet: {', '.join(undeclared)}",
                         spec.source.locate(("adversary", "alphabet")))
    return tuple(env.actions[b] for b in alphabet)


def spec_acceptor(spec: Spec, symbols: tuple[str, ...], language_class: str, k: int,
                  tier: tuple[str, ...] | None) -> Acceptor:
    """The acceptor of a class; a tsl tier must be made of the adversary's symbols, and not empty."""
    if language_class == "tsl":
        if not symbols:
            raise LearnError("class tsl over an empty alphabet: the adversary has no symbol a tier could hold",
                             spec.source.locate(("adversary", "alphabet")), "give the environment actions other than the silent one")
        if not tier:
            raise LearnError("class tsl with an empty tier: no move of the adversary would count",
                             spec.source.locate(("adversary", "tier")),
                             "name the symbols its rule looks at, or leave 'tier' out to learn the tier")
        outside = [t for t in tier if t not in symbols]
        if outside:
            raise LearnError(f"tier symbols {', '.join(outside)} are not symbols of the adversary",
                             spec.source.locate(("adversary", "tier")))
    return Acceptor(language_class, k, symbols, frozenset(tier or ()))


def rule_tier(adversary: AdversarySpec) -> tuple[str, ...] | None:
    """The tier the rule is written on: ``tier``, else (tsl with the tier learned) the symbols its
    factors name, in the order they first appear; None for another class."""
    if adversary.language_class != "tsl":
        return None
    if adversary.tier is not None:
        return tuple(adversary.tier)
    factors = adversary.permitted or adversary.forbidden or ()
    return tuple(dict.fromkeys(s for f in factors for s in f if s not in (LEFT, RIGHT)))


def true_environment(spec: Spec, env: Semiautomaton) -> EnvironmentProduct | None:
    """The environment the adversary really is: the physical ``env`` restricted by the spec's
    rule, or None when the spec writes no rule (then the physical environment is the truth)."""
    adversary = spec.adversary
    if adversary is None or (adversary.permitted is None and adversary.forbidden is None):
        return None
    symbols = adversary_symbols(spec, env, adversary)
    acceptor = spec_acceptor(spec, symbols, adversary.language_class, adversary.k, rule_tier(adversary))
    key = "permitted" if adversary.permitted is not None else "forbidden"
    factors = frozenset(tuple(f) for f in getattr(adversary, key))
    for i, factor in enumerate(getattr(adversary, key)):
        problem = _factor_problem(tuple(factor), acceptor)
        if problem:
            raise SpecError(problem, spec.source.locate(("adversary", key, i)))
    k = acceptor.k
    if key == "permitted":
        return environment_product(env, acceptor, adversary.reads, lambda f: allowed(f, factors, k))
    return environment_product(env, acceptor, adversary.reads, lambda f: not forbids(f, factors))


def _factor_problem(factor: tuple[str, ...], acceptor: Acceptor) -> str | None:
    """Why ``factor`` cannot be a factor of the class's grammar (None if it can)."""
    k, cls = acceptor.k, acceptor.language_class
    if not factor:
        return "an empty factor"
    if len(factor) > k:
        return f"{len(factor)} symbols, more than k = {k}"
    inner = factor[1:-1]
    if LEFT in inner or RIGHT in inner or factor[-1] == LEFT or factor[0] == RIGHT:
        return "⋊ may only open a factor and ⋉ only close it"
    if cls == "sp" and (LEFT in factor or RIGHT in factor):
        return "a subsequence (class sp) has no ⋊ or ⋉"
    if cls == "tsl":
        off = [s for s in factor if s not in acceptor.tier and s not in (LEFT, RIGHT)]
        if off:
            return f"{', '.join(off)} not on the tier"
    return None
