"""The compiler's inner loop as compiled kernels: a chunk of product states -> their moves.

Stage: inside ``game.product``. For interactions written with resources only (no explicit
blocked table, no ``blocked_when`` guard: the resources are bitsets, which a kernel can test),
one pass per chunk decodes each state's key, walks the mover's enabled moves in action order,
drops the blocked ones and the task's rejections, and writes the edges straight into buffers;
a second pass maps the target keys to state ids in a dense id map, numbering unseen keys in
order of first occurrence. The result is identical, array for array, to the numpy path in
``game.product`` (tests/game/test_product.py checks it), at a fraction of its memory traffic:
no temporary per move beyond the outputs.
"""

from __future__ import annotations

import numpy as np

from gisynth.game.compiled import AGENT, ENVIRONMENT


def expand_chunk(keys: np.ndarray, n2: int, ns: int, m1: int,
                   a_indptr: np.ndarray, a_action: np.ndarray, a_target: np.ndarray, a_uses: np.ndarray,
                   a_blocks: np.ndarray, e_indptr: np.ndarray, e_action: np.ndarray, e_target: np.ndarray,
                   e_uses: np.ndarray, e_blocks: np.ndarray, projection: np.ndarray, projected: bool,
                   task_next: np.ndarray, reads_states: bool, task_final: np.ndarray,
                   packed: np.ndarray, turn: np.ndarray, final: np.ndarray, ends: np.ndarray,
                   dst: np.ndarray, act: np.ndarray) -> int:
    """Fill the rows of ``keys`` (packed key and turn, ``game.packed``; final), their edges (target key, action) and
    ``ends[i]``, the edge count after state i; the number of edges."""
    k = 0
    for i in range(len(keys)):
        key = keys[i]
        c = key % 2
        rest = key // 2
        qs = rest % ns
        rest = rest // ns
        q2 = rest % n2
        q1 = rest // n2
        packed[i] = key // 2
        turn[i] = c
        final[i] = c == ENVIRONMENT and task_final[qs]
        if c == AGENT:  # the mover's moves, and the other player's state, which may block them
            mover, other = q1, projection[q2] if projected else q2  # the interaction reads the physical state
            indptr, action, target, uses, blocks = a_indptr, a_action, a_target, a_uses, a_blocks
        else:
            mover, other = q2, q1
            indptr, action, target, uses, blocks = e_indptr, e_action, e_target, e_uses, e_blocks
        for j in range(indptr[mover], indptr[mover + 1]):
            blocked = False
            for w in range(uses.shape[1]):
                if uses[j, w] & blocks[other, w]:
                    blocked = True
                    break
            if blocked:
                continue
            t = target[j]
            b = action[j]
            if c == AGENT:
                tq = task_next[qs, t] if reads_states else task_next[qs, b]
                to = ((t * n2 + q2) * ns + tq) * 2 + ENVIRONMENT
            else:  # reading agent states, the task does not move when the environment does
                b = m1 + b
                tq = qs if reads_states else task_next[qs, b]
                to = ((q1 * n2 + t) * ns + tq) * 2 + AGENT
            if tq < 0:
                continue
            dst[k] = to
            act[k] = b
            k += 1
        ends[i] = k
    return k


def number_keys(slot: np.ndarray, dst: np.ndarray, n_found: int, max_states: int,
                      found: np.ndarray, new_keys: np.ndarray) -> int:
    """``found[k]``: the id of key ``dst[k]``, numbering unseen keys from ``n_found`` on in order
    of first occurrence (``slot[key] = id + 1``); the number of new keys, or -1 as soon as they
    would take the game past ``max_states``."""
    n_new = 0
    for k in range(len(dst)):
        s = slot[dst[k]]
        if s == 0:
            if n_found + n_new >= max_states:
                return -1
            new_keys[n_new] = dst[k]
            n_new += 1
            s = n_found + n_new
            slot[dst[k]] = s
        found[k] = s - 1
    return n_new
