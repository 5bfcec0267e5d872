"""Characteristic samples: a few words of a regular language that show every factor a learner
needs, so that a learner fed them returns the language itself.

Stage: inference (checks and benchmarks). Consumes a DFA of the target language (trim, so every
state can still reach acceptance); produces a set of words of the language. For the window
learners (SL-k, TSL-k, and the tier learner, which also needs the (k+1)-factors) the words show
every m-factor of ``⋊π_T(w)⋉`` for each tier T and width m asked for; for SP-k every word of
length at most k is enough, since an SP language holds each subsequence of its words.
"""

from __future__ import annotations

import itertools
from collections import deque
from collections.abc import Iterable, Sequence

from gisynth.automata.dfa import DFA, accepted_words
from gisynth.automata.slk import LEFT

Word = tuple[str, ...]


def completions(dfa: DFA) -> dict[int, Word]:
    """A shortest word leading from each state to acceptance (states that cannot are absent)."""
    finish: dict[int, Word] = {}
    for q in range(dfa.n_states):
        seen, queue = {q}, deque[tuple[int, Word]]([(q, ())])
        while queue:
            p, suffix = queue.popleft()
            if dfa.final[p]:
                finish[q] = suffix
                break
            for j, s in enumerate(dfa.alphabet):
                r = int(dfa.next[p, j])
                if r >= 0 and r not in seen:
                    seen.add(r)
                    queue.append((r, (*suffix, s)))
    return finish


def window_sample(dfa: DFA, widths: Iterable[int], tiers: Iterable[Sequence[str]]) -> set[Word]:
    """Words of ``L(dfa)`` showing every m-factor of the tier projections, for each m and tier.

    Breadth-first over (state, last m-1 symbols of ``⋊π_T(w)``): every move that completes a
    factor, and every accepting pair (which ends one), gives a word with it.
    """
    finish = completions(dfa)
    words: set[Word] = set()
    for tier, m in itertools.product([frozenset(t) for t in tiers], widths):
        start = (dfa.initial, (LEFT,)[:m - 1])
        seen, queue = {start}, deque[tuple[tuple[int, Word], Word]]([(start, ())])
        while queue:
            (q, tail), word = queue.popleft()
            if dfa.final[q]:
                words.add(word)
            for j, s in enumerate(dfa.alphabet):
                r = int(dfa.next[q, j])
                if r < 0 or r not in finish:
                    continue
                new = tail if s not in tier else (*tail, s)[max(len(tail) + 2 - m, 0):]
                words.add((*word, s) + finish[r])
                if (r, new) not in seen:
                    seen.add((r, new))
                    queue.append(((r, new), (*word, s)))
    return words


def sp_sample(dfa: DFA, k: int) -> set[Word]:
    """Every word of ``L(dfa)`` of length at most k: a characteristic sample for SP-k."""
    return set(accepted_words(dfa, k))
