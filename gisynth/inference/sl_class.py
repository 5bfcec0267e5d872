"""Is a regular language Strictly Local, and for which smallest k? (Sec. IV-C)

Stage: inference. Consumes a ``DFA`` or a semiautomaton given as plain tables; produces a frozen
``SLVerdict``. The paper uses Caron's algorithm (P. Caron, "Families of locally testable
languages", 1998; Theor. Comput. Sci. 242, 2000), which decides strict local testability on the
pair graph of the minimal automaton. We use the equivalent, exact suffix-substitution-closure
characterisation (Rogers & Pullum 2011, "Aural pattern recognition experiments and the
subregular hierarchy") and read the smallest k off the same pair graph.

**Closure.** With the paper's ``f_k`` on ``⋊w⋉`` (short words included, see
``gisynth.inference.strictly_local``), L is SL_k iff for all words ``u1, v1, u2, v2`` and every
``x ∈ Sigma^{k-1}``: ``u1 x v1 ∈ L`` and ``u2 x v2 ∈ L`` imply ``u1 x v2 ∈ L``. (Only if: every
k-factor of ``⋊u1xv2⋉`` lies inside ``⋊u1x`` or inside ``xv2⋉``. If: for ``G = f_k(L)`` a word
whose factors are all in G is rebuilt from left to right by substitutions; a short factor holds
both boundaries, so it can only come from the word itself.)

**Pair graph.** Let M be the trim minimal DFA of L (only useful states, partial moves). Put
``p = δ(i, u1 x)`` and ``q = δ(i, u2 x)``; the closure says the residual of q is contained in the
residual of p, and by symmetry they are equal, i.e. ``p = q`` in M. So L is SL_k iff *every pair
of useful states reading the same word x of length k-1 lands on one state*: in the graph on
unordered pairs ``{p, q}`` of useful states with ``{p, q} -a-> {δ(p, a), δ(q, a)}`` (when both
moves exist), every path of length k-1 must end on the diagonal. The diagonal only leads to the
diagonal, so a path that ends off the diagonal stays off it throughout. Hence:

* a cycle among off-diagonal pairs gives such paths of every length: L is not SL;
* otherwise the off-diagonal pairs form a DAG; let ``l`` be its longest path (in edges; -1 if
  there is no off-diagonal pair, i.e. M has at most one state). Suffixes of a path are paths, so
  paths of every length ``<= l`` end off the diagonal and none longer: L is SL_k iff
  ``k - 1 > l``, and the smallest k is ``max(1, l + 2)``.

Boundary cases: the empty language and the languages ``A*`` (one useful state) are SL_1; x ranges
over ``Sigma^{k-1}`` only (no boundary symbol), which is what the short-word rule requires.

**The paper's bound.** ``level_bound`` is Lemma (Sec. IV-C): ``k_max = max_{q ∈ F} γ(q) + 1`` on
the canonical DFA. It is *not* an upper bound in general. ``(ab)*`` has one final state, at
level 0, so ``k_max = 1``, yet it is SL_2 and not SL_1. Among semiautomata (all states final, the
paper's setting), the three-state one
``0 -a-> 1 -a-> 2``, ``1 -b-> 0``, ``2 -b-> 2`` (all final, initial 0) has ``k_max = 3`` but is
SL_4 and not SL_3 (``ab`` and ``aab`` are read, ``abb`` is not, although ``aabb`` is). We report
it as the paper defines it, next to the exact k.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from gisynth.automata.dfa import DFA, determinize, levels, minimize
from gisynth.errors import CompileError


@dataclass(frozen=True)
class SLVerdict:
    """Whether a language is SL, the smallest such k (``None`` if not SL), and the paper's
    ``k_max = max level of a final state + 1`` on its canonical DFA."""

    is_sl: bool
    k: int | None
    k_max: int


def off_diagonal_depth(dfa: DFA) -> int | None:
    """Longest path among off-diagonal pairs of the trim minimal DFA; ``None`` if they cycle.

    Kahn-style peeling: remove the pairs with no incoming edge, layer by layer; a pair removed
    in layer ``j`` ends a longest path of exactly ``j`` edges. Pairs never removed lie on or
    after a cycle.

    >>> off_diagonal_depth(DFA(("a",), [[0]], 0, [True])) # a*: one useful state
    -1
    """
    m = minimize(dfa)
    n = m.n_states
    if n <= 1:
        return -1
    p, q = np.triu_indices(n, k=1)  # pair j is {p[j] < q[j]}, in row-major order

    def pair_id(lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
        lo, hi = lo.astype(np.int64), hi.astype(np.int64)
        pair: np.ndarray = lo * (2 * n - lo - 1) // 2 + (hi - lo - 1)  # rows before lo, then the column
        return pair

    sources, targets = [], []
    for a in range(len(m.alphabet)):
        sp, sq = m.next[p, a], m.next[q, a]
        keep = (sp >= 0) & (sq >= 0) & (sp != sq)  # moves onto the diagonal never matter
        lo, hi = np.minimum(sp[keep], sq[keep]), np.maximum(sp[keep], sq[keep])
        sources.append(np.flatnonzero(keep))
        targets.append(pair_id(lo, hi))
    src, dst = np.concatenate(sources), np.concatenate(targets)
    order = np.argsort(src, kind="stable")
    src, dst = src[order], dst[order]
    start = np.searchsorted(src, np.arange(p.size + 1))
    indegree = np.bincount(dst, minlength=p.size)
    layer = np.flatnonzero(indegree == 0)
    removed, depth = 0, -1
    while layer.size:  # every round removes at least one pair, so at most n(n-1)/2 rounds
        removed += layer.size
        depth += 1
        out = np.concatenate([dst[start[u]:start[u + 1]] for u in layer])
        np.subtract.at(indegree, out, 1)
        touched = np.unique(out)
        layer = touched[indegree[touched] == 0]
    return depth if removed == p.size else None


def level_bound(dfa: DFA) -> int:
    """The paper's ``k_max``: one more than the largest level of a final state of the
    canonical DFA (1 for the empty language, which has no final state)."""
    m = minimize(dfa)
    final_levels = levels(m)[m.final]
    return int(final_levels.max()) + 1 if final_levels.size else 1


def sl_class(dfa: DFA) -> SLVerdict:
    """Decide whether ``L(dfa)`` is Strictly Local and find the smallest k (module docstring).

    >>> sl_class(DFA(("a", "b"), [[1, -1], [-1, 0]], 0, [True, False]))  # (ab)*
    SLVerdict(is_sl=True, k=2, k_max=1)
    """
    depth = off_diagonal_depth(dfa)
    k = None if depth is None else max(1, depth + 2)
    return SLVerdict(k is not None, k, level_bound(dfa))


def is_sl_k(dfa: DFA, k: int) -> bool:
    """Whether ``L(dfa)`` is SL_k (the hierarchy is nested, so: SL with smallest k' <= k)."""
    verdict = sl_class(dfa)
    return verdict.is_sl and verdict.k is not None and verdict.k <= k


def semiautomaton_dfa(n_states: int, alphabet: Sequence[str], next_table: np.ndarray,
                      initial_states: Sequence[int] | np.ndarray, max_states: int | None = None) -> DFA:
    """The DFA of a semiautomaton's language: the words readable from some initial state.

    Raises ``CompileError`` if the table does not have ``n_states`` rows and one column per
    symbol, or refers to a state outside ``0..n_states-1``.
    """
    table = np.asarray(next_table)
    if table.ndim != 2 or table.shape != (n_states, len(alphabet)):
        raise CompileError(f"next table has shape {table.shape}, expected ({n_states}, {len(alphabet)})")
    if table.size and (table.min() < -1 or table.max() >= n_states):
        raise CompileError(f"next table refers to a state outside 0..{n_states - 1}")
    if len(initial_states) == 0:
        raise CompileError("a semiautomaton needs at least one initial state")
    return determinize(tuple(alphabet), table, initial_states, max_states=max_states)


def sl_class_of_semiautomaton(n_states: int, alphabet: Sequence[str], next_table: np.ndarray,
                              initial_states: Sequence[int] | np.ndarray, max_states: int | None = None) -> SLVerdict:
    """``sl_class`` for a semiautomaton (all states final, several initial states allowed);
    ``max_states`` bounds its DFA (the pair graph is quadratic in it): past it, a ``CompileError``.

    ``next_table[q, a]`` is the successor of state ``q`` on ``alphabet[a]`` or -1.

    >>> sl_class_of_semiautomaton(3, ("a", "b"), np.array([[1, -1], [2, 0], [-1, 2]]), [0])
    SLVerdict(is_sl=True, k=4, k_max=3)
    """
    return sl_class(semiautomaton_dfa(n_states, alphabet, next_table, initial_states, max_states))
